"""Pouring stages: pour-pose generator (lip over the target's opening) and the staged tilt-and-hold.

The pour's geometry is derived from the source (radius, height, fill), the target's opening and
the material class (`pour_plan`): the lip sits a stated height above the target's rim, inset from
the target's axis by the range of the stream it will pour; the tilt goes fast to just below the
spill angle, then at a rate that keeps the outflow at a design flow, up to a maximum tilt and a hold
per material class. Discrete pieces (eggs) poured into an open vessel are lowered into it: the hand
behind and to one side of the source, the lip sliding and sinking into the opening as it tilts.
These are the planner's own estimates (vessel walls, angle of repose, weir coefficients), not read
from any simulator.
"""

from __future__ import annotations

import functools
import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, FailureError, fail
from bt_pour.materials import BOTTOM_M, MATERIAL_KINDS, WALL_M, spill_angle
from bt_pour.motion import flow
from bt_pour.motion.cartesian import PATH_COLLIDES, follow_poses
from bt_pour.motion.constraints import tilt_of
from bt_pour.motion.context import PlanContext, count_blocker, top_blockers
from bt_pour.motion.path import PathPiece, PlanState, PourEvent, Solution
from bt_pour.motion.pour_profiles import PROFILES, PourProfile
from bt_pour.motion.stages import Candidate, Generator, Propagator
from bt_pour.motion.timing import parametrize
from bt_pour.robot.spec import load_spec
from bt_pour.robot.urdf import FINGER_DEPTH, FINGER_THICKNESS, GRIPPER_BODY, Proxy, finger_proxy
from bt_pour.scene.collision import VESSEL_BOTTOM, is_open_vessel, vessel_inner_radius
from bt_pour.scene.description import SceneObject

UP = np.array([0.0, 0.0, 1.0])
WALL, BOTTOM = WALL_M, BOTTOM_M  # the planner's estimate of a vessel's wall and bottom (m): the catalogue cup's


BODY_MARGIN = 0.012  # the source's body (and, when the plan clears the hand, the palm) stays this far above the rim
# A lowered pour (the source taken into an open target, the hand behind it and to one side): the tool's heading
# from the pour direction about the vertical. Straight behind (0) turns the tool through the vertical, where this
# arm's wrist is singular (the tool along the forearm) over a table; at 45 deg the source turned 15 deg in the
# fingers (the tilt is then mostly about the fingers' axis, held only by the pads' torsional friction); at 60 deg
# it turned 0.3-0.8 deg and the fingers still stay over the opening (measured on the T3 egg worlds).
LOWERED_HEADINGS = (math.radians(60.0), math.radians(-60.0))
LOWERED_RATE = math.radians(10.0)  # rad/s: lowered pieces roll out of the mouth instead of tumbling out
CENTRE_WEIGHT = 0.5  # m of lip height a lowered lip trades per m nearer the target's axis
LIP_DILATION_DEG = 10  # the nominal lip table: the required height held this many degrees longer, then
LIP_SMOOTHING_DEG = 6  # smoothed by a Gaussian of this width (deg)
SCHEDULE_STEP = math.radians(0.5)  # grid of the flow model's tilt schedule
ONSET_STEP = math.radians(5.0)  # the onset lags the schedule is planned for, 0 to the profile's spread
# Where clutter beside the target blocks every pour pose at the profile's lip height, the whole pour is lifted by
# these steps (m): the hand and the held source pass over what stands there. A higher lip is a longer fall, so
# it is offered only then, and the flow schedule (the stream's landing from the higher lip) slows the tilt.
RAISED_LIPS = (0.03, 0.06)


@dataclass(frozen=True)
class PourPlan:
    """The derived geometry of one pour: where the lip goes, how fast and how far to tilt."""

    kind: str
    profile: PourProfile
    spill_angle: float  # rad: the fill reaches the lip here (granular: plus the angle of repose)
    fast_tilt: float  # rad: the tilt reached at full speed
    max_tilt: float
    hold_s: float
    inset: float  # m: lip's horizontal distance from the target's axis (toward the source)
    lip_low: float  # m: lip above the target rim while flowing
    lip_high: float  # m: lip above the rim in the upright pour pose (the source's base clears the rim)
    stream_speed: float  # m/s at the design flow
    jet_range: float  # m the stream travels while falling lip_low
    source_radius: float  # inner
    source_depth: float
    target_radius: float  # outer (footprint)
    source_volume: float = 0.0  # m^3 of liquid or granular material in the source
    # (depth below the lip, offset toward b, distance from the plane of the pour); the palm's are off the plane
    body_points: tuple[tuple[float, float, float], ...] = ()
    clears_hand: bool = False  # the lip profile also keeps the gripper's palm above the target's rim
    lip_table: tuple[float, ...] = ()  # lip height at every whole degree of tilt, smooth and non-increasing
    # (inner radius, floor below the rim) of an open target the source is lowered into; points over the
    # opening then only stay BODY_MARGIN above its floor. None: the whole footprint counts as the rim.
    opening: tuple[float, float] | None = None
    inset_table: tuple[float, ...] = ()  # a lowered pour's lip inset at every whole degree (it slides along b)
    raised: float = 0.0  # m the whole pour is lifted above the profile's lip height (RAISED_LIPS), 0: not

    def lip_height(self, tilt: float) -> float:
        """Lip height above the target's rim at a tilt (interpolated from the smooth table)."""
        if not self.lip_table:
            return self.required_lip_height(tilt)
        return float(np.interp(math.degrees(tilt), np.arange(len(self.lip_table)), self.lip_table))

    def inset_at(self, tilt: float) -> float:
        """The lip's distance from the target's axis toward the source at a tilt (a lowered lip slides)."""
        if not self.inset_table:
            return self.inset
        return float(np.interp(math.degrees(tilt), np.arange(len(self.inset_table)), self.inset_table))

    def required_lip_height(self, tilt: float) -> float:
        """The lowest lip height at which the source and the fingers (and palm) clear the target at a tilt.

        Each body point (relative to the lip: `depth` below it, `out` toward the target, `lat` off the
        plane of the pour) turns about the lip; a point that comes over the target's footprint must
        stay BODY_MARGIN above the rim, or, over the opening of a target it is lowered into, above its floor.
        """
        if self.opening is not None:
            return float(_needs(self, np.array([tilt]), np.array([self.inset_at(tilt)]), paired=True)[0])
        c, s = math.cos(tilt), math.sin(tilt)
        need = -math.inf
        reach = self.inset - self.target_radius - BODY_MARGIN  # the footprint's near edge, relative to the lip
        beside = self.target_radius + BODY_MARGIN
        for depth, out, lat in self.body_points:
            x = -depth * s + out * c
            z = -depth * c - out * s
            if x >= reach and abs(lat) <= beside:
                need = max(need, -z + BODY_MARGIN)
        return min(self.lip_high, max(self.lip_low, need))

    def as_dict(self) -> dict[str, float | str]:
        """Plain-data form for reports."""
        return {
            "kind": self.kind,
            "spill_angle_deg": round(math.degrees(self.spill_angle), 1),
            "fast_tilt_deg": round(math.degrees(self.fast_tilt), 1),
            "max_tilt_deg": round(math.degrees(self.max_tilt), 1),
            "hold_s": self.hold_s,
            "inset_m": round(self.inset, 4),
            "lip_above_rim_m": round(self.lip_low, 4),
            "stream_speed_m_s": round(self.stream_speed, 3),
            "jet_range_m": round(self.jet_range, 4),
            "lip_clears_palm": self.clears_hand,
            "lowered_into_target": self.opening is not None,
            "lowest_lip_above_rim_m": round(min(self.lip_table[: round(math.degrees(self.max_tilt)) + 1]), 4)
            if self.lip_table
            else round(self.lip_low, 4),
            **({"lip_raised_m": self.raised} if self.raised else {}),
        }


