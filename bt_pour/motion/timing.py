"""Jerk-limited time parametrisation with ruckig, through waypoints without stopping.

Consecutive moving pieces (connections, Cartesian moves) form one run, timed as one path: a C2
cubic spline q(s) through all their waypoints (joint-space arc length s), its velocity limit
curve (every joint's velocity, the centripetal share of its acceleration, the TCP-speed and tilt
caps of the pieces that have them), and a jerk-limited s(t) made of one-dimensional ruckig
profiles between sections whose pass-through speeds a backward/forward pass makes reachable.
The arm rests only where a stage says so: at gripper events, holds, and around each tilt of the
pour (each tilt is its own rest-to-rest run, as the pour stage defines it). The result is checked
against every joint's velocity and acceleration limit; a run that fails is timed the old way
(vertex to vertex, or one constant-limit profile), which always satisfies them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from ruckig import InputParameter, Result, Ruckig, Synchronization
from ruckig import Trajectory as RuckigTrajectory
from scipy.interpolate import CubicSpline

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


class RunTimingError(RuntimeError):
    """A run could not be timed through its waypoints within the limits."""


def _run_path(pieces: list[PathPiece]) -> tuple[np.ndarray, np.ndarray, list[float], list[np.ndarray]]:
    """(s, q) knots of a run's spline, each piece's end arc length, and each rate cap's profile on the knots."""
    qs, prof_rows, ends = [], [], []
    caps = sorted({(name, rate) for p in pieces for _, rate, name in p.rate_limits})
    level = np.zeros(len(caps))
    for piece in pieces:
        w = piece.waypoints if piece.dense else interpolate_polyline(piece.waypoints, np.radians(1.0))
        profiles = []
        for c, (name, rate) in enumerate(caps):
            prof = next((pr for pr, r, nm in piece.rate_limits if (nm, r) == (name, rate)), None)
            # A cap only binds on its own pieces: elsewhere its coordinate stays flat.
            prof = np.full(len(w), level[c]) if prof is None else level[c] + (prof[: len(w)] - prof[0])
            profiles.append(prof)
            level[c] = prof[-1]
        rows = np.column_stack(profiles) if caps else np.zeros((len(w), 0))
        start = 1 if qs else 0
        qs.extend(w[start:])
        prof_rows.extend(rows[start:])
        ends.append(len(qs) - 1)
    q = np.array(qs)
    prof = np.array(prof_rows).reshape(len(q), len(caps))
    step = np.linalg.norm(np.diff(q, axis=0), axis=1)
    keep = np.concatenate([[True], step > 1e-9])
    idx = np.cumsum(keep) - 1
    q, prof = q[keep], prof[keep]
    s = np.concatenate([[0.0], np.cumsum(step[keep[1:]])])
    piece_ends = [float(s[idx[e]]) for e in ends]
    return s, q, piece_ends, [prof[:, c] for c in range(len(caps))] + [np.array([r for _, r in caps])]


