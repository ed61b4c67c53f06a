"""The UFactory 850 through the manufacturer's SDK (xarm-python-sdk, `XArmAPI`).

The SDK has no joint-trajectory call, so a VerifiedTrajectory is streamed sample by sample with
`set_servo_angle_j` in servo mode (mode 1) at a fixed rate: 100 Hz, the trajectory's own sample
period, so the streamed points are exactly the verified ones. Before streaming, the measured
joints must match the trajectory's start. Any non-zero SDK code, a controller error or a lost
connection stops the arm at once and comes back as ExecutionFailed with the code and its meaning.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from bt_pour.backends.base import Backend, DropEvent, ExecutionResult, Feedback, GraspCheck, ReleaseCheck
from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode, FailureError, fail
from bt_pour.motion.path import GripperEvent
from bt_pour.robot.spec import default_spec
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.verify.verifier import VerifiedTrajectory

STREAM_HZ = 100.0
GRIPPER_OPEN_POS = 850.0  # SDK gripper units at the gripper's full opening (the robot file's max_opening, 85 mm)
CLOSED_GAP = 0.004  # a gap below this after closing: the fingers closed on nothing
CLOSE_MARGIN = 0.02  # a grasp commands this much less than the object's width: the drive squeezes, then stalls on it
API_CODES = {  # xarm.x3.code.APIState, with the manufacturer's meanings
    -1: "not connected",
    -2: "not ready (motion not enabled or state not set)",
    -3: "API exception (bad argument)",
    -4: "command does not exist",
    -6: "Cartesian limit",
    -7: "joint limit",
    -8: "out of range",
    -9: "emergency stop",
    -10: "no such joint",
    1: "the controller has an uncleared error",
    2: "the controller has an uncleared warning",
    3: "reply timed out",
    4: "TCP length error",
    5: "TCP sequence error",
    6: "TCP protocol error",
    7: "reply does not match the command",
    8: "write failed",
    9: "state not ready",
    10: "result invalid",
    11: "other error",
    12: "parameter error",
}


def code_meaning(code: int) -> str:
    """A readable meaning of an SDK return code."""
    return API_CODES.get(int(code), "unknown SDK code")


def controller_error(code: int) -> str:
    """The controller's own title for an error code, from the SDK's tables when available."""
    try:
        from xarm.core.config.x_code import ControllerError

        return str(ControllerError(code).info["en"]["title"])
    except Exception:  # noqa: BLE001 - the table is informative only
        return f"controller error {code}"


def default_api(ip: str) -> Any:
    """The real SDK object (not yet connected); the SDK's prints and logs go to stderr, never stdout."""
    import contextlib
    import sys

    with contextlib.redirect_stdout(sys.stderr):
        from xarm.core.utils.log import logger
        from xarm.wrapper import XArmAPI

        for handler in getattr(logger, "handlers", []):
            if hasattr(handler, "setStream"):
                handler.setStream(sys.stderr)
        return XArmAPI(ip, is_radian=True, do_not_open=True)


