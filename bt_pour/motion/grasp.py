"""Grasp generator: side grasps around a cylinder (or box) at several heights and approach angles."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, fail
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PlanState
from bt_pour.motion.stages import Candidate, Generator

UP = np.array([0.0, 0.0, 1.0])
FINGER_HALF_HEIGHT = 0.0125  # finger pads reach this far above and below the TCP across the pad


def grasp_frame(approach: np.ndarray, x_up: bool) -> np.ndarray:
    """TCP rotation for an approach direction: z along it, fingers closing horizontally across it."""
    # Plain arithmetic on 3-vectors: np.cross and np.linalg.norm cost microseconds each, and the
    # generator builds thousands of these frames per plan.
    zx, zy, zz = (float(v) for v in approach)
    n = math.sqrt(zx * zx + zy * zy + zz * zz)
    zx, zy, zz = zx / n, zy / n, zz / n
    sx, sy = (zy, -zx) if x_up else (-zy, zx)  # z x up, or up x z (both horizontal)
    ns = math.hypot(sx, sy)
    if ns < 1e-9:  # straight down: fingers close along world y
        sx, sy, ns = 0.0, 1.0, 1.0
    yx, yy = sx / ns, sy / ns
    # x = y x z with y = (yx, yy, 0)
    return np.array([[yy * zz, yx, zx], [-yx * zz, yy, zy], [yx * zy - yy * zx, 0.0, zz]])


# A grasp pose's twin key: (where along the object, from which direction). A side grasp and its twin (the hand
# turned half a turn about the approach) share one; heights of one direction share its second part.
TwinKey = tuple[str, str]


def rotate_z(v: np.ndarray, angle: float) -> np.ndarray:
    """Rotate a vector about the vertical."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])


