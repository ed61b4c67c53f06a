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

import hashlib
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import numpy as np
from ruckig import InputParameter, Result, Ruckig, Synchronization
from ruckig import Trajectory as RuckigTrajectory

from bt_pour.motion.path import PathPiece
from bt_pour.motion.trajectory import TimedSegment, Trajectory

if TYPE_CHECKING:  # scipy and toppra (which imports matplotlib) load on the first timed run, not at start-up
    from scipy.interpolate import CubicSpline
    from toppra import constraint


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


@lru_cache(maxsize=1)
def _run_path_class() -> type:
    """toppra's geometric-path base class, subclassed on first use (importing toppra costs ~1 s)."""
    from toppra.interpolator import AbstractGeometricPath

    class RunPath(AbstractGeometricPath):
        """A run's geometric path for TOPP-RA: the joint spline q(s), plus the coordinate s itself.

        The extra coordinate carries the path-speed bound (its velocity is the path speed).
        """

        def __init__(self, spline: CubicSpline, length: float) -> None:
            self.spline, self.length = spline, length

        def __call__(self, path_positions: float | np.ndarray, order: int = 0) -> np.ndarray:
            """Joint values (or derivatives) and s (or its derivative) at arc lengths."""
            s = np.atleast_1d(np.asarray(path_positions, float))
            last = s if order == 0 else (np.ones_like(s) if order == 1 else np.zeros_like(s))
            out = np.hstack([self.spline(s, order), last[:, None]])
            return out if np.ndim(path_positions) else out[0]

        @property
        def dof(self) -> int:
            """Joints plus the path coordinate."""
            return self.spline.c.shape[-1] + 1

        @property
        def path_interval(self) -> np.ndarray:
            """[0, length]."""
            return np.array([0.0, self.length])

    return RunPath


def _geometric_path(spline: CubicSpline, length: float) -> Any:
    """A run's geometric path for TOPP-RA."""
    return _run_path_class()(spline, length)


def _speed_bound(
    spline: CubicSpline,
    grid: np.ndarray,
    lim: TimingLimits,
    caps: list[np.ndarray],
    rates: np.ndarray,
    s_knots: np.ndarray,
    scale: float,
    width: float,
) -> np.ndarray:
    """The largest path speed at each grid point, eroded so a window of `width` seconds stays under it.

    At each point: every joint's velocity, the speed at which the path's curvature alone uses
    0.9 x scale of a joint's acceleration, half the jerk (x scale) for the spline's third derivative,
    and each rate cap. The jerk smoothing averages speeds over `width` seconds, so near a slow point
    the bound rises no faster than 2 / width per unit of path.
    """
    from scipy.interpolate import PchipInterpolator

    d1, d2 = np.abs(spline(grid, 1)), np.abs(spline(grid, 2))
    vs = 1.0 if scale >= 1.0 else scale
    with np.errstate(divide="ignore"):
        bound = np.min(lim.velocity * vs / np.maximum(d1, 1e-12), axis=1)
        bound = np.minimum(bound, np.min(np.sqrt(0.9 * scale * lim.acceleration / np.maximum(d2, 1e-12)), axis=1))
        # The spline's third derivative is constant between knots: q''' sd^3 may use half of the jerk.
        mid = 0.5 * (grid[1:] + grid[:-1])
        d3 = np.abs(spline(mid, 3))
        d3 = np.maximum(np.vstack([d3[:1], d3]), np.vstack([d3, d3[-1:]]))
        bound = np.minimum(bound, np.min(np.cbrt(0.5 * scale * lim.jerk / np.maximum(d3, 1e-12)), axis=1))
        for prof, rate in zip(caps, rates, strict=True):
            dp = np.abs(PchipInterpolator(s_knots, prof)(grid, 1))
            bound = np.minimum(bound, rate * vs / np.maximum(dp, 1e-12))
    # A point d away from a slower one may go at most 2 d / width faster: within width/2 s of it
    # the arm cannot reach that point (a cone, in two vectorised passes).
    c = 2.0 / width
    fwd = c * grid + np.minimum.accumulate(bound - c * grid)
    bwd = -c * grid + np.minimum.accumulate((bound + c * grid)[::-1])[::-1]
    eroded = np.minimum(fwd, bwd)
    return eroded


