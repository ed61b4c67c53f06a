"""Fact check of held-out corpus 29 against its scenes (reads files only; it never calls the resolver).

Every id a case names exists in its scene; a task's sources are graspable (a movable class, <= 75 mm wide); a pour's
sources hold something and are containers; a target is a container that is not a source; a question's candidates
exist. Warnings (not errors) flag "everything" tasks that leave out a graspable container holding something.
Run: python agent/corpus_heldout29/check_facts.py [--facts]  (--facts prints each scene's objects).
"""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import yaml

from bt_pour.scene.description import GRASP_MAX_WIDTH, SceneObject, load_scene_file
from bt_pour.semantic.corpus import load_corpus, scene_path

HERE = Path(__file__).resolve().parent


def scene_objects(name: str) -> dict[str, SceneObject]:
    """id -> object of a corpus scene (the folder's scenes/ first, else the shipped one)."""
    return {o.id: o for o in load_scene_file(scene_path(HERE, name)).objects}


def check_case(where: str, objs: dict[str, SceneObject], case: dict, warn: list[str]) -> list[str]:
    """Every fact error of one case."""
    errs: list[str] = []
    expect = case["expect"] if isinstance(case["expect"], list) else [case["expect"]]
    for e in expect:
        kind = e["kind"]
        if kind == "task":
            sources = e.get("sources") or [e.get("source")]
            if None in sources or not sources:
                errs.append(f"{where}: task without source(s)")
                continue
            target = e.get("target")
            if "pour" not in e:
                errs.append(f"{where}: task without pour")
            for s in sources:
                if s not in objs:
                    errs.append(f"{where}: source {s!r} not in scene")
                    continue
                o = objs[s]
                if not o.is_graspable:
                    errs.append(f"{where}: source {s} not graspable ({o.object_class}, {o.grasp_width * 1000:.0f} mm)")
                if e.get("pour") and (o.is_empty or not o.is_container):
                    errs.append(f"{where}: pour source {s} is empty or not a container")
                if not e.get("pour") and o.is_container and not o.is_empty:
                    warn.append(f"{where}: put of {s}, which holds {o.material}")
            if len(set(sources)) != len(sources):
                errs.append(f"{where}: a source named twice")
            if target not in objs:
                errs.append(f"{where}: target {target!r} not in scene")
            elif not objs[target].is_container:
                errs.append(f"{where}: target {target} is not a container")
            if target in sources:
                errs.append(f"{where}: target {target} is also a source")
            if case.get("category") == "everything" and target in objs:
                full = {i for i, o in objs.items() if o.is_container and not o.is_empty and o.is_graspable}
                missing = sorted(full - set(sources) - {target})
                if missing:
                    warn.append(f"{where}: everything-task leaves out {missing}")
        elif kind == "clarify":
            for c in e.get("candidates", []):
                if c not in objs:
                    errs.append(f"{where}: candidate {c!r} not in scene")
    return errs


def print_facts(name: str, objs: dict[str, SceneObject]) -> None:
    """One line per object: class, label, colour, width, height, contents, graspable."""
    print(f"== {name}")
    for o in objs.values():
        what = f"{o.material} {o.fill:.2f}" if not o.is_empty else "empty"
        grip = "grasp" if o.is_graspable else "NO-GRASP"
        x, y = o.position[0], o.position[1]
        print(
            f"  {o.id:14} {o.object_class:8} {str(o.label):12} {str(o.color):9} w={o.grasp_width * 1000:3.0f}mm "
            f"h={o.proxy_height * 100:4.1f}cm x={x:.2f} y={y:+.2f} {what:12} {grip}"
        )


def main() -> int:
    """Check every case file; print counts per category; exit 1 on any error."""
    cases = load_corpus(HERE)  # the loader's own format check first
    errs: list[str] = []
    warn: list[str] = []
    seen: Counter[str] = Counter()
    scenes: dict[str, dict[str, SceneObject]] = {}
    for f in sorted(HERE.glob("*.yaml")):
        doc = yaml.safe_load(f.read_text())
        for i, c in enumerate(doc["cases"]):
            name = str(c.get("scene", doc["scene"]))
            objs = scenes.setdefault(name, scene_objects(name))
            where = f"{f.name}: cases[{i}] ({c['instruction'][:50]!r})"
            errs += check_case(where, objs, c, warn)
            seen[c["instruction"].strip().lower()] += 1
    errs += [f"duplicate instruction {t!r} x{n}" for t, n in seen.items() if n > 1]
    if "--facts" in sys.argv:
        for name, objs in sorted(scenes.items()):
            print_facts(name, objs)
    print(f"grasp max width {GRASP_MAX_WIDTH * 1000:.0f} mm")
    cats = Counter(c.category for c in cases)
    for cat, n in sorted(cats.items()):
        print(f"  {cat:12} {n}")
    print(f"{len(cases)} cases, {len(scenes)} scenes, {len(errs)} errors, {len(warn)} warnings")
    for w in warn:
        print("WARN", w)
    for e in errs:
        print("ERROR", e)
    return 1 if errs else 0


if __name__ == "__main__":
    sys.exit(main())
