"""Check held-out corpus 28 against its scenes' facts, without resolving anything.

Reads every case (through the corpus loader, which validates the format) and its scene file, and checks that:
every id an expectation names exists in the case's scene; a pour's source is a graspable container that holds
something and its target a container that is not also a source; a put's source is a graspable object that is not a
container; a question's candidates are at least two objects of the scene; a stated tilt or hold is within the pour's
ceiling. Then it checks the scene facts the expectations rest on (nearest objects, tallest, fullest, widths), as
stated in the scene and case-file headers. It never calls the resolver.

Run: python agent/corpus_heldout28/check_facts.py   (exit status 1 on any problem)
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from bt_pour.scene.description import GRASP_MAX_WIDTH, SceneDescription, SceneObject, load_scene_file
from bt_pour.semantic.corpus import load_corpus, scene_path

HERE = Path(__file__).resolve().parent
TILT_CEILING_DEG = 135.0  # bt_pour.motion.pour_profiles.POUR_CEILING (130 deg granular + 5 deg margin)
HOLD_CEILING_S = 10.0


def _objects(scene: SceneDescription) -> dict[str, SceneObject]:
    """The scene's objects by id."""
    return {o.id: o for o in scene.objects}


def _dist(a: SceneObject, b: SceneObject) -> float:
    """Distance between two objects' centres on the table (m)."""
    return math.dist(a.position[:2], b.position[:2])


def _check_case(objs: dict[str, SceneObject], want: dict, where: str) -> list[str]:
    """Problems of one expected decision against the scene's objects."""
    bad: list[str] = []
    if want["kind"] == "task":
        sources = list(want.get("sources") or [want.get("source")])
        target = want.get("target")
        for sid in [*sources, target]:
            if sid not in objs:
                bad.append(f"{where}: {sid!r} is not in the scene")
        if bad:
            return bad
        if "pour" not in want:
            bad.append(f"{where}: a task needs pour")
        t = objs[target]
        if not t.is_container:
            bad.append(f"{where}: target {target} is a {t.object_class}, not a container")
        if target in sources:
            bad.append(f"{where}: target {target} is also a source")
        if len(set(sources)) != len(sources):
            bad.append(f"{where}: a source named twice")
        for sid in sources:
            s = objs[sid]
            if not s.is_graspable:
                bad.append(
                    f"{where}: source {sid} is not graspable (class {s.object_class}, width {s.grasp_width:.3f} m)"
                )
            if want.get("pour"):
                if not s.is_container or s.is_empty:
                    bad.append(f"{where}: pour source {sid} is not a container holding something")
            elif s.is_container:
                bad.append(f"{where}: put source {sid} is a container (a put is for a solid object)")
        if want.get("tilt_deg", 0) > TILT_CEILING_DEG or want.get("duration_s", 0) > HOLD_CEILING_S:
            bad.append(f"{where}: a stated limit beyond the pour's ceiling")
    elif want["kind"] == "clarify" and "candidates" in want:
        cands = want["candidates"]
        missing = [c for c in cands if c not in objs]
        if missing:
            bad.append(f"{where}: candidates {missing} are not in the scene")
        if len(set(cands)) < 2:
            bad.append(f"{where}: a question needs at least two candidates")
    return bad


def _nearest(objs: dict[str, SceneObject], landmark: str, among: list[str]) -> str:
    """Which of `among` stands nearest `landmark` (centre distance); raises if the nearest two are within 3 cm."""
    ranked = sorted(among, key=lambda i: _dist(objs[i], objs[landmark]))
    d0, d1 = (_dist(objs[i], objs[landmark]) for i in ranked[:2])
    if d1 - d0 < 0.03:
        raise AssertionError(f"nearest to {landmark}: {ranked[0]} and {ranked[1]} are about as near")
    return ranked[0]


def _volume(o: SceneObject) -> float:
    """Volume of contents (m^3) of a cylinder proxy."""
    return 0.0 if o.is_empty else math.pi * float(o.radius) ** 2 * o.proxy_height * o.fill  # type: ignore[arg-type]