@lru_cache(maxsize=16)
def _acceleration_constraint(limits: tuple[float, ...]) -> constraint.JointAccelerationConstraint:
    """toppra's joint acceleration constraint for these limits (and a free path coordinate), built once."""
    from toppra import constraint

    alim = np.append(np.asarray(limits), 1e9)
    return constraint.JointAccelerationConstraint(np.column_stack([-alim, alim]))


def _topp(path: Any, lim: TimingLimits, scale: float, grid: np.ndarray, bound: np.ndarray) -> np.ndarray:
    """TOPP-RA's time-optimal path speed at the grid points, rest to rest, under `bound` and 0.9 x scale of a."""
    from toppra import algorithm, constraint

    n = path.dof - 1
    # toppra asks for the bounds at each grid point by its value: answer from a table.
    table = np.empty((len(grid), n + 1, 2))
    table[:, :n, 0], table[:, :n, 1] = -1e9, 1e9
    table[:, n, 0], table[:, n, 1] = -bound, bound
    at = {float(g): i for i, g in enumerate(grid)}

    def vlim(s: float) -> np.ndarray:
        i = at.get(float(s))
        return table[i] if i is not None else table[int(np.clip(np.searchsorted(grid, s), 0, len(grid) - 1))]

    constraints = [
        constraint.JointVelocityConstraintVarying(vlim),
        _acceleration_constraint(tuple(float(a) for a in lim.acceleration * 0.9 * scale)),
    ]
    instance = algorithm.TOPPRA(constraints, path, gridpoints=grid, solver_wrapper="seidel")
    _, sd, _ = instance.compute_parameterization(0.0, 0.0)
    if sd is None or not np.all(np.isfinite(sd)):
        raise RunTimingError("TOPP-RA found no feasible parametrisation")
    return np.maximum(np.asarray(sd, float), 0.0)


def _box_filtered(grid: np.ndarray, sd: np.ndarray, width: float, h: float) -> tuple[np.ndarray, ...]:
    """s(t), sd(t), sdd(t) on a time grid of step h: the TOPP-RA profile averaged over a sliding window.

    TOPP-RA's acceleration is bang-bang; averaging s(t) over `width` seconds makes the acceleration
    a continuous ramp (its jumps of at most 2a become slopes of at most 2a / width, the jerk) and
    lengthens the motion by `width`. The averaged speed at t is the mean of speeds met within
    width/2 of t, so it stays under the limits except where the limit curve dips sharply (checked
    after, with a slower retry).
    """
    ds = np.diff(grid)
    mean = 0.5 * (sd[:-1] + sd[1:])
    if np.any(mean <= 1e-12):
        raise RunTimingError("the path speed is zero inside the run")
    dt = ds / mean
    t_knots = np.concatenate([[0.0], np.cumsum(dt)])
    total = float(t_knots[-1])
    tt = np.arange(0.0, total + h, h)
    i = np.clip(np.searchsorted(t_knots, tt, side="right") - 1, 0, len(ds) - 1)
    acc = (sd[1:] ** 2 - sd[:-1] ** 2) / (2 * ds)
    tau = np.clip(tt - t_knots[i], 0.0, dt[i])
    s = np.minimum(grid[i] + sd[i] * tau + 0.5 * acc[i] * tau * tau, grid[-1])
    s[-1] = grid[-1]
    m = max(2, int(round(width / h)))
    padded = np.concatenate([np.zeros(m), s, np.full(m, grid[-1])])
    c = np.concatenate([[0.0], np.cumsum(padded)])
    # Window of m samples ending at each index: the mean position over the last `width` seconds.
    sf = (c[m:] - c[:-m]) / m
    sf = sf[: len(s) + m]
    sf = np.clip(sf, 0.0, grid[-1])
    sdf = np.gradient(sf, h)
    sddf = np.gradient(sdf, h)
    return sf, sdf, sddf


