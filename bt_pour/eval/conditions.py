"""The seed's conditions, each the real mechanism with one thing changed; all share robot, perception and planner."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from bt_pour.resources import data_file
from bt_pour.run_mode import RunMode, run_mode


@dataclass(frozen=True)
class Condition:
    """How a trial is run: which engine, which mechanisms are on."""

    name: str
    mode: str  # Engine.run mode: tree | no_task_graph | fsm
    retry: bool = True
    safe_pose: bool = True
    uses_resolver: bool = True
    summary: str = ""
    needs_model: bool = False  # a language model must be configured, else the condition is not run

    def run_mode(self, fsm: str | None = None, fsm_params: Mapping[str, Any] | None = None) -> RunMode:
        """How Engine.run runs this condition (a state machine's file and parameters are the trial's)."""
        return run_mode(self.mode, retry=self.retry, safe_pose=self.safe_pose, fsm=fsm, fsm_params=fsm_params)


CONDITIONS: dict[str, Condition] = {
    "ours": Condition("ours", "tree", summary="resolver -> canonical tree with retry and safe pose"),
    "fsm": Condition(
        "fsm",
        "fsm",
        retry=False,
        safe_pose=False,
        uses_resolver=False,
        summary="scripted state machine per task family (trees/fsm), references bound by fixed rules",
    ),
    "no_task_graph": Condition(
        "no_task_graph",
        "no_task_graph",
        summary="a language model makes its own tool calls (no canonical sequencing); the runtime applies the tree's "
        "retry and safe-pose recovery to them",
        needs_model=True,
    ),
    "flat_sequence": Condition(
        "flat_sequence",
        "flat_sequence",
        summary="the tree's nominal calls replayed in order without the tree, with its recovery (no language model; "
        "never compared with the seed's LLM row)",
    ),
    "no_retry": Condition("no_retry", "tree", retry=False, summary="ours without retry"),
    "no_safe_pose": Condition("no_safe_pose", "tree", safe_pose=False, summary="ours without the safe pose"),
}
SEED_NAMES = {"fsm": "fsm_bt"}  # our condition -> its name in shared/reference/seed_results.yaml


def parse_list(text: str, known: tuple[str, ...] | list[str], what: str) -> list[str]:
    """A comma-separated choice from a known list (ValueError naming the bad item and the known ones)."""
    items = [x.strip() for x in text.split(",") if x.strip()]
    if not items:
        raise ValueError(f"--{what}: give at least one of {', '.join(known)}")
    bad = [x for x in items if x not in known]
    if bad:
        raise ValueError(f"--{what}: unknown {bad[0]!r} (known: {', '.join(known)})")
    return list(dict.fromkeys(items))


def fsm_file(task: str) -> str:
    """The scripted machine of a task family."""
    return str(data_file("trees", "fsm", f"{task}.yaml"))