class GraspGenerator(Generator):
    """Ranked grasps of one object, each IK-solved and collision-checked with open fingers.

    Side grasps approach horizontally or pitched down (so the wrist clears the table for low
    objects) from several angles around the object; objects that are not containers also get
    top-down grasps. Fingers always close horizontally across the object's axis.
    """

    def __init__(
        self,
        name: str,
        object_id: str,
        heights: tuple[float, ...] = (0.65, 0.8, 0.5, 0.35),
        pitches_deg: tuple[float, ...] = (0, 25, 45),
        approach_offsets_deg: tuple[float, ...] = (0, 25, -25, 50, -50, 75, -75, 100, -100, 130, -130, 180),
        solutions_per_pose: int = 2,
    ) -> None:
        super().__init__(name)
        self.object_id = object_id
        self.heights = heights
        self.pitches = [math.radians(p) for p in pitches_deg]
        self.offsets = [math.radians(a) for a in approach_offsets_deg]
        self.solutions_per_pose = solutions_per_pose

    def poses(self, state: PlanState, table_z: float) -> list[tuple[float, pin.SE3, str, TwinKey]]:
        """Candidate TCP poses with their heuristic cost, label and twin key (a side grasp and its twin,
        the hand turned half a turn about the approach, share one), best first."""
        obj = state.scene.get(self.object_id)
        h = obj.spec.proxy_height
        base = obj.pose.translation
        lo, hi = FINGER_HALF_HEIGHT + 0.005, h - FINGER_HALF_HEIGHT - 0.005
        if hi < lo:
            raise fail(
                FailureCode.TargetUnreachable, f"{self.object_id} is too short to grasp", stage=self.name, height_m=h
            )
        radial = np.array([base[0], base[1], 0.0])
        radial = radial / (np.linalg.norm(radial) or 1.0)
        out = []
        for frac in self.heights:
            zg = min(max(frac * h, lo), hi)
            centre = base + np.array([0.0, 0.0, zg])
            for pitch in self.pitches:
                for off in self.offsets:
                    d = rotate_z(radial, off)
                    d = math.cos(pitch) * d - math.sin(pitch) * UP
                    for x_up in (False, True):
                        # Pitched grasps swing the hand through a wide arc when pouring: last resort for containers.
                        pitch_cost = (4.0 if obj.spec.is_container else 0.8) * pitch
                        cost = abs(off) + 2.0 * abs(frac - 0.65) + pitch_cost + (0.05 if x_up else 0.0)
                        key = (
                            f"side grasp at {zg:.3f} m",
                            f"approach {math.degrees(off):+.0f} deg, pitch {math.degrees(pitch):.0f} deg",
                        )
                        label = f"{key[0]}, {key[1]}, {'x up' if x_up else 'x down'}"
                        out.append((cost, pin.SE3(grasp_frame(d, x_up), centre), label, key))
            if not obj.spec.is_container:
                for yaw in (0, 45, 90, 135):
                    d = rotate_z(radial, math.radians(yaw))
                    rot = grasp_frame(-UP, False)
                    rz = pin.rpy.rpyToMatrix(0.0, 0.0, math.atan2(d[1], d[0]))
                    cost = 0.5 + 2.0 * abs(frac - 0.5) + 0.01 * yaw
                    key = (f"top grasp at {zg:.3f} m", f"yaw {yaw} deg")
                    out.append((cost, pin.SE3(rz @ rot, centre), f"{key[0]}, {key[1]}", key))
        out.sort(key=lambda t: t[0])
        return out

    def candidates(self, start: PlanState, ctx: PlanContext) -> Iterator[Candidate]:
        """IK-pruned grasp states, cheapest pose first, nearest IK solution first within a pose."""
        if self.object_id not in start.scene.objects:
            raise fail(FailureCode.UnknownObject, f"no object {self.object_id!r} in the scene", stage=self.name)
        stats: dict[str, Any] = {}
        any_ik = False
        poses = [(c + ctx.jitter(), p, lbl, key) for c, p, lbl, key in self.poses(start, start.scene.table_height)]
        poses.sort(key=lambda t: t[0])
        # A side grasp and its twin (the hand turned half a turn about the approach, fingers swapped)
        # hold the object alike, but one may need half a turn less of joint 6 to reach: the two are
        # tried together, the one the arm reaches sooner first.
        twins: dict[TwinKey, list[tuple[float, pin.SE3, str]]] = {}
        for cost, pose, label, key in poses:
            twins.setdefault(key, []).append((cost, pose, label))
        vmax = ctx.robot.velocity_limit

        def solved(group: list[tuple[float, pin.SE3, str]]) -> list[tuple[float, float, np.ndarray, str]]:
            found = []
            for cost, pose, label in group:
                for k, q in enumerate(ctx.solve_ik(pose, start, self.solutions_per_pose, stats)):
                    reach = float(np.max(np.abs(q - start.q) / vmax))
                    found.append((reach, cost, q, f"{label}, IK solution {k + 1}"))
            return sorted(found, key=lambda t: t[0])

        # Heights of one approach direction tend to fail alike (the wrist meets the robot's base or a neighbour on
        # that side), so each direction offers its best reachable height first and the other heights only after
        # every direction has had a turn: the stage's candidate budget is not spent on one blocked side.
        served: set[str] = set()
        later: list[list[tuple[float, pin.SE3, str]]] = []
        for key, group in twins.items():
            if key[1] in served:
                later.append(group)
                continue
            found = solved(group)
            if found:
                served.add(key[1])
            for _, cost, q, label in found:
                any_ik = True
                yield Candidate(PlanState(q, start.scene), cost + 0.1 * float(np.linalg.norm(q - start.q)), label)
        for group in later:
            for _, cost, q, label in solved(group):
                yield Candidate(PlanState(q, start.scene), cost + 0.1 * float(np.linalg.norm(q - start.q)), label)
        if not any_ik:
            obj = start.scene.get(self.object_id)
            raise ctx.unreachable(self.name, f"grasp of {self.object_id}", stats, obj.pose.translation)