def _jump_width(spline: CubicSpline, grid: np.ndarray, sd: np.ndarray, lim: TimingLimits) -> float:
    """The smoothing window (s) that ramps each of this TOPP-RA profile's acceleration jumps within JERK_SHARE of jerk.

    The path acceleration is constant on each grid interval, so each joint's acceleration jumps by
    q'(s) times its change at the grid points (from and to rest at the ends); the curvature term
    q''(s) sd^2 is continuous. Jumps closer together than the window add up: the samples are checked.
    """
    ds = np.diff(grid)
    sdd = np.concatenate([[0.0], (sd[1:] ** 2 - sd[:-1] ** 2) / (2 * ds), [0.0]])
    jump = np.abs(spline(grid, 1) * np.diff(sdd)[:, None])  # (grid point, joint)
    return float(np.max(jump / (JERK_SHARE * lim.jerk)))


KNOT_SPACING = 0.03  # rad of joint-space arc length between the spline's knots
JERK_SHARE = 0.8  # of each joint's jerk limit the smoothing window may use (the final samples are checked)


def _resampled(
    s: np.ndarray, q: np.ndarray, ends: list[float], caps: list[np.ndarray], spacing: float
) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """Knots every `spacing` along the run's polyline (each piece's end kept exactly).

    The stages sample their paths finely (5 mm, 1 deg); a cubic spline through every such point
    follows each small kink and the rounding of its numbers with large third derivatives, which
    the jerk limit turns into crawling. Through points `spacing` apart on the same polyline the
    spline is smooth and stays within a fraction of a milliradian of it on smooth stretches.
    """
    marks = [0.0, *ends]
    out = [np.array([0.0])]
    for a, b in zip(marks[:-1], marks[1:], strict=True):
        if b - a <= 1e-12:
            continue
        n = max(1, int(np.ceil((b - a) / spacing)))
        out.append(np.linspace(a, b, n + 1)[1:])
    sr = np.concatenate(out)
    qr = np.column_stack([np.interp(sr, s, q[:, j]) for j in range(q.shape[1])])
    qr[0], qr[-1] = q[0], q[-1]
    return sr, qr, [np.interp(sr, s, c) for c in caps]


REPAIR_ROUNDS = 6


def _sampled(
    spline: CubicSpline,
    grid: np.ndarray,
    sd: np.ndarray,
    width: float,
    lim: TimingLimits,
    caps: list[np.ndarray],
    rates: np.ndarray,
    s_knots: np.ndarray,
) -> tuple[np.ndarray, ...]:
    """Samples of the smoothed profile every dt, and the path positions where a limit is exceeded.

    Checked: every joint's velocity, acceleration and jerk (the change of acceleration between
    samples over dt), and each rate cap (the profile's change between samples over dt, 2 % slack
    for its interpolation).
    """
    h = lim.dt / 10
    sf, sdf, sddf = _box_filtered(grid, sd, width, h)
    steps = max(1, int(np.ceil((len(sf) - 1) * h / lim.dt - 1e-9)))
    idx = np.minimum(np.arange(1, steps + 1) * 10, len(sf) - 1)
    s_, sd_, sdd_ = sf[idx], sdf[idx], sddf[idx]
    length = float(grid[-1])
    s_[-1], sd_[-1], sdd_[-1] = length, 0.0, 0.0
    if np.any(np.diff(s_) < -1e-12):
        raise RunTimingError("the path parameter runs backwards")
    d1 = spline(s_, 1)
    q = spline(s_)
    qd = d1 * sd_[:, None]
    qdd = spline(s_, 2) * (sd_**2)[:, None] + d1 * sdd_[:, None]
    jerk = np.diff(np.vstack([np.zeros((1, q.shape[1])), qdd]), axis=0) / lim.dt
    over = (
        np.any(np.abs(qd) > lim.velocity * 1.0001, axis=1)
        | np.any(np.abs(qdd) > lim.acceleration * 1.0001, axis=1)
        | np.any(np.abs(jerk) > lim.jerk * 1.0001, axis=1)
    )
    for prof, rate in zip(caps, rates, strict=True):
        p = np.interp(np.concatenate([[0.0], s_]), s_knots, prof)
        over |= np.abs(np.diff(p)) / lim.dt > rate * 1.02
    return q, qd, qdd, s_, s_[over]


