"""The verifier: checks a whole timed trajectory against the scene it was planned on.

It rejects joint-limit, velocity and acceleration violations, discontinuities, any collision
(world, self, held object) anywhere along the motion (certified by distance bounds between
samples, with python-fcl re-measuring the closest poses), near-singular configurations and a held
container tilted beyond a small bound outside pour stages. A passing trajectory comes back as a
`VerifiedTrajectory`, signed with this process's key and bound to the scene revision; nothing else
can construct one.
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

from bt_pour.failures import Failure, FailureCode, FailureError
from bt_pour.materials import TRANSPORT_TILT_MAX, transport_tilt_bound
from bt_pour.motion.path import PourEvent
from bt_pour.motion.timing import TimingLimits
from bt_pour.motion.trajectory import Trajectory
from bt_pour.robot.model import RobotModel
from bt_pour.scene.collision import Certificate, CollisionWorld
from bt_pour.scene.planning_scene import PlanningScene, SceneRevision
from bt_pour.verify.crosscheck import Disagreement, FclCrossCheck

_KEY = secrets.token_bytes(32)
_TOKEN = object()


@dataclass(frozen=True)
class VerifierSettings:
    """How densely and how strictly to check."""

    cross_check_poses: int = 4  # poses of least clearance per segment that python-fcl re-measures
    cross_check_pairs: int = 6  # the closest pairs at each of those poses
    velocity_tolerance: float = 1.05
    acceleration_tolerance: float = 1.10
    min_manipulability: float = 1e-3
    tilt_bound: float = TRANSPORT_TILT_MAX
    position_tolerance: float = 1e-6
    clearance: bool = False  # also compute the clearance profile (slower; for reports)
    # The pour skill's manifest bounds (the runtime passes them from the registry; None: not checked).
    pour_tilt_max: float | None = None  # rad, the held container's tilt in a pour
    pour_rate_max: float | None = None  # rad/s, how fast it tilts
    pour_hold_max: float | None = None  # s, one hold at a tilt


@dataclass
class VerificationReport:
    """What the verifier checked and found."""

    ok: bool
    failures: list[Failure] = field(default_factory=list)
    samples: int = 0
    collision_checks: int = 0
    cross_checked_poses: int = 0
    min_manipulability: float = math.inf
    max_tilt_outside_pour_deg: float = 0.0
    clearance_t: list[float] = field(default_factory=list)
    clearance_m: list[float] = field(default_factory=list)
    clearance_min_at: dict[str, Any] | None = None  # where the profile's minimum is: t, stage, the pair's bodies

    def as_dict(self) -> dict[str, Any]:
        """Plain-data form."""
        return {
            "ok": self.ok,
            "samples": self.samples,
            "collision_checks": self.collision_checks,
            "cross_checked_poses": self.cross_checked_poses,
            "min_manipulability": round(self.min_manipulability, 5) if math.isfinite(self.min_manipulability) else None,
            "max_tilt_outside_pour_deg": round(self.max_tilt_outside_pour_deg, 3),
            "min_clearance_m": round(min(self.clearance_m), 4) if self.clearance_m else None,
            **({"min_clearance_at": self.clearance_min_at} if self.clearance_min_at else {}),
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


def _at(q: np.ndarray, u: float) -> np.ndarray:
    """The configuration at path position u (row index + fraction) of the polyline through q's rows."""
    k = min(int(u), len(q) - 1)
    return q[k] + (u - k) * (q[min(k + 1, len(q) - 1)] - q[k])


