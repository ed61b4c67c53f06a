"""The one interface every backend implements, and the checks every backend makes before moving."""

from __future__ import annotations

import threading
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode, FailureError, fail
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import VerifiedTrajectory

START_TOLERANCE = 1e-3  # rad: measured joints must match the trajectory's first sample


@dataclass
class ExecutionResult:
    """What a backend did: whether it finished, how far it got, and the failure if it did not."""

    ok: bool
    executed_s: float
    final_q: np.ndarray
    failure: Failure | None = None


class Backend(ABC):
    """Execute a VerifiedTrajectory, drive the gripper, report joint state, stop.

    Every motion runs under the caller's CancelToken: `run` refuses to start once it is set, and
    `execute` polls it between samples. `stop()` cancels whatever motion is running now; the
    backend never clears a token, so a stop that lands between two phases of a call is not lost.
    """

    name = "backend"

    def __init__(self) -> None:
        self._active: CancelToken | None = None
        self._active_lock = threading.Lock()

    def admit(self, vt: object, scene: PlanningScene) -> VerifiedTrajectory:
        """Refuse anything but an authentic VerifiedTrajectory of the current scene revision from here."""
        if not isinstance(vt, VerifiedTrajectory):
            raise fail(
                FailureCode.ExecutionFailed,
                "refused: only verified trajectories are executed",
                stage=f"{self.name} backend",
            )
        if not vt.is_authentic():
            raise fail(
                FailureCode.ExecutionFailed,
                "refused: trajectory was changed after verification",
                stage=f"{self.name} backend",
            )
        if vt.revision != scene.revision:
            raise fail(
                FailureCode.ExecutionFailed,
                "refused: the scene changed since this trajectory was verified",
                stage=f"{self.name} backend",
                planned_revision=str(vt.revision),
                current_revision=str(scene.revision),
            )
        q0 = vt.trajectory.q[0]
        q = self.joint_state()
        err = float(np.max(np.abs(q - q0)))
        if err > START_TOLERANCE:
            raise fail(
                FailureCode.ExecutionFailed,
                "refused: the arm is not where the trajectory starts",
                stage=f"{self.name} backend",
                start_error_rad=round(err, 5),
            )
        return vt

    def run(
        self,
        vt: object,
        scene: PlanningScene,
        progress: Callable[[float, float], None] | None = None,
        cancel: CancelToken | None = None,
    ) -> ExecutionResult:
        """Admit then execute under the call's token; every refusal, stop or fault comes back as data."""
        token = cancel if cancel is not None else CancelToken()
        try:
            verified = self.admit(vt, scene)
            token.check(f"{self.name} backend")
        except FailureError as exc:
            return ExecutionResult(False, 0.0, self.joint_state(), exc.failure)
        with self._active_lock:
            self._active = token
        try:
            # Checked again under the lock: a stop() that raced the hand-over is not lost.
            if token.cancelled:
                return ExecutionResult(False, 0.0, self.joint_state(), token.failure(f"{self.name} backend").failure)
            return self.execute(verified, scene, progress, token)
        finally:
            with self._active_lock:
                self._active = None

    @abstractmethod
    def execute(
        self,
        vt: VerifiedTrajectory,
        scene: PlanningScene,
        progress: Callable[[float, float], None] | None,
        cancel: CancelToken,
    ) -> ExecutionResult:
        """Move along an admitted trajectory, applying its gripper and pour events; stop when `cancel` is set."""

    @abstractmethod
    def joint_state(self) -> np.ndarray:
        """Measured joint positions (rad)."""

    @abstractmethod
    def set_gripper(self, width: float) -> None:
        """Open or close the fingers to a gap (m)."""

    def stop(self) -> None:
        """Halt at once; a running execute() returns Cancelled."""
        with self._active_lock:
            if self._active is not None:
                self._active.cancel()

    def stopped_result(self, t: float, q: np.ndarray, cancel: CancelToken) -> ExecutionResult:
        """The result of a motion cut short by a stop at time t."""
        f = cancel.failure(f"{self.name} backend").failure
        return ExecutionResult(False, t, q.copy(), f.model_copy(update={"evidence": {"t": round(t, 3)}}))
