"""Grounded, compact facts about a scene for tools and language models: no poses to act on, just facts."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Literal

if TYPE_CHECKING:
    from bt_pour.scene.planning_scene import ObjectState, PlanningScene


Viewpoint = Literal["robot", "user"]
SIDE_BAND = 0.05  # m either side of the centre line that counts as "middle"


def side_of(y: float, viewpoint: Viewpoint = "robot") -> str:
    """left / right / middle: +y is the robot's left; a user facing the robot sees it mirrored."""
    if abs(y) <= SIDE_BAND:
        return "middle"
    left = y > 0 if viewpoint == "robot" else y < 0
    return "left" if left else "right"


def object_facts(st: ObjectState, held: bool, viewpoint: Viewpoint = "robot") -> dict[str, Any]:
    """One object as facts."""
    s = st.spec
    x, y, z = (float(v) for v in st.pose.translation)
    return {
        "id": s.id,
        "class": s.object_class,
        "label": s.label,
        "color": s.color,
        "material": None if s.is_empty else s.material,
        "fill": round(s.fill, 3),
        "empty": s.is_empty,
        "container": s.is_container,
        "graspable": s.is_graspable,
        "side": side_of(y, viewpoint),
        "distance_m": round(math.hypot(x, y), 3),
        "position_m": [round(x, 3), round(y, 3), round(z, 3)],
        "held": held,
        "inside": st.inside,
    }


def scene_facts(scene: PlanningScene, viewpoint: Viewpoint = "robot") -> dict[str, Any]:
    """The scene as the get_scene tool returns it."""
    held = scene.held.object_id if scene.held else None
    return {
        "scene": scene.description.name,
        "revision": str(scene.revision),
        "frame": f"robot base: +x forward, +y left, z up; table top at z = {scene.table_height:.3f}",
        "viewpoint": viewpoint,
        "held": held,
        "objects": [object_facts(o, o.spec.id == held, viewpoint) for o in scene.objects.values()],
    }


def find(
    scene: PlanningScene,
    object_class: str | None = None,
    color: str | None = None,
    material: str | None = None,
    empty: bool | None = None,
    viewpoint: Viewpoint = "robot",
) -> list[dict]:
    """Objects matching every given filter."""
    out = []
    for f in scene_facts(scene, viewpoint)["objects"]:
        if object_class is not None and f["class"] != object_class:
            continue
        if color is not None and (f["color"] or "").lower() != color.lower():
            continue
        if material is not None and f["material"] != material:
            continue
        if empty is not None and f["empty"] != empty:
            continue
        out.append(f)
    return out