def body_points(
    source: SceneObject, grasp_z: float | None, hand: pin.SE3 | None = None
) -> tuple[tuple[float, float, float], ...]:
    """Outline of the source and the two finger pads in the plane of the pour, relative to the lip; and the palm.

    Points are (depth below the lip, offset toward the target, distance from the plane of the pour);
    the near wall is at offset 0, the far wall at -2r. The fingers press on the near and far sides at
    the grasp height. `hand` (the TCP pose in the source's frame) adds the gripper body's box.
    """
    h, r = source.proxy_height, source.footprint_radius
    pts = [(d, 0.0, 0.0) for d in np.linspace(0.0, h, 12)] + [(h, -x, 0.0) for x in np.linspace(0.0, 2 * r, 6)]
    pts += [(d, -2 * r, 0.0) for d in np.linspace(0.0, h, 6)]
    if grasp_z is not None:
        depth = h - grasp_z
        for dd in (-FINGER_DEPTH / 2, FINGER_DEPTH / 2):
            for w in (0.0, FINGER_THICKNESS + 0.002):
                pts += [(depth + dd, w, 0.0), (depth + dd, -2 * r - w, 0.0)]
    if hand is not None:
        pts += palm_points(source, hand)
    return tuple((float(a), float(b), float(c)) for a, b, c in pts)


def palm_points(source: SceneObject, hand: pin.SE3) -> list[tuple[float, float, float]]:
    """The gripper body's box, sampled, as pour points; for the tool along either sense of the tilt axis.

    The pour pose holds the tool along the tilt axis, so the palm hangs beside the source, off the
    plane of the pour; which side depends on the pose, and both are kept.
    """
    h, r = source.proxy_height, source.footprint_radius
    pts = _palm_grid() @ hand.rotation.T + hand.translation  # in the source's frame (base centre, z up)
    axis = hand.rotation[:, 2].copy()
    axis[2] = 0.0
    n = float(np.linalg.norm(axis))
    if n < 1e-6:
        return []
    out = []
    for sign in (1.0, -1.0):
        a = sign * axis / n
        b = np.array([a[1], -a[0], 0.0])  # toward the target when the tilt axis is a
        out += [(h - float(p[2]), float(p @ b) - r, abs(float(p @ a))) for p in pts]
    return out


def lowered_body_points(source: SceneObject, hand: pin.SE3, b: np.ndarray) -> tuple[tuple[float, float, float], ...]:
    """The source's wall, the finger pads and the gripper body, sampled, as pour points for a pour toward b.

    For a lowered pour (the hand behind the source and to one side), where the source goes into the
    target's opening: the whole cylinder counts (its sides, not only its outline in the plane of the
    pour) and the hand where it really is. `hand` is the TCP pose and b the pour direction in the source's frame.
    """
    h, r = source.proxy_height, source.footprint_radius
    a = up_cross(b)
    phi = np.linspace(0.0, 2 * math.pi, 16, endpoint=False)
    ring = np.stack([np.cos(phi), np.sin(phi)], axis=1) * r
    wall = [(x, y, z) for z in np.linspace(0.0, h, 8) for x, y in ring] + [(0.0, 0.0, 0.0)]
    pts = np.array(wall)
    hand_pts = _hand_grid(2 * r) @ hand.rotation.T + hand.translation
    out = np.concatenate([pts, hand_pts])
    return tuple((float(h - p[2]), float(p @ b - r), float(p @ a)) for p in out)


@functools.cache
def _hand_grid(opening: float) -> np.ndarray:
    """Sample points of the finger pads and the gripper body in the TCP frame, for a finger gap."""
    boxes = [finger_proxy(side, opening) for side in ("left", "right")]
    boxes.append(Proxy("box", GRIPPER_BODY["size"], GRIPPER_BODY["xyz"]))
    return np.concatenate([_box_points(box, (3, 3, 4)) for box in boxes])


