"""Pouring stages: pour-pose generator (lip over the target's opening) and the staged tilt-and-hold.

The pour's geometry is derived from the source (radius, height, fill), the target's opening and
the material class (`pour_plan`): the lip sits a stated height above the target's rim, inset from
the target's axis by the range of the stream it will pour; the tilt goes fast to just below the
spill angle, then at a rate that keeps the outflow at a design flow, up to a maximum tilt and a hold
per material class. These are the planner's own estimates (vessel walls, angle of repose, weir
coefficients), not read from any simulator.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, FailureError, fail
from bt_pour.motion import flow
from bt_pour.motion.cartesian import PATH_COLLIDES, follow_poses
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PathPiece, PlanState, PourEvent, Solution
from bt_pour.motion.stages import Candidate, Generator, Propagator
from bt_pour.robot.spec import load_spec
from bt_pour.robot.urdf import FINGER_DEPTH, FINGER_THICKNESS, GRIPPER_BODY
from bt_pour.scene.description import MATERIAL_KINDS, SceneObject

UP = np.array([0.0, 0.0, 1.0])
WALL = 0.003  # the planner's estimate of a vessel's wall thickness (m)
BOTTOM = 0.005  # and of its bottom


@dataclass(frozen=True)
class PourProfile:
    """How one material class is poured (the planner's estimates, with their reasons)."""

    lip_height: float  # lip above the target's rim while material flows (m)
    design_flow: float | None  # outflow (m^3/s) the tilt rate is slowed to; None: a fixed slow rate
    slow_rate: float  # rad/s once the material moves, when there is no flow law (discrete pieces)
    max_tilt: float  # rad
    hold_s: float
    repose: float  # rad: the bulk's surface angle (0 for liquids)
    velocity_coefficient: float  # exit speed = Cv sqrt(2 g h)
    discharge_coefficient: float  # weir Cd
    edge_margin: float  # the stream stays this far inside the target's inner wall (m)
    spill_margin: float = math.radians(5.0)  # the fast tilt stops this far below the spill angle


PROFILES: dict[str, PourProfile] = {
    # 3 cm drop: the stream (head ~7 mm at 25 ml/s, ~0.33 m/s) reaches ~2.6 cm; 100+ deg empties a cup.
    "liquid": PourProfile(0.03, 25e-6, math.radians(30), math.radians(110), 1.5, 0.0, 0.9, 0.62, 0.008),
    # Beans and rice hold their surface at ~32 deg: the cup empties only past 90 + 32 deg.
    "granular": PourProfile(0.03, 30e-6, math.radians(30), math.radians(130), 2.5, math.radians(32), 0.6, 0.35, 0.008),
    # Eggs roll out one by one: low over the rim, a slow tilt, no stream.
    "discrete": PourProfile(0.012, None, math.radians(20), math.radians(120), 2.0, 0.0, 0.0, 0.0, 0.035),
}
PROFILES["none"] = PROFILES["liquid"]
BODY_MARGIN = 0.012  # the source's body (and, when the plan clears the hand, the palm) stays this far above the rim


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

    def lip_height(self, tilt: float) -> float:
        """Lip height above the target's rim at a tilt (interpolated from the smooth table)."""
        if not self.lip_table:
            return self.required_lip_height(tilt)
        return float(np.interp(math.degrees(tilt), np.arange(len(self.lip_table)), self.lip_table))

    def required_lip_height(self, tilt: float) -> float:
        """The lowest lip height at which the source and the fingers (and palm) clear the target's rim at a tilt.

        Each body point (relative to the lip: `depth` below it, `out` toward the target, `lat` off the
        plane of the pour) turns about the lip; a point that comes over the target's footprint must
        stay BODY_MARGIN above the rim.
        """
        c, s = math.cos(tilt), math.sin(tilt)
        need = 0.0
        reach = self.inset - self.target_radius - BODY_MARGIN  # the footprint's near edge, relative to the lip
        beside = self.target_radius + BODY_MARGIN
        for depth, out, lat in self.body_points:
            x = -depth * s + out * c
            z = -depth * c - out * s
            if x >= reach and lat <= beside:
                need = max(need, -z + BODY_MARGIN)
        return min(self.lip_high, max(self.lip_low, need))

    def poured_volume(self, tilt: float) -> float:
        """Volume (m^3) that has left the source by a tilt, quasi-statically."""
        v0 = self.source_volume
        return max(0.0, v0 - flow.capacity(self.source_radius, self.source_depth, tilt - self.profile.repose))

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


@functools.cache
def _palm_grid() -> np.ndarray:
    """Sample points of the gripper body's box in the TCP frame (the spec read once)."""
    tcp_z = float(load_spec().gripper.tcp_offset_xyz[2])
    sx, sy, sz = (v / 2 for v in GRIPPER_BODY["size"])
    cz = float(GRIPPER_BODY["xyz"][2]) - tcp_z
    return np.array(
        [
            (x, y, cz + z)
            for x in np.linspace(-sx, sx, 3)
            for y in np.linspace(-sy, sy, 5)
            for z in np.linspace(-sz, sz, 4)
        ]
    )


def pour_plan(
    source: SceneObject,
    target: SceneObject,
    tilt: float | None = None,
    hold_s: float | None = None,
    grasp_z: float | None = None,
    hand: pin.SE3 | None = None,
) -> PourPlan:
    """Derive a pour's geometry from the source, the target's opening, the material class and the grasp.

    With `hand` (the TCP pose in the source's frame) the lip profile also keeps the palm above the rim.
    """
    kind = MATERIAL_KINDS.get(source.material or "none", "none")
    prof = PROFILES.get(kind, PROFILES["liquid"])
    r_s = max(1e-3, source.footprint_radius - WALL)
    h_s = max(1e-3, source.proxy_height - BOTTOM)
    r_t = target.footprint_radius
    volume = source.fill * math.pi * r_s * r_s * h_s if kind in ("liquid", "granular") else 0.0
    if kind in ("liquid", "granular") and volume > 0:
        spill = flow.spill_angle(r_s, h_s, volume) + prof.repose
    elif kind == "discrete":
        spill = math.radians(65.0)  # pieces lying in the cup start to slide out past their friction angle
    else:
        spill = math.radians(45.0)
    fast = max(0.0, spill - prof.spill_margin)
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
        source.proxy_height + 0.03,
        speed,
        reach,
        r_s,
        h_s,
        r_t,
        volume,
        body_points(source, grasp_z, hand),
        hand is not None,
    )
    return replace(plan, lip_table=_smooth_lip_table(plan))


