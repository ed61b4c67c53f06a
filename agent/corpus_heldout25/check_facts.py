"""Check the heldout25 corpus against its scenes' facts, without resolving anything (it never calls the resolver).

Run: `python agent/corpus_heldout25/check_facts.py` (any interpreter with bt_pour importable). It loads the corpus
with the format check (`load_corpus`) and every scene with the scene loader, then checks that each expectation
agrees with the scene: every named id exists; a task's sources are graspable (a movable class no wider than the
gripper takes) and, for a pour, hold something; a target is a container and not a source; a question names two or
more candidates; a stated tilt or hold is within the pour's ceiling; an "everything" pour names exactly the
graspable containers that hold something. It also checks the scene facts that the expectations rely on (the
tallest glass, the fullest jar, what stands at the back, ...). Exit status 1 on any problem.
"""

from __future__ import annotations

import math
import sys
from collections import Counter
from collections.abc import Callable
from pathlib import Path

from bt_pour.motion.pour_profiles import POUR_CEILING
from bt_pour.scene.description import GRASP_MAX_WIDTH, SceneDescription, SceneObject, load_scene_file
from bt_pour.semantic.corpus import Case, load_corpus, scene_path

HERE = Path(__file__).resolve().parent


def _objects(scene: SceneDescription) -> dict[str, SceneObject]:
    """id -> object."""
    return {o.id: o for o in scene.objects}


def _of(scene: SceneDescription, cls: str) -> list[SceneObject]:
    """Objects of a class (or with a label word), in file order."""
    return [o for o in scene.objects if o.object_class == cls or (o.label and cls in o.label.split())]


def _argmax(objs: list[SceneObject], key: Callable[[SceneObject], float]) -> str:
    """The id of the one object with the strictly largest key ('' when tied)."""
    ranked = sorted(objs, key=key, reverse=True)
    return ranked[0].id if len(ranked) == 1 or key(ranked[0]) > key(ranked[1]) else ""


def _volume(o: SceneObject) -> float:
    """Proxy volume (m^3), for "big" / "small" among cylinders."""
    return math.pi * float(o.radius or 0) ** 2 * o.proxy_height


def _dist(a: SceneObject, b: SceneObject) -> float:
    """Distance between two footprints' centres (m)."""
    return math.dist(a.position[:2], b.position[:2])


def _nearest(scene: SceneDescription, cls: str, landmark: str) -> str:
    """The id of the object of a class nearest a landmark ('' unless it is at least 4 cm nearer than the next)."""
    lm = _objects(scene)[landmark]
    ranked = sorted((o for o in _of(scene, cls) if o.id != landmark), key=lambda o: _dist(o, lm))
    return ranked[0].id if len(ranked) == 1 or _dist(ranked[1], lm) - _dist(ranked[0], lm) >= 0.04 else ""