@functools.cache
def _palm_grid() -> np.ndarray:
    """Sample points of the gripper body's box in the TCP frame (the spec read once)."""
    return _box_points(Proxy("box", GRIPPER_BODY["size"], GRIPPER_BODY["xyz"]), (3, 5, 4))


def _box_points(box: Proxy, counts: tuple[int, int, int]) -> np.ndarray:
    """A grid of points through a gripper-frame box (corners included), in the TCP frame."""
    tcp_z = float(load_spec().gripper.tcp_offset_xyz[2])
    half = np.asarray(box.dims, float) / 2
    centre = np.asarray(box.xyz, float) - np.array([0.0, 0.0, tcp_z])
    axes = [np.linspace(-h, h, n) for h, n in zip(half, counts, strict=True)]
    return np.array([centre + (x, y, z) for x in axes[0] for y in axes[1] for z in axes[2]])


def pour_plan(
    source: SceneObject,
    target: SceneObject,
    tilt: float | None = None,
    hold_s: float | None = None,
    grasp_z: float | None = None,
    hand: pin.SE3 | None = None,
    lowered: float | None = None,
    raised: float = 0.0,
) -> PourPlan:
    """Derive a pour's geometry from the source, the target's opening, the material class and the grasp.

    With `hand` (the TCP pose in the source's frame) the lip profile also keeps the palm above the rim.
    `lowered` (with `hand`: the tool's heading from the pour direction, one of LOWERED_HEADINGS): the source
    goes into an open target's opening, down to the material's `lowered_lip` above its floor (`can_lower`).
    `raised` (m, not with `lowered`) lifts the whole pour: the lip flows that much higher above the rim, the
    upright pose stands that much higher, the stream's range and the flow schedule follow from the longer fall.
    """
    kind = MATERIAL_KINDS.get(source.material or "none", "none")
    prof = PROFILES.get(kind, PROFILES["liquid"])
    if raised:
        if lowered is not None:
            raise ValueError("a lowered pour is not raised")
        prof = replace(prof, lip_height=prof.lip_height + raised)
    r_s = max(1e-3, source.footprint_radius - WALL)
    h_s = max(1e-3, source.proxy_height - BOTTOM)
    r_t = target.footprint_radius
    volume = source.fill * math.pi * r_s * r_s * h_s if kind in ("liquid", "granular") else 0.0
    if kind in ("liquid", "granular") and volume > 0:
        spill = spill_angle(r_s, h_s, volume) + prof.repose
    elif kind == "discrete":
        spill = math.radians(65.0)  # pieces lying in the cup start to slide out past their friction angle
    else:
        spill = math.radians(45.0)
    fast = _fast_tilt(spill, prof)
    max_tilt = tilt if tilt is not None else prof.max_tilt
    fast = min(fast, max_tilt)
    if prof.design_flow is not None:
        mid = min(max(spill + math.radians(15.0), 0.2), math.radians(85.0)) - prof.repose
        head = flow.head_for_flow(r_s, max(mid, 0.1), prof.design_flow, prof.discharge_coefficient)
        speed = flow.exit_speed(head, prof.velocity_coefficient)
    else:
        speed = 0.0
    reach = flow.jet_range(speed, prof.lip_height)
    room = max(0.0, r_t - WALL - prof.edge_margin)
    inset = min(reach, room) if prof.design_flow is not None else room
    plan = PourPlan(
        kind,
        prof,
        spill,
        fast,
        max_tilt,
        hold_s if hold_s is not None else prof.hold_s,
        inset,
        prof.lip_height,
        source.proxy_height + 0.03 + raised,
        speed,
        reach,
        r_s,
        h_s,
        r_t,
        volume,
        body_points(source, grasp_z, hand),
        hand is not None,
        raised=raised,
    )
    if lowered is not None:
        if hand is None or not can_lower(source, target):
            raise ValueError(f"{source.id} cannot be lowered into {target.id}")
        return _lowered(plan, source, target, hand, lowered)
    return replace(plan, lip_table=_smooth_lip_table(plan))


def can_lower(source: SceneObject, target: SceneObject) -> bool:
    """Whether a pour may take the source into the target: its material is lowered and the target is open."""
    prof = PROFILES.get(MATERIAL_KINDS.get(source.material or "none", "none"), PROFILES["liquid"])
    return prof.lowered_lip is not None and is_open_vessel(target)


def _lowered(plan: PourPlan, source: SceneObject, target: SceneObject, hand: pin.SE3, heading: float) -> PourPlan:
    """The pour into an open target's opening: at each tilt the lip slides to where it can go lowest.

    The source's silhouette changes as it turns (its body behind the lip when level, its mouth ahead
    of it when steep), and no one place of the lip keeps it inside the opening all the way: the lip's
    inset follows the best one, smoothed; up to the fast tilt it is that tilt's, or nearer the source if
    that would take the upright source's centre past the target's axis (that line is the pour direction).
    """
    tool = hand.rotation[:, 2].copy()
    tool[2] = 0.0
    b = pin.rpy.rpyToMatrix(0.0, 0.0, -heading) @ tool / max(float(np.linalg.norm(tool)), 1e-9)
    depth = target.proxy_height - VESSEL_BOTTOM
    inner = vessel_inner_radius(target)
    base = replace(
        plan,
        profile=replace(plan.profile, slow_rate=min(plan.profile.slow_rate, LOWERED_RATE)),
        lip_low=plan.profile.lowered_lip - depth,
        body_points=lowered_body_points(source, hand, b),
        clears_hand=True,
        opening=(inner, depth),
    )
    insets = np.arange(plan.inset, -inner, -0.004)
    need = _needs(base, np.radians(np.arange(181)), insets)  # (tilt, inset)
    # Of the insets nearly as low as the best, the one nearest the axis: the pieces land mid-floor, with room
    # to roll away from the mouth (against the far wall they stack up under it and the last one stays in).
    best = insets[np.argmin(need + CENTRE_WEIGHT * np.abs(insets)[None, :], axis=1)]
    # The material's own fast tilt, not a smaller asked-for tilt: the pose generator and the pour stage may be
    # asked for different tilts and must agree on where the upright lip is.
    first = min(180, round(math.degrees(_fast_tilt(plan.spill_angle, plan.profile))))
    # Upright, the source's centre stays on its own side of the target's axis (that line is the pour direction).
    own_side = WALL + 0.005 - source.footprint_radius
    best[:first] = max(float(best[first]), own_side)
    k = np.exp(-0.5 * (np.arange(-20, 21) / 8.0) ** 2)
    inset_table = np.convolve(np.pad(best, 20, mode="edge"), k / k.sum(), mode="valid")
    inset_table[0] = max(float(inset_table[0]), own_side)
    moved = replace(base, inset=float(inset_table[0]), inset_table=tuple(float(v) for v in inset_table))
    return replace(moved, lip_table=_lowered_lip_table(moved))


