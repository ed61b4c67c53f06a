"""Whether two upright object proxies (vertical cylinders, yawed boxes) overlap: a scene-file check.

Every proxy stands upright (it only turns about z), so two proxies overlap exactly when their
height intervals overlap and their footprints (circles, rotated rectangles) do. The footprint
test is exact: circle-circle, circle-rectangle by the closest point, rectangle-rectangle by the
separating axes of both rectangles.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

# Proxies may touch (a lid resting on walls, cups side by side); they overlap when they interpenetrate by more.
TOUCH_TOLERANCE = 1e-3


@dataclass(frozen=True)
class Footprint:
    """An upright proxy: base centre (x, y, z), yaw, height, and a radius (cylinder) or half-sizes (box)."""

    x: float
    y: float
    z: float
    yaw: float
    height: float
    radius: float | None = None
    half: tuple[float, float] | None = None

    def corners(self) -> list[tuple[float, float]]:
        """A box's footprint corners."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hx, hy = self.half  # type: ignore[misc]
        signs = ((1, 1), (-1, 1), (-1, -1), (1, -1))
        return [(self.x + c * u * hx - s * v * hy, self.y + s * u * hx + c * v * hy) for u, v in signs]


def overlap(a: Footprint, b: Footprint, tol: float = TOUCH_TOLERANCE) -> bool:
    """Whether two proxies interpenetrate by more than `tol` (m)."""
    if min(a.z + a.height, b.z + b.height) - max(a.z, b.z) <= tol:
        return False
    if a.radius is not None and b.radius is not None:
        return math.hypot(a.x - b.x, a.y - b.y) < a.radius + b.radius - tol
    if a.radius is not None or b.radius is not None:
        circle, box = (a, b) if a.radius is not None else (b, a)
        return _circle_box(circle, box, tol)
    return _boxes(a, b, tol)


def largest_clear_scale(
    scaled: Callable[[float], Footprint], others: list[Footprint], floor: float, tol: float
) -> float | None:
    """The largest width scale in [floor, 1] at which the footprint `scaled(f)` overlaps none of `others` by more
    than `tol` (bisection, 20 steps, the clear end kept), or None if even `floor` does not clear them."""
    return largest_scale(lambda f: not any(overlap(scaled(f), b, tol=tol) for b in others), floor)


def largest_scale(clear: Callable[[float], bool], floor: float) -> float | None:
    """The largest scale in [floor, 1] at which `clear(f)` holds (bisection, 20 steps, the clear end kept), or None
    if even `floor` is not clear; `clear` must hold for every scale below one where it holds."""
    if clear(1.0):
        return 1.0
    if not clear(floor):
        return None
    lo, hi = floor, 1.0
    for _ in range(20):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if clear(mid) else (lo, mid)
    return lo


def _circle_box(circle: Footprint, box: Footprint, tol: float) -> bool:
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    dx, dy = circle.x - box.x, circle.y - box.y
    u, v = c * dx + s * dy, -s * dx + c * dy  # the circle's centre in the box frame
    hx, hy = box.half  # type: ignore[misc]
    if abs(u) <= hx and abs(v) <= hy:
        return True
    du, dv = abs(u) - min(abs(u), hx), abs(v) - min(abs(v), hy)
    return math.hypot(du, dv) < circle.radius - tol  # type: ignore[operator]


def _boxes(a: Footprint, b: Footprint, tol: float) -> bool:
    pa, pb = a.corners(), b.corners()
    for yaw in (a.yaw, a.yaw + math.pi / 2, b.yaw, b.yaw + math.pi / 2):
        ax, ay = math.cos(yaw), math.sin(yaw)
        ra = [ax * x + ay * y for x, y in pa]
        rb = [ax * x + ay * y for x, y in pb]
        if min(max(ra), max(rb)) - max(min(ra), min(rb)) <= tol:
            return False  # a separating axis
    return True
