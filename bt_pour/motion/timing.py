"""Jerk-limited time parametrisation with ruckig.

Polylines from the connector are timed vertex to vertex with phase-synchronised ruckig profiles
(every joint starts and stops together, so the motion stays on the straight segment). Dense smooth
paths (Cartesian moves, upright transfers, tilts) are timed along their length: a cubic Hermite
curve q(s) through the waypoints and a one-dimensional ruckig profile s(t) whose limits keep every
joint's velocity and acceleration and every task-space rate (TCP speed, tilt rate) within bounds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from ruckig import InputParameter, Result, Ruckig, Synchronization
from ruckig import Trajectory as RuckigTrajectory

from bt_pour.motion.path import PathPiece
from bt_pour.motion.trajectory import TimedSegment, Trajectory


@dataclass(frozen=True)
class TimingLimits:
    """Joint limits used for timing: URDF velocity x scaling, and our acceleration and jerk bounds."""

    velocity: np.ndarray
    acceleration: np.ndarray
    jerk: np.ndarray
    dt: float = 0.01

    @classmethod
    def for_robot(
        cls,
        urdf_velocity: np.ndarray,
        velocity_scaling: float = 0.5,
        acceleration: float = 3.0,
        jerk: float = 30.0,
        dt: float = 0.01,
    ) -> TimingLimits:
        """Limits from the URDF velocities and a velocity-scaling factor in (0, 1]."""
        if not 0.0 < velocity_scaling <= 1.0:
            raise ValueError("velocity_scaling must be in (0, 1]")
        n = len(urdf_velocity)
        return cls(np.asarray(urdf_velocity, float) * velocity_scaling, np.full(n, acceleration), np.full(n, jerk), dt)


def _ruckig(
    start: np.ndarray, goal: np.ndarray, vmax: Sequence[float], amax: Sequence[float], jmax: Sequence[float]
) -> RuckigTrajectory:
    n = len(start)
    inp = InputParameter(n)
    inp.current_position = start.tolist()
    inp.current_velocity = [0.0] * n
    inp.current_acceleration = [0.0] * n
    inp.target_position = goal.tolist()
    inp.target_velocity = [0.0] * n
    inp.target_acceleration = [0.0] * n
    inp.max_velocity = list(map(float, vmax))
    inp.max_acceleration = list(map(float, amax))
    inp.max_jerk = list(map(float, jmax))
    inp.synchronization = Synchronization.Phase
    traj = RuckigTrajectory(n)
    result = Ruckig(n).calculate(inp, traj)
    if result not in (Result.Working, Result.Finished):
        inp.synchronization = Synchronization.Time
        result = Ruckig(n).calculate(inp, traj)
        if result not in (Result.Working, Result.Finished):
            raise RuntimeError(f"ruckig failed: {result}")
    return traj


def _sample(traj: RuckigTrajectory, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    steps = max(1, int(np.ceil(traj.duration / dt - 1e-9)))
    p, v, a = [], [], []
    for k in range(1, steps + 1):
        pk, vk, ak = traj.at_time(min(k * dt, traj.duration))
        p.append(pk)
        v.append(vk)
        a.append(ak)
    return np.array(p), np.array(v), np.array(a)


def time_polyline(wps: np.ndarray, lim: TimingLimits) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Samples (after the first waypoint) stopping at every vertex, straight between them."""
    ps, vs, accs = [], [], []
    for a, b in zip(wps[:-1], wps[1:], strict=True):
        if np.max(np.abs(b - a)) < 1e-9:
            continue
        p, v, acc = _sample(_ruckig(a, b, lim.velocity, lim.acceleration, lim.jerk), lim.dt)
        p[-1] = b
        ps.append(p)
        vs.append(v)
        accs.append(acc)
    if not ps:
        n = wps.shape[1]
        return np.array([wps[-1]]), np.zeros((1, n)), np.zeros((1, n))
    return np.vstack(ps), np.vstack(vs), np.vstack(accs)