def _needs(plan: PourPlan, tilts: np.ndarray, insets: np.ndarray, paired: bool = False) -> np.ndarray:
    """Required lip height (rim-relative) of a lowered plan, vectorised: every (tilt, inset), or with
    `paired` one inset per tilt.

    A body point over the target's opening stays BODY_MARGIN above its floor, one over its wall or rim
    BODY_MARGIN above the rim.
    """
    pts = np.asarray(plan.body_points)
    depth, out, lat = pts[:, 0], pts[:, 1], pts[:, 2]
    c, s = np.cos(tilts)[:, None], np.sin(tilts)[:, None]
    x = -depth * s + out * c  # (tilt, point)
    z = -depth * c - out * s
    if paired:
        rho = np.hypot(x - insets[:, None], lat)  # (tilt, point), from the target's axis
    else:
        rho, z = np.hypot(x[:, None, :] - insets[None, :, None], lat), z[:, None, :]  # (tilt, inset, point)
    inside = rho <= plan.opening[0] - BODY_MARGIN
    over = ~inside & (rho <= plan.target_radius + BODY_MARGIN)
    req = np.where(inside, -plan.opening[1] - z + BODY_MARGIN, -np.inf)
    req = np.maximum(req, np.where(over, -z + BODY_MARGIN, -np.inf))
    return np.clip(req.max(axis=-1), plan.lip_low, plan.lip_high)


def _lowered_lip_table(plan: PourPlan) -> tuple[float, ...]:
    """Lip heights per degree for a lowered pour: from the upright pose's height down while the tilt is fast.

    Not made non-increasing: inside the target the lip may rise again at the end of the tilt, once
    the pieces are out (the mouth swings toward the far wall). Smooth, and never below what is needed.
    """
    tilts = np.radians(np.arange(181))
    need = _needs(plan, tilts, np.array([plan.inset_at(t) for t in tilts]), paired=True)
    env = np.array([need[max(0, d - 5) : d + 6].max() for d in range(181)])
    k = np.exp(-0.5 * (np.arange(-15, 16) / 5.0) ** 2)
    smooth = np.convolve(np.pad(env, 15, mode="edge"), k / k.sum(), mode="valid")
    smooth += max(0.0, float(np.max(need - smooth)))
    smooth = np.clip(smooth, plan.lip_low, plan.lip_high)
    # The upright pour pose holds the lip at lip_high: the descent spreads over the fast tilt.
    blend = np.clip(np.arange(181) / max(1.0, math.degrees(plan.fast_tilt)), 0.0, 1.0)
    return tuple(float(v) for v in plan.lip_high + (smooth - plan.lip_high) * blend)


def _smooth_lip_table(plan: PourPlan) -> tuple[float, ...]:
    """Required lip heights per degree made non-increasing and smooth (a kinked path times slowly), never lower.

    The non-increasing envelope is held LIP_DILATION_DEG later, smoothed by a Gaussian of LIP_SMOOTHING_DEG
    and raised by what it still falls short of the envelope anywhere (if at all): down to the lowest lip
    where the tilt allows it. (Raising the whole smoothed curve by its largest shortfall instead, as before,
    kept T1's lip 17 mm above its 30 mm floor at every tilt past 80 deg: a longer fall, a longer stream.)
    """
    need = np.array([plan.required_lip_height(math.radians(d)) for d in range(181)])
    env = np.maximum.accumulate(need[::-1])[::-1]
    w, n = LIP_DILATION_DEG, 3 * LIP_SMOOTHING_DEG
    held = env[np.maximum(np.arange(181) - w, 0)]  # the running maximum over +-w of a non-increasing curve
    k = np.exp(-0.5 * (np.arange(-n, n + 1) / LIP_SMOOTHING_DEG) ** 2)
    smooth = np.convolve(np.pad(held, n, mode="edge"), k / k.sum(), mode="valid")
    smooth = np.clip(smooth + max(0.0, float(np.max(env - smooth))), plan.lip_low, plan.lip_high)
    # The upright pour pose holds the lip at lip_high: the table starts there and eases onto the smoothed
    # curve over the fast tilt (1 - (1 - u)^2: no jump at the first waypoint, which the arm leaves from rest,
    # and no kink where the fast tilt runs on into the flow-limited one; still non-increasing, never lower).
    u = np.clip(np.arange(181) / max(1.0, math.degrees(plan.fast_tilt)), 0.0, 1.0)
    ease = 1.0 - (1.0 - u) ** 2
    return tuple(float(v) for v in plan.lip_high - (plan.lip_high - smooth) * ease)


