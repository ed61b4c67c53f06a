"""Keeping a held container upright: tilt measurement and a chart of the upright configurations.

With a container in the hand, every configuration that keeps it upright is fixed by the first three
joints and the container's yaw: the spherical wrist then has a closed-form solution. Planning in
that 4-D chart (q1, q2, q3, yaw) keeps the tilt at zero along the whole path instead of rejecting
almost every random sample of the 6-D joint space.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from bt_pour._native import Checker
from bt_pour.robot.ik import IKSolver
from bt_pour.scene.planning_scene import PlanningScene


def held_rotation(ik: IKSolver, q: np.ndarray, scene: PlanningScene) -> np.ndarray | None:
    """World rotation of the held object at q (None if nothing is held)."""
    if scene.held is None:
        return None
    tcp = ik.robot.tcp_pose(q, ik.data)
    return tcp.rotation @ scene.held.tcp_to_object.rotation


def tilt_of(rotation: np.ndarray) -> float:
    """Angle (rad) between an object's axis and the vertical."""
    return float(math.acos(max(-1.0, min(1.0, rotation[2, 2]))))


def holds_container(scene: PlanningScene) -> bool:
    """Whether the gripper holds something that could spill."""
    return scene.held is not None and scene.objects[scene.held.object_id].spec.is_container


class UprightChart:
    """Coordinates (q1, q2, q3, yaw) for configurations holding the object upright in one wrist branch."""

    dim = 4

    def __init__(self, ik: IKSolver, tcp_to_object: pin.SE3, branch: float, q5_min: float = 0.0) -> None:
        self.ik = ik
        self.robot = ik.robot
        self.r_tcp_obj = tcp_to_object.rotation.copy()
        self.branch = 1.0 if branch >= 0 else -1.0
        self.q5_limit = float(self.robot.upper[4])
        # Near q5 = 0 the wrist is singular: a small step of the chart turns q4 and q6 fast and far
        # (a path short in the chart is long in joint time there), so the chart can keep clear of it.
        self.q5_min = float(q5_min)

    def attach(self, checker: Checker) -> Checker:
        """The compiled checker set up to decode and check this chart (wrist solved in compiled code)."""
        checker.set_chart(
            3,
            np.ascontiguousarray(self.ik.A),
            np.ascontiguousarray(self.r_tcp_obj),
            self.branch,
            self.q5_limit,
            self.q5_min,
        )
        return checker

    def encode(self, q: np.ndarray) -> np.ndarray:
        """Chart coordinates of a configuration (assumed upright)."""
        tcp = self.robot.tcp_pose(q, self.ik.data)
        r = tcp.rotation @ self.r_tcp_obj
        return np.array([q[0], q[1], q[2], math.atan2(r[1, 0], r[0, 0])])

    def decode(self, x: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray | None:
        """Configuration for chart coordinates; None if the wrist would leave its limits, branch or clearance."""
        yaw = x[3]
        rz = np.array([[math.cos(yaw), -math.sin(yaw), 0.0], [math.sin(yaw), math.cos(yaw), 0.0], [0.0, 0.0, 1.0]])
        q4, q5, q6 = self.ik.wrist(x[:3], rz @ self.r_tcp_obj.T, self.branch)
        if abs(q5) > self.q5_limit or abs(q5) < self.q5_min or abs(math.sin(q5)) < 1e-3:
            return None
        q = np.array([x[0], x[1], x[2], q4, q5, q6])
        if reference is not None:
            for j in (3, 5):
                q[j] += 2 * math.pi * round((reference[j] - q[j]) / (2 * math.pi))
        return q