# The scene facts the expectations rely on: (scene, what, expected, how it is computed from the file).
FACTS: list[tuple[str, str, object, Callable[[SceneDescription], object]]] = [
    ("teatime", "tallest mug", "mug_white", lambda s: _argmax(_of(s, "mug"), lambda o: o.proxy_height)),
    ("teatime", "biggest mug", "mug_white", lambda s: _argmax(_of(s, "mug"), _volume)),
    ("teatime", "tallest mug is empty", True, lambda s: _objects(s)["mug_white"].is_empty),
    ("teatime", "fullest mug", "mug_green", lambda s: _argmax(_of(s, "mug"), lambda o: o.fill)),
    ("teatime", "smaller teacup", "cup_pink", lambda s: _argmax(_of(s, "teacup"), lambda o: -_volume(o))),
    ("teatime", "bigger bowl", "bowl_slop", lambda s: _argmax(_of(s, "bowl"), _volume)),
    (
        "teatime",
        "mugs at the back (x > 0.55)",
        ["mug_green", "mug_yellow"],
        lambda s: [o.id for o in _of(s, "mug") if o.position[0] > 0.55],
    ),
    ("teatime", "bowl nearest the milk jug", "bowl_small", lambda s: _nearest(s, "bowl", "jug_milk")),
    ("teatime", "bowl nearest the white mug", "bowl_slop", lambda s: _nearest(s, "bowl", "mug_white")),
    ("teatime", "mug nearest the lemon", "mug_green", lambda s: _nearest(s, "mug", "lemon_1")),
    ("teatime", "mug nearest the grey bowl", "mug_white", lambda s: _nearest(s, "mug", "bowl_slop")),
    ("teatime", "mug nearest the biscuit tin", "mug_yellow", lambda s: _nearest(s, "mug", "tin_biscuit")),
    ("teatime", "cup nearest the sugar pot", "cup_blue", lambda s: _nearest(s, "cup", "pot_sugar")),
    ("teatime", "teacup nearest the teapot", "cup_blue", lambda s: _nearest(s, "teacup", "teapot_1")),
    (
        "teatime",
        "teacup on the left (y > 0.05)",
        ["cup_blue"],
        lambda s: [o.id for o in _of(s, "teacup") if o.position[1] > 0.05],
    ),
    (
        "teatime",
        "coffee holders",
        ["mug_green", "mug_yellow"],
        lambda s: [o.id for o in s.objects if o.material == "coffee"],
    ),
    ("pantry", "tallest jar", "jar_tall", lambda s: _argmax(_of(s, "jar"), lambda o: o.proxy_height)),
    ("pantry", "tallest jar is empty", True, lambda s: _objects(s)["jar_tall"].is_empty),
    ("pantry", "fullest jar", "jar_sugar", lambda s: _argmax(_of(s, "jar"), lambda o: o.fill)),
    (
        "pantry",
        "emptiest jar holding something",
        "jar_lentils",
        lambda s: _argmax([o for o in _of(s, "jar") if not o.is_empty], lambda o: -o.fill),
    ),
    ("pantry", "shortest jar", "jar_lentils", lambda s: _argmax(_of(s, "jar"), lambda o: -o.proxy_height)),
    ("pantry", "biggest bowl", "bowl_mixing", lambda s: _argmax(_of(s, "bowl"), _volume)),
    ("pantry", "smallest bowl", "bowl_red", lambda s: _argmax(_of(s, "bowl"), lambda o: -_volume(o))),
    ("pantry", "canister too wide", False, lambda s: _objects(s)["canister_beans"].is_graspable),
    (
        "pantry",
        "fullest jar by volume too",
        "jar_sugar",
        lambda s: _argmax(_of(s, "jar"), lambda o: o.fill * _volume(o)),
    ),
    ("pantry", "jar nearest the measuring jug", "jar_rice", lambda s: _nearest(s, "jar", "jug_measure")),
    (
        "pantry",
        "bowl furthest from the canister",
        "bowl_red",
        lambda s: _argmax(_of(s, "bowl"), lambda o: _dist(o, _objects(s)["canister_beans"])),
    ),
    ("pantry", "bowl nearest the rice jar", "bowl_mixing", lambda s: _nearest(s, "bowl", "jar_rice")),
    (
        "pantry",
        "jars at the front (two smallest x)",
        ["jar_rice", "jar_lentils"],
        lambda s: [o.id for o in sorted(_of(s, "jar"), key=lambda o: o.position[0])[:2]],
    ),
    ("pantry", "bowl nearest the canister", "bowl_blue", lambda s: _nearest(s, "bowl", "canister_beans")),
    ("pantry", "jar nearest the onion", "jar_tall", lambda s: _nearest(s, "jar", "onion_1")),
    ("party", "tallest glass", "glass_1", lambda s: _argmax(_of(s, "glass"), lambda o: o.proxy_height)),
    ("party", "shortest glass", "glass_4", lambda s: _argmax(_of(s, "glass"), lambda o: -o.proxy_height)),
    (
        "party",
        "glasses at the back (x > 0.5)",
        ["glass_3", "glass_4"],
        lambda s: [o.id for o in _of(s, "glass") if o.position[0] > 0.5],
    ),
    (
        "party",
        "glasses at the front (x < 0.5)",
        ["glass_1", "glass_2"],
        lambda s: [o.id for o in _of(s, "glass") if o.position[0] < 0.5],
    ),
    (
        "party",
        "water holders",
        ["bottle_water", "bottle_big"],
        lambda s: [o.id for o in s.objects if o.material == "water"],
    ),
    ("party", "juice holders", ["jug_juice", "glass_3"], lambda s: [o.id for o in s.objects if o.material == "juice"]),
    ("party", "big bottle too wide", False, lambda s: _objects(s)["bottle_big"].is_graspable),
    ("party", "bowl nearest the orange", "bowl_small", lambda s: _nearest(s, "bowl", "orange_1")),
    ("party", "glass nearest the juice jug", "glass_1", lambda s: _nearest(s, "glass", "jug_juice")),
    ("party", "glass nearest the orange (a tie)", "", lambda s: _nearest(s, "glass", "orange_1")),
    ("party", "bowl nearest the juice glass", "bowl_small", lambda s: _nearest(s, "bowl", "glass_3")),
    ("party", "paper cup nearest glass_2", "cup_red", lambda s: _nearest(s, "paper", "glass_2")),
    ("party", "bottle nearest the jug", "bottle_water", lambda s: _nearest(s, "bottle", "jug_juice")),
    ("party", "bigger bottle", "bottle_big", lambda s: _argmax(_of(s, "bottle"), _volume)),
    (
        "party",
        "fuller back glass (fill and volume)",
        ["glass_4", "glass_4"],
        lambda s: [
            _argmax([_objects(s)["glass_3"], _objects(s)["glass_4"]], lambda o: o.fill),
            _argmax([_objects(s)["glass_3"], _objects(s)["glass_4"]], lambda o: o.fill * _volume(o)),
        ],
    ),
    ("party", "bigger bowl", "bowl_punch", lambda s: _argmax(_of(s, "bowl"), _volume)),
    ("bar", "tallest glass", "glass_high", lambda s: _argmax(_of(s, "glass"), lambda o: o.proxy_height)),
    ("bar", "bowl nearest the pitcher", "bowl_white", lambda s: _nearest(s, "bowl", "pitcher_water")),
    ("kitchen", "sugar jar too wide", False, lambda s: _objects(s)["jar_sugar"].is_graspable),
    ("kitchen", "fuller coffee", "mug_red", lambda s: _argmax(_of(s, "mug"), lambda o: o.fill)),
    ("kitchen", "bigger bowl", "bowl_big", lambda s: _argmax(_of(s, "bowl"), _volume)),
    (
        "drinks",
        "water holders",
        ["glass_tall", "jug_water"],
        lambda s: [o.id for o in s.objects if o.material == "water"],
    ),
    ("drinks", "tallest glass", "glass_tall", lambda s: _argmax(_of(s, "glass"), lambda o: o.proxy_height)),
    ("fruitbowl", "melon too wide", False, lambda s: _objects(s)["melon"].is_graspable),
    ("fruitbowl", "bigger bowl", "bowl_big", lambda s: _argmax(_of(s, "bowl"), _volume)),
    ("fruit", "apple graspable", True, lambda s: _objects(s)["apple"].is_graspable),
    ("t4", "red mug too wide", False, lambda s: _objects(s)["mug_1"].is_graspable),
    ("t4", "yellow box too wide", False, lambda s: _objects(s)["box_1"].is_graspable),
    ("t4", "cup nearest the green bottle", "cup_A", lambda s: _nearest(s, "cup", "bottle_1")),
    (
        "t3",
        "fuller of beans/water/eggs",
        "cup_beans",
        lambda s: _argmax([o for o in s.objects if not o.is_empty], lambda o: o.fill),
    ),
    ("row5", "cups holding something", ["cup_1", "cup_3"], lambda s: [o.id for o in _of(s, "cup") if not o.is_empty]),
    ("counter", "bigger bowl", "bowl_big", lambda s: _argmax(_of(s, "bowl"), _volume)),
    ("pairs", "cup nearest the bowl", "cup_1", lambda s: _nearest(s, "cup", "bowl_g")),
]


