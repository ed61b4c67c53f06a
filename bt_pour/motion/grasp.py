"""Grasp generator: side grasps around a cylinder (or box) at several heights and approach angles."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, fail
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PlanState
from bt_pour.motion.stages import Candidate, Generator

UP = np.array([0.0, 0.0, 1.0])
FINGER_HALF_HEIGHT = 0.0125  # finger pads reach this far above and below the TCP
BODY_HALF_HEIGHT = 0.0325  # the gripper body reaches this far below the TCP in a side grasp


def side_grasp_frame(approach: np.ndarray, x_up: bool) -> np.ndarray:
    """TCP rotation for a horizontal approach direction: z along it, fingers closing horizontally."""
    z = approach / np.linalg.norm(approach)
    y = np.cross(z, UP) if x_up else np.cross(UP, z)
    x = np.cross(y, z)
    return np.column_stack([x, y, z])


def rotate_z(v: np.ndarray, angle: float) -> np.ndarray:
    """Rotate a vector about the vertical."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])


class GraspGenerator(Generator):
    """Ranked side grasps of one object, each IK-solved and collision-checked (open fingers)."""

    def __init__(self, name: str, object_id: str, heights=(0.5, 0.4, 0.62),
                 approach_offsets_deg=(0, 25, -25, 50, -50, 75, -75, 100, -100, 130, -130, 180),
                 solutions_per_pose: int = 2) -> None:
        super().__init__(name)
        self.object_id = object_id
        self.heights = heights
        self.offsets = [math.radians(a) for a in approach_offsets_deg]
        self.solutions_per_pose = solutions_per_pose

    def poses(self, state: PlanState, table_z: float) -> list[tuple[float, pin.SE3, str]]:
        """Candidate TCP poses with their heuristic cost and label, best first."""
        obj = state.scene.get(self.object_id)
        h = obj.spec.proxy_height
        base = obj.pose.translation
        lo = max(table_z - base[2] + BODY_HALF_HEIGHT + 0.008, FINGER_HALF_HEIGHT)
        hi = h - FINGER_HALF_HEIGHT - 0.005
        if hi < lo:
            raise fail(FailureCode.TargetUnreachable, f"{self.object_id} is too short for a side grasp",
                       stage=self.name, height_m=h)
        radial = np.array([base[0], base[1], 0.0])
        radial = radial / (np.linalg.norm(radial) or 1.0)
        out = []
        for frac in self.heights:
            zg = min(max(frac * h, lo), hi)
            for off in self.offsets:
                d = rotate_z(radial, off)
                for x_up in (False, True):
                    rot = side_grasp_frame(d, x_up)
                    pose = pin.SE3(rot, base + np.array([0.0, 0.0, zg]))
                    cost = abs(off) + 3.0 * abs(frac - 0.5) + (0.05 if x_up else 0.0)
                    label = f"height {zg:.3f} m, approach {math.degrees(off):+.0f} deg, {'x up' if x_up else 'x down'}"
                    out.append((cost, pose, label))
        out.sort(key=lambda t: t[0])
        return out

    def candidates(self, start: PlanState, ctx: PlanContext) -> Iterator[Candidate]:
        """IK-pruned grasp states, cheapest pose first, nearest IK solution first within a pose."""
        if self.object_id not in start.scene.objects:
            raise fail(FailureCode.UnknownObject, f"no object {self.object_id!r} in the scene", stage=self.name)
        world = ctx.world(start.scene)
        tried = 0
        any_ik = False
        for cost, pose, label in self.poses(start, start.scene.table_height):
            tried += 1
            res = ctx.ik.solve(pose, start.q, world.is_valid, ctx.rng)
            if not res.ok:
                continue
            any_ik = True
            for k, q in enumerate(res.solutions[: self.solutions_per_pose]):
                yield Candidate(PlanState(q, start.scene), cost + 0.1 * float(np.linalg.norm(q - start.q)),
                                f"{label}, IK solution {k + 1}")
        if not any_ik:
            obj = start.scene.get(self.object_id)
            raise fail(FailureCode.TargetUnreachable, f"no collision-free IK solution for any grasp of {self.object_id}",
                       stage=self.name, candidates_tried=tried,
                       target_xyz=[round(float(v), 4) for v in obj.pose.translation])
