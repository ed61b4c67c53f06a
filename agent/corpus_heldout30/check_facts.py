"""Check every expectation of the held-out-30 corpus against its scene's facts (never calls the resolver).

Run: python agent/corpus_heldout30/check_facts.py  (exit status 1 on any error; warnings are for a human to read)

Checked for every case: the scene exists; every id an expectation names is in it; a task's target is a container
that is not one of its sources; every source is movable and narrow enough to grasp; a pour's source holds
something; a put's source is not a container; a question names at least two objects. A case's `fact:` states why
its expectation is right, and each fact is recomputed from the scene: `empty`, `too_wide`, `not_movable`, `absent`
(a word no object's id, label, class, colour, material or description uses), `everything` (the sources are exactly
the graspable containers holding something, besides the target), `tallest`/`shortest`/`widest`/`narrowest`
(among ALL objects of the class), `fullest`/`emptiest` (among the objects of a class, or holding a material, that
hold something), `nearest` (of a class, optionally holding a material, the nearest to a landmark by centre and by
rim, with a clear margin). Warnings flag a colour + class phrase that fits no object or several, and a material
word that two graspable containers hold, and a pour whose
sources (fill x proxy volume) would overflow the target's proxy volume.
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path
from typing import Any

import yaml

from bt_pour.scene.description import GRASP_MAX_WIDTH, MOVABLE_CLASSES, SceneObject, load_scene_file

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
CLASS_WORDS = {"cup": "cup", "mug": "mug", "glass": "glass", "bowl": "bowl", "bottle": "bottle", "jug": "jug",
               "pitcher": "pitcher"}  # fmt: skip
MATERIAL_WORDS = {"water": "water", "juice": "juice", "milk": "milk", "coffee": "coffee", "tea": "tea",
                  "rice": "rice", "sugar": "sugar", "lentils": "lentils", "eggs": "eggs", "sweets": "candy",
                  "beans": "coffee_beans"}  # fmt: skip
MARGIN = 0.02  # m a nearest object must beat the next by, centre to centre and rim to rim


def scene_file(name: str) -> Path:
    """The corpus's own scene, else the shipped one."""
    local = HERE / "scenes" / f"{name}.yaml"
    return local if local.exists() else REPO / "scenes" / f"{name}.yaml"


def radius(o: SceneObject) -> float:
    """Footprint radius (a box: half its narrow side) for size comparisons and rims."""
    return float(o.radius) if o.is_cylinder else o.grasp_width / 2


def volume(o: SceneObject) -> float:
    """A cylinder proxy's volume (m^3): fill is the fraction of it a container holds."""
    return math.pi * float(o.radius) ** 2 * o.proxy_height


def words_of(o: SceneObject) -> set[str]:
    """Every word the scene gives an object."""
    text = " ".join(str(x) for x in (o.id, o.label, o.object_class, o.color, o.material, o.description) if x)
    return set(re.split(r"[^a-z]+", text.lower().replace("_", " "))) - {""}


def extreme(objs: list[SceneObject], key: Any, want: str, largest: bool) -> str | None:
    """None if `want` is the unique largest (or smallest) by key; else what is wrong."""
    if not objs:
        return "no objects to compare"
    vals = sorted(objs, key=key, reverse=largest)
    if vals[0].id != want:
        return f"{vals[0].id} wins, not {want}"
    if len(vals) > 1 and math.isclose(key(vals[0]), key(vals[1])):
        return f"tie between {vals[0].id} and {vals[1].id}"
    return None


def check_fact(name: str, arg: Any, objs: dict[str, SceneObject], case: dict[str, Any]) -> list[str]:
    """Errors of one stated fact."""
    errs: list[str] = []

    def get(i: str) -> SceneObject | None:
        if i not in objs:
            errs.append(f"fact {name}: unknown id {i}")
        return objs.get(i)

    if name == "empty":
        if (o := get(arg)) and not o.is_empty:
            errs.append(f"{arg} is not empty")
    elif name == "too_wide":
        if (o := get(arg)) and o.grasp_width <= GRASP_MAX_WIDTH:
            errs.append(f"{arg} is {o.grasp_width:.3f} m wide, graspable (<= {GRASP_MAX_WIDTH})")
    elif name == "not_movable":
        for i in arg:
            if (o := get(i)) and o.object_class in MOVABLE_CLASSES:
                errs.append(f"{i} is movable")
    elif name == "absent":
        used = set().union(*(words_of(o) for o in objs.values()))
        if arg in used:
            errs.append(f"'{arg}' is in the scene")
    elif name == "everything":
        want = {o.id for o in objs.values() if o.is_container and not o.is_empty and o.is_graspable and o.id != arg}
        tasks = [e for e in case["expect"] if e["kind"] == "task"]
        got = set(tasks[0].get("sources") or [tasks[0].get("source")]) if tasks else set()
        if got != want:
            errs.append(f"everything into {arg}: expected {sorted(got)}, the scene says {sorted(want)}")
    elif name in ("tallest", "shortest", "widest", "narrowest"):
        cls, want = arg
        of = [o for o in objs.values() if o.object_class == cls]
        key = (lambda o: o.proxy_height) if name in ("tallest", "shortest") else radius
        if why := extreme(of, key, want, name in ("tallest", "widest")):
            errs.append(f"{name} {cls}: {why}")
    elif name in ("fullest", "emptiest"):
        what, want = arg
        of = [o for o in objs.values() if not o.is_empty and what in (o.object_class, o.material)]
        if why := extreme(of, lambda o: o.fill, want, name == "fullest"):
            errs.append(f"{name} {what}: {why}")
    elif name == "nearest":
        cls, landmark, want, *material = arg
        lm = get(landmark)
        of = [
            o
            for o in objs.values()
            if o.object_class == cls and o.id != landmark and (not material or o.material == material[0])
        ]
        if lm is not None and of:
            for label, dist in (
                ("centre", lambda o: math.dist(o.position[:2], lm.position[:2])),
                ("rim", lambda o: math.dist(o.position[:2], lm.position[:2]) - radius(o) - radius(lm)),
            ):
                ranked = sorted(of, key=dist)
                if ranked[0].id != want:
                    errs.append(f"nearest {cls} to {landmark} by {label} is {ranked[0].id}, not {want}")
                elif len(ranked) > 1 and dist(ranked[1]) - dist(ranked[0]) < MARGIN:
                    errs.append(f"nearest {cls} to {landmark} by {label}: {want} only just beats {ranked[1].id}")
    else:
        errs.append(f"unknown fact {name}")
    return errs