class XArmBackend(Backend):
    """Stream verified trajectories to a UF850 (servo mode 1, 100 Hz)."""

    name = "xarm"

    def __init__(
        self,
        ip: str,
        api_factory: Callable[[str], Any] = default_api,
        connect_timeout_s: float = 5.0,
        rate_hz: float = STREAM_HZ,
        clock: Callable[[], float] = time.perf_counter,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        super().__init__()
        self.max_opening = default_spec().gripper.max_opening  # m: the finger gap at GRIPPER_OPEN_POS
        self.ip = ip
        self.api_factory = api_factory
        self.connect_timeout_s = connect_timeout_s
        self.rate_hz = rate_hz
        self.clock, self.sleep = clock, sleep
        self.api: Any = None

    # -- connection ---------------------------------------------------------------------------------
    def connect(self) -> None:
        """Connect, clear errors and warnings, enable motion, servo mode, ready state; FailureError if not.

        Connected already: nothing to do."""
        if self.api is not None:
            return
        holder: dict[str, Any] = {}

        def work() -> None:
            try:
                api = self.api_factory(self.ip)
                api.connect(port=self.ip)
                holder["api"] = api
            except Exception as exc:  # noqa: BLE001 - any SDK or socket error is a connection failure
                holder["error"] = f"{type(exc).__name__}: {exc}"

        t = threading.Thread(target=work, daemon=True)
        t.start()
        t.join(self.connect_timeout_s)
        api = holder.get("api")
        if t.is_alive() or api is None or not getattr(api, "connected", False):
            why = holder.get("error") or ("timed out" if t.is_alive() else "connection refused or no arm answered")
            raise fail(
                FailureCode.ExecutionFailed,
                f"cannot connect to the arm at {self.ip}: {why}",
                stage="xarm backend",
                robot_ip=self.ip,
            )
        self.api = api
        for step, call in (
            ("clean_error", lambda: api.clean_error()),
            ("clean_warn", lambda: api.clean_warn()),
            ("motion_enable", lambda: api.motion_enable(enable=True)),
            ("set_mode(1)", lambda: api.set_mode(1)),
            ("set_state(0)", lambda: api.set_state(0)),
        ):
            code = call()
            if code not in (0, None):
                raise fail(
                    FailureCode.ExecutionFailed,
                    f"arm set-up failed at {step}: SDK code {code} ({code_meaning(code)})",
                    stage="xarm backend",
                    sdk_code=int(code),
                    step=step,
                )

    def _require(self) -> Any:
        if self.api is None:
            self.connect()
        return self.api

    # -- Backend ------------------------------------------------------------------------------------
    def joint_state(self) -> np.ndarray:
        """Measured joints (rad)."""
        code, angles = self._require().get_servo_angle(is_radian=True)
        if code != 0:
            raise fail(
                FailureCode.ExecutionFailed,
                f"reading the joints failed: SDK code {code} ({code_meaning(code)})",
                stage="xarm backend",
                sdk_code=int(code),
            )
        return np.asarray(angles[:6], dtype=float)

    def run(
        self,
        vt: object,
        scene: PlanningScene,
        progress: Callable[[float, float], None] | None = None,
        cancel: CancelToken | None = None,
    ) -> ExecutionResult:
        """Connect if needed, admit (verified, current revision, start matches), then stream."""
        try:
            self._require()
        except FailureError as exc:
            return ExecutionResult(False, 0.0, np.full(6, np.nan), exc.failure)
        return super().run(vt, scene, progress, cancel)

    def set_gripper(self, width: float) -> None:
        """Drive the gripper to a finger gap (m)."""
        api = self._require()
        code = api.set_gripper_position(self._to_sdk(float(np.clip(width, 0.0, self.max_opening))), wait=True)
        if code != 0:
            raise fail(
                FailureCode.ExecutionFailed,
                f"gripper command failed: SDK code {code} ({code_meaning(code)})",
                stage="xarm backend",
                sdk_code=int(code),
            )

    def gripper_gap(self) -> float | None:
        """The measured finger gap (m) from the SDK's gripper position, or None if it cannot be read."""
        read = getattr(self.api, "get_gripper_position", None)
        if read is None:
            return None
        try:
            code, pos = read()
        except Exception:  # noqa: BLE001 - an unreadable gripper is reported as unknown, never as held
            return None
        if code != 0 or pos is None:
            return None
        return float(pos) / GRIPPER_OPEN_POS * self.max_opening

    def _to_sdk(self, gap: float) -> float:
        """A finger gap (m) in the SDK's gripper units (0 closed, GRIPPER_OPEN_POS at max_opening)."""
        return gap / self.max_opening * GRIPPER_OPEN_POS

    def _grasp_check(self, ev: GripperEvent, t: float) -> GraspCheck:
        """After closing: the fingers stalled on the object, well before the squeeze they were commanded to."""
        gap = self.gripper_gap()
        held = gap is None or (max(CLOSED_GAP, ev.width - CLOSE_MARGIN / 2) < gap < ev.width + 0.01)
        sdk_position = None if gap is None else round(self._to_sdk(gap), 1)
        evidence = {"sdk_gripper_position": sdk_position}
        if gap is None:
            evidence["note"] = "gripper position unreadable: held assumed from the command"
        return GraspCheck(ev.object_id or "", held, gap, ev.width, t, evidence)

    def execute(
        self,
        vt: VerifiedTrajectory,
        scene: PlanningScene,
        progress: Callable[[float, float], None] | None,
        cancel: CancelToken,
    ) -> ExecutionResult:
        """Stream every sample at the fixed rate; apply gripper and pour events at segment ends.

        The gripper call blocks until the fingers arrive while the arm holds still; the schedule is
        then rebased so the next sample goes out one period later, never in a burst to catch up.
        """
        api = self.api
        traj = vt.trajectory
        period = 1.0 / self.rate_hz
        ends = {seg.i1: seg for seg in traj.segments if seg.event is not None}
        fb = Feedback(measured_by="xArm SDK (gripper position, joint state)")
        t0 = self.clock()
        for k in range(len(traj.t)):
            if cancel.cancelled:
                self._halt()
                return self._failed(k, traj, FailureCode.Cancelled, "stopped on request")
            if not getattr(api, "connected", False):
                self._halt()
                return self._failed(k, traj, FailureCode.ExecutionFailed, "lost the connection to the arm", sdk_code=-1)
            code = api.set_servo_angle_j(traj.q[k].tolist(), is_radian=True)
            if code != 0:
                self._halt()
                return self._failed(
                    k,
                    traj,
                    FailureCode.ExecutionFailed,
                    f"SDK code {code} ({code_meaning(code)}) while streaming",
                    sdk_code=int(code),
                )
            err = int(getattr(api, "error_code", 0) or 0)
            if err:
                self._halt()
                return self._failed(
                    k,
                    traj,
                    FailureCode.ExecutionFailed,
                    f"controller error {err} ({controller_error(err)})",
                    controller_error=err,
                )
            seg = ends.get(k)
            if seg is not None:
                if isinstance(seg.event, GripperEvent):
                    ev = seg.event
                    grasp = ev.action == "close" and ev.object_id is not None
                    try:
                        self.set_gripper(max(0.0, ev.width - CLOSE_MARGIN) if grasp else ev.width)
                    except FailureError as exc:
                        self._halt()
                        return ExecutionResult(False, float(traj.t[k]), traj.q[k].copy(), exc.failure)
                    t0 = self.clock() - k * period
                    missed = False
                    if ev.action == "close" and ev.object_id is not None:
                        check = self._grasp_check(ev, float(traj.t[k]))
                        fb.grasps.append(check)
                        missed = not check.held
                    elif ev.action == "open" and scene.held is not None:
                        fb.releases.append(ReleaseCheck(scene.held.object_id, None, None, True, float(traj.t[k])))
                    if missed:
                        scene.set_gripper(fb.grasps[-1].finger_gap_m or 0.0)  # the scene must not say it is held
                    else:
                        seg.event.apply(scene)
                else:
                    seg.event.apply(scene)
            if progress is not None and k % 100 == 0:
                progress(float(traj.t[k]), traj.duration)
            delay = t0 + (k + 1) * period - self.clock()
            if delay > 0:
                self.sleep(delay)
        gap = self.gripper_gap()
        if scene.held is not None and gap is not None and gap <= CLOSED_GAP:
            oid = scene.held.object_id
            fb.drops.append(DropEvent(oid, traj.duration, "end of motion", {"finger_gap_m": round(gap, 4)}))
            scene.detach(scene.held.picked_from or scene.objects[oid].pose, opening=gap)
        fb.held_object = scene.held.object_id if scene.held is not None else None
        fb.finger_gap_m = gap
        return ExecutionResult(True, traj.duration, traj.q[-1].copy(), feedback=fb)

    def stop(self) -> None:
        """Stop at once (state 4 is the SDK's stop)."""
        super().stop()
        if self.api is not None:
            self._halt()

    def _halt(self) -> None:
        try:
            self.api.set_state(4)
        except Exception:  # noqa: BLE001, S110 - the arm may already be gone; the stop was requested
            pass

    def _failed(self, k: int, traj: Any, code: FailureCode, message: str, **evidence: Any) -> ExecutionResult:
        return ExecutionResult(
            False,
            float(traj.t[k]),
            traj.q[k].copy(),
            Failure(
                code=code, stage="xarm backend", message=message, evidence={"t": round(float(traj.t[k]), 3), **evidence}
            ),
        )
