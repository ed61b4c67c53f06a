"""The harness's task instructions and the README's `bt-pour run` instructions resolve as they did before the
conversational resolver work of issue 23 (round 2): a change to the offline resolver must not change the tasks the
evaluation runs. The recorded decisions (tests/data/harness_decisions.json) were made by the resolver on main at
f248759; `python tests/unit/test_resolver_harness.py --record` writes them again (only on purpose)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from bt_pour.eval.worlds import FAMILIES, generate
from bt_pour.resources import builtin_scene
from bt_pour.scene.description import parse_scene
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.offline import OfflineResolver

RECORD = Path(__file__).resolve().parents[1] / "data" / "harness_decisions.json"
SEEDS = range(40)
README_RUNS = (("default", "pour the water into the cup on the right"), ("default", "pour it into the cup"))


def decisions() -> dict[str, Any]:
    """Every harness family's instruction for seeds 0-39 and the README's runs, with the decision for each."""
    resolver = OfflineResolver()
    out: dict[str, Any] = {}
    for task in FAMILIES:
        for seed in SEEDS:
            trial = generate(task, seed)
            scene = PlanningScene.from_description(parse_scene(trial.scene, f"{task} seed {seed}"))
            got = resolver.resolve(trial.instruction, scene).as_dict()
            out[f"{task}/{seed}"] = {"instruction": trial.instruction, "decision": got}
    for name, text in README_RUNS:
        got = resolver.resolve(text, PlanningScene.load(builtin_scene(name))).as_dict()
        out[f"readme/{name}/{text}"] = {"instruction": text, "decision": got}
    return out


def test_the_harness_and_readme_instructions_resolve_as_recorded():
    """Point of the brief: the five task families' instructions (and `bt-pour run`'s examples) are unchanged."""
    want = json.loads(RECORD.read_text())
    got = decisions()
    assert sorted(got) == sorted(want)
    changed = [k for k in want if got[k] != want[k]]
    assert not changed, f"{len(changed)} harness instructions now resolve differently, e.g. {changed[:3]}"
    assert sum(v["decision"]["kind"] == "task" for v in got.values()) >= 5 * len(SEEDS)  # the tasks are tasks


if __name__ == "__main__" and "--record" in sys.argv:
    RECORD.write_text(json.dumps(decisions(), indent=1, sort_keys=True) + "\n")