def flow_schedule(plan: PourPlan, max_rate: float) -> flow.TiltSchedule | None:
    """The flow model's schedule for a plan's tilt from its fast tilt to its last (None: no flow law, no fill).

    At each tilt (every SCHEDULE_STEP) the stream may stand as high over the lip as still lands inside the
    target's opening from where the lip is then (its height over the rim, its inset: `flow.stream_head_limit`);
    the tilt goes as fast as `max_rate` and that head allow, the excess a quick tilt leaves over the lip
    included (`flow.SourceFlow.schedule`), for every onset lag up to the profile's `onset_spread`; a granular bulk
    past 90 deg + repose holds nothing. The hold ends when the head has fallen to the profile's `stop_head`.
    """
    prof = plan.profile
    if prof.design_flow is None or plan.source_volume <= 0 or plan.max_tilt <= plan.fast_tilt:
        return None
    n = max(2, int(math.ceil((plan.max_tilt - plan.fast_tilt) / SCHEDULE_STEP)) + 1)
    tilts = np.linspace(plan.fast_tilt, plan.max_tilt, n)
    degrees = np.degrees(tilts)
    drop = np.interp(degrees, np.arange(len(plan.lip_table)), plan.lip_table) if plan.lip_table else plan.lip_low
    inset = np.interp(degrees, np.arange(len(plan.inset_table)), plan.inset_table) if plan.inset_table else plan.inset
    limit = flow.stream_head_limit(
        plan.source_radius,
        tilts - prof.repose,
        drop,
        inset,
        plan.target_radius - WALL,
        prof.velocity_coefficient,
        prof.edge_margin,
    )
    return source_flow(plan).schedule(tilts, limit, max_rate)


def source_flow(plan: PourPlan) -> flow.SourceFlow:
    """The held source's flow as the plan's profile models it, for every onset lag up to its `onset_spread`."""
    prof = plan.profile
    return flow.SourceFlow(
        plan.source_radius,
        plan.source_depth,
        plan.source_volume,
        prof.repose,
        prof.discharge_coefficient,
        prof.stop_head,
        _onset_lags(prof),
        avalanche=plan.kind == "granular",
    )


def _onset_lags(prof: PourProfile) -> tuple[float, ...]:
    """The onset lags a profile's flow is planned for: 0 to its `onset_spread`, every ONSET_STEP."""
    return tuple(np.linspace(0.0, prof.onset_spread, int(round(prof.onset_spread / ONSET_STEP)) + 1))


def _fast_tilt(spill: float, prof: PourProfile) -> float:
    """Where the material's fast tilt ends (rad): `spill_margin` below its spill angle."""
    return max(0.0, spill - prof.spill_margin)


def up_cross(v: np.ndarray) -> np.ndarray:
    """The vertical crossed with v, (-v_y, v_x, 0): np.cross costs microseconds, and poses are built per tilt step."""
    return np.array([-float(v[1]), float(v[0]), 0.0])


def axis_rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix about a unit axis."""
    return pin.exp3(np.asarray(axis, float) * angle)


def pour_geometry(
    source_pose: pin.SE3, source_radius: float, source_height: float, target_xy: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pour direction b (horizontal, source -> target), tilt axis a = up x b and the lip point."""
    c = source_pose.translation
    b = np.array([target_xy[0] - c[0], target_xy[1] - c[1], 0.0])
    n = np.linalg.norm(b)
    if n < 1e-6:
        raise ValueError("source is above the target's centre")
    b /= n
    a = up_cross(b)
    lip = c + source_radius * b + source_height * UP
    return b, a, lip


def tilted(source_pose: pin.SE3, axis: np.ndarray, lip: np.ndarray, angle: float) -> pin.SE3:
    """The source pose turned by `angle` about the axis through the lip."""
    r = axis_rotation(axis, angle)
    return pin.SE3(r @ source_pose.rotation, lip + r @ (source_pose.translation - lip))