def _smooth_lip_table(plan: PourPlan) -> tuple[float, ...]:
    """Required lip heights per degree made non-increasing and smooth (a kinked path times slowly), never lower."""
    need = np.array([plan.required_lip_height(math.radians(d)) for d in range(181)])
    env = np.maximum.accumulate(need[::-1])[::-1]
    k = np.exp(-0.5 * (np.arange(-30, 31) / 10.0) ** 2)
    smooth = np.convolve(np.pad(env, 30, mode="edge"), k / k.sum(), mode="valid")
    smooth += max(0.0, float(np.max(env - smooth)))
    return tuple(float(v) for v in np.clip(smooth, plan.lip_low, plan.lip_high))


def transport_tilt_bound(source: SceneObject, cap: float = math.radians(12.0)) -> float:
    """Largest tilt a held container may have outside a pour: min(cap, spill angle - margin)."""
    kind = MATERIAL_KINDS.get(source.material or "none", "none")
    if kind not in ("liquid", "granular") or source.fill <= 0:
        return cap
    prof = PROFILES[kind]
    r_s = max(1e-3, source.footprint_radius - WALL)
    h_s = max(1e-3, source.proxy_height - BOTTOM)
    spill = flow.spill_angle(r_s, h_s, source.fill * math.pi * r_s * r_s * h_s) + prof.repose
    return min(cap, max(math.radians(2.0), spill - prof.spill_margin))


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
    a = np.cross(UP, b)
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
        the target's rim (a higher lip at the tilts where the hand comes over it).
        """
        scene = start.scene
        if scene.held is None:
            raise fail(FailureCode.PreconditionFailed, "not holding a container", stage=self.name)
        src = scene.objects[scene.held.object_id]
        tgt = scene.objects[self.target_id]
        plan = held_pour_plan(scene, self.target_id, self.lookahead_tilt)
        palm_plan: PourPlan | None = None  # computed only if a tilt collides
        rs = src.spec.footprint_radius
        t_xy = tgt.pose.translation[:2]
        tcp = ctx.robot.tcp_pose(start.q, ctx.ik.data)
        here = (tcp * scene.held.tcp_to_object).translation
        phi0 = math.atan2(here[1] - t_xy[1], here[0] - t_xy[0])
        tool_z = tcp.rotation[:, 2]
        t_obj = scene.held.tcp_to_object
        d_obj = t_obj.rotation[2, :]  # tool z in object coordinates
        tried = 0
        stats: dict[str, int] = {}
        any_ik = False
        yielded = 0
        lookahead_failures: dict[str, int] = {}
        retry: list[tuple[np.ndarray, str, float]] = []
        for off in sorted(self.azimuths, key=lambda a: abs(a) + ctx.jitter()):
            phi = phi0 + off
            outward = np.array([math.cos(phi), math.sin(phi), 0.0])
            b = -outward
            lip_xy = np.array([*t_xy, 0.0]) - plan.inset * b
            centre = lip_xy - rs * b
            centre[2] = tgt.top_z + self.clearance
            a = np.cross(UP, b)
            # The tool along +a or -a: the side the hand already faces first, so the carry does not
            # swing the held container half a turn about the vertical (slip grows with that swing).
            for sigma in sorted((1.0, -1.0), key=lambda s: -s * float(a @ tool_z)):
                tried += 1
                want = sigma * a
                yaw = math.atan2(want[1], want[0]) - math.atan2(d_obj[1], d_obj[0])
                obj_pose = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), centre)
                tcp_pose = obj_pose * t_obj.inverse()
                same_branch = ctx.solve_ik(tcp_pose, start, stats=stats)
                if not same_branch:
                    continue
                any_ik = True
                label = f"azimuth {math.degrees(off):+.0f} deg, tool z {'+' if sigma > 0 else '-'}a"
                for q in same_branch[:2]:
                    cost = abs(off) + 0.1 * float(np.linalg.norm(q - start.q))
                    why = self._tilt_fails(ctx, PlanState(q, scene), plan)
                    if why is None:
                        yielded += 1
                        yield Candidate(PlanState(q, scene), cost, label)
                        continue
                    lookahead_failures[why] = lookahead_failures.get(why, 0) + 1
                    if why == PATH_COLLIDES:
                        retry.append((q, label, cost))
        if retry:
            palm_plan = held_pour_plan(scene, self.target_id, self.lookahead_tilt, clear_palm=True)
            if palm_plan.lip_table == plan.lip_table:
                retry = []  # the palm asks nothing more: the same tilt would collide again
        for q, label, cost in retry:
            why = self._tilt_fails(ctx, PlanState(q, scene), palm_plan)
            if why is None:
                yielded += 1
                yield Candidate(PlanState(q, scene), cost + math.pi, f"{label}, lip clears the palm")
            else:
                key = f"{why} (lip clearing the palm)"
                lookahead_failures[key] = lookahead_failures.get(key, 0) + 1
        if any_ik and not yielded:
            reason = max(lookahead_failures, key=lookahead_failures.get)
            raise fail(
                FailureCode.TargetUnreachable,
                f"no pour pose over {self.target_id} can tilt to {math.degrees(plan.max_tilt):.0f} deg ({reason})",
                stage=self.name,
                candidates_tried=tried,
                lookahead_failures=lookahead_failures,
            )
        if not any_ik:
            raise ctx.unreachable(self.name, f"pour pose over {self.target_id}", stats, tgt.pose.translation)

    def _tilt_fails(self, ctx: PlanContext, state: PlanState, plan: PourPlan) -> str | None:
        """Why the whole tilt from this pose fails (the first failure's message), or None when it does not."""
        if not self.check_ahead or plan.max_tilt <= 0:
            return None
        try:
            pour_path(ctx, state, pour_frame(ctx, state, self.target_id), plan, 0.0, plan.max_tilt, self.name)
        except FailureError as exc:
            return exc.failure.message
        return None


def held_pour_plan(
    scene: Any, target_id: str, tilt: float | None, hold_s: float | None = None, clear_palm: bool = False
) -> PourPlan:
    """The held source's pour over a target: the nominal lip profile, or the one that also keeps the palm clear.

    The nominal profile keeps the source and fingers above the rim (the lowest lip, the shortest fall);
    the palm-clearing one is the fallback where the nominal tilt runs the palm into the rim.
    """
    src, tgt = scene.objects[scene.held.object_id].spec, scene.objects[target_id].spec
    hand = scene.held.tcp_to_object.inverse() if clear_palm else None  # the TCP in the source's frame
    return pour_plan(src, tgt, tilt, hold_s, grasp_height(scene), hand)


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
    return pin.SE3(pose.rotation, pose.translation - drop * UP)


def pour_path(
    ctx: PlanContext,
    state: PlanState,
    frame: tuple[pin.SE3, np.ndarray, np.ndarray, float],
    plan: PourPlan,
    from_angle: float,
    angle: float,
    stage: str,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Waypoints from one tilt to another along the pour path; the tilt and poured-volume profiles."""
    t_inv = state.scene.held.tcp_to_object.inverse()
    dz = abs(plan.lip_height(angle) - plan.lip_height(from_angle))
    n = max(
        1, int(math.ceil(max(abs(angle - from_angle) / ctx.settings.rotation_step, dz / ctx.settings.cartesian_step)))
    )
    angles = from_angle + (angle - from_angle) * np.arange(1, n + 1) / n
    poses = [pour_pose(frame, plan, th) * t_inv for th in angles]
    wps = follow_poses(ctx, state.scene, state.q, poses, stage, tilt_allowed=True)
    prof = np.concatenate([[from_angle], angles])
    return wps, prof, np.array([plan.poured_volume(th) for th in prof])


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
        plan = held_pour_plan(scene, self.target_id, self.tilt, self.hold_s)
        try:
            return self._pour(state, ctx, plan)
        except FailureError as exc:
            # As the pour pose generator does: a tilt that runs into something gets the palm-clearing lip.
            if exc.failure.message != PATH_COLLIDES:
                raise
            palm = held_pour_plan(scene, self.target_id, self.tilt, self.hold_s, clear_palm=True)
            if palm.lip_table == plan.lip_table:
                raise
            return self._pour(state, ctx, palm)

    def _pour(self, state: PlanState, ctx: PlanContext, plan: PourPlan) -> Solution:
        """The pour along one lip profile."""
        scene = state.scene
        frame = pour_frame(ctx, state, self.target_id)
        pieces: list[PathPiece] = []
        q = state.q
        # The tilt schedule: one fast move below the spill angle, then chunks the flow limits.
        marks = [0.0]
        if plan.fast_tilt > 1e-3:
            marks.append(plan.fast_tilt)
        n_slow = max(1, int(math.ceil((plan.max_tilt - marks[-1]) / self.chunk))) if plan.max_tilt > marks[-1] else 0
        marks += [marks[-1] + (plan.max_tilt - marks[-1]) * (k + 1) / n_slow for k in range(n_slow)]
        forward: list[tuple[np.ndarray, np.ndarray]] = []
        for k, (a0, a1) in enumerate(zip(marks[:-1], marks[1:], strict=True)):
            fast = k == 0 and plan.fast_tilt > 1e-3
            label = f"{self.name} / {'tilt to the spill angle' if fast else f'flow-limited tilt {k}'}"
            wps, prof, vol = pour_path(ctx, PlanState(q, scene), frame, plan, a0, a1, label)
            limits = [(prof, self.max_rate, "tilt_rate_rad_s")]
            if not fast:
                if plan.profile.design_flow is not None:
                    limits.append((vol, plan.profile.design_flow, "outflow_m3_s"))
                else:
                    limits.append((prof, min(self.max_rate, plan.profile.slow_rate), "tilt_rate_rad_s"))
            pieces.append(PathPiece(label, "pour", wps, tilt_allowed=True, scene=scene, rate_limits=limits))
            forward.append((wps, prof))
            q = wps[-1]
        event = PourEvent(scene.held.object_id, self.target_id)
        pieces.append(
            PathPiece(
                f"{self.name} / hold",
                "hold",
                np.array([q, q]),
                tilt_allowed=True,
                hold_s=plan.hold_s,
                event=event,
                scene=scene,
            )
        )
        end_scene = scene.copy()
        event.apply(end_scene)
        # Back upright along the same path, piece by piece (each joins the next at rest).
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
                    rate_limits=[(prof[::-1].copy(), self.max_rate, "tilt_rate_rad_s")],
                )
            )
        return Solution(pieces, PlanState(state.q.copy(), end_scene), cost=sum(p.length for p in pieces))
