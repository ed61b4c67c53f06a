"""Pouring stages: pour-pose generator (lip over the target's opening) and the staged tilt-and-hold."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pinocchio as pin

from bt_pour.failures import FailureCode, FailureError, fail
from bt_pour.motion.cartesian import follow_poses
from bt_pour.motion.context import PlanContext
from bt_pour.motion.path import PathPiece, PlanState, PourEvent, Solution
from bt_pour.motion.stages import Candidate, Generator, Propagator

UP = np.array([0.0, 0.0, 1.0])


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
    """Upright poses of the held source with its lip above the target's opening, ready to tilt toward it."""

    def __init__(
        self,
        name: str,
        target_id: str,
        lookahead_tilt: float | None = None,
        clearance: float = 0.03,
        lip_inset: float = 0.4,
        azimuths_deg: tuple[float, ...] = (0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180),
    ) -> None:
        super().__init__(name)
        self.target_id = target_id
        self.lookahead_tilt = lookahead_tilt
        self.clearance = clearance
        self.lip_inset = lip_inset
        self.azimuths = [math.radians(a) for a in azimuths_deg]

    def candidates(self, start: PlanState, ctx: PlanContext) -> Iterator[Candidate]:
        """IK-pruned pour poses, the ones nearest the source's side of the target first."""
        scene = start.scene
        if scene.held is None:
            raise fail(FailureCode.PreconditionFailed, "not holding a container", stage=self.name)
        src = scene.objects[scene.held.object_id]
        tgt = scene.objects[self.target_id]
        rs = src.spec.footprint_radius
        rt = tgt.spec.footprint_radius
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
            lip_xy = np.array([*t_xy, 0.0]) - self.lip_inset * rt * b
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
                    if self.lookahead_tilt:
                        try:
                            tilt_path(
                                ctx, state, pour_frame(ctx, state, self.target_id), self.lookahead_tilt, self.name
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
                f"no pour pose over {self.target_id} can tilt to {math.degrees(self.lookahead_tilt):.0f} deg "
                f"({reason})",
                stage=self.name,
                candidates_tried=tried,
                lookahead_failures=lookahead_failures,
            )
        if not any_ik:
            raise ctx.unreachable(self.name, f"pour pose over {self.target_id}", stats, tgt.pose.translation)


def pour_frame(ctx: PlanContext, state: PlanState, target_id: str) -> tuple[pin.SE3, np.ndarray, np.ndarray]:
    """The held source's upright pose at this state, its tilt axis and its lip point over the target."""
    scene = state.scene
    src, tgt = scene.objects[scene.held.object_id], scene.objects[target_id]
    pose = ctx.robot.tcp_pose(state.q, ctx.ik.data) * scene.held.tcp_to_object
    _, a, lip = pour_geometry(pose, src.spec.footprint_radius, src.spec.proxy_height, tgt.pose.translation[:2])
    return pose, a, lip


def tilt_path(
    ctx: PlanContext,
    state: PlanState,
    frame: tuple[pin.SE3, np.ndarray, np.ndarray],
    angle: float,
    stage: str,
    from_angle: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Waypoints turning the held source about its lip from `from_angle` to `angle`, and the tilt profile."""
    upright, a, lip = frame
    t_inv = state.scene.held.tcp_to_object.inverse()
    n = max(1, int(math.ceil(abs(angle - from_angle) / ctx.settings.rotation_step)))
    angles = from_angle + (angle - from_angle) * np.arange(1, n + 1) / n
    poses = [tilted(upright, a, lip, th) * t_inv for th in angles]
    wps = follow_poses(ctx, state.scene, state.q, poses, stage, tilt_allowed=True)
    return wps, np.concatenate([[from_angle], angles])


class StagedPour(Propagator):
    """Tilt toward the target in steps of at most `step`, dwell after each, hold at the final tilt, return upright."""

    def __init__(
        self,
        name: str,
        target_id: str,
        tilt: float,
        hold_s: float,
        max_rate: float,
        step: float = math.radians(30.0),
        dwell_s: float = 0.5,
    ) -> None:
        super().__init__(name)
        self.target_id = target_id
        self.tilt = tilt
        self.hold_s = hold_s
        self.max_rate = max_rate
        self.step = step
        self.dwell_s = dwell_s

    def forward(self, state: PlanState, ctx: PlanContext) -> Solution:
        """The whole pour from an upright pour pose back to it."""
        scene = state.scene
        if scene.held is None or self.target_id not in scene.objects:
            raise fail(FailureCode.PreconditionFailed, "pour needs a held container and a target", stage=self.name)
        pieces: list[PathPiece] = []
        n = max(1, int(math.ceil(self.tilt / self.step)))
        q = state.q
        prev = 0.0
        frame = pour_frame(ctx, state, self.target_id)
        for k in range(1, n + 1):
            goal = self.tilt * k / n
            wps, prof = tilt_path(ctx, PlanState(q, scene), frame, goal, f"{self.name} / tilt {k}", prev)
            pieces.append(
                PathPiece(
                    f"{self.name} / tilt {k}",
                    "pour",
                    wps,
                    tilt_allowed=True,
                    scene=scene,
                    rate_limits=[(prof, self.max_rate, "tilt_rate_rad_s")],
                )
            )
            q, prev = wps[-1], goal
            hold = self.hold_s if k == n else self.dwell_s
            event = PourEvent(scene.held.object_id, self.target_id) if k == n else None
            pieces.append(
                PathPiece(
                    f"{self.name} / hold {k}",
                    "hold",
                    np.array([q, q]),
                    tilt_allowed=True,
                    hold_s=hold,
                    event=event,
                    scene=scene,
                )
            )
        wps, prof = tilt_path(ctx, PlanState(q, scene), frame, 0.0, f"{self.name} / return upright", self.tilt)
        if float(np.max(np.abs(wps[-1] - state.q))) > 1e-3:
            raise fail(
                FailureCode.PlanningFailed, "returning upright did not come back to the pour pose", stage=self.name
            )
        wps[-1] = state.q
        pieces.append(
            PathPiece(
                f"{self.name} / return upright",
                "pour",
                wps,
                tilt_allowed=True,
                scene=scene,
                rate_limits=[(prof, self.max_rate, "tilt_rate_rad_s")],
            )
        )
        end_scene = scene.copy()
        pieces[-2].event.apply(end_scene)
        for p in pieces[-1:]:
            p.scene = end_scene
        return Solution(pieces, PlanState(state.q.copy(), end_scene), cost=sum(p.length for p in pieces))