class PourPoseGenerator(Generator):
    """Upright poses of the held source with its lip over the target's opening, ready to tilt toward it.

    The lip goes `pour_plan(...).inset` from the target's axis toward the source and, upright, the
    source's base `clearance` above the target's rim; the staged pour then lowers the lip as it tilts.
    `lookahead_tilt` (None: the material's maximum tilt) is checked ahead along that same path.
    """

    def __init__(
        self,
        name: str,
        target_id: str,
        lookahead_tilt: float | None = None,
        clearance: float = 0.03,
        azimuths_deg: tuple[float, ...] = (0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180),
        check_ahead: bool = True,
    ) -> None:
        super().__init__(name)
        self.target_id = target_id
        self.lookahead_tilt = lookahead_tilt
        self.check_ahead = check_ahead
        self.clearance = clearance
        self.azimuths = [math.radians(a) for a in azimuths_deg]

    def candidates(self, start: PlanState, ctx: PlanContext) -> Iterator[Candidate]:
        """IK-pruned pour poses, the ones nearest the source's side of the target and the hand's heading first.

        Every pose is first tried with the nominal (lowest) lip profile; the poses where that tilt ran
        into something are tried again, after all of them, with the profile that keeps the palm above
        the target's rim (a higher lip at the tilts where the hand comes over it). Only when no pose can tilt
        at that height are the over-the-rim poses tried again with the whole pour lifted (RAISED_LIPS).
        """
        scene = start.scene
        if scene.held is None:
            raise fail(FailureCode.PreconditionFailed, "not holding a container", stage=self.name)
        src = scene.objects[scene.held.object_id]
        tgt = scene.objects[self.target_id]
        plan = held_pour_plan(scene, self.target_id, self.lookahead_tilt)
        rs = src.spec.footprint_radius
        t_xy = tgt.pose.translation[:2]
        tcp = ctx.robot.tcp_pose(start.q, ctx.ik.data)
        here = (tcp * scene.held.tcp_to_object).translation
        phi0 = math.atan2(here[1] - t_xy[1], here[0] - t_xy[0])
        tool_z = tcp.rotation[:, 2]
        t_obj = scene.held.tcp_to_object
        d_obj = t_obj.rotation[2, :]  # tool z in object coordinates
        tried = 0
        stats: dict[str, Any] = {}
        any_ik = False
        yielded = 0
        lookahead_failures: dict[str, int] = {}
        blockers: dict[str, int] = {}  # what the tilts ran into, body pair -> tilts
        headings = LOWERED_HEADINGS if can_lower(src.spec, tgt.spec) else ()
        offsets = sorted(self.azimuths, key=lambda a: abs(a) + ctx.jitter())

        def lowered_poses() -> Iterator[tuple[float, np.ndarray, np.ndarray, PourPlan, str]]:
            # Lowered (hand behind the source) first where the material asks for it: the shortest fall.
            for h in headings:
                low = held_pour_plan(scene, self.target_id, self.lookahead_tilt, lowered=h)  # built when reached
                for off in offsets:
                    b = -np.array([math.cos(phi0 + off), math.sin(phi0 + off), 0.0])
                    want = pin.rpy.rpyToMatrix(0.0, 0.0, h) @ b
                    yield off, b, want, low, f"lowered into the target, tool {math.degrees(h):+.0f} deg from the pour"

        def over_rim_poses(over: PourPlan) -> Iterator[tuple[float, np.ndarray, np.ndarray, PourPlan, str]]:
            for off in offsets:
                b = -np.array([math.cos(phi0 + off), math.sin(phi0 + off), 0.0])
                a = up_cross(b)
                # The tool along +a or -a: the side the hand already faces first, so the carry does not
                # swing the held container half a turn about the vertical (slip grows with that swing).
                for sigma in sorted((1.0, -1.0), key=lambda s: -s * float(a @ tool_z)):
                    yield off, b, sigma * a, over, f"tool z {'+' if sigma > 0 else '-'}a"

        def tier(
            pose_iter: Iterator[tuple[float, np.ndarray, np.ndarray, PourPlan, str]], over: PourPlan, note: str
        ) -> Iterator[Candidate]:
            """The candidates of one lip height: each pose with the plan `over` (or its lowered one), then the
            poses whose tilt ran into something with the palm-clearing lip at that height."""
            nonlocal tried, any_ik, yielded
            # A raised pose ranks after every pose at the profile's height.
            lift = 2 * math.pi * over.raised / RAISED_LIPS[0] if over.raised else 0.0
            retry: list[tuple[np.ndarray, str, float]] = []
            for off, b, want, pose_plan, what in pose_iter:
                centre = np.array([*t_xy, 0.0]) - (pose_plan.inset + rs) * b
                centre[2] = tgt.top_z + self.clearance + pose_plan.raised
                tried += 1
                yaw = math.atan2(want[1], want[0]) - math.atan2(d_obj[1], d_obj[0])
                obj_pose = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), centre)
                same_branch = ctx.solve_ik(obj_pose * t_obj.inverse(), start, stats=stats)
                if not same_branch:
                    continue
                any_ik = True
                label = f"azimuth {math.degrees(off):+.0f} deg, {what}{note}"
                for q in same_branch[:2]:
                    cost = abs(off) + 0.1 * float(np.linalg.norm(q - start.q)) + lift
                    why = self._tilt_fails(ctx, PlanState(q, scene), pose_plan, blockers)
                    if why is None:
                        yielded += 1
                        yield Candidate(PlanState(q, scene), cost, label)
                        continue
                    key = (why if pose_plan is over else f"{why} (lowered)") + note
                    lookahead_failures[key] = lookahead_failures.get(key, 0) + 1
                    if why == PATH_COLLIDES and pose_plan is over:
                        retry.append((q, label, cost))
            if retry:
                palm = held_pour_plan(scene, self.target_id, self.lookahead_tilt, clear_palm=True, raised=over.raised)
                if palm.lip_table == over.lip_table:
                    retry = []  # the palm asks nothing more: the same tilt would collide again
            for q, label, cost in retry:
                why = self._tilt_fails(ctx, PlanState(q, scene), palm, blockers)
                if why is None:
                    yielded += 1
                    yield Candidate(PlanState(q, scene), cost + math.pi, f"{label}, lip clears the palm")
                else:
                    key = f"{why} (lip clearing the palm){note}"
                    lookahead_failures[key] = lookahead_failures.get(key, 0) + 1

        yield from tier(itertools.chain(lowered_poses(), over_rim_poses(plan)), plan, "")
        # Only where no pose at the profile's height can tilt (clutter beside the target): the pour lifted over it.
        for raised in RAISED_LIPS:
            if yielded or not any_ik:
                break
            up = held_pour_plan(scene, self.target_id, self.lookahead_tilt, raised=raised)
            yield from tier(over_rim_poses(up), up, f", lip raised {100 * raised:.0f} cm")
        if any_ik and not yielded:
            reason = max(lookahead_failures, key=lookahead_failures.get)
            named = dict(sorted(blockers.items(), key=lambda kv: -kv[1]))
            if named:
                reason += ": " + top_blockers(named)
            raise fail(
                FailureCode.TargetUnreachable,
                f"no pour pose over {self.target_id} can tilt to {math.degrees(plan.max_tilt):.0f} deg ({reason})",
                stage=self.name,
                candidates_tried=tried,
                lips_raised_m=list(RAISED_LIPS),
                lookahead_failures=lookahead_failures,
                blocked_by=dict(named),
            )
        if not any_ik:
            raise ctx.unreachable(self.name, f"pour pose over {self.target_id}", stats, tgt.pose.translation)

    def _tilt_fails(self, ctx: PlanContext, state: PlanState, plan: PourPlan, blockers: dict[str, int]) -> str | None:
        """Why the whole tilt from this pose fails (the first failure's message, its contacts counted into
        `blockers`), or None when it does not."""
        if not self.check_ahead or plan.max_tilt <= 0:
            return None
        try:
            pour_path(ctx, state, pour_frame(ctx, state, self.target_id), plan, 0.0, plan.max_tilt, self.name)
        except FailureError as exc:
            for c in exc.failure.evidence.get("contacts", ()):
                count_blocker(blockers, c["body_a"], c["body_b"])
            return exc.failure.message
        return None


