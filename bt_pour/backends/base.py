"""The one interface every backend implements, and the checks every backend makes before moving."""

from __future__ import annotations

import threading
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode, FailureError, fail
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import VerifiedTrajectory

START_TOLERANCE = 1e-3  # rad: measured joints must match the trajectory's first sample


@dataclass
class GraspCheck:
    """Whether a close on an object ended with the object in the hand, and what that was judged on."""

    object_id: str
    held: bool
    finger_gap_m: float | None  # measured gap after closing (None if the backend cannot measure it)
    expected_gap_m: float  # the object's width the plan closed on
    t: float
    evidence: dict[str, Any] = field(default_factory=dict)


@dataclass
class ReleaseCheck:
    """Where a released object came to rest: tilt from upright, distance from the planned spot."""

    object_id: str
    tilt_deg: float | None
    offset_m: float | None
    free_of_hand: bool
    t: float


@dataclass
class DropEvent:
    """The held object left the hand while it was being carried."""

    object_id: str
    t: float
    stage: str
    evidence: dict[str, Any] = field(default_factory=dict)


@dataclass
class PourMeasure:
    """Where the material of one pour went, as fractions of the source's material (by mass) before it."""

    source: str
    target: str
    material: str
    kind: str  # liquid | granular | discrete
    mass_kg: float
    in_target: float
    spilled: float
    left_in_source: float
    pieces: int = 0  # discrete: how many pieces
    broken: int = 0  # discrete: pieces whose peak contact force exceeded the break threshold
    model: str = "planned"  # what measured it: planned (kinematic), reduced-order, particles


@dataclass
class Feedback:
    """What really happened during one execution, as the backend measured it.

    `measured_by` says how much to trust it: the kinematic backend reports the planned state
    (a grasp always holds), the physics backend what the simulation did, the arm what its SDK reads.
    """

    measured_by: str
    held_object: str | None = None
    finger_gap_m: float | None = None
    grasps: list[GraspCheck] = field(default_factory=list)
    releases: list[ReleaseCheck] = field(default_factory=list)
    drops: list[DropEvent] = field(default_factory=list)
    pours: list[PourMeasure] = field(default_factory=list)
    unplanned_contacts: list[dict[str, Any]] = field(default_factory=list)
    max_tracking_error_rad: float | None = None
    # What the hand feels at the end, holding still: the load it carries (a wrist force sensor's reading, kg), and
    # the held object's pose in the tool frame as measured (x, y, z m; rotation vector rad), when it can tell.
    payload_kg: float | None = None
    held_in_tcp: list[float] | None = None

    def as_dict(self) -> dict[str, Any]:
        """Plain-data form for results and audit records (floats rounded)."""
        return _rounded(asdict(self))


def _rounded(x: Any) -> Any:
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float):
        return round(x, 5)
    if isinstance(x, dict):
        return {k: _rounded(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_rounded(v) for v in x]
    return x


@dataclass
class ExecutionResult:
    """What a backend did: whether it finished, how far it got, the failure if it did not, what it measured."""

    ok: bool
    executed_s: float
    final_q: np.ndarray
    failure: Failure | None = None
    feedback: Feedback | None = None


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

    def connect(self) -> None:
        """Reach the device before anything is planned (FailureError if it cannot be reached); a simulation is there."""
        return None

    def reset(self, q: np.ndarray) -> None:
        """A new world was set up: put the arm at q if this backend can (a simulation can; an arm is where it is)."""
        return None

    def fault(self) -> Failure | None:
        """A fault that makes every motion meaningless now (a simulation that blew up, a device in error), else None.

        The runtime asks before it plans an actuating call: nothing is planned on a state it cannot trust.
        """
        return None

    def world_scene(self) -> PlanningScene | None:
        """The world as it stands now, for a camera to look at (a simulating backend), else None."""
        return None

    def labels(self) -> dict[str, str]:
        """What a result measured by this backend must say about how far to trust the measurement (none here)."""
        return {}

    def bind_scene(self, scene: PlanningScene) -> None:
        """A new scene was set up (setup_scene): backends that simulate a world rebuild it here."""
        return None

    def close(self) -> None:
        """Finish what the backend writes (e.g. a video) and release what it holds; the default holds nothing."""
        return None

    def stop(self) -> None:
        """Halt at once; a running execute() returns Cancelled."""
        with self._active_lock:
            if self._active is not None:
                self._active.cancel()

    def stopped_result(self, t: float, q: np.ndarray, cancel: CancelToken) -> ExecutionResult:
        """The result of a motion cut short by a stop at time t."""
        f = cancel.failure(f"{self.name} backend").failure
        return ExecutionResult(False, t, q.copy(), f.model_copy(update={"evidence": {"t": round(t, 3)}}))