def interpolate_polyline(path: np.ndarray, resolution: float) -> np.ndarray:
    """Points along a polyline at most `resolution` apart (max-norm), vertices kept."""
    out = [path[0]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        n = max(1, int(np.ceil(float(np.max(np.abs(b - a))) / resolution)))
        out.extend(a + (b - a) * (k / n) for k in range(1, n + 1))
    return np.array(out)


def _stop_distance(v0: float, v1: float, a: float, j: float) -> float:
    """Length of the jerk-limited speed change v0 -> v1 (zero acceleration at both ends).

    The S-curve is point-symmetric about its middle, so its mean speed is (v0 + v1) / 2.
    """
    dv = abs(v0 - v1)
    t = dv / a + a / j if dv >= a * a / j else 2 * np.sqrt(dv / j)
    return 0.5 * (v0 + v1) * t


def time_run(pieces: list[PathPiece], lim: TimingLimits, scale: float = 1.0) -> tuple[np.ndarray, ...]:
    """Samples (after the first) of one run timed through its waypoints, and each piece's last sample index."""
    s_knots, q_knots, piece_ends, caps = _run_path(pieces)
    rates = caps.pop()
    length = float(s_knots[-1])
    if length < 1e-9:
        raise RunTimingError("run does not move")
    spline = CubicSpline(s_knots, q_knots, bc_type="natural" if len(s_knots) > 2 else "not-a-knot")
    grid = np.linspace(0.0, length, max(64, min(4000, 3 * len(s_knots))))
    d1, d2 = spline(grid, 1), spline(grid, 2)
    d1max = np.maximum(np.max(np.abs(d1), axis=0), 1e-9)
    # Velocity limit curve: joint velocities, the centripetal half of each joint's acceleration, the caps.
    with np.errstate(divide="ignore"):
        vlc = np.min(lim.velocity / np.maximum(np.abs(d1), 1e-12), axis=1)
        vlc = np.minimum(vlc, np.min(np.sqrt(0.3 * lim.acceleration / np.maximum(np.abs(d2), 1e-12)), axis=1))
        for prof, rate in zip(caps, rates, strict=True):
            dp = np.abs(np.gradient(np.interp(grid, s_knots, prof), grid))
            vlc = np.minimum(vlc, rate / np.maximum(dp, 1e-12))
    vlc *= scale
    a = float(np.min(0.7 * lim.acceleration / d1max)) * scale
    j = float(np.min(0.5 * lim.jerk / d1max)) * scale
    # Sections of nearly constant limit, each crossed by one ruckig profile.
    edges, lo_v = [0], vlc[0]
    for i in range(1, len(grid)):
        lo_v = min(lo_v, vlc[i])
        if vlc[i] > 1.4 * lo_v or vlc[i] < lo_v / 1.4 or grid[i] - grid[edges[-1]] > 0.6:
            if grid[i] - grid[edges[-1]] > 0.01:
                edges.append(i)
                lo_v = vlc[i]
    if edges[-1] != len(grid) - 1:
        edges.append(len(grid) - 1)
    edges = np.array(edges)
    count = len(edges) - 1
    vmax = np.array([float(np.min(vlc[edges[i] : edges[i + 1] + 1])) for i in range(count)])
    sb = grid[edges]
    vb = np.zeros(count + 1)
    vb[1:-1] = np.minimum(vmax[:-1], vmax[1:])
    for _ in range(3):  # make every pass-through speed reachable from its neighbours
        for i in range(1, count + 1):
            while vb[i] > vb[i - 1] and _stop_distance(vb[i - 1], vb[i], a, j) > sb[i] - sb[i - 1]:
                vb[i] = max(vb[i - 1], 0.95 * vb[i] - 1e-6)
        for i in range(count - 1, -1, -1):
            while vb[i] > vb[i + 1] and _stop_distance(vb[i], vb[i + 1], a, j) > sb[i + 1] - sb[i]:
                vb[i] = max(vb[i + 1], 0.95 * vb[i] - 1e-6)
    profiles, t0 = [], [0.0]
    for i in range(count):
        inp = InputParameter(1)
        inp.current_position, inp.current_velocity, inp.current_acceleration = [sb[i]], [vb[i]], [0.0]
        inp.target_position, inp.target_velocity, inp.target_acceleration = [sb[i + 1]], [vb[i + 1]], [0.0]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = [max(vmax[i], vb[i], vb[i + 1])], [a], [j]
        traj = RuckigTrajectory(1)
        if Ruckig(1).calculate(inp, traj) not in (Result.Working, Result.Finished):
            raise RunTimingError("ruckig found no section profile")
        profiles.append(traj)
        t0.append(t0[-1] + traj.duration)
    steps = max(1, int(np.ceil(t0[-1] / lim.dt - 1e-9)))
    times = np.minimum(np.arange(1, steps + 1) * lim.dt, t0[-1])
    sec = np.clip(np.searchsorted(t0, times, side="right") - 1, 0, count - 1)
    sv = np.empty((steps, 3))
    for k, (tk, i) in enumerate(zip(times, sec, strict=True)):
        p, v, acc = profiles[i].at_time(min(tk - t0[i], profiles[i].duration))
        sv[k] = (p[0], v[0], acc[0])
    sv[-1] = (length, 0.0, 0.0)
    if np.any(np.diff(np.concatenate([[0.0], sv[:, 0]])) < -1e-9) or np.any(sv[:, 1] < -1e-6):
        raise RunTimingError("the path parameter runs backwards")
    s_, sd, sdd = np.clip(sv[:, 0], 0, length), sv[:, 1], sv[:, 2]
    q = spline(s_)
    qd = spline(s_, 1) * sd[:, None]
    qdd = spline(s_, 2) * (sd**2)[:, None] + spline(s_, 1) * sdd[:, None]
    q[-1] = q_knots[-1]
    if not (np.all(np.abs(qd) <= lim.velocity * 1.0001) and np.all(np.abs(qdd) <= lim.acceleration * 1.0001)):
        raise RunTimingError("limits exceeded")
    ends = [int(np.searchsorted(s_, e - 1e-9)) for e in piece_ends]
    ends[-1] = steps - 1
    return q, qd, qdd, np.array(ends)


def _time_piece(piece: PathPiece, lim: TimingLimits) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The conservative timing of one piece (rest to rest; polylines stop at every vertex)."""
    return time_dense(piece, lim) if piece.dense else time_polyline(piece.waypoints, lim)


def _joinable(piece: PathPiece) -> bool:
    """Whether a piece may be passed through without stopping: a moving smooth path or one straight segment.

    A polyline with corners (an RRT path whose blend could not be proven free) stops at each vertex.
    """
    return piece.kind in ("connect", "cartesian") and piece.length > 1e-9 and (piece.dense or len(piece.waypoints) == 2)


def _runs(pieces: list[PathPiece]) -> list[list[PathPiece]]:
    """Joinable pieces in a row are one run; holds, gripper events, each tilt and cornered polylines stand alone."""
    runs: list[list[PathPiece]] = []
    for piece in pieces:
        if _joinable(piece) and runs and _joinable(runs[-1][-1]):
            runs[-1].append(piece)
        else:
            runs.append([piece])
    return runs


def parametrize(
    pieces: list[PathPiece], joint_names: list[str], lim: TimingLimits, through_waypoints: bool = True
) -> Trajectory:
    """Time a whole plan: one segment per piece, continuous positions; rests only where stages need them."""
    n = len(joint_names)
    qs = [pieces[0].start[None, :]]
    qds = [np.zeros((1, n))]
    qdds = [np.zeros((1, n))]
    segments: list[TimedSegment] = []
    count = 1
    for run in _runs(pieces) if through_waypoints else [[p] for p in pieces]:
        first = run[0]
        if first.kind in ("hold", "gripper"):
            steps = max(1, int(np.ceil(first.hold_s / lim.dt - 1e-9)))
            timed = [(first, np.tile(first.end, (steps, 1)), np.zeros((steps, n)), np.zeros((steps, n)))]
        else:
            timed = None
            if through_waypoints and (_joinable(first) or first.kind == "pour"):
                for scale in (1.0, 0.85, 0.7, 0.5):
                    try:
                        p, v, acc, ends = time_run(run, lim, scale)
                    except RunTimingError:
                        continue
                    starts = np.concatenate([[0], ends[:-1] + 1])
                    timed = [
                        (piece, p[a : b + 1], v[a : b + 1], acc[a : b + 1])
                        for piece, a, b in zip(run, starts, ends, strict=True)
                    ]
                    break
            rest = [(piece, *_time_piece(piece, lim)) for piece in run]
            # Keep whichever is quicker: a run of short straight moves can be faster stopping.
            if timed is None or sum(len(x[1]) for x in rest) < sum(len(x[1]) for x in timed):
                timed = rest
        for piece, p, v, acc in timed:
            segments.append(
                TimedSegment(piece.stage, piece.kind, count - 1, count - 1 + len(p), piece.tilt_allowed, piece.event)
            )
            qs.append(p)
            qds.append(v)
            qdds.append(acc)
            count += len(p)
    q = np.vstack(qs)
    return Trajectory(joint_names, lim.dt, np.arange(len(q)) * lim.dt, q, np.vstack(qds), np.vstack(qdds), segments)