def held_pour_plan(
    scene: Any,
    target_id: str,
    tilt: float | None,
    hold_s: float | None = None,
    clear_palm: bool = False,
    lowered: float | None = None,
    raised: float = 0.0,
) -> PourPlan:
    """The held source's pour over a target: the nominal lip profile, the palm-clearing one, or the lowered one.

    The nominal profile keeps the source and fingers above the rim (the lowest lip, the shortest fall);
    the palm-clearing one is the fallback where the nominal tilt runs the palm into the rim; the lowered
    one (hand behind the source) takes the source into an open target. `raised` lifts either over-the-rim
    profile by one of RAISED_LIPS (clutter beside the target).
    """
    src, tgt = scene.objects[scene.held.object_id].spec, scene.objects[target_id].spec
    hand = scene.held.tcp_to_object.inverse() if clear_palm or lowered is not None else None  # TCP in source frame
    return pour_plan(src, tgt, tilt, hold_s, grasp_height(scene), hand, lowered=lowered, raised=raised)


def raised_lip(plan: PourPlan, lip_over_rim: float) -> float:
    """Which of RAISED_LIPS (0.0: none) an upright pour pose was made for, from its lip's height over the rim.

    `plan` is the nominal plan of that pour: its upright lip stands `lip_high` over the rim; a pose made for a
    raised pour stands one of RAISED_LIPS higher (half a step decides, so a few mm of IK residual do not).
    """
    if not RAISED_LIPS:
        return 0.0
    excess = lip_over_rim - plan.lip_high
    best = min((0.0, *RAISED_LIPS), key=lambda r: abs(excess - r))
    return best if abs(excess - best) < RAISED_LIPS[0] / 2 else 0.0


def lowered_heading(tool_z: np.ndarray, source_xy: np.ndarray, target_xy: np.ndarray) -> float | None:
    """The LOWERED_HEADINGS entry the tool's heading matches (within 20 deg) for a pour toward the target, else None."""
    line = math.atan2(target_xy[1] - source_xy[1], target_xy[0] - source_xy[0])
    if math.hypot(tool_z[0], tool_z[1]) < 1e-6:
        return None
    rel = math.atan2(tool_z[1], tool_z[0]) - line
    for h in LOWERED_HEADINGS:
        if abs(math.remainder(rel - h, 2 * math.pi)) < math.radians(20.0):
            return h
    return None


def grasp_height(scene: object) -> float | None:
    """Height of the TCP above the held object's base (where the fingers are), or None."""
    held = getattr(scene, "held", None)
    return float(held.tcp_to_object.inverse().translation[2]) if held is not None else None


def pour_frame(ctx: PlanContext, state: PlanState, target_id: str) -> tuple[pin.SE3, np.ndarray, np.ndarray, float]:
    """The held source's upright pose at this state, its tilt axis, its lip point and the target's rim height."""
    scene = state.scene
    src, tgt = scene.objects[scene.held.object_id], scene.objects[target_id]
    pose = ctx.robot.tcp_pose(state.q, ctx.ik.data) * scene.held.tcp_to_object
    _, a, lip = pour_geometry(pose, src.spec.footprint_radius, src.spec.proxy_height, tgt.pose.translation[:2])
    return pose, a, lip, tgt.top_z


def pour_pose(frame: tuple[pin.SE3, np.ndarray, np.ndarray, float], plan: PourPlan, tilt: float) -> pin.SE3:
    """The source's pose at a tilt: turned about its lip, the lip lowered to `plan.lip_height(tilt)`."""
    upright, a, lip, rim_z = frame
    pose = tilted(upright, a, lip, tilt)
    drop = max(0.0, (lip[2] - rim_z) - plan.lip_height(tilt))
    slide = -(plan.inset - plan.inset_at(tilt)) * up_cross(a)  # (a x up) toward the target as the inset shrinks
    return pin.SE3(pose.rotation, pose.translation - drop * UP + slide)