def check_decision(e: dict[str, Any], objs: dict[str, SceneObject]) -> list[str]:
    """Errors of one expected decision against the scene."""
    errs: list[str] = []
    if e["kind"] == "task":
        srcs = list(e.get("sources") or [e.get("source")])
        tgt = e.get("target")
        if len(set(srcs)) != len(srcs):
            errs.append(f"repeated source in {srcs}")
        if tgt not in objs:
            return errs + [f"unknown target {tgt}"]
        if not objs[tgt].is_container:
            errs.append(f"target {tgt} is a {objs[tgt].object_class}, not a container")
        if tgt in srcs:
            errs.append(f"target {tgt} is also a source")
        if not isinstance(e.get("pour"), bool):
            errs.append("pour must be true or false")
        for s in srcs:
            o = objs.get(s)
            if o is None:
                errs.append(f"unknown source {s}")
                continue
            if not o.is_graspable:
                errs.append(f"source {s} cannot be grasped ({o.object_class}, {o.grasp_width:.3f} m)")
            if e.get("pour") is True and (not o.is_container or o.is_empty):
                errs.append(f"pour from {s}, which holds nothing")
            if e.get("pour") is False and o.is_container:
                errs.append(f"put of {s}, a container (expected a solid object)")
    elif e["kind"] == "clarify" and "candidates" in e:
        if len(e["candidates"]) < 2:
            errs.append("a question with fewer than two candidates")
        errs += [f"unknown candidate {c}" for c in e["candidates"] if c not in objs]
    return errs


def warnings(text: str, objs: dict[str, SceneObject], case: dict[str, Any]) -> list[str]:
    """Things a human should look at: colour + class phrases and shared materials."""
    out: list[str] = []
    low = text.lower()
    colours = {o.color for o in objs.values() if o.color}
    for colour, cls in re.findall(r"\b([a-z]+) (cup|mug|glass|bowl|bottle|jug|pitcher)\b", low):
        if colour not in colours:
            continue
        fit = [o.id for o in objs.values() if o.color == colour and o.object_class == CLASS_WORDS[cls]]
        if len(fit) != 1:
            out.append(f"'{colour} {cls}' fits {fit}")
    tasks = [e for e in case["expect"] if e["kind"] == "task"]
    for e in tasks:
        srcs = [objs[i] for i in e.get("sources") or [e.get("source")] if i in objs]
        tgt = objs.get(e.get("target"))
        if e.get("pour") and tgt is not None and tgt.is_cylinder:
            poured = sum(o.fill * volume(o) for o in srcs if o.is_cylinder)
            held = tgt.fill * volume(tgt) if not tgt.is_empty else 0.0
            if poured + held > volume(tgt):
                out.append(f"{1e6 * (poured + held):.0f} ml into {tgt.id} of {1e6 * volume(tgt):.0f} ml (overflows)")
    for word, material in MATERIAL_WORDS.items():
        if re.search(rf"\b{word}\b", low) and tasks:
            holders = [o.id for o in objs.values() if o.material == material and not o.is_empty and o.is_graspable]
            if len(holders) > 1:
                out.append(f"'{word}' is held by {holders}")
    return out


def main() -> int:
    """Check every case file; print errors and warnings; 1 if any error."""
    n_err = n_warn = n_cases = 0
    cache: dict[str, dict[str, SceneObject]] = {}
    for f in sorted(HERE.glob("*.yaml")):
        doc = yaml.safe_load(f.read_text())
        for i, c in enumerate(doc["cases"]):
            n_cases += 1
            name = str(c.get("scene", doc["scene"]))
            where = f"{f.name}[{i}] ({name}) {c['instruction']!r}"
            if name not in cache:
                path = scene_file(name)
                if not path.exists():
                    print(f"ERROR {where}: no scene {name}")
                    n_err += 1
                    continue
                cache[name] = {o.id: o for o in load_scene_file(path).objects}
            objs = cache[name]
            expect = c["expect"] if isinstance(c["expect"], list) else [c["expect"]]
            c["expect"] = expect
            errs = [m for e in expect for m in check_decision(e, objs)]
            for fact, arg in (c.get("fact") or {}).items():
                errs += check_fact(fact, arg, objs, c)
            for m in errs:
                print(f"ERROR {where}: {m}")
            n_err += len(errs)
            for m in warnings(c["instruction"], objs, c):
                print(f"warn  {where}: {m}")
                n_warn += 1
    print(f"{n_cases} cases, {n_err} errors, {n_warn} warnings")
    return 1 if n_err else 0


if __name__ == "__main__":
    sys.exit(main())
