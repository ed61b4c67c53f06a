"""What the camera cannot tell: names, kinds and contents, from the scene file's inventory, by position.

A camera sees where objects are and how big; it does not see that a cup holds water, nor the name a person (or a
scripted rule) uses for it, its colour name shifts with the light (a white cup in the evening is "gray") and its
detector may call a bowl an obstacle. Those come from the scene file, read as an inventory ("a white cup of water
stands on the left"): each perceived object takes the id, class, colour, material, fill, label and description of
the inventory object nearest to it (one to one, closest pairs first, within `max_distance_m`). Pose and size stay
what the camera measured, with its error (a proxy of another kind than its class's is enclosed by one of the right
kind; with `clear_reshaped`, a box turned cylinder that reaches into a neighbour is shrunk to clear it, never below
the box's shorter side, which the camera measured, and a cylinder turned into the square round it is turned about
its axis to clear one: every such square holds the circle the camera measured). Unmatched perceived objects keep
their own ids, the colour the camera named and no contents; an inventory object nobody matched was not seen, and is
not in the planning scene.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from bt_pour.scene.description import SceneDescription, SceneObject
from bt_pour.scene.footprint import Footprint, largest_clear_scale, overlap

CARRIED = ("id", "color", "material", "fill", "label", "description")  # and the class (see _as_class)


MIN_RESHAPED_SCALE = 0.75  # a reshaped proxy shrinks at most to this to clear its neighbours (its size error)
SQUARE_YAWS_DEG = tuple(range(0, 90, 5))  # the turns tried for a square round a circle (it repeats every 90 deg)


def associate(
    perceived: SceneDescription,
    inventory: SceneDescription,
    max_distance_m: float = 0.06,
    clear_reshaped: bool = False,
) -> tuple[SceneDescription, dict[str, Any]]:
    """The perceived scene with the inventory's names and contents carried over, and the association made.

    `clear_reshaped`: a box turned into the inventory's cylinder (across its longer side, so larger than measured
    the other way) that reaches into a neighbour is shrunk just enough to clear it, at most to
    `MIN_RESHAPED_SCALE` and never below the box's shorter side; a cylinder turned into the square round it is
    turned about its axis until it clears (`SQUARE_YAWS_DEG`), never made smaller (the square holds the circle at
    any turn, and the box the circle was fitted to lies inside the circle); else the look is refused. Reshaped
    proxies are cleared in the perceived order: where two meet, the first takes the change.
    """
    pairs = sorted(
        (math.dist(p.position[:2], q.position[:2]), i, j)
        for i, p in enumerate(perceived.objects)
        for j, q in enumerate(inventory.objects)
    )
    match: dict[int, int] = {}
    used: set[int] = set()
    for d, i, j in pairs:
        if d > max_distance_m:
            break
        if i not in match and j not in used:
            match[i], used = j, used | {j}
    # An unmatched object never takes a name the inventory uses (that name is another object, seen or not).
    taken = {o.id for o in inventory.objects} | {p.id for i, p in enumerate(perceived.objects) if i in match}
    objects = []
    reshaped: list[tuple[int, float]] = []  # (index, the smallest scale its measured size allows)
    squared: list[int] = []  # cylinders turned into the square round them
    for i, p in enumerate(perceived.objects):
        data = p.model_dump(by_alias=True, exclude_none=True)
        if i in match:
            inv = inventory.objects[match[i]].model_dump(by_alias=True, exclude_none=True)
            data.update({k: inv[k] for k in CARRIED if k in inv})
            if inv["class"] != data["class"]:
                floor = _as_class(data, inv)
                if floor is not None and floor < 1.0:
                    reshaped.append((len(objects), floor))
                elif floor is not None:
                    squared.append(len(objects))
            if not p.is_container:  # contents only go into something that can hold them
                data.pop("material", None)
                data["fill"] = 0.0
        elif data["id"] in taken:
            base, k = f"{data['id']}_seen", 1
            while (name := base if k == 1 else f"{base}{k}") in taken:
                k += 1
            data["id"] = name
        taken.add(data["id"])
        objects.append(data)
    shrunk, turned = {}, {}
    if clear_reshaped:
        for k, floor in reshaped:
            scale = _clear_of_neighbours(objects, k, perceived.table.height, floor)
            if scale is not None and scale < 1.0:
                shrunk[objects[k]["id"]] = round(1.0 - scale, 3)
        for k in squared:
            yaw = _turned_clear(objects, k, perceived.table.height)
            if yaw:
                turned[objects[k]["id"]] = yaw
    out = SceneDescription.model_validate(
        {**perceived.model_dump(by_alias=True, exclude_none=True), "objects": objects}
    )
    report = {
        "max_distance_mm": round(max_distance_m * 1000),
        "rule": "names, classes, colours and contents from the scene file's inventory, associated by position "
        f"(nearest first, within {max_distance_m * 1000:.0f} mm); poses and sizes from the camera",
        "matched": {perceived.objects[i].id: inventory.objects[j].id for i, j in match.items()},
        "unmatched_perceived": [p.id for i, p in enumerate(perceived.objects) if i not in match],
        "not_seen": [q.id for j, q in enumerate(inventory.objects) if j not in used],
        "distance_to_inventory_mm": {
            inventory.objects[j].id: round(1000 * math.dist(perceived.objects[i].position[:2], q.position[:2]), 1)
            for i, j in match.items()
            for q in [inventory.objects[j]]
        },
        **({"reshaped_shrunk_by": shrunk} if shrunk else {}),
        **({"reshaped_turned_deg": turned} if turned else {}),
    }
    return out, report


def _as_class(data: dict[str, Any], inv: dict[str, Any]) -> float | None:
    """A perceived object the detector named with another class than the inventory's: the inventory's class, with
    the camera's proxy turned into that class's kind (a box into the cylinder across its longer side, a cylinder
    into the box round it). The smallest scale of the new proxy that still holds what the camera measured (1.0:
    none smaller does: the square round a circle, which `_turned_clear` may turn instead), or None if the kind did
    not change."""
    data["class"] = inv["class"]
    want_cylinder = "radius" in inv
    if want_cylinder and "size" in data:
        sx, sy, sz = data.pop("size")
        data["radius"], data["height"] = round(max(sx, sy) / 2, 5), sz  # across its longer side
        return max(MIN_RESHAPED_SCALE, min(sx, sy) / max(sx, sy, 1e-9))
    if not want_cylinder and "radius" in data:
        r, h = data.pop("radius"), data.pop("height")
        data["size"] = [2 * r, 2 * r, h]
        return 1.0
    return None


def _turned_clear(objects: list[dict[str, Any]], k: int, table_z: float) -> float | None:
    """Turn object k (a square round a measured circle) about its axis to the first of `SQUARE_YAWS_DEG` at which it
    clears the others, in place; the turn (deg) made, 0.0 if it was clear, None if no turn clears (left as it was,
    and the scene refuses it)."""
    others = [_footprint(o, table_z) for j, o in enumerate(objects) if j != k]
    o = objects[k]
    base = float(o.get("yaw", 0.0))
    for deg in SQUARE_YAWS_DEG:
        turned = {**o, "yaw": base + math.radians(deg)}
        if not any(overlap(_footprint(turned, table_z), b, tol=0.0) for b in others):
            o["yaw"] = turned["yaw"]
            return float(deg)
    return None


def _footprint(data: dict[str, Any], table_z: float, scale: float = 1.0) -> Footprint:
    """The footprint of an object's scene data, its width scaled."""
    f = SceneObject.model_validate(data).footprint(table_z)
    if f.radius is not None:
        return dataclasses.replace(f, radius=f.radius * scale)
    return dataclasses.replace(f, half=(f.half[0] * scale, f.half[1] * scale))  # type: ignore[index]


def _clear_of_neighbours(objects: list[dict[str, Any]], k: int, table_z: float, floor: float) -> float | None:
    """Shrink object k's width (in place) just enough to clear the others, not below `floor`; the scale, or None if
    `floor` does not clear them (it is left as it was, and the scene refuses it). Not touching at all: rounding the
    proxy (10 um) stays inside the scene's 1 mm."""
    others = [_footprint(o, table_z) for j, o in enumerate(objects) if j != k]
    lo = largest_clear_scale(lambda f: _footprint(objects[k], table_z, f), others, floor, tol=0.0)
    if lo is None or lo == 1.0:
        return lo
    o = objects[k]
    if "radius" in o:
        o["radius"] = round(o["radius"] * lo, 5)
    else:
        o["size"] = [round(o["size"][0] * lo, 5), round(o["size"][1] * lo, 5), o["size"][2]]
    return lo