def time_run(pieces: list[PathPiece], lim: TimingLimits, scale: float = 1.0) -> tuple[np.ndarray, ...]:
    """Samples (after the first) of one run timed through its waypoints, and each piece's last sample index.

    The run's path is a C2 cubic spline q(s) through points of its waypoints' polyline every
    KNOT_SPACING (and every piece's end); TOPP-RA (toppra) finds the time-optimal speed along it
    under every joint's velocity and acceleration limit, each piece's rate caps (TCP speed, tilt
    rate, ...) and a bound for the spline's third derivative, then a sliding-window average of s(t)
    limits the jerk. Velocity, acceleration, jerk and caps are checked on the final samples.
    """
    s_knots, q_knots, piece_ends, caps = _run_path(pieces)
    rates = caps.pop()
    length = float(s_knots[-1])
    if length < 1e-9:
        raise RunTimingError("run does not move")
    s_knots, q_knots, caps = _resampled(s_knots, q_knots, piece_ends, caps, KNOT_SPACING)
    from scipy.interpolate import CubicSpline

    spline = CubicSpline(s_knots, q_knots, bc_type="natural" if len(s_knots) > 2 else "not-a-knot")
    # Grid: the knots (the spline's curvature is largest there; the samples are checked after).
    grid = s_knots
    if len(grid) < 41:
        grid = np.linspace(0.0, length, 41)
    # The window that turns the largest acceleration jump (2 a) into a ramp within the jerk limit
    # (JERK_SHARE of the jerk; the final samples are checked and repaired); wider on the slower retries.
    width = float(np.max(2 * 0.9 * scale * lim.acceleration / (JERK_SHARE * lim.jerk))) / scale**2
    bound = _speed_bound(spline, grid, lim, caps, rates, s_knots, scale, width)
    path = _geometric_path(spline, length)
    # TOPP-RA, smoothing, then every limit checked on the samples; where one is exceeded the speed
    # bound is lowered locally and the profile recomputed (a few rounds), so one tight spot does
    # not slow the whole run.
    try_narrow = True
    for _ in range(REPAIR_ROUNDS):
        sd = _topp(path, lim, scale, grid, bound)
        # The window this profile's own acceleration jumps need (a cruise at a cap jumps by a, not 2 a), if the
        # samples keep every limit with it; else (and for the rest of this run) the window for the largest jump.
        narrow = _jump_width(spline, grid, sd, lim) if try_narrow else width
        if narrow < width:
            q, qd, qdd, s_, bad = _sampled(spline, grid, sd, narrow, lim, caps, rates, s_knots)
            if not len(bad):
                break
            try_narrow = False
        q, qd, qdd, s_, bad = _sampled(spline, grid, sd, width, lim, caps, rates, s_knots)
        if not len(bad):
            break
        near = np.zeros(len(grid), dtype=bool)
        for sb in bad:
            near |= np.abs(grid - sb) <= 0.05
        bound = np.where(near, 0.7 * bound, bound)
    else:
        raise RunTimingError("limits exceeded after local repairs")
    q[-1] = q_knots[-1]
    steps = len(q)
    ends = [int(np.searchsorted(s_, e - 1e-9)) for e in piece_ends]
    ends[-1] = steps - 1
    return q, qd, qdd, np.array(ends)


