"""The kinematic backend (embedded default): moves a simulated joint state along verified trajectories."""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable

import numpy as np

from bt_pour.backends.base import Backend, ExecutionResult, Feedback, GraspCheck, PourMeasure, ReleaseCheck
from bt_pour.cancel import CancelToken
from bt_pour.materials import MATERIAL_KINDS
from bt_pour.motion.path import GripperEvent, PourEvent
from bt_pour.robot.spec import SAFE_Q, default_spec
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import VerifiedTrajectory


class KinematicBackend(Backend):
    """Perfect tracking of the planned samples, optionally paced at real time (`speed` > 0)."""

    name = "kinematic"

    def __init__(self, q0: np.ndarray | None = None, speed: float = 0.0) -> None:
        super().__init__()
        self.q = np.array(SAFE_Q if q0 is None else q0, dtype=float)
        self.speed = speed
        self.gripper_width = default_spec().gripper.max_opening
        self.executed: deque[str] = deque(maxlen=256)  # digests of what ran, for tests and audits

    def joint_state(self) -> np.ndarray:
        """Current simulated joints."""
        return self.q.copy()

    def reset(self, q: np.ndarray) -> None:
        """Put the simulated arm at q."""
        self.q = np.array(q, dtype=float)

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
        fb = Feedback(measured_by="planned state (kinematic backend: every grasp holds, every pour lands)")
        for k in range(len(traj.t)):
            if cancel.cancelled:
                return self.stopped_result(float(traj.t[k]), self.q, cancel)
            self.q = traj.q[k].copy()
            seg = ends.get(k)
            if seg is not None:
                planned_feedback(seg.event, scene, float(traj.t[k]), fb)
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
        fb.held_object = scene.held.object_id if scene.held else None
        fb.finger_gap_m = self.gripper_width
        fb.max_tracking_error_rad = 0.0
        return ExecutionResult(True, traj.duration, self.q.copy(), feedback=fb)


def planned_feedback(event: GripperEvent | PourEvent, scene: PlanningScene, t: float, fb: Feedback) -> None:
    """The trivial truth of an event about to be applied as planned: it happens exactly as planned."""
    if isinstance(event, GripperEvent) and event.action == "close" and event.object_id is not None:
        fb.grasps.append(GraspCheck(event.object_id, True, event.width, event.width, t, {"planned": True}))
    elif isinstance(event, GripperEvent) and event.action == "open" and scene.held is not None:
        fb.releases.append(ReleaseCheck(scene.held.object_id, 0.0, 0.0, True, t))
    elif isinstance(event, PourEvent):
        src = scene.objects[event.source].spec
        fb.pours.append(
            PourMeasure(
                event.source,
                event.target,
                src.material or "none",
                MATERIAL_KINDS.get(src.material or "none", "none"),
                0.0,
                in_target=event.fraction,
                spilled=0.0,
                left_in_source=1.0 - event.fraction,
            )
        )
