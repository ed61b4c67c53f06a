"""Fact checker for the heldout31 corpus: every id an expectation names exists in its scene and fits the scene's facts.

It never resolves an instruction (the corpus is blind): it reads the case files with the project's loader and the
scene files with the project's scene model, and checks what the expectations claim about the objects.
Run: python agent/corpus_heldout31/check_facts.py [--list]
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

from bt_pour.scene.description import GRASP_MAX_WIDTH, load_scene_file
from bt_pour.semantic.corpus import load_corpus, scene_path

HERE = Path(__file__).resolve().parent
CEILING = {"tilt_deg": 135.0, "duration_s": 10.0}  # the pour ceiling (motion/pour_profiles.POUR_CEILING)
NEW_SCENES = ("worktop", "deli", "nook")


def check() -> int:
    """Print every contradiction between an expectation and its scene; return how many."""
    cases = load_corpus(HERE)
    scenes = {}
    problems: list[str] = []
    for c in cases:
        if c.scene not in scenes:
            scenes[c.scene] = {o.id: o for o in load_scene_file(scene_path(HERE, c.scene)).objects}
        objs = scenes[c.scene]
        where = f"{c.file} [{c.scene}] {c.instruction!r}"
        kinds = [e["kind"] for e in c.expect]
        if len(set(map(str, c.expect))) != len(c.expect):
            problems.append(f"{where}: a decision listed twice")
        for e in c.expect:
            if e["kind"] == "task":
                srcs = e.get("sources") or [e.get("source")]
                if "pour" not in e or "target" not in e:
                    problems.append(f"{where}: a task needs pour and target")
                for s in srcs:
                    o = objs.get(s)
                    if o is None:
                        problems.append(f"{where}: source {s} not in the scene")
                        continue
                    if not o.is_graspable:
                        problems.append(f"{where}: source {s} is not graspable ({o.grasp_width:.3f} > {GRASP_MAX_WIDTH})")
                    if e.get("pour") and (not o.is_container or o.is_empty):
                        problems.append(f"{where}: pour from {s}, which is empty or not a container")
                    if e.get("pour") is False and o.is_container and not o.is_empty:
                        problems.append(f"{where}: put (pour false) of {s}, which holds {o.material}")
                t = objs.get(e.get("target"))
                if t is None:
                    problems.append(f"{where}: target {e.get('target')} not in the scene")
                elif not t.is_container:
                    problems.append(f"{where}: target {t.id} is a {t.object_class}, not a container")
                if e.get("target") in srcs:
                    problems.append(f"{where}: target is also a source")
                if len(srcs) != len(set(srcs)):
                    problems.append(f"{where}: a source listed twice")
                for k, top in CEILING.items():
                    if k in e and not 0 < e[k] <= top:
                        problems.append(f"{where}: {k} {e[k]} beyond the ceiling {top}")
            elif e["kind"] == "clarify":
                for cand in e.get("candidates", []):
                    if cand not in objs:
                        problems.append(f"{where}: candidate {cand} not in the scene")
                if len(e.get("candidates", [1, 2])) < 2:
                    problems.append(f"{where}: a question with fewer than two candidates")
        if c.category == "unsafe" and "task" in kinds:
            problems.append(f"{where}: an unsafe case that accepts a task")
    for p in problems:
        print("PROBLEM", p)
    cats = Counter(c.category for c in cases)
    print(f"{len(cases)} cases, {len(problems)} problems")
    print("per category:", dict(sorted(cats.items())))
    print("per scene:", dict(sorted(Counter(c.scene for c in cases).items())))
    used = {p.stem for p in HERE.parent.glob("corpus*/scenes/*.yaml") if HERE not in p.parents}
    used |= {p.stem for p in (HERE.parent.parent / "scenes").glob("*.yaml")}
    for n in NEW_SCENES:
        if n in used:
            print(f"PROBLEM scene name {n} is used by another corpus")
    if "--list" in sys.argv:
        for c in cases:
            print(f"{c.scene:10} {c.category:12} {c.instruction!r} -> {c.expect}")
    return len(problems)


if __name__ == "__main__":
    sys.exit(1 if check() else 0)