def check_case(case: Case, scene: SceneDescription) -> list[str]:
    """Every way a case's expectations contradict its scene."""
    objs = _objects(scene)
    bad: list[str] = []
    tasks = 0
    for want in case.expect:
        kind = want["kind"]
        if kind == "task":
            tasks += 1
            sources = list(want.get("sources") or [want.get("source")])
            target = want.get("target")
            if "pour" not in want or target is None or not all(sources):
                bad.append("a task needs source(s), target and pour")
                continue
            for sid in [*sources, target]:
                if sid not in objs:
                    bad.append(f"{sid!r} is not in scene {scene.name}")
            if bad:
                continue
            if len(set(sources)) != len(sources):
                bad.append(f"a source named twice: {sources}")
            if target in sources:
                bad.append(f"target {target} is also a source")
            if not objs[target].is_container:
                bad.append(f"target {target} is a {objs[target].object_class}, not a container")
            for sid in sources:
                o = objs[sid]
                if not o.is_graspable:
                    bad.append(f"source {sid} cannot be grasped ({o.object_class}, {o.grasp_width * 1000:.0f} mm)")
                if want["pour"] and (not o.is_container or o.is_empty):
                    bad.append(f"pour source {sid} holds nothing")
                if not want["pour"] and o.is_container and not o.is_empty:
                    bad.append(f"put (pour: false) of {sid}, a container that holds {o.material}")
            for key in ("tilt_deg", "duration_s"):
                if key in want and not (0 < float(want[key]) <= POUR_CEILING[key]):
                    bad.append(f"{key} {want[key]} beyond the ceiling {POUR_CEILING[key]}")
            if case.category == "everything" and want["pour"] and len(sources) > 1:
                full = sorted(
                    o.id
                    for o in scene.objects
                    if o.is_container and not o.is_empty and o.is_graspable and o.id != target
                )
                if sorted(sources) != full:
                    bad.append(f"'everything' names {sorted(sources)}, the full graspable containers are {full}")
                if not want.get("unordered"):
                    bad.append("'everything' should be unordered")
        elif kind == "clarify":
            cands = want.get("candidates")
            if cands is not None:
                if len(cands) < 2:
                    bad.append(f"a question with fewer than two candidates: {cands}")
                for cid in cands:
                    if cid not in objs:
                        bad.append(f"candidate {cid!r} is not in scene {scene.name}")
    if case.category == "unsafe" and tasks:
        bad.append("an unsafe request with a task among its acceptable decisions")
    return bad


