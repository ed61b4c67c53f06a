"""The verifier: replays a whole timed trajectory densely against the scene it was planned on.

It rejects joint-limit, velocity and acceleration violations, discontinuities, any collision
(world, self, held object), near-singular configurations and a held container tilted beyond a
small bound outside pour stages. A passing trajectory comes back as a `VerifiedTrajectory`, signed
with this process's key and bound to the scene revision; nothing else can construct one.
"""

from __future__ import annotations

import hashlib
import hmac
import math
import secrets
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.failures import Failure, FailureCode, FailureError
from bt_pour.motion.pour import transport_tilt_bound
from bt_pour.motion.timing import TimingLimits
from bt_pour.motion.trajectory import Trajectory
from bt_pour.robot.model import RobotModel
from bt_pour.scene.collision import CollisionWorld
from bt_pour.scene.planning_scene import PlanningScene, SceneRevision

_KEY = secrets.token_bytes(32)
_TOKEN = object()


@dataclass(frozen=True)
class VerifierSettings:
    """How densely and how strictly to check."""

    max_joint_step: float = math.radians(1.0)
    max_tcp_step: float = 0.005
    velocity_tolerance: float = 1.05
    acceleration_tolerance: float = 1.10
    min_manipulability: float = 1e-3
    tilt_bound: float = math.radians(12.0)
    position_tolerance: float = 1e-6
    clearance: bool = False  # also compute the clearance profile (slower; for reports)


@dataclass
class VerificationReport:
    """What the verifier checked and found."""

    ok: bool
    failures: list[Failure] = field(default_factory=list)
    samples: int = 0
    collision_checks: int = 0
    min_manipulability: float = math.inf
    max_tilt_outside_pour_deg: float = 0.0
    clearance_t: list[float] = field(default_factory=list)
    clearance_m: list[float] = field(default_factory=list)

    def as_dict(self) -> dict[str, Any]:
        """Plain-data form."""
        return {
            "ok": self.ok,
            "samples": self.samples,
            "collision_checks": self.collision_checks,
            "min_manipulability": round(self.min_manipulability, 5) if math.isfinite(self.min_manipulability) else None,
            "max_tilt_outside_pour_deg": round(self.max_tilt_outside_pour_deg, 3),
            "min_clearance_m": round(min(self.clearance_m), 4) if self.clearance_m else None,
            "failures": [f.model_dump(mode="json") for f in self.failures],
        }


class VerifiedTrajectory:
    """A trajectory the verifier accepted, bound to one scene revision. Only `Verifier` can make one."""

    def __init__(
        self,
        token: object,
        trajectory: Trajectory,
        revision: SceneRevision,
        report: VerificationReport,
        scene: PlanningScene,
    ) -> None:
        if token is not _TOKEN:
            raise TypeError("only the Verifier can construct a VerifiedTrajectory")
        self.trajectory = trajectory
        self.revision = revision
        self.report = report
        self.start_scene = scene
        self.digest = trajectory.digest()
        self.signature = self._sign()

    def _sign(self) -> str:
        return hmac.new(_KEY, f"{self.digest}|{self.revision}".encode(), hashlib.sha256).hexdigest()

    def is_authentic(self) -> bool:
        """Whether the samples and revision are exactly those the verifier signed."""
        return hmac.compare_digest(self.signature, self._sign()) and self.digest == self.trajectory.digest()


