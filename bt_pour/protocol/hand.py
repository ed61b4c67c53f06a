"""What the hand measures, taken into the belief: a held cup's width, its fill and its pose in the fingers.

The camera cannot see a cup's fill and sees a held cup poorly; the hand measures the finger gap, the load it
carries and (with force-torque or in simulation) the object's pose in the fingers. Each measurement that
differs from the belief by more than it can tell updates the planning scene (a new revision: plans made on the
old belief are stale) and the next plan is made on it: a pour's spill angle and lip follow the fill and the grasp.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.materials import estimate_fill
from bt_pour.scene.planning_scene import PlanningScene

# A held object's pose in the hand is believed from the hand once it slipped 3 mm or turned 2 deg (a pour's lip
# moves ~4 mm); a fill once the load says it is off by more than the load can tell (bt_pour.materials).
SLIP_M, SLIP_RAD = 0.003, float(np.radians(2.0))
RADIUS_NEWS_M = 0.002  # the finger gap reads a held cup's width within ~2 mm (the pads rest on its outermost points)


def believe_the_hand(scene: PlanningScene, fb: Any) -> dict[str, Any]:
    """What the hand measured, taken into the belief: a held cup's fill from the load it carries (the scene
    file's fill may be wrong; the camera cannot see it), and its pose in the hand if it slipped. The next
    plan is made on that (a pour's spill angle and lip follow the fill and the grasp)."""
    held = scene.held
    if held is None:
        return {}
    spec = scene.objects[held.object_id].spec
    out: dict[str, Any] = {}
    gap = fb.finger_gap_m
    if gap is not None and spec.radius is not None and abs(gap / 2 - float(spec.radius)) > RADIUS_NEWS_M:
        # The fingers rest on the cup's sides: their gap is its diameter, to the pads' squeeze.
        out["radius"] = {"believed": round(float(spec.radius), 4), "measured": round(gap / 2, 4)}
        spec = spec.model_copy(update={"radius": round(gap / 2, 5), "size_uncertainty": RADIUS_NEWS_M})
        scene.set_spec(held.object_id, spec)  # a new revision: the belief changed
    r, h = spec.radius, spec.height
    if fb.payload_kg is not None and r is not None and h is not None and spec.material not in (None, "none"):
        est = estimate_fill(fb.payload_kg, float(r), float(h), spec.material)
        if est is not None and abs(est[0] - spec.fill) > est[1]:  # the belief is off by more than the estimate
            fill, spread = est
            out["fill"] = {"believed": round(spec.fill, 3), "measured": round(fill, 3), "within": round(spread, 3),
                           "payload_kg": fb.payload_kg}  # fmt: skip
            scene.set_fill(held.object_id, fill)
    if fb.held_in_tcp is not None:
        felt = pin.SE3(pin.exp3(np.asarray(fb.held_in_tcp[3:], float)), np.asarray(fb.held_in_tcp[:3], float))
        d = held.tcp_to_object.actInv(felt)
        # A round vessel turned about its own axis is the same vessel: only its axis' tilt and its shift count.
        axis = d.rotation[:, 2]
        tilt = float(np.arccos(np.clip(axis[2], -1.0, 1.0)))
        moved = float(np.linalg.norm(d.translation))
        if moved > SLIP_M or tilt > SLIP_RAD:
            out["grasp"] = {"slipped_mm": round(1000 * moved, 1), "tilted_deg": round(float(np.degrees(tilt)), 2)}
            swing = _swing(axis) if spec.is_cylinder else d.rotation
            scene.set_grasp(held.tcp_to_object * pin.SE3(swing, d.translation))
    return out


def _swing(axis: np.ndarray) -> np.ndarray:
    """The smallest rotation taking z to `axis` (a tilt with no turn about z)."""
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, axis)
    s, c = float(np.linalg.norm(v)), float(np.dot(z, axis))
    if s < 1e-9:
        return np.eye(3)
    return pin.exp3(v / s * float(np.arctan2(s, c)))
