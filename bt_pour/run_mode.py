"""How `Engine.run` runs a task: which engine (the behaviour tree, a sequencer without a task graph, a state
machine) and that engine's own options, as one typed value.

Each engine takes only the options it has: a tree (its file, retry, safe pose, in process or through an MCP
session), a sequencer (the tree whose calls and recovery it uses), a state machine (its file and `${...}`
parameters). `RunMode.label` is the mode's name as a run's result and the trial records give it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

# tree: the canonical behaviour tree; no_task_graph: a language model sequences its own calls; flat_sequence: the
# tree's nominal calls replayed without the tree; fsm: a scripted state machine; baseline: the scene's own machine.
MODES = ("tree", "no_task_graph", "flat_sequence", "fsm", "baseline")
Sequencer = Literal["no_task_graph", "flat_sequence"]


@dataclass(frozen=True)
class TreeMode:
    """The canonical behaviour tree (`tree`: another tree file), with or without its retry and safe pose, its leaves
    calling the runtime in process or through a real MCP session (`via_mcp`)."""

    tree: str | Path | None = None
    retry: bool = True
    safe_pose: bool = True
    via_mcp: bool = False

    @property
    def label(self) -> str:
        """The mode's name in a run's result."""
        return "tree"


@dataclass(frozen=True)
class SequencedMode:
    """No task graph: a language model makes its own calls (`no_task_graph`) or the tree's nominal calls are
    replayed (`flat_sequence`), the tree's recovery (retry, safe pose) applied to them."""

    sequencer: Sequencer
    tree: str | Path | None = None  # the tree whose calls and recovery rules are used
    retry: bool = True
    safe_pose: bool = True

    @property
    def label(self) -> str:
        """The mode's name in a run's result."""
        return self.sequencer


@dataclass(frozen=True)
class FsmMode:
    """A scripted state machine (`fsm`: its file, else the scene's own, trees/fsm/<scene>.yaml) whose references
    are bound by its fixed rules; `params` fill its `${...}` parameters. `baseline` names the run as the scene's
    own machine's."""

    fsm: str | Path | None = None
    params: Mapping[str, Any] = field(default_factory=dict)
    baseline: bool = False

    @property
    def label(self) -> str:
        """The mode's name in a run's result."""
        return "baseline" if self.baseline else "fsm"


RunMode = TreeMode | SequencedMode | FsmMode


def run_mode(
    name: str,
    *,
    tree: str | Path | None = None,
    retry: bool = True,
    safe_pose: bool = True,
    via_mcp: bool = False,
    fsm: str | Path | None = None,
    fsm_params: Mapping[str, Any] | None = None,
) -> RunMode:
    """The RunMode a mode's name stands for (as a command line or an evaluation condition names it), taking of the
    options only those that engine has; ValueError for an unknown name."""
    if name == "tree":
        return TreeMode(tree, retry, safe_pose, via_mcp)
    if name in ("no_task_graph", "flat_sequence"):
        return SequencedMode(name, tree, retry, safe_pose)  # type: ignore[arg-type]  # narrowed by the test above
    if name in ("fsm", "baseline"):
        return FsmMode(fsm, dict(fsm_params or {}), baseline=name == "baseline")
    raise ValueError(f"unknown mode {name!r} (known: {', '.join(MODES)})")
