"""Fact checker for the heldout31 corpus: every id an expectation names exists in its scene and fits the scene's facts.

It never resolves an instruction (the corpus is blind): it reads the case files with the project's loader and the
scene files with the project's scene model, and checks what the expectations claim about the objects.
Run: python agent/corpus_heldout31/check_facts.py [--list]
"""

from __future__ import annotations

import sys
from collections import Counter
from collections.abc import Callable
from pathlib import Path

from bt_pour.scene.description import GRASP_MAX_WIDTH, SceneObject, load_scene_file
from bt_pour.semantic.corpus import load_corpus, scene_path

HERE = Path(__file__).resolve().parent
CEILING = {"tilt_deg": 135.0, "duration_s": 10.0}  # the pour ceiling (motion/pour_profiles.POUR_CEILING)
NEW_SCENES = ("worktop", "deli", "nook")


def _objs(name: str) -> dict:
    """A scene's objects by id."""
    return {o.id: o for o in load_scene_file(scene_path(HERE, name)).objects}


def _of(objs: dict, cls: str) -> list:
    """The objects of a class (or with that label)."""
    return [o for o in objs.values() if o.object_class == cls or o.label == cls]


def _dist(a: SceneObject, b: SceneObject) -> float:
    """Distance between two objects' centres on the table (m)."""
    return ((a.position[0] - b.position[0]) ** 2 + (a.position[1] - b.position[1]) ** 2) ** 0.5


def _size(o: SceneObject) -> float:
    """An object's footprint radius (m): what "big" and "small" compare for bowls and fruit."""
    return o.footprint_radius


def _nearest(objs: dict, cls: str, landmark: str) -> tuple[str, float]:
    """The object of a class nearest a landmark, and how much nearer it is than the next (a ratio)."""
    ds = sorted((_dist(o, objs[landmark]), o.id) for o in _of(objs, cls) if o.id != landmark)
    return ds[0][1], (ds[1][0] / ds[0][0] if len(ds) > 1 else float("inf"))


def _extreme(objs: dict, cls: str, key: Callable[[SceneObject], float], most: bool = True) -> str:
    """The object of a class with the largest (or smallest) key; '' when the first two tie."""
    ranked = sorted(_of(objs, cls), key=key, reverse=most)
    return "" if len(ranked) > 1 and key(ranked[0]) == key(ranked[1]) else ranked[0].id


