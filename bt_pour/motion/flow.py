"""Quasi-static pouring from an open cylinder: the planner's outflow relations (weir, exit speed, jet range, schedule).

The planner uses these to shape a pour (where the lip goes, how fast to tilt). The cylinder's geometry (capacity
at a tilt, spill angle) is neutral and lives in bt_pour.materials. The physics backend's reduced-order material
model moves material with these same outflow relations, so it is no independent judge of them: the particle model
is (bt_pour.backends.mujoco.materials says so in every result it measures). All angles are tilts from upright
(rad); a granular bulk behaves as a liquid whose surface stands at its angle of repose, i.e. as a liquid in a
cylinder tilted by (tilt - repose).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

G = 9.81
# Across the wetted lip the weir's flux goes as (1 - u^2)^1.5 (u: the fraction of the half-width from its middle):
# |u| <= 0.83 carries 98 % of it, |u| <= 0.75 95 %, |u| <= 0.88 99 %.
STREAM_CORE = 0.83
MIN_HEAD = 5e-4  # m: the least head a tilt schedule allows, whatever the opening


def surface_area(radius: float, depth: float, tilt: float) -> float:
    """Area (m^2) of the level surface at the lip inside the tilted cylinder: volume per metre of head."""
    tilt = min(max(tilt, 0.0), math.radians(84.0))  # near 90 deg the surface runs along the wall: capped
    t = math.tan(tilt)
    x0 = max(-radius, radius - depth / t) if t > 1e-9 else -radius
    a = math.acos(max(-1.0, min(1.0, x0 / radius)))
    segment = radius * radius * (a - math.sin(a) * math.cos(a))  # circle area with x >= x0
    return segment / math.cos(tilt)


def weir_flow(radius: float, tilt: float, head: float, discharge_coefficient: float) -> float:
    """Outflow (m^3/s) over the lowest point of a tilted circular rim at a head (m) above it.

    A sharp-crested weir, q = (2/3) Cd sqrt(2 g) (h - z)^1.5 per metre of lip, integrated over the
    rim near its lowest point, which rises as z = s^2 sin(tilt) / (2 R) along the lip:
    Q = (pi/4) Cd sqrt(2 g) sqrt(2 R / sin(tilt)) h^2.
    """
    if head <= 0.0:
        return 0.0
    s = max(math.sin(min(max(tilt, 1e-3), math.pi / 2)), 0.05)
    return 0.25 * math.pi * discharge_coefficient * math.sqrt(2 * G) * math.sqrt(2 * radius / s) * head * head


def wetted_half_width(radius: float, tilt: float, head: float) -> float:
    """Half the lip length the flow crosses at a head (m): where the rim stays below the surface."""
    s = max(math.sin(min(max(tilt, 1e-3), math.pi / 2)), 0.05)
    return min(radius, math.sqrt(max(0.0, 2 * radius * head / s)))


def exit_speed(head: float, velocity_coefficient: float) -> float:
    """Speed (m/s) of the stream leaving the lip (Torricelli)."""
    return velocity_coefficient * math.sqrt(2 * G * max(head, 0.0))


def jet_range(speed: float, drop: float) -> float:
    """Horizontal distance (m) a stream leaving the lip horizontally at `speed` travels while falling `drop`."""
    return speed * math.sqrt(2 * max(drop, 0.0) / G)


def head_for_flow(radius: float, tilt: float, flow: float, discharge_coefficient: float) -> float:
    """The head (m) at which the weir passes `flow` (m^3/s): the inverse of `weir_flow`."""
    unit = weir_flow(radius, tilt, 1.0, discharge_coefficient)
    return math.sqrt(max(flow, 0.0) / unit) if unit > 0 else 0.0


def surface_areas(radius: float, depth: float, tilts: np.ndarray) -> np.ndarray:
    """`surface_area` at many tilts at once (m^2)."""
    tilt = np.clip(np.asarray(tilts, float), 0.0, math.radians(84.0))
    t = np.tan(tilt)
    with np.errstate(divide="ignore"):
        x0 = np.where(t > 1e-9, np.maximum(-radius, radius - depth / np.where(t > 1e-9, t, 1.0)), -radius)
    a = np.arccos(np.clip(x0 / radius, -1.0, 1.0))
    return radius * radius * (a - np.sin(a) * np.cos(a)) / np.cos(tilt)


def weir_unit(radius: float, tilts: np.ndarray, discharge_coefficient: float) -> np.ndarray:
    """`weir_flow` at a head of 1 m at many tilts at once: the flow at head h is this times h^2 (m^3/s)."""
    s = np.maximum(np.sin(np.clip(np.asarray(tilts, float), 1e-3, math.pi / 2)), 0.05)
    return 0.25 * math.pi * discharge_coefficient * math.sqrt(2 * G) * np.sqrt(2 * radius / s)


def capacities(radius: float, depth: float, tilts: np.ndarray) -> np.ndarray:
    """`capacity` at many tilts at once (m^3), in closed form.

    Where the level surface through the lip meets the floor at x0 = R - depth / tan(tilt), the fill is a
    cylindrical wedge: tan(tilt) * integral from x0 to R of (x - x0) 2 sqrt(R^2 - x^2) dx.
    """
    tilts = np.asarray(tilts, float)
    t = np.tan(np.clip(tilts, 1e-9, math.pi / 2 - 1e-9))
    r2 = radius * radius
    x0 = np.clip(radius - depth / t, -radius, radius)
    w = np.sqrt(np.maximum(r2 - x0 * x0, 0.0))
    wedge = t * (2.0 / 3.0 * w**3 - x0 * (0.5 * math.pi * r2 - x0 * w - r2 * np.arcsin(x0 / radius)))
    out = np.where(depth >= 2 * radius * t, math.pi * r2 * (depth - radius * t), wedge)
    out[tilts <= 0.0] = math.pi * r2 * depth
    out[tilts >= math.pi / 2] = 0.0
    return out


def stream_head_limit(
    radius: float,
    tilt: np.ndarray,
    drop: np.ndarray,
    inset: np.ndarray,
    room: float,
    velocity_coefficient: float,
    edge_margin: float,
) -> np.ndarray:
    """The largest head (m) at each tilt whose stream lands inside a target's opening, `edge_margin` clear.

    The stream leaves the lip horizontally toward the target at Cv sqrt(2 g h) and falls `drop` to the
    target's rim: its middle lands `inset` short of the target's axis plus its range, and must stay
    `edge_margin` inside `room` (the opening's radius); across it the stream is as wide as the wetted
    lip, and the part of it that carries STREAM_CORE of the flux must land a quarter of `edge_margin`
    inside `room` (where the lip really is differs from the plan by millimetres: the vessel's inner
    radius, the arm's tracking; with no margin there, T4's pour lost 1 % over the rim). The weir
    relation itself holds while the wetted lip is within the source's rim, h <= R sin(tilt) / 2: no
    more is asked of it. Vectorised over tilts (bisection on the head).
    """
    tilt, drop, inset = np.broadcast_arrays(*(np.asarray(a, float) for a in (tilt, drop, inset)))
    s = np.maximum(np.sin(np.clip(tilt, 1e-3, math.pi / 2)), 0.05)
    top = radius * s / 2
    fall = np.sqrt(2 * np.maximum(drop, 0.0) / G)
    reach = room - edge_margin

    def lands(h: np.ndarray) -> np.ndarray:
        x = -inset + velocity_coefficient * np.sqrt(2 * G * h) * fall
        half = np.minimum(radius, np.sqrt(2 * radius * h / s))
        return (x <= reach) & (np.hypot(x, STREAM_CORE * half) <= room - edge_margin / 4)

    lo, hi = np.zeros_like(top), top.copy()
    ok = lands(hi)
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        good = lands(mid)
        lo = np.where(good, mid, lo)
        hi = np.where(good, hi, mid)
    return np.where(ok, top, lo)


@dataclass(frozen=True)
class TiltSchedule:
    """The fastest tilt whose outflow the stream carries into the target, as the flow model predicts it.

    On a grid of tilts from the start of the flow-limited tilt to its end: when the tilt may reach each
    (s from the start). `stop_s` is how long the last tilt must be held until the model's outflow has fallen
    to the stop rate.
    """

    tilt: np.ndarray
    time: np.ndarray
    stop_s: float

    def time_at(self, tilts: np.ndarray) -> np.ndarray:
        """The schedule's time (s) at tilts: a tilt that never runs ahead of it keeps the stream inside."""
        return np.interp(tilts, self.tilt, self.time)


@dataclass(frozen=True)
class SourceFlow:
    """How a held source's contents leave it, for the flow model: the open cylinder, what it holds, the bulk's law.

    `onset_lags` (rad): the bulk may hold its surface that much steeper than level before it flows (a coarse bulk,
    surface tension); every relation here is taken for each lag and the slowest kept. `avalanche`: past 90 deg
    (+ repose) a granular bulk holds nothing and its excess leaves at once. The flow counts as stopped when the head
    at the last tilt has fallen to `stop_head`.
    """

    radius: float
    depth: float
    volume: float
    repose: float
    discharge_coefficient: float
    stop_head: float
    onset_lags: Sequence[float] = (0.0,)
    avalanche: bool = False

    def schedule(self, tilts: np.ndarray, head_limit: np.ndarray, max_rate: float) -> TiltSchedule:
        """Plan the tilt over a grid of tilts: as fast as `max_rate` allows, slower where the head would pass its limit.

        The source holds `volume`; what exceeds the capacity at a tilt (granular: at tilt - repose) stands
        over the lip at head h = excess / surface area and leaves at the weir rate Q = k h^2. At a fixed
        tilt the excess then decays as e(t) = e0 / (1 + k e0 t / A^2), so each grid step is solved in closed
        form: the tilt arrives (the capacity drops), then the step lasts at least its share of `max_rate`
        and as long as the head needs to fall back to its limit. Planned for each onset lag and, step by step,
        the slowest kept, so a tilt that never runs ahead of it keeps the head under its limit whichever lag holds
        (the excess at each tilt only shrinks when the tilt is slower); the hold is the longest of theirs.
        """
        tilts = np.asarray(tilts, float)
        n = len(tilts)
        steps = np.diff(tilts) / max_rate
        span = np.zeros((len(self.onset_lags), n))  # s each model spends reaching each grid tilt
        stop_s = 0.0
        for m, lag in enumerate(self.onset_lags):
            eff = tilts - self.repose - lag
            cap = capacities(self.radius, self.depth, eff)
            area = surface_areas(self.radius, self.depth, eff)
            unit = weir_unit(self.radius, eff, self.discharge_coefficient)
            a2k_all = area * area / unit  # e(t) = e0 / (1 + e0 t / a2k)
            dump = (self.avalanche & (eff >= math.pi / 2)).tolist()
            # Plain floats in the loop: numpy scalars cost several times more per operation.
            # A head limit of zero (an opening that takes no stream from this lip) would ask for an endless dwell:
            # MIN_HEAD is always allowed, the slowest pour the model has.
            e_lim = (np.maximum(head_limit, MIN_HEAD) * area).tolist()
            caps, a2k, steps_l = cap.tolist(), a2k_all.tolist(), steps.tolist()
            spans = [0.0] * n
            v = self.volume
            for k in range(n):
                step = steps_l[k - 1] if k else 0.0
                e = v - caps[k]
                if e > 0.0:
                    if dump[k]:
                        e = 0.0
                    else:
                        dwell = a2k[k] * (1.0 / e_lim[k] - 1.0 / e) if e > e_lim[k] else 0.0
                        if dwell > step:
                            step = dwell
                        e = e / (1.0 + e * step / a2k[k])
                    v = caps[k] + e
                spans[k] = step
            span[m] = spans
            e = v - caps[-1]
            stop = 0.0
            if e > 0.0 and not dump[-1]:
                e_stop = self.stop_head * area[-1]
                if e > e_stop:
                    stop, e = a2k[-1] * (1.0 / e_stop - 1.0 / e), e_stop
            stop_s = max(stop_s, stop)
        time = np.cumsum(span.max(axis=0))
        return TiltSchedule(tilts, time, stop_s)

    def hold_after(self, tilts: np.ndarray, dt: float) -> float:
        """How long (s) the last tilt must be held until the head has fallen to `stop_head`, after the tilt as timed.

        `tilts` (rad) are the timed tilt's samples every `dt` s. The arm follows a schedule from behind (never ahead
        of it), so at every tilt less stands over the lip than the schedule assumed and more has left when it comes
        to rest: replayed along the real motion, step by step in `schedule`'s closed form, the hold is what that
        motion leaves, the longest over the onset lags.
        """
        tilts = np.asarray(tilts, float)
        longest = 0.0
        for lag in self.onset_lags:
            eff = tilts - self.repose - lag
            caps = capacities(self.radius, self.depth, eff).tolist()
            area = surface_areas(self.radius, self.depth, eff[-1:])
            a2k = (
                surface_areas(self.radius, self.depth, eff) ** 2
                / weir_unit(self.radius, eff, self.discharge_coefficient)
            ).tolist()
            if self.avalanche and eff[-1] >= math.pi / 2:
                continue  # the bulk holds nothing past 90 deg + repose: it has left on arrival
            v = self.volume
            for k in range(1, len(caps)):
                e = v - caps[k]
                if e > 0.0:
                    v = caps[k] + e / (1.0 + e * dt / a2k[k])
            e, e_stop = v - caps[-1], self.stop_head * float(area[0])
            if e > e_stop:
                longest = max(longest, a2k[-1] * (1.0 / e_stop - 1.0 / e))
        return longest