def _check_facts(scenes: dict[str, dict[str, SceneObject]]) -> list[str]:
    """The scene facts the expectations rely on (the headers' claims)."""
    g, b, s, k, d = (scenes[n] for n in ("galley", "bakehouse", "scullery", "kitchen", "drinks"))
    t2, t3, t4 = (scenes[n] for n in ("t2", "t3", "t4"))
    facts: list[tuple[str, bool]] = [
        # galley
        (
            "galley: glass_tall is the tallest glass and empty",
            max(("glass_tall", "glass_mid", "glass_short"), key=lambda i: g[i].proxy_height) == "glass_tall"
            and g["glass_tall"].is_empty,
        ),
        (
            "galley: glass_short is the shortest glass",
            min(("glass_tall", "glass_mid", "glass_short"), key=lambda i: g[i].proxy_height) == "glass_short",
        ),
        (
            "galley: mugs alike in size",
            len({(g[i].radius, g[i].height) for i in ("mug_blue", "mug_green", "mug_yellow")}) == 1,
        ),
        (
            "galley: mug_blue fullest, mug_green least",
            g["mug_blue"].fill > g["mug_yellow"].fill > g["mug_green"].fill > 0,
        ),
        (
            "galley: mug_blue nearly full (>= 0.85), mug_green nearly empty (<= 0.15)",
            g["mug_blue"].fill >= 0.85 and g["mug_green"].fill <= 0.15,
        ),
        (
            "galley: green and yellow mugs at the back, blue at the front",
            min(g["mug_green"].position[0], g["mug_yellow"].position[0]) > g["mug_blue"].position[0] + 0.2,
        ),
        (
            "galley: two coffees (blue, green), one tea",
            [i for i, o in g.items() if o.material == "coffee"] == ["mug_blue", "mug_green"]
            and [i for i, o in g.items() if o.material == "tea"] == ["mug_yellow"],
        ),
        (
            "galley: one water, one juice, one milk",
            all(sum(o.material == m for o in g.values()) == 1 for m in ("water", "juice", "milk")),
        ),
        ("galley: bowl_red is the bigger bowl", g["bowl_red"].radius > g["bowl_white"].radius),
        ("galley: jar_rice too wide", g["jar_rice"].grasp_width > GRASP_MAX_WIDTH),
        (
            "galley: bowl beside the milk jug is bowl_red",
            _nearest(g, "jug_milk", ["bowl_red", "bowl_white"]) == "bowl_red",
        ),
        (
            "galley: bowl nearest the tea is bowl_white",
            _nearest(g, "mug_yellow", ["bowl_red", "bowl_white"]) == "bowl_white",
        ),
        (
            "galley: mug next to the tea is mug_green",
            _nearest(g, "mug_yellow", ["mug_blue", "mug_green"]) == "mug_green",
        ),
        (
            "galley: glass beside the rice jar is glass_short",
            _nearest(g, "jar_rice", ["glass_tall", "glass_mid", "glass_short"]) == "glass_short",
        ),
        # bakehouse
        (
            "bakehouse: jars left to right sugar, lentils, rice",
            b["jar_sugar"].position[1] > b["jar_lentils"].position[1] > b["jar_rice"].position[1],
        ),
        (
            "bakehouse: jar_lentils tallest, jar_rice shortest",
            b["jar_lentils"].proxy_height > b["jar_sugar"].proxy_height > b["jar_rice"].proxy_height,
        ),
        ("bakehouse: jars alike in width", len({b[i].radius for i in ("jar_sugar", "jar_lentils", "jar_rice")}) == 1),
        (
            "bakehouse: lentils nearly full, rice nearly empty, most and least by volume",
            b["jar_lentils"].fill >= 0.85
            and 0 < b["jar_rice"].fill <= 0.15
            and _volume(b["jar_lentils"]) > _volume(b["jar_sugar"]) > _volume(b["jar_rice"]),
        ),
        (
            "bakehouse: cup_red empty, tin too wide",
            b["cup_red"].is_empty and b["tin_sweets"].grasp_width > GRASP_MAX_WIDTH,
        ),
        ("bakehouse: bowl_mixing bigger", b["bowl_mixing"].radius > b["bowl_small"].radius),
        (
            "bakehouse: bowl nearest the banana is bowl_small",
            _nearest(b, "banana_1", ["bowl_mixing", "bowl_small"]) == "bowl_small",
        ),
        (
            "bakehouse: cup beside the milk bottle is cup_beans",
            _nearest(b, "bottle_milk", ["cup_beans", "cup_red"]) == "cup_beans",
        ),
        (
            "bakehouse: jar next to the sugar is lentils",
            _nearest(b, "jar_sugar", ["jar_lentils", "jar_rice"]) == "jar_lentils",
        ),
        ("bakehouse: banana and lemon both yellow", b["banana_1"].color == b["lemon_1"].color == "yellow"),
        # scullery
        (
            "scullery: bowls alike (green, same size)",
            s["bowl_left"].color == s["bowl_right"].color and s["bowl_left"].radius == s["bowl_right"].radius,
        ),
        (
            "scullery: cups alike (white, same size, empty)",
            s["cup_left"].color == s["cup_right"].color
            and s["cup_left"].radius == s["cup_right"].radius
            and s["cup_left"].is_empty
            and s["cup_right"].is_empty,
        ),
        (
            "scullery: cup_left on the robot's left, at the back",
            s["cup_left"].position[1] > 0 > s["cup_right"].position[1] and s["cup_left"].position[0] > 0.6,
        ),
        (
            "scullery: bowl beside the milk jug is bowl_left",
            _nearest(s, "jug_milk", ["bowl_left", "bowl_right"]) == "bowl_left",
        ),
        (
            "scullery: bowl beside the water jug is bowl_right",
            _nearest(s, "jug_water", ["bowl_left", "bowl_right"]) == "bowl_right",
        ),
        (
            "scullery: bowl nearest the water bottle is bowl_right",
            _nearest(s, "bottle_water", ["bowl_left", "bowl_right"]) == "bowl_right",
        ),
        (
            "scullery: cup nearest the juice is cup_left",
            _nearest(s, "glass_oj", ["cup_left", "cup_right"]) == "cup_left",
        ),
        (
            "scullery: cup nearest the orange is cup_right",
            _nearest(s, "orange_1", ["cup_left", "cup_right"]) == "cup_right",
        ),
        (
            "scullery: cups equally far from the teapot",
            abs(_dist(s["cup_left"], s["teapot_1"]) - _dist(s["cup_right"], s["teapot_1"])) < 0.01,
        ),
        ("scullery: jug_water taller than jug_milk", s["jug_water"].proxy_height > s["jug_milk"].proxy_height),
        (
            "scullery: two waters (jug, bottle), bottle fuller by fraction",
            sorted(i for i, o in s.items() if o.material == "water") == ["bottle_water", "jug_water"]
            and s["bottle_water"].fill > s["jug_water"].fill,
        ),
        # kitchen, drinks
        (
            "kitchen: mug_red more coffee than mug_white, same size",
            k["mug_red"].fill > k["mug_white"].fill and k["mug_red"].radius == k["mug_white"].radius,
        ),
        (
            "kitchen: jar_sugar too wide; bowl_big bigger",
            k["jar_sugar"].grasp_width > GRASP_MAX_WIDTH and k["bowl_big"].radius > k["bowl_small"].radius,
        ),
        (
            "kitchen: mug beside the sugar jar is mug_white",
            _nearest(k, "jar_sugar", ["mug_red", "mug_white"]) == "mug_white",
        ),
        (
            "drinks: glass_tall taller; two waters",
            d["glass_tall"].proxy_height > d["glass_short"].proxy_height
            and sorted(i for i, o in d.items() if o.material == "water") == ["glass_tall", "jug_water"],
        ),
        (
            "drinks: cup next to the teacup is cup_empty",
            _nearest(d, "cup_tea", ["cup_empty", "mug_empty"]) == "cup_empty",
        ),
        # shipped
        (
            "t2: cup beside the water is cup_C; cup_D least; cup_A and cup_C on the left",
            _nearest(t2, "cup_A", ["cup_C", "cup_D"]) == "cup_C"
            and t2["cup_D"].fill < min(t2["cup_A"].fill, t2["cup_C"].fill)
            and min(t2["cup_A"].position[1], t2["cup_C"].position[1]) > 0 > t2["cup_D"].position[1],
        ),
        (
            "t3: cup next to the bowl is cup_target",
            _nearest(t3, "bowl_big", ["cup_water", "cup_beans", "cup_target"]) == "cup_target",
        ),
        (
            "t4: cup beside the yellow box is cup_B; box_1 too wide",
            _nearest(t4, "box_1", ["cup_A", "cup_B", "cup_C"]) == "cup_B" and t4["box_1"].grasp_width > GRASP_MAX_WIDTH,
        ),
        (
            "t4: full containers are cup_A and bottle_1 only",
            sorted(i for i, o in t4.items() if o.is_container and not o.is_empty) == ["bottle_1", "cup_A"],
        ),
    ]
    return [f"fact does not hold: {name}" for name, ok in facts if not ok]