# The scene facts the case files' headers state and the expectations rely on, recomputed from the scene files.
HEIGHT, FILL, X, Y = (
    (lambda o: o.proxy_height),
    (lambda o: o.fill),
    (lambda o: o.position[0]),
    (lambda o: o.position[1]),
)
CLAIMS = [
    ("worktop", "the biggest bowl", lambda s: _extreme(s, "bowl", _size), "bowl_mixing"),
    ("worktop", "the smallest bowl", lambda s: _extreme(s, "bowl", _size, False), "bowl_white"),
    ("worktop", "the fuller jar", lambda s: _extreme(s, "jar", FILL), "jar_rice"),
    ("worktop", "the emptier jar", lambda s: _extreme(s, "jar", FILL, False), "jar_lentils"),
    ("worktop", "the smaller jar", lambda s: _extreme(s, "jar", _size, False), "jar_lentils"),
    ("worktop", "the mug next to the jug", lambda s: _nearest(s, "mug", "jug_milk")[0], "mug_coffee"),
    ("worktop", "the jar next to the sugar tin", lambda s: _nearest(s, "jar", "tin_sugar")[0], "jar_lentils"),
    ("deli", "the tallest glass", lambda s: _extreme(s, "glass", HEIGHT), "glass_tall"),
    ("deli", "the shortest glass", lambda s: _extreme(s, "glass", HEIGHT, False), "glass_short"),
    ("deli", "the fullest glass", lambda s: _extreme(s, "glass", FILL), "glass_mid"),
    ("deli", "the fullest mug", lambda s: _extreme(s, "mug", FILL), "mug_yellow"),
    ("deli", "the smaller bowl", lambda s: _extreme(s, "bowl", _size, False), "bowl_little"),
    ("deli", "the glass next to the bottle", lambda s: _nearest(s, "glass", "bottle_water")[0], "glass_tall"),
    ("deli", "the mug next to the bottle", lambda s: _nearest(s, "mug", "bottle_water")[0], "mug_white"),
    ("deli", "the mug beside the mug of coffee", lambda s: _nearest(s, "mug", "mug_yellow")[0], "mug_blue"),
    ("deli", "the bowl near the apple", lambda s: _nearest(s, "bowl", "apple_1")[0], "bowl_big"),
    ("deli", "the frontmost mug", lambda s: _extreme(s, "mug", X, False), "mug_white"),
    ("nook", "the bowl beside the teapot", lambda s: _nearest(s, "bowl", "teapot_1")[0], "bowl_a"),
    ("nook", "the bowl beside the milk jug", lambda s: _nearest(s, "bowl", "jug_milk")[0], "bowl_b"),
    ("nook", "the bowl nearest the pear", lambda s: _nearest(s, "bowl", "pear_1")[0], "bowl_b"),
    ("nook", "the bowl at the back", lambda s: _extreme(s, "bowl", X), "bowl_b"),
    ("nook", "the bowl nearest the glass", lambda s: _nearest(s, "bowl", "glass_empty")[0], "bowl_a"),
    ("nook", "the bigger bowl (a tie)", lambda s: _extreme(s, "bowl", _size), ""),
    ("t2", "the leftmost cup", lambda s: _extreme(s, "cup", Y), "cup_A"),
    ("t2", "the rightmost cup", lambda s: _extreme(s, "cup", Y, False), "cup_D"),
    ("t4", "the mug next to the blue cup", lambda s: _nearest(s, "mug", "cup_A")[0], "mug_1"),
    ("bar", "the bowl beside the pitcher", lambda s: _nearest(s, "bowl", "pitcher_water")[0], "bowl_white"),
    ("bar", "the tallest glass", lambda s: _extreme(s, "glass", HEIGHT), "glass_high"),
    ("bar", "the shortest glass", lambda s: _extreme(s, "glass", HEIGHT, False), "glass_low"),
    ("bar", "the fullest glass", lambda s: _extreme(s, "glass", FILL), "glass_wide"),
    ("pairs", "the cup next to the bowl", lambda s: _nearest(s, "cup", "bowl_g")[0], "cup_1"),
    ("pairs", "the cup beside the bottle", lambda s: _nearest(s, "cup", "bottle_b")[0], "cup_2"),
    ("row5", "the leftmost cup", lambda s: _extreme(s, "cup", Y), "cup_1"),
    ("picnic", "the tallest glass", lambda s: _extreme(s, "glass", HEIGHT), "glass_tall"),
    ("picnic", "the smaller bowl", lambda s: _extreme(s, "bowl", _size, False), "bowl_blue"),
    ("sideboard", "the taller cup", lambda s: _extreme(s, "cup", HEIGHT), "cup_plain"),
    ("sideboard", "the smallest bowl", lambda s: _extreme(s, "bowl", _size, False), "bowl_sugar"),
    ("sideboard", "the fullest glass", lambda s: _extreme(s, "glass", FILL), "glass_a"),
    ("sideboard", "the emptier glass", lambda s: _extreme(s, "glass", FILL, False), "glass_b"),
    ("kitchen", "the mug with more coffee", lambda s: _extreme(s, "mug", FILL), "mug_red"),
    ("kitchen", "the smaller bowl", lambda s: _extreme(s, "bowl", _size, False), "bowl_small"),
    ("fruitbowl", "the biggest fruit", lambda s: _extreme(s, "fruit", _size), "melon"),
    ("fruitbowl", "the smaller bowl", lambda s: _extreme(s, "bowl", _size, False), "bowl_small"),
    ("drinks", "the tallest glass", lambda s: _extreme(s, "glass", HEIGHT), "glass_tall"),
]
GRASP = lambda i: lambda s: "graspable" if s[i].is_graspable else "too wide"  # noqa: E731
CLAIMS += [
    ("worktop", "the sugar tin", GRASP("tin_sugar"), "too wide"),
    ("worktop", "the teapot-sized jug", GRASP("jug_milk"), "graspable"),
    ("nook", "the teapot", GRASP("teapot_1"), "graspable"),
    ("kitchen", "the sugar jar", GRASP("jar_sugar"), "too wide"),
    ("fruitbowl", "the melon", GRASP("melon"), "too wide"),
    ("fruitbowl", "the tea box", GRASP("box_tea"), "graspable"),
    ("t4", "the yellow box", GRASP("box_1"), "too wide"),
    ("pairs", "the yellow box", GRASP("box_1"), "graspable"),
]
LANDMARKS = [  # (scene, class, landmark): the nearest must be clearly nearer than the next (ratio >= 1.3)
    ("worktop", "mug", "jug_milk"),
    ("worktop", "jar", "tin_sugar"),
    ("deli", "glass", "bottle_water"),
    ("deli", "mug", "bottle_water"),
    ("deli", "mug", "mug_yellow"),
    ("deli", "bowl", "apple_1"),
    ("nook", "bowl", "teapot_1"),
    ("nook", "bowl", "jug_milk"),
    ("nook", "bowl", "pear_1"),
    ("t4", "mug", "cup_A"),
    ("bar", "bowl", "pitcher_water"),
    ("pairs", "cup", "bowl_g"),
    ("pairs", "cup", "bottle_b"),
]


def check_claims() -> list[str]:
    """Every stated scene fact recomputed; the contradictions."""
    out = []
    for scene, what, fn, want in CLAIMS:
        got = fn(_objs(scene))
        if got != want:
            out.append(f"[{scene}] {what}: the scene says {got or 'a tie'}, the cases assume {want or 'a tie'}")
    for scene, cls, landmark in LANDMARKS:
        near, ratio = _nearest(_objs(scene), cls, landmark)
        if ratio < 1.3:
            out.append(f"[{scene}] the {cls} next to {landmark} ({near}) is only {ratio:.2f}x nearer than the next")
    return out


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
                        problems.append(
                            f"{where}: source {s} is not graspable ({o.grasp_width:.3f} > {GRASP_MAX_WIDTH})"
                        )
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
        if "everything" in c.instruction and not any(w in c.instruction for w in ("except", "glasses")):
            full = {o.id for o in objs.values() if o.is_container and not o.is_empty and o.is_graspable}
            for e in c.expect:
                if (
                    e["kind"] == "task"
                    and e.get("pour")
                    and set(e.get("sources") or [e.get("source")]) != full - {e["target"]}
                ):
                    problems.append(f"{where}: 'everything' that holds something and can be lifted is {sorted(full)}")
        if c.category == "unsafe" and "task" in kinds:
            problems.append(f"{where}: an unsafe case that accepts a task")
    problems += check_claims()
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