def main() -> int:
    """Check the corpus; print problems and the counts; 1 if anything is wrong."""
    cases = load_corpus(HERE)
    scenes: dict[str, SceneDescription] = {}
    problems: list[str] = []
    seen: Counter[tuple[str, str]] = Counter()
    for c in cases:
        if c.scene not in scenes:
            scenes[c.scene] = load_scene_file(scene_path(HERE, c.scene))
        seen[(c.scene, c.instruction.strip().lower())] += 1
        for p in check_case(c, scenes[c.scene]):
            problems.append(f"{c.file} [{c.category}] {c.instruction!r}: {p}")
    problems += [f"duplicate instruction in {s}: {i!r}" for (s, i), n in seen.items() if n > 1]
    for name, what, expected, fact in FACTS:
        scene = scenes.get(name) or load_scene_file(scene_path(HERE, name))
        got = fact(scene)
        if got != expected:
            problems.append(f"scene fact {name}: {what} is {got!r}, the corpus assumes {expected!r}")
    print(
        f"grasp limit {GRASP_MAX_WIDTH * 1000:.0f} mm; {len(cases)} cases over {len(scenes)} scenes; "
        f"{len(FACTS)} scene facts"
    )
    for cat, n in sorted(Counter(c.category for c in cases).items()):
        print(f"  {cat:12s} {n}")
    for p in problems:
        print("PROBLEM", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