class HermitePath:
    """C1 cubic Hermite curve through waypoints, parametrised by joint-space arc length."""

    def __init__(self, wps: np.ndarray) -> None:
        keep = [0]
        for i in range(1, len(wps)):
            if np.linalg.norm(wps[i] - wps[keep[-1]]) > 1e-9:
                keep.append(i)
        self.p = wps[keep]
        seg = np.linalg.norm(np.diff(self.p, axis=0), axis=1)
        self.s = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self.s[-1])
        self.m = (
            np.gradient(self.p, self.s, axis=0, edge_order=1)
            if len(self.p) > 2
            else np.tile((self.p[-1] - self.p[0]) / max(self.length, 1e-12), (len(self.p), 1))
        )

    def evaluate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q(s), dq/ds, d2q/ds2 at arc lengths s."""
        s = np.clip(s, 0.0, self.length)
        i = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.s) - 2)
        h = (self.s[i + 1] - self.s[i])[:, None]
        u = ((s - self.s[i])[:, None]) / h
        p0, p1, m0, m1 = self.p[i], self.p[i + 1], self.m[i] * h, self.m[i + 1] * h
        u2, u3 = u * u, u * u * u
        q = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1
        dq = ((6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1) / h
        ddq = ((12 * u - 6) * p0 + (6 * u - 4) * m0 + (-12 * u + 6) * p1 + (6 * u - 2) * m1) / (h * h)
        return q, dq, ddq


def time_dense(piece: PathPiece, lim: TimingLimits) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Samples (after the first waypoint) along a dense path with a 1-D jerk-limited profile."""
    path = HermitePath(piece.waypoints)
    n = piece.waypoints.shape[1]
    if path.length < 1e-9:
        return np.array([piece.end]), np.zeros((1, n)), np.zeros((1, n))
    probe = np.linspace(0.0, path.length, max(200, 4 * len(path.s)))
    _, d1, d2 = path.evaluate(probe)
    d1max = np.maximum(np.max(np.abs(d1), axis=0), 1e-9)
    d2max = np.max(np.abs(d2), axis=0)
    v = float(np.min(lim.velocity / d1max))
    a = float(np.min(lim.acceleration / d1max)) * 0.5
    j = float(np.min(lim.jerk / d1max)) * 0.3
    curv = d2max > 1e-9
    if np.any(curv):
        v = min(v, float(np.min(np.sqrt(0.5 * lim.acceleration[curv] / d2max[curv]))))
    for profile, max_rate, _name in piece.rate_limits:
        prof = np.interp(probe, _profile_s(piece, path), profile[: len(piece.waypoints)])
        dp = np.max(np.abs(np.gradient(prof, probe)))
        if dp > 1e-9:
            v = min(v, max_rate / dp)
    for _ in range(8):
        traj = _ruckig(np.array([0.0]), np.array([path.length]), [v], [a], [j])
        s, sd, sdd = (arr[:, 0] for arr in _sample(traj, lim.dt))
        q, d1s, d2s = path.evaluate(s)
        qd = d1s * sd[:, None]
        qdd = d2s * (sd**2)[:, None] + d1s * sdd[:, None]
        if np.all(np.abs(qd) <= lim.velocity * 1.0001) and np.all(np.abs(qdd) <= lim.acceleration * 1.0001):
            q[-1] = piece.end
            return q, qd, qdd
        v, a, j = v * 0.8, a * 0.7, j * 0.6
    raise RuntimeError(f"could not time {piece.stage} within the joint limits")


def _profile_s(piece: PathPiece, path: HermitePath) -> np.ndarray:
    """Arc length at each original waypoint (duplicates share a value)."""
    seg = np.linalg.norm(np.diff(piece.waypoints, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(seg)])


def parametrize(pieces: list[PathPiece], joint_names: list[str], lim: TimingLimits) -> Trajectory:
    """Time a whole plan: one segment per piece, continuous positions, rest between pieces."""
    n = len(joint_names)
    qs = [pieces[0].start[None, :]]
    qds = [np.zeros((1, n))]
    qdds = [np.zeros((1, n))]
    segments: list[TimedSegment] = []
    count = 1
    for piece in pieces:
        if piece.kind in ("hold", "gripper"):
            steps = max(1, int(np.ceil(piece.hold_s / lim.dt - 1e-9)))
            p = np.tile(piece.end, (steps, 1))
            v = np.zeros((steps, n))
            acc = np.zeros((steps, n))
        elif piece.dense:
            p, v, acc = time_dense(piece, lim)
        else:
            p, v, acc = time_polyline(piece.waypoints, lim)
        segments.append(
            TimedSegment(piece.stage, piece.kind, count - 1, count - 1 + len(p), piece.tilt_allowed, piece.event)
        )
        qs.append(p)
        qds.append(v)
        qdds.append(acc)
        count += len(p)
    q = np.vstack(qs)
    return Trajectory(joint_names, lim.dt, np.arange(len(q)) * lim.dt, q, np.vstack(qds), np.vstack(qdds), segments)