def _everything(scenes: dict[str, dict[str, SceneObject]], cases: list) -> list[str]:
    """An `everything` case pours only graspable containers holding something (notes any left out)."""
    bad = []
    for c in cases:
        if c.category != "everything":
            continue
        objs = scenes[c.scene]
        full = {i for i, o in objs.items() if o.is_container and not o.is_empty and o.is_graspable}
        for want in c.expect:
            if want["kind"] == "task" and want.get("pour"):
                got = set(want.get("sources") or [want["source"]])
                extra = got - full
                if extra:
                    bad.append(
                        f"{c.file}: {c.instruction!r}: sources {sorted(extra)} are not graspable and holding something"
                    )
                missing = full - got - {want["target"]}
                if missing:
                    print(f"  note {c.scene}: {c.instruction!r} leaves out {sorted(missing)} (exclusion in the words?)")
    return bad


def main() -> int:
    """Check every case and fact; print the problems."""
    cases = load_corpus(HERE)
    scenes: dict[str, dict[str, SceneObject]] = {}
    for c in cases:
        if c.scene not in scenes:
            scenes[c.scene] = _objects(load_scene_file(scene_path(HERE, c.scene)))
    for name in ("galley", "bakehouse", "scullery", "kitchen", "drinks", "t2", "t3", "t4"):
        scenes.setdefault(name, _objects(load_scene_file(scene_path(HERE, name))))
    problems: list[str] = []
    for c in cases:
        for j, want in enumerate(c.expect):
            problems += _check_case(scenes[c.scene], want, f"{c.file}: {c.instruction!r} expect[{j}]")
    problems += _check_facts(scenes)
    problems += _everything(scenes, cases)
    for p in problems:
        print(p)
    print(f"{len(cases)} cases over {len(scenes)} scenes; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
