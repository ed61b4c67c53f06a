"""Quasi-static pouring from an open cylinder: capacity at a tilt, spill angle, weir outflow, jet range.

The planner uses these to shape a pour (where the lip goes, how fast to tilt); the physics
backend's reduced-order material model uses the same relations to move material. All angles are
tilts from upright (rad); a granular bulk behaves as a liquid whose surface stands at its angle of
repose, i.e. as a liquid in a cylinder tilted by (tilt - repose).
"""

from __future__ import annotations

import math

import numpy as np

G = 9.81
_U = np.linspace(-1.0, 1.0, 401)  # quadrature nodes across the cylinder's diameter


def capacity(radius: float, depth: float, tilt: float) -> float:
    """Volume (m^3) an open cylinder (inner radius, depth floor-to-rim) holds at a tilt before it overflows."""
    if tilt <= 0.0:
        return math.pi * radius * radius * depth
    if tilt >= math.pi / 2:
        return 0.0
    t = math.tan(tilt)
    if depth >= 2 * radius * t:  # the level surface through the lip does not reach the floor
        return math.pi * radius * radius * (depth - radius * t)
    x = radius * _U
    z = np.clip(depth - (radius - x) * t, 0.0, None)  # column height over the floor at x (lip at x = +radius)
    return float(np.trapezoid(z * 2.0 * np.sqrt(np.clip(radius * radius - x * x, 0.0, None)), x))


def surface_area(radius: float, depth: float, tilt: float) -> float:
    """Area (m^2) of the level surface at the lip inside the tilted cylinder: volume per metre of head."""
    tilt = min(max(tilt, 0.0), math.radians(84.0))  # near 90 deg the surface runs along the wall: capped
    t = math.tan(tilt)
    x0 = max(-radius, radius - depth / t) if t > 1e-9 else -radius
    a = math.acos(max(-1.0, min(1.0, x0 / radius)))
    segment = radius * radius * (a - math.sin(a) * math.cos(a))  # circle area with x >= x0
    return segment / math.cos(tilt)


def spill_angle(radius: float, depth: float, volume: float) -> float:
    """The tilt (rad) at which `volume` just reaches the lip (0 if it is already full, pi/2 if empty)."""
    if volume <= 0.0:
        return math.pi / 2
    if volume >= capacity(radius, depth, 0.0):
        return 0.0
    lo, hi = 0.0, math.pi / 2
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if capacity(radius, depth, mid) > volume:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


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
