"""What contents and vessels are, for everyone: kinds, spill and tilt bounds, and the robot's catalogue beliefs.

The one neutral place for facts the planner (bt_pour.motion), the verifier (bt_pour.verify) and the physics
backend (bt_pour.backends.mujoco) all need: which kind of bulk a content is, where an open cylinder spills, and
how far a held container may tilt outside a pour. The verifier and the simulation take these from here, never
from the planner's pour code. Also the robot's beliefs about a cup it holds (densities, an empty cup's mass),
kept apart from the simulation that judges a trial (bt_pour.backends.mujoco's physics.yaml has the world's own
numbers): a belief the robot uses to estimate a held cup's fill from the load it measures must not be the same
code as the world it is judged in. The numbers are handbook values, stated as such.
"""

from __future__ import annotations

import math

import numpy as np

# How each content flows: a liquid keeps a level surface; a granular bulk a surface at its angle of repose (it
# behaves as a liquid in a cylinder tilted by tilt - repose); discrete pieces roll out one by one.
MATERIAL_KINDS: dict[str, str] = {
    "water": "liquid", "juice": "liquid", "milk": "liquid", "coffee": "liquid", "tea": "liquid",
    "coffee_beans": "granular", "rice": "granular", "sugar": "granular", "lentils": "granular",
    "eggs": "discrete", "candy": "discrete", "none": "none",
}  # fmt: skip
# The bulk's surface angle (rad): coffee beans and rice hold theirs at ~32 deg (angle of repose, handbook).
REPOSE: dict[str, float] = {"liquid": 0.0, "granular": math.radians(32.0)}
# Outside a pour a held container stays this far below the tilt where its fill would reach the lip.
SPILL_MARGIN = math.radians(5.0)
_U = np.linspace(-1.0, 1.0, 401)  # quadrature nodes across the cylinder's diameter

# kg/m^3 of the bulk as it sits in a cup (handbook values: water 1000, milk 1030, fruit juice ~1040; coffee
# beans ~380 and rice ~850 as poured, loose).
DENSITY: dict[str, float] = {
    "water": 1000.0,
    "juice": 1040.0,
    "milk": 1030.0,
    "coffee": 1000.0,
    "tea": 1000.0,
    "coffee_beans": 380.0,
    "rice": 850.0,
    "sugar": 850.0,
    "lentils": 800.0,
}
# A thin-walled cup of a catalogue: 3 mm walls, a 5 mm bottom, 1100 kg/m^3 (polypropylene / thin glass). Real cups
# of one size weigh 60-150 g (plastic tumbler to thin glass): +-45 g around the catalogue's is what the robot
# cannot know without weighing the cup empty.
WALL_M, BOTTOM_M, SHELL_DENSITY = 0.003, 0.005, 1100.0
EMPTY_MASS_SPREAD_KG = 0.045
# The largest tilt (rad) a held container may have outside a pour stage: the planner plans within it and the
# verifier checks it (less where the container's fill would spill sooner: transport_tilt_bound).
TRANSPORT_TILT_MAX = math.radians(12.0)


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


def transport_tilt_bound(
    material: str | None, fill: float, radius: float, height: float, cap: float = TRANSPORT_TILT_MAX
) -> float:
    """Largest tilt a held container (outer radius and height) may have outside a pour: min(cap, spill - margin)."""
    kind = MATERIAL_KINDS.get(material or "none", "none")
    if kind not in REPOSE or fill <= 0:
        return cap
    r = max(1e-3, radius - WALL_M)
    h = max(1e-3, height - BOTTOM_M)
    spill = spill_angle(r, h, fill * math.pi * r * r * h) + REPOSE[kind]
    return min(cap, max(math.radians(2.0), spill - SPILL_MARGIN))


def inner_volume(radius: float, height: float) -> float:
    """The volume (m^3) a cup of this outer radius and height holds to the rim."""
    return math.pi * max(radius - WALL_M, 0.0) ** 2 * max(height - BOTTOM_M, 0.0)


def empty_mass(radius: float, height: float) -> float:
    """What a catalogue cup of this size weighs empty (kg)."""
    shell = math.pi * radius * radius * BOTTOM_M + 2 * math.pi * (radius - WALL_M / 2) * WALL_M * (height - BOTTOM_M)
    return SHELL_DENSITY * shell


def estimate_fill(payload_kg: float, radius: float, height: float, material: str | None) -> tuple[float, float] | None:
    """The fill (0..1) a measured payload implies for a cup of this size and content, and how far off it may be
    (the unknown empty mass, as a fill); None if the content is not in the catalogue (its density unknown)."""
    rho = DENSITY.get(material or "")
    volume = inner_volume(radius, height)
    if rho is None or volume <= 0:
        return None
    full = rho * volume
    fill = (payload_kg - empty_mass(radius, height)) / full
    return min(1.0, max(0.0, fill)), EMPTY_MASS_SPREAD_KG / full
