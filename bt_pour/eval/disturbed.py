"""A trial world disturbed by one draw of the disturbance factors (bt_pour/eval/disturbances.yaml).

From the nominal world of a (task, seed) each factor that is on changes what it claims and nothing else:
clutter adds distractors (classes and colours the instruction does not name, empty, 1.5-3 cm apart, one close to
the source on the robot's side); physics changes the true fills, sizes and masses of the vessels (the scene file
the robot is told keeps the nominal ones) and the contact settings; field_of_view moves a task object to the
camera's image border so a stated fraction of its width is cut; moving_world plans the world's events (the source
displaced after the camera looked; an obstacle set down in the transfer path after the plan was made). Perception
and calibration change the sensor, not the world: their values travel with the trial. Everything is seeded by the
draw; nothing here decides an outcome.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from typing import Any

import numpy as np

from bt_pour.eval.disturbances import draw
from bt_pour.eval.worlds import X_RANGE, Y_MAX, Trial
from bt_pour.scene.description import GRASP_MAX_WIDTH

# Distractors of a cluttered counter: never a class or colour the task's own objects have, never holding anything,
# so the instruction keeps meaning what it meant.
CLUTTER = [
    {"class": "box", "size": [0.07, 0.11, 0.09]},
    {"class": "box", "size": [0.05, 0.05, 0.12]},
    {"class": "bottle", "radius": 0.03, "height": 0.22},
    {"class": "jug", "radius": 0.045, "height": 0.16},
    {"class": "fruit", "radius": 0.036, "height": 0.075},
    {"class": "glass", "radius": 0.031, "height": 0.11},
    {"class": "mug", "radius": 0.038, "height": 0.09},
    {"class": "bowl", "radius": 0.06, "height": 0.06},
]
# Classes a person may call by each other's name ("the cup" for a mug): a distractor of one would be a rival
# referent for the other. Every other class is kindred only to itself.
_DRINKING_VESSELS = frozenset({"cup", "mug", "glass"})
KINDRED: dict[str, frozenset[str]] = {c: _DRINKING_VESSELS for c in _DRINKING_VESSELS}
NEUTRAL_COLOURS = ("gray", "yellow", "purple", "black", "pink", "green", "brown")
MAX_GRASP_RADIUS = GRASP_MAX_WIDTH / 2  # m: a vessel stays narrow enough for the gripper to close on it
LATE_OBSTACLE = {"id": "late_bottle", "class": "obstacle", "size": [0.07, 0.07, 0.22], "color": "gray"}
PARKED_Z = -0.45  # m: under the table top, where no camera sees and no arm reaches, until it is set down


def disturb(trial: Trial, name: str) -> Trial:
    """The trial under a disturbance (a profile or one factor): world, told scene, events, physics, the draw."""
    d = draw(name, trial.task, trial.seed)
    world = copy.deepcopy(trial.scene)
    told = copy.deepcopy(trial.scene)
    tags: dict[str, Any] = {}
    physics: dict[str, Any] = {}
    events: dict[str, Any] = {}
    if (v := d.get("clutter")) is not None:
        tags["clutter"] = _clutter(world, told, trial, v)
    if (v := d.get("physics")) is not None:
        physics = _physics(world, v)
        tags["physics"] = {k: physics[k] for k in ("pad_friction", "table_friction") if k in physics}
    if (v := d.get("field_of_view")) is not None:
        tags["field_of_view"] = _cut_by_border(world, told, trial, v)
    if (v := d.get("moving_world")) is not None:
        events = _moving(world, trial, v)
        tags["moving_world"] = {k: e.get("object") for k, e in events.items()}
    return dataclasses.replace(
        trial,
        scene=told,
        world=world if world != told else None,
        events=events,
        physics=physics,
        disturbance=d.as_dict(),
        tags={**trial.tags, **tags, "disturbance": name},
    )


def task_ids(trial: Trial) -> list[str]:
    """The objects the task is about (sources, targets, placed objects)."""
    return list(dict.fromkeys([i for pair in [*trial.pours, *trial.places] for i in pair]))


def _footprints(scene: dict[str, Any]) -> list[tuple[float, float, float]]:
    return [(o["position"][0], o["position"][1], _radius(o)) for o in scene["objects"]]


def _radius(o: dict[str, Any]) -> float:
    return float(o["radius"]) if o.get("radius") else math.hypot(o["size"][0], o["size"][1]) / 2


def _free(xy: tuple[float, float], r: float, placed: list[tuple[float, float, float]], gap: float) -> bool:
    return all(math.hypot(xy[0] - x, xy[1] - y) >= r + pr + gap for x, y, pr in placed)


def _clutter(world: dict[str, Any], told: dict[str, Any], trial: Trial, v: dict[str, Any]) -> dict[str, Any]:
    """5-8 distractors (they are on the table: the scene file lists them too), one close to the source."""
    rng = np.random.default_rng(v["seed"])
    ids = set(task_ids(trial))
    task_objs = [o for o in world["objects"] if o["id"] in ids]
    # A person asking for "the cup" may mean a mug or a glass too: no distractor shares a kind of the task's.
    taken_classes = {c for o in task_objs for c in KINDRED.get(o["class"], {o["class"]})}
    taken_colours = {o.get("color") for o in world["objects"]}
    pool = [c for c in CLUTTER if c["class"] not in taken_classes]
    colours = [c for c in NEUTRAL_COLOURS if c not in taken_colours] or list(NEUTRAL_COLOURS)
    placed = _footprints(world)
    gap = float(v["gap_m"])
    added = []

    def add(kind: dict[str, Any], xy: tuple[float, float]) -> None:
        k = len(added) + 1
        obj = {
            **{key: val for key, val in kind.items()},
            "id": f"clutter_{k}",
            "position": [round(xy[0], 4), round(xy[1], 4)],
            "yaw": round(float(rng.uniform(-math.pi, math.pi)), 4),
            "color": colours[k % len(colours)],
        }
        world["objects"].append(obj)
        told["objects"].append(copy.deepcopy(obj))
        placed.append((xy[0], xy[1], _radius(obj)))
        added.append(obj["id"])

    source = next((o for o in task_objs if trial.pours and o["id"] == trial.pours[0][0]), task_objs[0])
    sx, sy = source["position"][:2]
    inward = -np.array([sx, sy]) / max(math.hypot(sx, sy), 1e-9)  # from the source toward the robot's base
    near = None
    kind = pool[int(rng.integers(len(pool)))]
    for turn in (0.0, 0.35, -0.35, 0.7, -0.7):
        c, s = math.cos(turn), math.sin(turn)
        u = np.array([c * inward[0] - s * inward[1], s * inward[0] + c * inward[1]])
        dist = _radius(source) + float(v["near_source_m"]) + _radius(kind)
        xy = (sx + dist * u[0], sy + dist * u[1])
        others = [p for p in placed if (p[0], p[1]) != (sx, sy)]
        if _in_table(xy, _radius(kind)) and _free(xy, _radius(kind), others, 0.01):
            add(kind, xy)
            near = float(v["near_source_m"])
            break
    for _ in range(int(v["distractors"]) - len(added)):
        kind = pool[int(rng.integers(len(pool)))]
        r = _radius(kind)
        for _try in range(300):
            xy = (float(rng.uniform(*X_RANGE)), float(rng.uniform(-Y_MAX, Y_MAX)))
            if _free(xy, r, placed, gap):
                add(kind, xy)
                break
    return {"distractors": len(added), "near_source_m": near, "gap_m": gap}


def _in_table(xy: tuple[float, float], r: float) -> bool:
    return X_RANGE[0] - 0.02 <= xy[0] <= X_RANGE[1] + 0.04 and abs(xy[1]) + r <= Y_MAX + 0.04


def _physics(world: dict[str, Any], v: dict[str, Any]) -> dict[str, Any]:
    """True fills, sizes and masses of the vessels (the told scene keeps the nominal ones), and contact settings.

    One draw per trial: the vessels of a trial are of one kind (scaled alike, as heavy, filled alike).
    """
    masses = {}
    for o in world["objects"]:
        if o["class"] not in ("cup", "mug", "glass") or not o.get("radius"):
            continue
        o["radius"] = round(min(MAX_GRASP_RADIUS, float(o["radius"]) * float(v["radius_scale"])), 4)
        o["height"] = round(float(o["height"]) * float(v["height_scale"]), 4)
        if float(o.get("fill") or 0.0) > 0 and o.get("material") not in ("eggs", "candy"):
            o["fill"] = round(float(v["fill"]), 3)
        masses[o["id"]] = round(float(v["container_mass_kg"]), 4)
    return {
        "pad_friction": float(v["pad_friction"]),
        "torsional_m": float(v["torsional_m"]),
        "noslip_iterations": int(v["noslip"]),
        "grip_force_scale": float(v["grip_force_scale"]),
        "table_friction": float(v["table_friction"]),
        "vessel_mass_kg": masses,
    }


def _cut_by_border(world: dict[str, Any], told: dict[str, Any], trial: Trial, v: dict[str, Any]) -> dict[str, Any]:
    """In a drawn share of trials, the source (or the placed object) stands where the image border cuts the
    drawn fraction of its width (both in the world and in the scene file: that is where it stands)."""
    rng = np.random.default_rng(v["seed"])
    if rng.random() >= float(v["trials_fraction"]):
        return {"cut": False}
    oid = trial.pours[0][0] if trial.pours else trial.places[0][0]
    obj = next(o for o in world["objects"] if o["id"] == oid)
    others = [(o["position"][0], o["position"][1], _radius(o)) for o in world["objects"] if o["id"] != oid]
    want = float(v["width_cut"])
    from bt_pour.perception.camera import camera_for_mount, mount_pose

    cam = camera_for_mount(None)
    T = mount_pose(None)
    i = cam.intrinsics
    r, h = _radius(obj), float(obj.get("height") or obj["size"][2])
    side = 1.0 if rng.random() < 0.5 else -1.0  # +y: the image's right edge as the camera looks back at the robot
    for x in np.linspace(0.32, 0.55, 8)[rng.permutation(8)]:
        y = _y_for_cut(T, i, float(x), r, h, want, side)
        if y is None or math.hypot(float(x), y) > 0.72 or not _free((float(x), y), r, others, 0.015):
            continue
        for scene in (world, told):
            o = next(o for o in scene["objects"] if o["id"] == oid)
            o["position"] = [round(float(x), 4), round(y, 4)]
        return {"cut": True, "object": oid, "width_cut": round(want, 3), "position": [round(float(x), 4), round(y, 4)]}
    return {"cut": False, "why": "no free, reachable spot at the border for that cut"}


def _y_for_cut(T: Any, intr: Any, x: float, r: float, h: float, frac: float, side: float) -> float | None:
    """The y at which an upright cylinder of radius r at x has `frac` of its image width beyond the left/right
    image border (bisection on y; None if the border does not meet the table there)."""

    def cut(y: float) -> float:
        us = []
        for dz in (0.2 * h, 0.5 * h, 0.8 * h):
            for dy in np.linspace(-r, r, 9):
                pc = T.actInv(np.array([x, y + dy, dz]))
                us.append(intr.fx * pc[0] / pc[2] + intr.cx)
        lo, hi = min(us), max(us)
        if hi - lo < 1e-6:
            return 0.0
        if side > 0:  # toward +y the image's u grows (the camera faces the robot)
            return float(np.clip((hi - (intr.width - 1)) / (hi - lo), 0.0, 1.0))
        return float(np.clip((0.0 - lo) / (hi - lo), 0.0, 1.0))

    a, b = 0.0, side * 0.8
    if cut(b) < frac:
        return None
    for _ in range(40):
        m = 0.5 * (a + b)
        if cut(m) < frac:
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def _moving(world: dict[str, Any], trial: Trial, v: dict[str, Any]) -> dict[str, Any]:
    """The world's events: the source nudged after the look; an obstacle set down between source and target after
    the plan (in the world from the start, parked under the table where nothing sees or reaches it)."""
    rng = np.random.default_rng(v["seed"])
    ids = task_ids(trial)
    source = next(o for o in world["objects"] if o["id"] == ids[0])
    placed = [(o["position"][0], o["position"][1], _radius(o)) for o in world["objects"] if o["id"] != source["id"]]
    events: dict[str, Any] = {}
    dist = float(v["displace_m"])
    for _try in range(24):
        a = float(rng.uniform(-math.pi, math.pi))
        dx, dy = dist * math.cos(a), dist * math.sin(a)
        xy = (source["position"][0] + dx, source["position"][1] + dy)
        if _in_table(xy, _radius(source)) and _free(xy, _radius(source), placed, 0.005):
            events["displace"] = {"object": source["id"], "dx": round(dx, 4), "dy": round(dy, 4), "after": "look"}
            break
    if int(v["obstacle_appears"]) and len(ids) >= 2:
        target = next(o for o in world["objects"] if o["id"] == ids[1])
        sx, sy = source["position"][:2]
        tx, ty = target["position"][:2]
        r = _radius(LATE_OBSTACLE)
        everything = [(o["position"][0], o["position"][1], _radius(o)) for o in world["objects"]]
        normal = np.array([-(ty - sy), tx - sx]) / max(math.hypot(tx - sx, ty - sy), 1e-9)
        spots = [(f, off) for f in (0.5, 0.35, 0.65, 0.25, 0.75) for off in (0.0, 0.05, -0.05, 0.1, -0.1)]
        for f, off in spots:
            xy = (sx + f * (tx - sx) + off * normal[0], sy + f * (ty - sy) + off * normal[1])
            if _free(xy, r, everything, 0.015):
                xy = (round(float(xy[0]), 4), round(float(xy[1]), 4))
                # In the world from the start, parked under the table (no camera sees it there, no arm reaches
                # it); set down at `at` when the pick is done (bt_pour.eval.harness).
                events["appear"] = {
                    "object": LATE_OBSTACLE["id"],
                    "spec": {**LATE_OBSTACLE, "position": list(xy), "yaw": 0.0},
                    "at": list(xy),
                    "parked_z": PARKED_Z,
                    "after": "pick",
                }
                break
    return events