class Verifier:
    """Dense replay of timed trajectories for one robot."""

    def __init__(self, robot: RobotModel, limits: TimingLimits, settings: VerifierSettings | None = None) -> None:
        self.robot = robot
        self.limits = limits
        self.settings = settings or VerifierSettings()
        self.data = robot.new_data()

    def verify(self, traj: Trajectory, scene: PlanningScene) -> VerifiedTrajectory:
        """Check everything; return a VerifiedTrajectory or raise FailureError(VerificationFailed)."""
        report = self.check(traj, scene)
        if not report.ok:
            first = min(report.failures, key=lambda f: f.evidence.get("t", 0.0))
            raise FailureError(
                first.model_copy(update={"evidence": {**first.evidence, "all_failures": len(report.failures)}})
            )
        return VerifiedTrajectory(_TOKEN, traj, scene.revision, report, scene.copy())

    # -- checks -----------------------------------------------------------------------------------
    def check(self, traj: Trajectory, scene: PlanningScene) -> VerificationReport:
        """All checks; the report lists every failure found (the earliest of each kind)."""
        rep = VerificationReport(ok=True, samples=len(traj.t))
        s = self.settings
        q, t = traj.q, traj.t
        names = self.robot.joint_names
        if q.ndim != 2 or q.shape[1] != self.robot.nq or len(t) != len(q) or len(q) < 1:
            return self._fail(rep, "trajectory shape does not match the robot", "verify")
        if not np.all(np.isfinite(q)) or not np.all(np.isfinite(t)):
            return self._fail(rep, "trajectory contains non-finite values", "verify")
        if len(t) > 1 and np.any(np.diff(t) <= 0):
            return self._fail(rep, "sample times are not increasing", "verify")

        def stage_at(k: int) -> str:
            for seg in traj.segments:
                if seg.i0 <= k <= seg.i1:
                    return seg.stage
            return "trajectory"

        # Joint limits.
        lo, hi = self.robot.lower, self.robot.upper
        over = np.maximum(lo - q, q - hi)
        bad = np.argwhere(over > s.position_tolerance)
        if len(bad):
            k, j = bad[0]
            bound = lo[j] if q[k, j] < lo[j] else hi[j]
            self._add(
                rep,
                "joint limit exceeded",
                stage_at(k),
                joint=names[j],
                value=round(float(q[k, j]), 5),
                bound=round(float(bound), 5),
                t=round(float(t[k]), 3),
            )

        # Velocity, discontinuities and acceleration from the samples themselves.
        if len(q) > 1:
            dt = np.diff(t)[:, None]
            vel = np.diff(q, axis=0) / dt
            vmax = self.limits.velocity * s.velocity_tolerance
            ratio = np.abs(vel) / vmax
            bad = np.argwhere(ratio > 1.0)
            if len(bad):
                k, j = bad[0]
                if ratio[k, j] > 3.0:
                    self._add(
                        rep,
                        "discontinuity: the position jumps between samples",
                        stage_at(k + 1),
                        joint=names[j],
                        jump_rad=round(float(q[k + 1, j] - q[k, j]), 5),
                        t=round(float(t[k + 1]), 3),
                    )
                else:
                    self._add(
                        rep,
                        "joint velocity limit exceeded",
                        stage_at(k),
                        joint=names[j],
                        value=round(float(vel[k, j]), 4),
                        bound=round(float(self.limits.velocity[j]), 4),
                        t=round(float(t[k]), 3),
                    )
            if len(q) > 2:
                acc = np.diff(vel, axis=0) / dt[1:]
                amax = self.limits.acceleration * s.acceleration_tolerance
                bad = np.argwhere(np.abs(acc) > amax)
                if len(bad) and not any("discontinuity" in f.message for f in rep.failures):
                    k, j = bad[0]
                    self._add(
                        rep,
                        "joint acceleration limit exceeded",
                        stage_at(k + 1),
                        joint=names[j],
                        value=round(float(acc[k, j]), 3),
                        bound=round(float(self.limits.acceleration[j]), 3),
                        t=round(float(t[k + 1]), 3),
                    )
        for a, b in zip(traj.segments[:-1], traj.segments[1:], strict=True):
            if b.i0 != a.i1:
                self._add(rep, "discontinuity: segments do not join", b.stage, t=round(float(t[b.i0]), 3))

        self._replay(traj, scene, rep, stage_at)
        rep.ok = not rep.failures
        return rep

    def _replay(
        self, traj: Trajectory, scene: PlanningScene, rep: VerificationReport, stage_at: Callable[[int], str]
    ) -> None:
        """Collisions, singularity and tilt at densely spaced configurations, segment by segment."""
        s = self.settings
        m, d, fid = self.robot.model, self.data, self.robot.tcp_frame
        live = scene.copy()
        segments = traj.segments or []
        collided = singular = tilted = False
        worlds: dict[Any, CollisionWorld] = {}
        for seg in segments:
            # The scene changes only at grasp/release events: one collision world per revision.
            key = live.revision
            world = worlds.get(key)
            if world is None:
                world = worlds[key] = CollisionWorld(self.robot, live)
            container = live.held is not None and live.objects[live.held.object_id].spec.is_container
            r_obj = live.held.tcp_to_object.rotation if live.held is not None else None
            # A filled container may tilt only to its spill angle minus a margin (and never past the cap).
            bound = transport_tilt_bound(live.objects[live.held.object_id].spec, s.tilt_bound) if container else 0.0
            prev_q, prev_p = None, None
            for k in range(seg.i0, seg.i1 + 1):
                q = traj.q[k]
                pin.forwardKinematics(m, d, q)
                tcp = pin.updateFramePlacement(m, d, fid).copy()
                if container and not seg.tilt_allowed:
                    tilt = math.degrees(math.acos(max(-1.0, min(1.0, (tcp.rotation @ r_obj)[2, 2]))))
                    rep.max_tilt_outside_pour_deg = max(rep.max_tilt_outside_pour_deg, tilt)
                    if tilt > math.degrees(bound) and not tilted:
                        tilted = True
                        self._add(
                            rep,
                            "held container tilted outside a pour stage",
                            seg.stage,
                            tilt_deg=round(tilt, 2),
                            bound_deg=round(math.degrees(bound), 2),
                            t=round(float(traj.t[k]), 3),
                        )
                if prev_q is not None:
                    jstep = float(np.max(np.abs(q - prev_q)))
                    pstep = float(np.linalg.norm(tcp.translation - prev_p))
                    if jstep < s.max_joint_step and pstep < s.max_tcp_step and k != seg.i1:
                        continue
                    n = max(1, int(math.ceil(max(jstep / s.max_joint_step, pstep / s.max_tcp_step))))
                    probes = [prev_q + (q - prev_q) * (i / n) for i in range(1, n + 1)]
                else:
                    probes = [q]
                for qp in probes:
                    rep.collision_checks += 1
                    if world.in_collision(qp) and not collided:
                        collided = True
                        c = world.contacts(qp)
                        self._add(
                            rep,
                            "collision",
                            seg.stage,
                            contacts=[x.as_dict() for x in c],
                            t=round(float(traj.t[k]), 3),
                            q=[round(float(v), 5) for v in qp],
                        )
                    # Singularities matter where the motion is defined in task space (Cartesian
                    # moves, tilts) and at stage boundaries; a joint-space move may pass through one.
                    task_space = seg.kind in ("cartesian", "pour") or k in (seg.i0, seg.i1)
                    mu = self.robot.manipulability(qp, d) if task_space else math.inf
                    rep.min_manipulability = min(rep.min_manipulability, mu)
                    if mu < s.min_manipulability and not singular:
                        singular = True
                        self._add(
                            rep,
                            "near-singular configuration",
                            seg.stage,
                            manipulability=round(mu, 5),
                            bound=s.min_manipulability,
                            t=round(float(traj.t[k]), 3),
                        )
                    if s.clearance:
                        dist, _ = world.clearance(qp)
                        rep.clearance_t.append(float(traj.t[k]))
                        rep.clearance_m.append(dist)
                prev_q, prev_p = q, tcp.translation
            if seg.event is not None:
                seg.event.apply(live)

    @staticmethod
    def _add(rep: VerificationReport, message: str, stage: str, **evidence: Any) -> None:
        rep.failures.append(
            Failure(code=FailureCode.VerificationFailed, stage=f"verify: {stage}", message=message, evidence=evidence)
        )

    def _fail(self, rep: VerificationReport, message: str, stage: str) -> VerificationReport:
        self._add(rep, message, stage)
        rep.ok = False
        return rep