RUN_MEMO_SIZE = 8  # timed runs remembered: a stage that times its own pieces (the pour's hold) is timed once
_timed_runs: OrderedDict[bytes, tuple[np.ndarray, ...] | None] = OrderedDict()
_timed_runs_lock = threading.Lock()


def _run_key(pieces: list[PathPiece], lim: TimingLimits, scale: float) -> bytes:
    """A digest of everything a run's timing depends on: the limits, the scale, each piece's path and rate caps."""
    h = hashlib.blake2b(digest_size=20)
    for arr in (lim.velocity, lim.acceleration, lim.jerk):
        h.update(np.ascontiguousarray(arr, float).tobytes())
    h.update(repr((float(lim.dt), float(scale))).encode())
    for piece in pieces:
        h.update(f"|{piece.kind}|{piece.dense}|{piece.waypoints.shape}".encode())
        h.update(np.ascontiguousarray(piece.waypoints, float).tobytes())
        for prof, rate, name in piece.rate_limits:
            h.update(f"|{name}|{float(rate)!r}|{len(prof)}".encode())
            h.update(np.ascontiguousarray(prof, float).tobytes())
    return h.digest()


def time_run_once(pieces: list[PathPiece], lim: TimingLimits, scale: float = 1.0) -> tuple[np.ndarray, ...]:
    """`time_run`, remembered for the last RUN_MEMO_SIZE runs (its result depends on nothing but the key's parts).

    The arrays come back read-only; a run that cannot be timed raises RunTimingError again.
    """
    key = _run_key(pieces, lim, scale)
    with _timed_runs_lock:
        hit = key in _timed_runs
        out = _timed_runs.get(key)
        if hit:
            _timed_runs.move_to_end(key)
    if not hit:
        try:
            out = time_run(pieces, lim, scale)
            for arr in out:
                arr.setflags(write=False)
        except RunTimingError:
            out = None
        with _timed_runs_lock:
            _timed_runs[key] = out
            while len(_timed_runs) > RUN_MEMO_SIZE:
                _timed_runs.popitem(last=False)
    if out is None:
        raise RunTimingError("run could not be timed at this scale")
    return out


def _time_piece(piece: PathPiece, lim: TimingLimits) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The conservative timing of one piece (rest to rest; polylines stop at every vertex)."""
    return time_dense(piece, lim) if piece.dense else time_polyline(piece.waypoints, lim)


def _family(piece: PathPiece) -> str | None:
    """Which pieces a piece may be passed through with, without stopping (None: it stands alone).

    Connections and Cartesian moves join each other; consecutive tilts of a pour join each other
    (a pour's rests are its hold pieces). A polyline with corners (an RRT path whose blend could not
    be proven free) stops at each vertex; holds and gripper events are rests.
    """
    if piece.length <= 1e-9:
        return None
    if piece.kind in ("connect", "cartesian") and (piece.dense or len(piece.waypoints) == 2):
        return "move"
    if piece.kind == "pour":
        return "pour"
    return None


def _runs(pieces: list[PathPiece]) -> list[list[PathPiece]]:
    """Consecutive pieces of one family are one run; everything else stands alone."""
    runs: list[list[PathPiece]] = []
    for piece in pieces:
        fam = _family(piece)
        if fam is not None and runs and _family(runs[-1][-1]) == fam:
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
            if through_waypoints and _family(first) is not None:
                for scale in (1.0, 0.8, 0.6, 0.4):
                    try:
                        p, v, acc, ends = time_run_once(run, lim, scale)
                    except RunTimingError:
                        continue
                    starts = np.concatenate([[0], ends[:-1] + 1])
                    timed = [
                        (piece, p[a : b + 1], v[a : b + 1], acc[a : b + 1])
                        for piece, a, b in zip(run, starts, ends, strict=True)
                    ]
                    break
            if timed is None:
                # Rest to rest: stopping at every vertex (polylines) or one profile per piece.
                timed = [(piece, *_time_piece(piece, lim)) for piece in run]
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