class Verifier:
    """Dense replay of timed trajectories for one robot."""

    def __init__(self, robot: RobotModel, limits: TimingLimits, settings: VerifierSettings | None = None) -> None:
        self.robot = robot
        self.limits = limits
        self.settings = settings or VerifierSettings()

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
        """Collisions (certified), singularity and tilt over the whole motion, segment by segment.

        The motion between samples is the straight joint-space step the backends stream, so each
        segment's samples form a polyline the compiled checker proves collision-free (distance
        bounds, not sampling). Kinematics for tilt and manipulability is batched per segment.
        python-fcl then re-measures the poses of least clearance (see `crosscheck`).
        """
        s = self.settings
        live = scene.copy()
        segments = traj.segments or []
        collided = singular = tilted = disagreed = False
        worlds: dict[Any, tuple[CollisionWorld, FclCrossCheck]] = {}
        previous_key: Any = None  # the world the segment before was checked in
        pour_found: set[str] = set()  # pour bounds already reported (each once)
        poured_out: set[str] = set()  # sources a pour's event in this trajectory has emptied
        tcp = self.robot.model.frames[self.robot.tcp_frame]
        tcp_joint, tcp_local = tcp.parentJoint, np.ascontiguousarray(tcp.placement.homogeneous)
        for seg in segments:
            # The scene changes only at grasp/release events: one collision world per revision.
            key = live.revision
            if key not in worlds:
                w = CollisionWorld(self.robot, live)
                worlds[key] = (w, FclCrossCheck(w))
            world, twin = worlds[key]
            q = np.ascontiguousarray(traj.q[seg.i0 : seg.i1 + 1])
            t = traj.t[seg.i0 : seg.i1 + 1]
            checker = world.checker
            container = live.held is not None and live.objects[live.held.object_id].spec.is_container
            # A filled container may tilt only to its spill angle minus a margin (and never past the cap).
            held = live.objects[live.held.object_id].spec if container else None
            bound = (
                transport_tilt_bound(held.material, held.fill, held.footprint_radius, held.proxy_height, s.tilt_bound)
                if held is not None
                else 0.0
            )
            if container:
                poses = checker.frame_poses(q, tcp_joint, tcp_local)
                r_obj = live.held.tcp_to_object.rotation
                cos_tilt = np.clip(poses[:, 2, :3] @ r_obj[:, 2], -1.0, 1.0)
            if container and seg.tilt_allowed:
                emptied = live.held.object_id in poured_out and held.is_empty
                self._check_pour(seg, t, traj.dt, np.arccos(cos_tilt), rep, pour_found, emptied)
            elif container:
                tilt = np.degrees(np.arccos(cos_tilt))
                k = int(np.argmax(tilt))
                rep.max_tilt_outside_pour_deg = max(rep.max_tilt_outside_pour_deg, float(tilt[k]))
                if tilt[k] > math.degrees(bound) and not tilted:
                    tilted = True
                    first = int(np.argmax(tilt > math.degrees(bound)))
                    self._add(
                        rep,
                        "held container tilted outside a pour stage",
                        seg.stage,
                        tilt_deg=round(float(tilt[first]), 2),
                        bound_deg=round(math.degrees(bound), 2),
                        t=round(float(t[first]), 3),
                    )
            # Singularities matter where the motion is defined in task space (Cartesian moves,
            # tilts) and at stage boundaries; a joint-space move may pass through one.
            rows = np.arange(len(q)) if seg.kind in ("cartesian", "pour") else np.array([0, len(q) - 1])
            mu = checker.manipulability(np.ascontiguousarray(q[rows]), tcp_joint, tcp_local)
            k = int(np.argmin(mu))
            rep.min_manipulability = min(rep.min_manipulability, float(mu[k]))
            if mu[k] < s.min_manipulability and not singular:
                singular = True
                first = int(np.argmax(mu < s.min_manipulability))
                self._add(
                    rep,
                    "near-singular configuration",
                    seg.stage,
                    manipulability=round(float(mu[first]), 5),
                    bound=s.min_manipulability,
                    t=round(float(t[rows[first]]), 3),
                )
            cert = world.certify(q)
            rep.collision_checks += cert.evaluations
            if not cert.ok and not collided:
                collided = True
                u, kind = cert.u, cert.kind
                if kind == 2:
                    # The proof stalled approaching a contact: find the contact just beyond it.
                    for du in np.geomspace(1e-6, 1.0, 40):
                        if cert.u + du <= len(q) - 1 and world.in_collision(_at(q, cert.u + du)):
                            u, kind = cert.u + du, 1
                            break
                k = min(int(u), len(q) - 1)
                qc = _at(q, u)
                tc = float(np.interp(u, np.arange(len(t)), t))
                contacts = world.contacts(qc) or [world.pair_bodies(cert.pair)]
                self._add(
                    rep,
                    "collision" if kind == 1 else "collision not excluded: clearance too small to certify",
                    seg.stage,
                    contacts=[x.as_dict() for x in contacts],
                    # The sample that ends the failing step (as the sampled replay reported it).
                    t=round(float(t[min(int(math.ceil(u)), len(t) - 1)]), 3),
                    t_exact=round(tc, 4),
                    q=[round(float(v), 5) for v in qc],
                )
            elif cert.ok and not disagreed and (key != previous_key or float(np.ptp(q, axis=0).max()) > 1e-9):
                # A segment that does not move (a hold, a gripper event) repeats the pose the segment
                # before it ended on, which was cross-checked there if that was in the same world (a
                # grasp or release between them makes a new world: the pose is checked again in it).
                found = self._cross_check(q, cert, world, twin)
                rep.cross_checked_poses += found[1]
                if found[0]:
                    disagreed = True
                    d = found[0][0]
                    self._add(
                        rep,
                        "independent narrow phase (python-fcl) disagrees with the certificate",
                        seg.stage,
                        pair=world.pair_bodies(d.pair).as_dict(),
                        q=d.q,
                        fcl_distance_m=d.fcl_distance,
                        certified_bound_m=d.certified_bound,
                        disagreements=len(found[0]),
                    )
            if s.clearance:
                d = [float(v) for v in checker.clearance_many(q)]
                k = int(np.argmin(d)) if d else 0
                if d and (not rep.clearance_m or d[k] < min(rep.clearance_m)):
                    near, _ = checker.closest_pairs(np.ascontiguousarray(q[k]), 1)
                    pair = world.pair_bodies(int(near[0])).as_dict() if len(near) else {}
                    rep.clearance_min_at = {"t": round(float(t[k]), 3), "stage": seg.stage, **pair}
                rep.clearance_t.extend(float(v) for v in t)
                rep.clearance_m.extend(d)
            previous_key = key
            if seg.event is not None:
                seg.event.apply(live)
                if isinstance(seg.event, PourEvent):
                    poured_out.add(seg.event.source)

    def _cross_check(
        self, q: np.ndarray, cert: Certificate, world: CollisionWorld, twin: FclCrossCheck
    ) -> tuple[list[Disagreement], int]:
        """python-fcl at the segment's poses of least certified clearance: the closest pairs there."""
        n = self.settings.cross_check_poses
        measured = np.flatnonzero(np.isfinite(cert.pair_min))
        us = cert.pair_min_u[measured[np.argsort(cert.pair_min[measured], kind="stable")]]
        # Distinct poses, least clearance first (pairs measured at one pose share its u exactly).
        _, first = np.unique(us, return_index=True)
        chosen = [float(u) for u in us[np.sort(first)[:n]]]
        out: list[Disagreement] = []
        for u in chosen:
            qu = _at(q, u)
            near, nearest = world.checker.closest_pairs(np.ascontiguousarray(qu), self.settings.cross_check_pairs)
            out.extend(twin.disagreements(qu, [int(p) for p in near], nearest))
        return out, len(chosen)

    def sampled_collisions(self, traj: Trajectory, scene: PlanningScene, step: float) -> list[tuple[float, list]]:
        """Sampling cross-check (for tests): coal at interpolated configurations at most `step` rad apart."""
        live = scene.copy()
        out = []
        for seg in traj.segments:
            world = CollisionWorld(self.robot, live)
            q = traj.q[seg.i0 : seg.i1 + 1]
            for k in range(len(q) - 1):
                n = max(1, int(math.ceil(float(np.max(np.abs(q[k + 1] - q[k]))) / step)))
                for i in range(n + 1):
                    qi = q[k] + (q[k + 1] - q[k]) * (i / n)
                    if world.in_collision_coal(qi):
                        out.append((float(traj.t[seg.i0 + k]), world.contacts(qi)))
                        break
            if seg.event is not None:
                seg.event.apply(live)
        return out

    def _check_pour(
        self,
        seg: Any,
        t: np.ndarray,
        dt: float,
        tilt: np.ndarray,
        rep: VerificationReport,
        found: set[str],
        emptied: bool = False,
    ) -> None:
        """A pour segment's container tilt (rad per sample), tilt rate and hold, against the pour manifest's bounds.

        The tilt-rate bound is the material's (how fast its surface may be turned): it holds while the container
        holds material. Once a pour's event in this trajectory has emptied the source (`emptied`: the scene books
        its fill moved), its way back upright is bounded by the joint limits alone, like any other held object's.
        """
        s = self.settings
        checks = []  # (what, measured, bound, slack, evidence key, sample)
        k = int(np.argmax(tilt))
        checks.append(("pour tilt", tilt[k], s.pour_tilt_max, math.radians(0.5), "tilt_deg", k))
        if len(t) > 1 and not emptied:
            rate = np.abs(np.diff(tilt)) / np.diff(t)
            k = int(np.argmax(rate))
            slack = (s.velocity_tolerance - 1.0) * (s.pour_rate_max or 0.0)
            checks.append(("pour tilt rate", rate[k], s.pour_rate_max, slack, "rate_deg_s", k))
        if seg.kind == "hold":
            checks.append(("pour hold", t[-1] - t[0], s.pour_hold_max, dt, "hold_s", 0))
        for what, value, bound, slack, key, i in checks:
            if bound is None or value <= bound + slack or what in found:
                continue
            found.add(what)
            scale = 1.0 if key == "hold_s" else math.degrees(1.0)
            self._add(
                rep,
                f"{what} beyond the pour skill's bound",
                seg.stage,
                **{key: round(float(value) * scale, 3), "bound": round(float(bound) * scale, 3)},
                t=round(float(t[i]), 3),
            )

    @staticmethod
    def _add(rep: VerificationReport, message: str, stage: str, **evidence: Any) -> None:
        rep.failures.append(
            Failure(code=FailureCode.VerificationFailed, stage=f"verify: {stage}", message=message, evidence=evidence)
        )

    def _fail(self, rep: VerificationReport, message: str, stage: str) -> VerificationReport:
        self._add(rep, message, stage)
        rep.ok = False
        return rep
