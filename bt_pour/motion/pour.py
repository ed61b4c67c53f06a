"""Pouring stages: pour-pose generator (lip over the target's opening) and the staged tilt-and-hold.

The pour's geometry is derived from the source (radius, height, fill), the target's opening and
the material class (`pour_plan`): the lip sits a stated height above the target's rim, inset from
the target's axis by the range of the stream it will pour; the tilt goes fast to just below the
spill angle, then at a rate that keeps the outflow at a design flow, up to a maximum tilt and a hold
per material class. These are the planner's own estimates (vessel walls, angle of repose, weir
coefficients), not read from any simulator.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, FailureError, fail
from bt_pour.motion import flow
from bt_pour.motion.cartesian import follow_poses
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PathPiece, PlanState, PourEvent, Solution
from bt_pour.motion.stages import Candidate, Generator, Propagator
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
BODY_MARGIN = 0.012  # the source's body stays this far above the target's rim while it descends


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

    def lip_height(self, tilt: float) -> float:
        """Lip height above the target's rim at a tilt: as low as the source's body clears the rim."""
        t = math.tan(min(max(tilt, 1e-3), math.radians(89.0)))
        need = (self.target_radius - self.inset + BODY_MARGIN) / t + BODY_MARGIN
        if tilt >= math.pi / 2:
            need = BODY_MARGIN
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
        }


def pour_plan(
    source: SceneObject, target: SceneObject, tilt: float | None = None, hold_s: float | None = None
) -> PourPlan:
    """Derive a pour's geometry from the source, the target's opening and the material class."""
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
    )
    return plan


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
        """IK-pruned pour poses, the ones nearest the source's side of the target first."""
        scene = start.scene
        if scene.held is None:
            raise fail(FailureCode.PreconditionFailed, "not holding a container", stage=self.name)
        src = scene.objects[scene.held.object_id]
        tgt = scene.objects[self.target_id]
        plan = pour_plan(src.spec, tgt.spec, self.lookahead_tilt)
        rs = src.spec.footprint_radius
        t_xy = tgt.pose.translation[:2]
        tcp = ctx.robot.tcp_pose(start.q, ctx.ik.data)
        here = (tcp * scene.held.tcp_to_object).translation
        phi0 = math.atan2(here[1] - t_xy[1], here[0] - t_xy[0])
        t_obj = scene.held.tcp_to_object
        d_obj = t_obj.rotation[2, :]  # tool z in object coordinates
        tried = 0
        stats: dict[str, int] = {}
        any_ik = False
        yielded = 0
        lookahead_failures: dict[str, int] = {}
        for off in sorted(self.azimuths, key=lambda a: abs(a) + ctx.jitter()):
            phi = phi0 + off
            outward = np.array([math.cos(phi), math.sin(phi), 0.0])
            b = -outward
            lip_xy = np.array([*t_xy, 0.0]) - plan.inset * b
            centre = lip_xy - rs * b
            centre[2] = tgt.top_z + self.clearance
            a = np.cross(UP, b)
            for sigma in (1.0, -1.0):
                tried += 1
                want = sigma * a
                yaw = math.atan2(want[1], want[0]) - math.atan2(d_obj[1], d_obj[0])
                obj_pose = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), centre)
                tcp_pose = obj_pose * t_obj.inverse()
                same_branch = ctx.solve_ik(tcp_pose, start, stats=stats)
                if not same_branch:
                    continue
                any_ik = True
                for q in same_branch[:2]:
                    state = PlanState(q, scene)
                    if self.check_ahead and plan.max_tilt > 0:
                        try:
                            pour_path(
                                ctx, state, pour_frame(ctx, state, self.target_id), plan, 0.0, plan.max_tilt, self.name
                            )
                        except FailureError as exc:
                            key = exc.failure.message
                            lookahead_failures[key] = lookahead_failures.get(key, 0) + 1
                            continue
                    label = f"azimuth {math.degrees(off):+.0f} deg, tool z {'+' if sigma > 0 else '-'}a"
                    yielded += 1
                    yield Candidate(state, abs(off) + 0.1 * float(np.linalg.norm(q - start.q)), label)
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
        src, tgt = scene.objects[scene.held.object_id], scene.objects[self.target_id]
        plan = pour_plan(src.spec, tgt.spec, self.tilt, self.hold_s)
        frame = pour_frame(ctx, state, self.target_id)
        pieces: list[PathPiece] = []
        q = state.q
        # The tilt schedule: one fast move below the spill angle, then chunks the flow limits.
        marks = [0.0]
        if plan.fast_tilt > 1e-3:
            marks.append(plan.fast_tilt)
        n_slow = max(1, int(math.ceil((plan.max_tilt - marks[-1]) / self.chunk))) if plan.max_tilt > marks[-1] else 0
        marks += [marks[-1] + (plan.max_tilt - marks[-1]) * (k + 1) / n_slow for k in range(n_slow)]
        path, path_tilt = [q], [0.0]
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
            path += list(wps[1:])
            path_tilt += list(prof[1:])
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
        back = np.array(path[::-1])
        back[-1] = state.q
        tilt_back = np.array(path_tilt[::-1])
        end_scene = scene.copy()
        event.apply(end_scene)
        pieces.append(
            PathPiece(
                f"{self.name} / return upright",
                "pour",
                back,
                tilt_allowed=True,
                scene=end_scene,
                rate_limits=[(tilt_back, self.max_rate, "tilt_rate_rad_s")],
            )
        )
        return Solution(pieces, PlanState(state.q.copy(), end_scene), cost=sum(p.length for p in pieces))