def pour_path(
    ctx: PlanContext,
    state: PlanState,
    frame: tuple[pin.SE3, np.ndarray, np.ndarray, float],
    plan: PourPlan,
    from_angle: float,
    angle: float,
    stage: str,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Waypoints from one tilt to another along the pour path, and the tilt profile."""
    t_inv = state.scene.held.tcp_to_object.inverse()
    dz = abs(plan.lip_height(angle) - plan.lip_height(from_angle)) + abs(
        plan.inset_at(angle) - plan.inset_at(from_angle)
    )
    n = max(
        1, int(math.ceil(max(abs(angle - from_angle) / ctx.settings.rotation_step, dz / ctx.settings.cartesian_step)))
    )
    angles = from_angle + (angle - from_angle) * np.arange(1, n + 1) / n
    poses = [pour_pose(frame, plan, th) * t_inv for th in angles]
    wps = follow_poses(ctx, state.scene, state.q, poses, stage, tilt_allowed=True)
    prof = np.concatenate([[from_angle], angles])
    return wps, prof


class StagedPour(Propagator):
    """Fast tilt to just below the spill angle (lowering the lip), a flow-limited tilt, hold, return upright.

    `tilt` and `hold_s` default (None) to the material class's; `max_rate` bounds the tilt rate.
    """

    def __init__(
        self,
        name: str,
        target_id: str,
        tilt: float | None,
        hold_s: float | None,
        max_rate: float,
        chunk: float = math.radians(10.0),
    ) -> None:
        super().__init__(name)
        self.target_id = target_id
        self.tilt = tilt
        self.hold_s = hold_s
        self.max_rate = max_rate
        self.chunk = chunk

    def forward(self, state: PlanState, ctx: PlanContext) -> Solution:
        """The whole pour from an upright pour pose back to it."""
        scene = state.scene
        if scene.held is None or self.target_id not in scene.objects:
            raise fail(FailureCode.PreconditionFailed, "pour needs a held container and a target", stage=self.name)
        src, tgt = scene.objects[scene.held.object_id], scene.objects[self.target_id]
        if can_lower(src.spec, tgt.spec):
            tcp = ctx.robot.tcp_pose(state.q, ctx.ik.data)
            here = (tcp * scene.held.tcp_to_object).translation[:2]
            heading = lowered_heading(tcp.rotation[:, 2], here, tgt.pose.translation[:2])
            if heading is not None:  # the pour pose generator chose a lowered pose
                low = held_pour_plan(scene, self.target_id, self.tilt, self.hold_s, lowered=heading)
                try:
                    return self._pour(state, ctx, low)
                except FailureError:
                    pass  # as from any pose: the plan over the rim, then the palm-clearing one
        plan = held_pour_plan(scene, self.target_id, self.tilt, self.hold_s)
        _, _, lip, rim_z = pour_frame(ctx, state, self.target_id)
        raised = raised_lip(plan, float(lip[2]) - rim_z)
        if raised:  # the pour pose generator lifted this pose over clutter: the pour is lifted with it
            plan = held_pour_plan(scene, self.target_id, self.tilt, self.hold_s, raised=raised)
        try:
            return self._pour(state, ctx, plan)
        except FailureError as exc:
            # As the pour pose generator does: a tilt that runs into something gets the palm-clearing lip.
            if exc.failure.message != PATH_COLLIDES:
                raise
            palm = held_pour_plan(scene, self.target_id, self.tilt, self.hold_s, clear_palm=True, raised=raised)
            if palm.lip_table == plan.lip_table:
                raise
            return self._pour(state, ctx, palm)

    def _pour(self, state: PlanState, ctx: PlanContext, plan: PourPlan) -> Solution:
        """The pour along one lip profile."""
        scene = state.scene
        frame = pour_frame(ctx, state, self.target_id)
        pieces: list[PathPiece] = []
        q = state.q
        schedule = flow_schedule(plan, self.max_rate)
        # The tilt: one fast move below the spill angle, then one flow-limited move on the flow model's schedule
        # (without a flow law: pieces of `chunk` at the class's slow rate).
        marks = [0.0]
        if plan.fast_tilt > 1e-3:
            marks.append(plan.fast_tilt)
        if plan.max_tilt > marks[-1]:
            n_slow = 1 if schedule is not None else max(1, int(math.ceil((plan.max_tilt - marks[-1]) / self.chunk)))
            marks += [marks[-1] + (plan.max_tilt - marks[-1]) * (k + 1) / n_slow for k in range(n_slow)]
        forward: list[tuple[np.ndarray, np.ndarray]] = []
        for k, (a0, a1) in enumerate(zip(marks[:-1], marks[1:], strict=True)):
            fast = k == 0 and plan.fast_tilt > 1e-3
            label = f"{self.name} / {'tilt to the spill angle' if fast else f'flow-limited tilt {k}'}"
            wps, prof = pour_path(ctx, PlanState(q, scene), frame, plan, a0, a1, label)
            limits = [(prof, self.max_rate, "tilt_rate_rad_s")]
            if not fast and schedule is not None:
                # The tilt never runs ahead of the schedule's clock: |d schedule_time / dt| <= 1.
                limits.append((schedule.time_at(prof), 1.0, "flow_schedule_s"))
            elif not fast:
                limits.append((prof, min(self.max_rate, plan.profile.slow_rate), "tilt_rate_rad_s"))
            pieces.append(PathPiece(label, "pour", wps, tilt_allowed=True, scene=scene, rate_limits=limits))
            forward.append((wps, prof))
            q = wps[-1]
        # The hold: as asked; else until the flow model says the flow has stopped, and the margin after it: the
        # model replayed along the tilt as it is timed (it follows the schedule from behind, so more has left
        # when it comes to rest than the schedule's own arrival leaves).
        flow_stop = self._flow_stop_s(ctx, scene, plan, pieces) if schedule is not None else None
        hold_s = plan.hold_s
        if self.hold_s is None and flow_stop is not None:
            hold_s = flow_stop + plan.profile.hold_margin_s
        event = PourEvent(scene.held.object_id, self.target_id)
        pieces.append(
            PathPiece(
                f"{self.name} / hold",
                "hold",
                np.array([q, q]),
                tilt_allowed=True,
                hold_s=hold_s,
                event=event,
                scene=scene,
            )
        )
        end_scene = scene.copy()
        event.apply(end_scene)
        # Back upright along the same path, one run. The tilt-rate bound is the material's: once the hold has
        # lasted until the flow model says the flow has stopped and the scene books the source empty, the way
        # back is bounded by the joint limits alone (the verifier spares the rate check only there).
        emptied = flow_stop is not None and hold_s >= flow_stop and end_scene.objects[event.source].spec.is_empty
        for k, (wps, prof) in enumerate(reversed(forward)):
            back = wps[::-1].copy()
            if k == len(forward) - 1:
                back[-1] = state.q
            pieces.append(
                PathPiece(
                    f"{self.name} / return upright {k + 1}",
                    "pour",
                    back,
                    tilt_allowed=True,
                    scene=end_scene,
                    rate_limits=[] if emptied else [(prof[::-1].copy(), self.max_rate, "tilt_rate_rad_s")],
                )
            )
        return Solution(pieces, PlanState(state.q.copy(), end_scene), cost=sum(p.length for p in pieces))

    @staticmethod
    def _flow_stop_s(ctx: PlanContext, scene: Any, plan: PourPlan, tilt: list[PathPiece]) -> float:
        """How long after the timed tilt the flow model's head falls to the profile's stop head (s).

        The tilt pieces are timed here as the plan's timing will time them (one rest-to-rest run; a slower retry
        there only leaves less standing over the lip) and the held source's tilt measured at every sample.
        """
        traj = parametrize(tilt, ctx.robot.joint_names, ctx.timing)
        obj = scene.held.tcp_to_object
        data = ctx.robot.new_data()
        tilts = np.array([tilt_of((ctx.robot.tcp_pose(q, data) * obj).rotation) for q in traj.q])
        return source_flow(plan).hold_after(tilts, traj.dt)
