"""The kinematic backend (embedded default): moves a simulated joint state along verified trajectories."""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable

import numpy as np

from bt_pour.backends.base import Backend, ExecutionResult
from bt_pour.cancel import CancelToken
from bt_pour.motion.safe_pose import SAFE_Q
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import VerifiedTrajectory


class KinematicBackend(Backend):
    """Perfect tracking of the planned samples, optionally paced at real time (`speed` > 0)."""

    name = "kinematic"

    def __init__(self, q0: np.ndarray | None = None, speed: float = 0.0) -> None:
        super().__init__()
        self.q = np.array(SAFE_Q if q0 is None else q0, dtype=float)
        self.speed = speed
        self.gripper_width = 0.085
        self.executed: deque[str] = deque(maxlen=256)  # digests of what ran, for tests and audits

    def joint_state(self) -> np.ndarray:
        """Current simulated joints."""
        return self.q.copy()

    def set_gripper(self, width: float) -> None:
        """Set the simulated finger gap."""
        self.gripper_width = width

    def execute(
        self,
        vt: VerifiedTrajectory,
        scene: PlanningScene,
        progress: Callable[[float, float], None] | None,
        cancel: CancelToken,
    ) -> ExecutionResult:
        """Step through the samples; apply each segment's event when the segment ends."""
        traj = vt.trajectory
        t0 = time.perf_counter()
        ends = {seg.i1: seg for seg in traj.segments if seg.event is not None}
        for k in range(len(traj.t)):
            if cancel.cancelled:
                return self.stopped_result(float(traj.t[k]), self.q, cancel)
            self.q = traj.q[k].copy()
            seg = ends.get(k)
            if seg is not None:
                seg.event.apply(scene)
                if hasattr(seg.event, "width"):
                    self.gripper_width = seg.event.width
            if self.speed > 0:
                delay = traj.t[k] / self.speed - (time.perf_counter() - t0)
                if delay > 0 and cancel.wait(delay):
                    continue
            if progress is not None and k % 100 == 0:
                progress(float(traj.t[k]), traj.duration)
        self.executed.append(vt.digest)
        return ExecutionResult(True, traj.duration, self.q.copy())
