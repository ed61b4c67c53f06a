"""Cartesian propagators: straight-line TCP moves (approach, lift, descend, retreat) with IK continuity."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, fail
from bt_pour.motion.constraints import held_rotation, holds_container, tilt_of
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PathPiece, PlanState, Solution
from bt_pour.motion.stages import Propagator
from bt_pour.scene.planning_scene import PlanningScene

PATH_COLLIDES = "Cartesian path collides"  # the message callers test to tell a collision from other failures
# The straight-line TCP moves' speed cap (m/s): ISO 10218-1's "reduced speed" for a robot working beside people,
# 250 mm/s at the TCP (the UF850's own TCP maximum is 1 m/s). Declared once: the moves and their tests read it.
TCP_SPEED_CAP = 0.25


def follow_poses(
    ctx: PlanContext,
    scene: PlanningScene,
    q0: np.ndarray,
    poses: Sequence[pin.SE3],
    stage: str,
    tilt_allowed: bool = False,
) -> np.ndarray:
    """Joint waypoints tracking TCP poses from q0, each IK-solved from the previous one and checked.

    Fails (PlanningFailed, naming the stage) on IK loss, a joint jump larger than the settings allow
    (a branch flip), a joint limit, a collision or, when holding a container, a tilt beyond the bound.
    """
    world = ctx.world(scene)
    robot = ctx.robot
    s = ctx.settings
    check_tilt = holds_container(scene) and not tilt_allowed
    # The held object's axis in the TCP frame: its tilt is the angle of R_tcp @ axis to the vertical.
    obj_axis = scene.held.tcp_to_object.rotation[:, 2].copy() if check_tilt else None
    lo, hi = robot.lower - 1e-9, robot.upper + 1e-9
    cos_bound = float(np.cos(s.tilt_bound))
    out = [np.array(q0, dtype=float)]
    q = out[0]
    step_q = np.zeros_like(q)
    for k, target in enumerate(poses):
        ctx.check_cancel()
        # Start from the last step continued: consecutive poses are evenly spaced, so this is
        # nearly the answer and DLS converges in one or two iterations instead of three or four.
        qn = ctx.ik.refine(target, q + step_q, max_iterations=25)
        if qn is None and k:
            qn = ctx.ik.refine(target, q, max_iterations=25)
        if qn is None:
            raise fail(
                FailureCode.PlanningFailed,
                "Cartesian path leaves the reachable workspace",
                stage=stage,
                waypoint=k,
                target_xyz=[round(float(v), 4) for v in target.translation],
            )
        step = float(np.max(np.abs(qn - q)))
        if step > s.max_joint_step:
            raise fail(
                FailureCode.PlanningFailed,
                "Cartesian path needs a joint jump (near a singularity)",
                stage=stage,
                waypoint=k,
                joint_step_rad=round(step, 4),
            )
        if not (np.all(qn >= lo) and np.all(qn <= hi)):
            j = int(np.argmax(np.maximum(robot.lower - qn, qn - robot.upper)))
            raise fail(
                FailureCode.PlanningFailed,
                "Cartesian path crosses a joint limit",
                stage=stage,
                joint=robot.joint_names[j],
                value=round(float(qn[j]), 4),
            )
        if world.in_collision(qn):
            contacts = world.contacts(qn)
            raise fail(
                FailureCode.PlanningFailed,
                PATH_COLLIDES,
                stage=stage,
                waypoint=k,
                contacts=[c.as_dict() for c in contacts],
                q=[round(float(v), 5) for v in qn],
            )
        if check_tilt:
            # refine() left the TCP placement of qn in the IK data: no second FK pass.
            cos_tilt = float(ctx.ik.data.oMf[robot.tcp_frame].rotation[2] @ obj_axis)
            if cos_tilt < cos_bound:
                tilt = tilt_of(held_rotation(ctx.ik, qn, scene))
                raise fail(
                    FailureCode.PlanningFailed,
                    "Cartesian path tilts the held container",
                    stage=stage,
                    tilt_deg=round(float(np.degrees(tilt)), 2),
                )
        out.append(qn)
        step_q = qn - q
        q = qn
    return np.array(out)


def linear_poses(start: pin.SE3, offset: np.ndarray, step: float) -> list[pin.SE3]:
    """TCP poses along a straight line from start by a world-frame offset, orientation fixed."""
    n = max(1, int(np.ceil(np.linalg.norm(offset) / step)))
    return [pin.SE3(start.rotation, start.translation + offset * (k / n)) for k in range(1, n + 1)]


class CartesianMove(Propagator):
    """Move the TCP in a straight line: along the tool axis (`frame="tool"`) or by a world offset."""

    def __init__(
        self,
        name: str,
        direction: Sequence[float],
        distance: float,
        frame: Literal["tool", "world"] = "world",
        max_speed: float = TCP_SPEED_CAP,
    ) -> None:
        super().__init__(name)
        d = np.asarray(direction, dtype=float)
        self.direction = d / np.linalg.norm(d)
        self.distance = distance
        self.frame = frame
        self.max_speed = max_speed

    def _offset(self, tcp: pin.SE3) -> np.ndarray:
        d = tcp.rotation @ self.direction if self.frame == "tool" else self.direction
        return d * self.distance

    def _piece(self, ctx: PlanContext, state: PlanState, sign: float) -> PathPiece:
        tcp = ctx.robot.tcp_pose(state.q, ctx.ik.data)
        poses = linear_poses(tcp, sign * self._offset(tcp), ctx.settings.cartesian_step)
        wps = follow_poses(ctx, state.scene, state.q, poses, self.name)
        travel = np.concatenate([[0.0], np.cumsum([self.distance / (len(wps) - 1)] * (len(wps) - 1))])
        return PathPiece(
            self.name,
            "cartesian",
            wps,
            dense=True,
            scene=state.scene,
            rate_limits=[(travel, self.max_speed, "tcp_speed_m_s")],
        )

    def forward(self, state: PlanState, ctx: PlanContext) -> Solution:
        """The move from the state."""
        piece = self._piece(ctx, state, +1.0)
        return Solution([piece], PlanState(piece.end, state.scene), cost=piece.length)

    def backward(self, state: PlanState, ctx: PlanContext) -> Solution:
        """The move that ends at the state: computed from it in reverse, then flipped."""
        piece = self._piece(ctx, state, -1.0).reversed()
        return Solution([piece], PlanState(piece.start, state.scene), cost=piece.length)
