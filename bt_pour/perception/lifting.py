"""Lifting: detections + aligned depth + extrinsics -> base-frame objects with cylinder or box proxies.

Per detection: the depth pixels of its mask (or, for a box-only detector, those near the median depth
of the box's centre), deprojected and moved to the base frame with T_base_camera; the robot's own
links are filtered out (its joint state and collision proxies, as MoveIt's self filter does); then a
proxy is fitted: a cylinder's radius from the silhouette width at the object's depth, its axis by a
fixed-radius circle fit to the visible surface, a box's footprint from the oriented rectangle of its
points; the height from the top surface. Anything wrong (no depth in a box, an object off the table)
raises a structured failure naming the detection; callers inject all objects or none.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from bt_pour.failures import FailureCode, fail
from bt_pour.perception.camera import CameraModel
from bt_pour.perception.detection import Detection
from bt_pour.scene.description import SceneObject, Table

# Detector label -> scene class (COCO names included for a stock YOLO); anything else is an obstacle proxy.
LABEL_CLASSES: dict[str, str] = {
    "cup": "cup",
    "mug": "mug",
    "glass": "glass",
    "wine glass": "glass",
    "bowl": "bowl",
    "bottle": "bottle",
    "pitcher": "pitcher",
    "jug": "jug",
    "vase": "jug",
    "fruit": "fruit",
    "apple": "fruit",
    "orange": "fruit",
    "banana": "fruit",
    "box": "box",
    "book": "box",
    "cell phone": "box",
    "obstacle": "obstacle",
}
BOX_CLASSES = frozenset({"box", "obstacle"})
MIN_POINTS = 30  # fewer valid depth pixels than this in a detection: its depth box is empty
# A segment mostly on the arm whose remnant is this small is the arm (its visuals reach past its proxies); a real
# object under the arm (a tall box) keeps thousands of points.
ROBOT_MOSTLY, ROBOT_REMNANT = 0.5, 500
ABOVE_TABLE_M = 0.006  # points closer to the table top than this belong to the table
MAX_HEIGHT_M = 1.0  # tallest proxy a scene holds
STANDING_M = 0.05  # an object has points this close to the table (it stands on it)
# A segment whose foot does not show stands behind something nearer when, under most of its lowest pixels, the image
# holds a surface at least this much nearer to the camera (a bottle in front of a tall box): it is kept, down to the
# table, rather than taken for a surface floating inside or on top of something.
OCCLUDER_NEARER_M = 0.03
OCCLUDED_COLUMNS = 0.5  # share of the segment's columns whose foot is hidden so
BELOW_PX = (2, 8)  # rows under a column's lowest pixel where the occluder is looked for
# ... and only a segment one thing could make: a footprint reaching further from its centre than this (the largest
# object a kitchen table holds, a 30 x 20 cm tray) is several things fused, which no proxy of one would be.
HIDDEN_FOOT_REACH_M = 0.18
GAUSS_TAIL_RATIO = 0.3173  # P(x > mu + sigma) / P(x > mu) for a Gaussian
# The bound this pipeline states for a perceived radius (a box's half-width), m: the size errors measured on the
# harness's trial worlds (bench/results_perception_trials_after.md, 50 worlds, 232 objects, colour detector) lie
# in -6.3 .. +3.1 mm (p5 / p95 of the worst class); a t4 cup was seen 5.2 mm narrow. Rounded up to 7 mm.
SIZE_UNCERTAINTY_M = 0.007
# A proxy the robot's body runs into at the look's joint state is cut from the robot's side until it stands this clear
# of the robot's proxies (just over the planner's 4 mm padding, so the pose the robot was seen in stays one it can
# plan from), its far side kept, down to BODY_CLEAR_FLOOR of its width; deeper than that, it is dropped.
BODY_CLEARANCE_M = 0.005
BODY_CLEAR_FLOOR = 0.5


@dataclass
class PerceivedObject:
    """An object the camera found, in the base frame, with the proxy the planner will use."""

    id: str
    object_class: str
    label: str
    color: str | None
    position: tuple[float, float]
    yaw: float
    height: float
    radius: float | None = None
    size: tuple[float, float, float] | None = None
    score: float = 0.0
    detector: str = ""
    points: int = 0
    box: tuple[int, int, int, int] = (0, 0, 0, 0)
    evidence: dict[str, Any] = field(default_factory=dict)

    def scene_object(self) -> SceneObject:
        """The scene-file object this becomes (no material: the camera does not know what is inside)."""
        data: dict[str, Any] = {
            "id": self.id,
            "class": self.object_class,
            "position": [round(self.position[0], 5), round(self.position[1], 5)],
            "yaw": round(self.yaw, 5),
            "color": self.color if self.color not in (None, "unknown") else None,
            "description": f"perceived by the {self.detector} detector as {self.label!r} (score {self.score:.2f})",
            "size_uncertainty": SIZE_UNCERTAINTY_M,
        }
        if self.size is not None:
            data["size"] = [round(v, 5) for v in self.size]
        else:
            data["radius"] = round(float(self.radius), 5)
            data["height"] = round(self.height, 5)
        if "label" in SceneObject.model_fields:  # the open-vocabulary name (issue 13's field), when the scene has it
            data["label"] = self.label
        return SceneObject.model_validate(data)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready summary."""
        out: dict[str, Any] = {
            "id": self.id,
            "class": self.object_class,
            "label": self.label,
            "color": self.color,
            "position": [round(v, 4) for v in self.position],
            "yaw_deg": round(math.degrees(self.yaw), 2),
            "height": round(self.height, 4),
            "score": round(self.score, 3),
            "detector": self.detector,
            "points": self.points,
            "box": list(self.box),
        }
        if self.size is not None:
            out["size"] = [round(v, 4) for v in self.size]
        else:
            out["radius"] = round(float(self.radius), 4)
        if self.evidence.get("foot_hidden"):
            out["foot_hidden"] = True
        if self.evidence.get("body_cleared_by"):
            out["body_cleared_by"] = self.evidence["body_cleared_by"]  # cut clear of the robot's body (share)
        if self.evidence.get("edge_loss_mm"):
            out["edge_loss_mm"] = self.evidence["edge_loss_mm"]  # the detector's stated loss, added to the width
        if self.evidence.get("cut_by_border"):
            out["cut_by_border"] = self.evidence["cut_by_border"]
            out["visible_fraction"] = self.evidence.get("visible_fraction")
        return out


class RobotSelfFilter:
    """Tells whether points lie on the robot (within a margin of its collision proxies at its joint state)."""

    def __init__(
        self,
        robot: Any,
        q: np.ndarray,
        margin: float = 0.02,
        viewpoint: np.ndarray | None = None,
        range_bound: float = 0.0,
    ) -> None:
        """`viewpoint` (the camera's position, base frame) and `range_bound` (a relative range error) make the test
        ray-aware: a point is on the robot if its ray from the viewpoint meets the robot within that share of its
        range either way (a depth error moves a pixel's point along its ray, not across it)."""
        import coal
        import pinocchio as pin

        self.margin = margin
        self.viewpoint = None if viewpoint is None else np.asarray(viewpoint, float).reshape(3)
        self.range_bound = float(range_bound)
        data = robot.model.createData()
        gdata = robot.collision_model.createData()
        pin.updateGeometryPlacements(robot.model, data, robot.collision_model, gdata, np.asarray(q, float))
        self._geoms = [
            (g.geometry, coal.Transform3s(gdata.oMg[k].rotation, gdata.oMg[k].translation))
            for k, g in enumerate(robot.collision_model.geometryObjects)
        ]
        # world-frame boxes round each proxy (grown by the margin): only points inside one get exact distances
        self._boxes = [_world_box(shape, pose, margin) for shape, pose in self._geoms]
        self._lo = np.min([b[0] for b in self._boxes], axis=0)
        self._hi = np.max([b[1] for b in self._boxes], axis=0)

    def on_robot(self, points: np.ndarray) -> np.ndarray:
        """Per point of one segment: whether it lies within the margin of a robot proxy (exact distances to the
        primitive shapes); with a viewpoint and a range bound, and if some of the segment's points are on the robot
        where they are (it is, at least in part, the robot's image), whether any point of its ray within that bound
        is. A segment none of whose points touch the robot keeps them all: a cup beside the base is not widened
        into it along the rays."""
        pts = np.asarray(points, float).reshape(-1, 3)
        exact = self.near(pts)
        if self.viewpoint is None or self.range_bound <= 0.0 or not exact.any():
            return exact
        hit = exact.copy()
        rays = pts - self.viewpoint
        far = float(np.linalg.norm(rays, axis=1).max()) if len(pts) else 0.0
        # samples along each ray a margin apart at the farthest point: a ray that crosses a proxy's margin shell
        # is caught unless it only grazes it (the worst case keeps ~0.87 of the margin)
        n = max(1, int(math.ceil(self.range_bound * far / self.margin)))
        for s in np.linspace(-self.range_bound, self.range_bound, 2 * n + 1):
            todo = np.flatnonzero(~hit)
            if len(todo) == 0:
                break
            hit[todo] = self.near(self.viewpoint + rays[todo] * (1.0 + s))
        return hit

    def near(self, pts: np.ndarray) -> np.ndarray:
        """Per point: whether it lies within the margin of a robot proxy where it is (not along its ray)."""
        pts = np.asarray(pts, float).reshape(-1, 3)
        near = np.zeros(len(pts), dtype=bool)
        candidates = np.nonzero(np.all((pts >= self._lo) & (pts <= self._hi), axis=1))[0]
        if len(candidates) == 0:
            return near
        sub = pts[candidates]
        hit = np.zeros(len(sub), dtype=bool)
        for (shape, pose), (lo, hi) in zip(self._geoms, self._boxes, strict=True):
            idx = np.nonzero(~hit & np.all((sub >= lo) & (sub <= hi), axis=1))[0]
            if len(idx) == 0:
                continue
            local = (sub[idx] - np.asarray(pose.getTranslation())) @ np.asarray(pose.getRotation())
            hit[idx] = _distance_to_shape(shape, local) < self.margin
        near[candidates] = hit
        return near

    def touching(self, shape: Any, pose: Any, clearance: float) -> np.ndarray | None:
        """Where (the base-frame origin of the robot proxy) a coal shape at a pose (base frame) comes within
        `clearance` of the robot at the filter's joint state, or None if it stays clear of every proxy."""
        import coal

        lo, hi = _world_box(shape, pose, clearance)
        if np.any(hi < self._lo - self.margin) or np.any(lo > self._hi + self.margin):
            return None
        request, result = coal.CollisionRequest(), coal.CollisionResult()
        request.security_margin = clearance
        for geom, at in self._geoms:
            result.clear()
            if coal.collide(shape, pose, geom, at, request, result):
                return np.asarray(at.getTranslation(), float)
        return None


def _cut(obj: PerceivedObject, away: np.ndarray, scale: float) -> PerceivedObject:
    """The object with its width along `away` (a unit xy direction from what it must clear) scaled, its far side
    kept: a cylinder's radius shrinks and its axis moves away by as much; a box loses depth on the side facing
    the direction's opposite (its local axis most along `away`)."""
    x, y = obj.position
    if obj.size is None:
        r = float(obj.radius)
        return dataclasses.replace(
            obj, radius=r * scale, position=(x + away[0] * r * (1 - scale), y + away[1] * r * (1 - scale))
        )
    axes = np.array([[math.cos(obj.yaw), math.sin(obj.yaw)], [-math.sin(obj.yaw), math.cos(obj.yaw)]])
    k = int(np.argmax(np.abs(axes @ away)))
    sign = 1.0 if float(axes[k] @ away) >= 0 else -1.0
    size = list(obj.size)
    shift = size[k] * (1 - scale) / 2
    size[k] *= scale
    return dataclasses.replace(
        obj, size=(size[0], size[1], size[2]), position=(x + sign * axes[k][0] * shift, y + sign * axes[k][1] * shift)
    )


def _world_box(shape: Any, pose: Any, margin: float) -> tuple[np.ndarray, np.ndarray]:
    """The axis-aligned world box round a coal shape at a pose, grown by `margin`."""
    shape.computeLocalAABB()
    lo, hi = np.asarray(shape.aabb_local.min_), np.asarray(shape.aabb_local.max_)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    world = corners @ np.asarray(pose.getRotation()).T + np.asarray(pose.getTranslation())
    return world.min(axis=0) - margin, world.max(axis=0) + margin


def _distance_to_shape(shape: Any, local: np.ndarray) -> np.ndarray:
    """Signed distance of points (in the shape's frame) to a coal primitive; its bounding box for other shapes."""
    kind = type(shape).__name__
    if kind == "Sphere":
        return np.linalg.norm(local, axis=1) - shape.radius
    if kind == "Capsule":
        h = shape.halfLength
        axis = np.zeros_like(local)
        axis[:, 2] = np.clip(local[:, 2], -h, h)
        return np.linalg.norm(local - axis, axis=1) - shape.radius
    if kind == "Cylinder":
        radial = np.hypot(local[:, 0], local[:, 1]) - shape.radius
        axial = np.abs(local[:, 2]) - shape.halfLength
        outside = np.hypot(np.maximum(radial, 0.0), np.maximum(axial, 0.0))
        return np.where((radial < 0) & (axial < 0), np.maximum(radial, axial), outside)
    if kind == "Box":
        q = np.abs(local) - np.asarray(shape.halfSide)
        return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)
    shape.computeLocalAABB()
    box = shape.aabb_local
    lo, hi = np.asarray(box.min_), np.asarray(box.max_)
    q = np.maximum(lo - local, local - hi)
    return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)


class Lifter:
    """Turns detections and the aligned depth into base-frame objects (all of them, or a structured failure)."""

    def __init__(
        self,
        camera: CameraModel,
        table: Table,
        self_filter: RobotSelfFilter | None = None,
        known_radius: Callable[[tuple[float, float]], float | None] | None = None,
        edge_loss: bool = False,
        body_clear: bool = False,
    ) -> None:
        camera.require_extrinsic(stage="lifting")
        # Whether a detection's stated edge loss is added back to a cylinder's silhouette width.
        self.edge_loss = edge_loss
        # Whether proxies are cleared of the robot's body at the look's joint state (`_clear_of_body`).
        self.body_clear = body_clear
        self.camera = camera
        self.table = table
        self.self_filter = self_filter
        # An object's stated radius by where it stands (the scene file's): a cylinder the image border cuts is
        # fitted with it, its centre from the arc that shows (its visible width says nothing of its size).
        self.known_radius = known_radius
        rx, ry = camera.intrinsics.ray_grid()
        self._rx, self._ry = np.ascontiguousarray(rx), np.ascontiguousarray(ry)

    def lift(
        self,
        detections: list[Detection],
        depth: np.ndarray,
        previous: dict[str, tuple[str, tuple[float, float]]] | None = None,
    ) -> tuple[list[PerceivedObject], list[dict[str, Any]]]:
        """The objects (with ids, see `assign_ids`), and what was set aside (robot links); FailureError on bad input."""
        objects, skipped = [], []
        for k, det in enumerate(detections):
            pts, n_valid = self._points(det, depth, k)
            where = {"detection": k, "label": det.label, "box": list(det.box)}
            if self.self_filter is not None:
                # A segment may join the arm and an object behind or below it (a tall box under the raised
                # arm): drop the arm's points and keep the object if enough of it stands on the table.
                on = self.self_filter.on_robot(pts)
                left = len(pts) - int(on.sum())
                if left < MIN_POINTS or (on.mean() > ROBOT_MOSTLY and left < ROBOT_REMNANT):
                    skipped.append(
                        {**where, "reason": "the robot itself", "points_on_robot": f"{int(on.sum())}/{len(pts)}"}
                    )
                    continue
                robot_share = float(on.mean()) if len(on) else 0.0
                pts = pts[~on]
            else:
                robot_share = 0.0
            hidden_foot = False
            if not (pts[:, 2] < self.table.height + STANDING_M).any():
                # Nothing shows near the table: a surface seen inside or on top of another object (a bottle's
                # content), a part of the robot the self filter did not reach, or a thing whose foot is hidden
                # behind something nearer. Only the last may stand there, and the planner must keep clear of it.
                hidden_foot = self._foot_hidden(det, depth)
                if not hidden_foot:
                    skipped.append(
                        {**where, "reason": f"floating: no point within {STANDING_M * 100:.0f} cm of the table"}
                    )
                    continue
            obj = self._fit(det, pts, n_valid, depth, k)
            if hidden_foot:
                if _reach(obj) > HIDDEN_FOOT_REACH_M:
                    skipped.append(
                        {**where, "reason": f"floating, and {_reach(obj):.2f} m across its centre: not one thing"}
                    )
                    continue
                obj.evidence["foot_hidden"] = True  # seen above an occluder: its proxy reaches down to the table
            if robot_share > 0:
                obj.evidence["robot_share"] = round(robot_share, 3)  # its segment ran into the arm's image
            if self.self_filter is not None and self._inside_robot(obj):
                # What is left of a segment may still be the arm (its visuals are wider than its proxies in
                # places): a proxy the robot's own body runs through cannot be a thing on the table.
                skipped.append({**where, "reason": "the robot itself (its body runs through the proxy)"})
                continue
            self._border_cut(obj, det, depth.shape)
            if obj.evidence.get("cut_by_border") and obj.radius is not None:
                self._refit_cut(obj, pts)
            objects.append(obj)
        objects = self._untangle(objects, skipped)
        if self.body_clear and self.self_filter is not None:
            objects = self._clear_of_body(objects, skipped)
        assign_ids(objects, previous)
        for obj in objects:
            self._check_on_table(obj)
        return objects, skipped

    def _foot_hidden(self, det: Detection, depth: np.ndarray) -> bool:
        """Whether a segment's lowest pixels sit above a nearer surface in most of its columns (its foot is occluded
        by something on the table; the arm in front of an object says nothing of where it stands).

        Per column of the mask (a box-only detection: of the box), the depth at the lowest pixel against the nearest
        valid depth a few rows under it: an occluder in front hides the foot, the table behind shows it.
        """
        h, w = depth.shape
        x0, y0, x1, y1 = (int(v) for v in det.box)
        x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, w), min(y1, h)
        region = det.mask[y0:y1, x0:x1] if det.mask is not None else np.ones((y1 - y0, x1 - x0), dtype=bool)
        region = region & (depth[y0:y1, x0:x1] > 0)
        cols = np.flatnonzero(region.any(axis=0))
        if len(cols) == 0:
            return False
        lowest = y0 + (region.shape[0] - 1 - np.argmax(region[::-1, cols], axis=0))
        occluders: list[tuple[int, int]] = []
        for c, r in zip((x0 + cols).tolist(), lowest.tolist(), strict=True):
            rows = np.arange(min(r + BELOW_PX[0], h), min(r + BELOW_PX[1], h))
            below = depth[rows, c]
            near = np.flatnonzero((below > 0) & (below < float(depth[r, c]) - OCCLUDER_NEARER_M))
            if len(near):
                occluders.append((int(rows[near[0]]), c))
        if len(occluders) < OCCLUDED_COLUMNS * len(cols):
            return False
        if self.self_filter is not None:
            rr, cc = np.array(occluders).T
            zz = depth[rr, cc].astype(np.float64)
            cam = np.stack([self._rx[rr, cc] * zz, self._ry[rr, cc] * zz, zz], axis=1)
            on_table = ~self.self_filter.on_robot(self.camera.to_base(cam))
            return int(on_table.sum()) >= OCCLUDED_COLUMNS * len(cols)
        return True

    def _untangle(self, objects: list[PerceivedObject], skipped: list[dict[str, Any]]) -> list[PerceivedObject]:
        """Objects the lifting made that cannot be separate things as they are: a surface inside a vessel below its
        rim is its contents (a liquid's surface), a piece whose centre lies inside another is a fragment of it;
        two neighbours whose proxies overlap a little (each one's size error) are told apart by shrinking the one
        seen less (at most by a quarter); two that overlap more become one enclosing obstacle (the planner keeps
        clear of both, never of neither)."""
        from bt_pour.scene.description import CONTAINER_CLASSES
        from bt_pour.scene.footprint import overlap

        z = self.table.height
        kept: list[PerceivedObject] = []
        for obj in sorted(objects, key=lambda o: -o.points):
            hosts = [k for k in kept if overlap(_prints(obj, z), _prints(k, z))]
            if not hosts:
                kept.append(obj)
                continue
            host = hosts[0]
            if math.dist(obj.position, host.position) < _reach(host):
                why = (
                    "the contents of"
                    if host.object_class in CONTAINER_CLASSES and obj.height <= host.height + 0.01
                    else "a fragment of"
                )
                skipped.append({"label": obj.label, "box": list(obj.box), "reason": f"{why} {host.label} (lifting)"})
                continue
            shrunk = _shrunk_clear_of(obj, hosts, z)
            if shrunk is not None:
                kept.append(shrunk)
                continue
            merged = _enclosing(host, obj)
            if any(overlap(_prints(merged, z), _prints(k, z)) for k in kept if k is not host):
                skipped.append({"label": obj.label, "box": list(obj.box), "reason": f"tangled with {host.label}"})
                continue
            skipped.append({"label": obj.label, "box": list(obj.box), "reason": f"merged with {host.label}"})
            kept[kept.index(host)] = merged
        return kept

    # -- points -----------------------------------------------------------------------------------
    def _points(self, det: Detection, depth: np.ndarray, k: int) -> tuple[np.ndarray, int]:
        h, w = depth.shape
        x0, y0, x1, y1 = (int(v) for v in det.box)
        x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, w), min(y1, h)
        where = f"detection {k} ({det.label!r}, box {list(det.box)})"
        if x1 <= x0 or y1 <= y0:
            raise fail(
                FailureCode.PerceptionFailed,
                f"{where} lies outside the image",
                stage="lifting",
                field=f"detections[{k}]",
            )
        region = det.mask[y0:y1, x0:x1] if det.mask is not None else np.ones((y1 - y0, x1 - x0), dtype=bool)
        z = depth[y0:y1, x0:x1]
        ok = region & (z > 0)
        if det.mask is None and ok.sum() >= MIN_POINTS:
            # a box also holds background: keep pixels near the median depth of its central part
            cy0, cy1 = (y1 - y0) // 4, 3 * (y1 - y0) // 4 + 1
            cx0, cx1 = (x1 - x0) // 4, 3 * (x1 - x0) // 4 + 1
            centre = z[cy0:cy1, cx0:cx1]
            if (centre > 0).sum() >= 5:
                z_med = float(np.median(centre[centre > 0]))
                width_m = (x1 - x0) * z_med / self.camera.intrinsics.fx
                ok &= np.abs(z - z_med) < max(0.6 * width_m, 0.05)
        n_valid = int(ok.sum())
        if n_valid < MIN_POINTS:
            raise fail(
                FailureCode.PerceptionFailed,
                f"{where} has no usable depth ({n_valid} valid pixels, need {MIN_POINTS}): empty depth box",
                stage="lifting",
                field=f"detections[{k}]",
                valid_pixels=n_valid,
            )
        zz = z[ok]
        cam = np.stack([self._rx[y0:y1, x0:x1][ok] * zz, self._ry[y0:y1, x0:x1][ok] * zz, zz], axis=1).astype(
            np.float64
        )
        base = self.camera.to_base(cam)
        base = base[base[:, 2] > self.table.height + ABOVE_TABLE_M]
        if len(base) < MIN_POINTS // 2:
            raise fail(
                FailureCode.PerceptionFailed,
                f"{where}: only {len(base)} of its depth points stand above the table",
                stage="lifting",
                field=f"detections[{k}]",
            )
        return base, n_valid

    # -- proxies ----------------------------------------------------------------------------------
    def _fit(self, det: Detection, pts: np.ndarray, n_valid: int, depth: np.ndarray, k: int) -> PerceivedObject:
        cls = LABEL_CLASSES.get(det.label.lower(), "obstacle")
        table_z = self.table.height
        height, sigma_v = self._top_height(pts)
        common = {
            "id": "",
            "object_class": cls,
            "label": det.label,
            "color": det.color,
            "score": float(det.score),
            "detector": det.detector,
            "points": int(len(pts)),
            "box": tuple(int(v) for v in det.box),
        }
        if cls in BOX_CLASSES:
            upper = pts[pts[:, 2] > table_z + 0.3 * height, :2]
            # the top face shows the whole footprint but holds few of the points (the side faces facing
            # the camera hold most): its extent is taken on its own, then joined with the sides'
            top = pts[pts[:, 2] > table_z + height - max(0.01, 2.5 * sigma_v), :2]
            centre, sides, yaw = _oriented_extent(
                upper if len(upper) >= 10 else pts[:, :2], top if len(top) >= 30 else None
            )
            sx, sy = max(sides[0], 0.01), max(sides[1], 0.01)
            if sy > sx:  # the box's x is its long side
                sx, sy, yaw = sy, sx, (yaw + math.pi) % math.pi - math.pi / 2
            return PerceivedObject(
                position=(float(centre[0]), float(centre[1])),
                yaw=yaw,
                height=height,
                size=(sx, sy, max(height, 0.01)),
                **common,
            )
        side = pts[(pts[:, 2] > table_z + 0.1 * height) & (pts[:, 2] < table_z + 0.9 * height), :2]
        if len(side) < 10:
            side = pts[:, :2]
        seen = radius = self._lateral_radius(side)
        evidence: dict[str, Any] = {"silhouette_radius": round(float(seen), 4)}
        if self.edge_loss and det.edge_loss_px > 0:
            # the pixels the mask lacks at each shaded edge, at the object's own depth (an edge the image border
            # cuts lacks none: the border, not the shading, ends the mask there)
            x0, _, x1, _ = det.box
            edges = int(x0 > 0) + int(x1 < self.camera.intrinsics.width)
            T = self.camera.T_base_camera
            z_cam = float(np.median((pts - T.translation) @ T.rotation[:, 2]))
            radius += 0.25 * edges * det.edge_loss_px * z_cam / self.camera.intrinsics.fx
            evidence["edge_loss_mm"] = round(1000 * float(radius - seen), 2)
        centre = self._circle_centre(side, radius)
        return PerceivedObject(
            position=(float(centre[0]), float(centre[1])),
            yaw=0.0,
            height=max(height, 0.01),
            radius=float(np.clip(radius, 0.01, 0.5)),
            evidence=evidence,
            **common,
        )

    def _clear_of_body(self, objects: list[PerceivedObject], skipped: list[dict[str, Any]]) -> list[PerceivedObject]:
        """Proxies cleared of the robot's body at the look's joint state: nothing stands where the robot is, so a
        proxy reaching into it holds something that is not there (the arm's image or a raised patch of table joined
        to its segment). It is cut from the robot's side until it stands `BODY_CLEARANCE_M` clear of the robot's
        proxies, its far side where the camera put it, at most to `BODY_CLEAR_FLOOR` of its width; one the body
        runs through deeper than that is dropped. A top the image cut off is checked at its visible height (the
        tallest-a-scene-holds guess above it says nothing of where the robot is)."""
        from bt_pour.scene.footprint import largest_scale

        assert self.self_filter is not None
        body = self.self_filter
        kept = []
        for obj in objects:
            height = float(obj.evidence.get("visible_height", obj.height))
            robot_at = body.touching(*self._proxy(obj, height), BODY_CLEARANCE_M)
            if robot_at is None:
                kept.append(obj)
                continue
            away = np.asarray(obj.position, float) - robot_at[:2]
            away = away / n if (n := float(np.linalg.norm(away))) > 1e-9 else np.array([1.0, 0.0])
            scale = largest_scale(
                lambda f, o=obj, a=away, h=height: (
                    body.touching(*self._proxy(_cut(o, a, f), h), BODY_CLEARANCE_M) is None
                ),
                BODY_CLEAR_FLOOR,
            )
            if scale is None:
                skipped.append(
                    {
                        "label": obj.label,
                        "box": list(obj.box),
                        "reason": "the robot's body runs through its proxy (the arm's or the table's image)",
                    }
                )
                continue
            cut = _cut(obj, away, scale)
            obj.position, obj.size, obj.radius = cut.position, cut.size, cut.radius
            if round(1.0 - scale, 3) > 0:
                obj.evidence["body_cleared_by"] = round(1.0 - scale, 3)
            kept.append(obj)
        return kept

    def _proxy(self, obj: PerceivedObject, height: float | None = None) -> tuple[Any, Any]:
        """The object's proxy (its height, or `height`) as a coal shape and its base-frame pose."""
        import coal

        height = max(obj.height if height is None else height, 1e-3)
        if obj.size is not None:
            shape = coal.Box(obj.size[0], obj.size[1], height)
        else:
            shape = coal.Cylinder(float(obj.radius), height)
        c, s = math.cos(obj.yaw), math.sin(obj.yaw)
        rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        centre = np.array([obj.position[0], obj.position[1], self.table.height + height / 2])
        return shape, coal.Transform3s(rotation, centre)

    def _inside_robot(self, obj: PerceivedObject) -> bool:
        """Whether the robot's proxies (with the self filter's margin) reach the proxy's axis anywhere along it."""
        z0 = self.table.height
        heights = z0 + np.linspace(0.15, 0.85, 5) * max(obj.height, 0.01)
        axis = np.column_stack([np.full(5, obj.position[0]), np.full(5, obj.position[1]), heights])
        # where a proxy stands, not where a pixel may be: exact, an object near the base is not the base
        return bool(self.self_filter.near(axis).any())

    def _refit_cut(self, obj: PerceivedObject, pts: np.ndarray) -> None:
        """A cylinder the border cuts: with a stated radius, its centre fitted to the arc that shows and the share of
        its width seen; without one, the visible part is all there is (marked so)."""
        seen = obj.radius
        known = self.known_radius(obj.position) if self.known_radius is not None else None
        if known is None or seen is None:
            obj.evidence["visible_fraction"] = None
            return
        table_z, height = self.table.height, obj.height
        side = pts[(pts[:, 2] > table_z + 0.1 * height) & (pts[:, 2] < table_z + 0.9 * height), :2]
        if len(side) < 10:
            side = pts[:, :2]
        centre = self._circle_centre(side, known)
        obj.position = (float(centre[0]), float(centre[1]))
        obj.radius = float(known)
        obj.evidence["radius_from"] = "the scene file's stated radius (the border cuts the object)"
        obj.evidence["visible_fraction"] = round(min(1.0, float(seen) / float(known)), 3)

    def _border_cut(self, obj: PerceivedObject, det: Detection, shape: tuple[int, int]) -> None:
        """Mark an object the image border cuts; if its top is cut off, its proxy reaches MAX_HEIGHT_M.

        Above the image's top edge the camera sees nothing: an object reaching that edge may be any
        height, so the proxy takes the tallest a scene holds and the planner keeps the arm out of what
        the camera could not rule out (the visible height stays in the evidence). Side and bottom cuts
        are only marked: the footprint is what is visible.
        """
        h, w = shape
        x0, y0, x1, y1 = det.box
        m = det.mask
        sides = []
        if y0 <= 0 and (m is None or m[0, max(x0, 0) : x1].any()):
            sides.append("top")
        if y1 >= h and (m is None or m[h - 1, max(x0, 0) : x1].any()):
            sides.append("bottom")
        if x0 <= 0 and (m is None or m[max(y0, 0) : y1, 0].any()):
            sides.append("left")
        if x1 >= w and (m is None or m[max(y0, 0) : y1, w - 1].any()):
            sides.append("right")
        if not sides:
            return
        obj.evidence["cut_by_border"] = sides
        if "top" in sides and obj.height < MAX_HEIGHT_M:
            obj.evidence["visible_height"] = round(obj.height, 4)
            obj.evidence["height_from"] = f"its top is out of view: the tallest a scene holds ({MAX_HEIGHT_M} m)"
            obj.height = MAX_HEIGHT_M
            if obj.size is not None:
                obj.size = (obj.size[0], obj.size[1], obj.height)

    def _top_height(self, pts: np.ndarray) -> tuple[float, float]:
        """Height of the top surface above the table, and the depth noise's vertical part there (m).

        With a camera looking down, depth noise has a vertical part sigma_v = sigma_z(z) |ray_z| / z
        (the camera file's depth-noise model: the sensor's datasheet numbers, not the simulator's
        truth), so the highest points lie above the top by up to ~2 sigma_v — how far depends on how
        many points the top holds (a box's face: many; a cup's rim: few). The top is instead the highest
        height t at which the points above t + sigma_v are as many, relative to those above t, as for
        a Gaussian about t (31.7 %): exact for a flat top, up to 0.7 sigma_v low for a rim over walls.
        """
        z98 = float(np.percentile(pts[:, 2], 98))
        T = self.camera.T_base_camera
        near_top = pts[pts[:, 2] > z98 - 0.02]
        rel = near_top - T.translation
        z_cam = np.maximum(rel @ T.rotation[:, 2], 1e-3)
        sigma_v = float(np.median(self.camera.depth.sigma(z_cam) * np.abs(rel[:, 2]) / z_cam))
        top = _tail_top(pts[:, 2], sigma_v)
        return top - self.table.height, sigma_v

    def _lateral_radius(self, xy: np.ndarray) -> float:
        """Half the visible surface's extent across the line of sight: the silhouette's width at the object's own
        depth (depth noise runs along the line of sight, so it barely widens it)."""
        cam = self.camera.T_base_camera.translation[:2]
        away = np.median(xy, axis=0) - cam
        across = np.array([-away[1], away[0]]) / max(np.linalg.norm(away), 1e-9)
        s = xy @ across
        return float(np.percentile(s, 99.5) - np.percentile(s, 0.5)) / 2

    def _circle_centre(self, xy: np.ndarray, radius: float) -> np.ndarray:
        """Centre of a circle of known radius through the visible surface (robust Gauss-Newton, best of two starts).

        Seen from the side, only the near wall shows and the median visible point sits about 0.87 r in
        front of the axis; seen from above, the rim and the far inner wall show too and the median is
        near the axis. Both starts are refined and the one that fits the points better wins.
        """
        cam = self.camera.T_base_camera.translation[:2]
        if len(xy) > 800:  # the fit needs the shape, not every pixel
            xy = xy[:: len(xy) // 500]
        med = np.median(xy, axis=0)
        away = med - cam
        away /= max(np.linalg.norm(away), 1e-9)
        best, best_cost = med, math.inf
        for start in (med + 0.87 * radius * away, med):
            c, cost = _fit_circle(xy, start, radius)
            if cost < best_cost:
                best, best_cost = c, cost
        return best

    def _check_on_table(self, obj: PerceivedObject) -> None:
        t = self.table
        x, y = obj.position
        reach = obj.radius if obj.radius is not None else math.hypot(obj.size[0], obj.size[1]) / 2
        dx, dy = abs(x - t.center[0]), abs(y - t.center[1])
        if dx > t.size[0] / 2 or dy > t.size[1] / 2:
            raise fail(
                FailureCode.PerceptionFailed,
                f"{obj.id or obj.label} ({obj.label!r}, {obj.color}) at ({x:.3f}, {y:.3f}) is outside the table "
                f"(centre {list(t.center)}, size {list(t.size)}); nothing was injected",
                stage="lifting",
                field=obj.id or obj.label,
                position=[round(x, 4), round(y, 4)],
                footprint_radius=round(float(reach), 4),
            )


def _tail_top(z: np.ndarray, sigma: float, min_tail: int = 20) -> float:
    """The highest t with #(z > t + sigma) / #(z > t) >= (1 - Phi(1)) / 0.5 (as about a Gaussian's mean), else p98."""
    if sigma <= 1e-6 or len(z) < 2 * min_tail:
        return float(np.percentile(z, 98))
    hs = np.sort(z)[::-1]  # descending
    k = np.arange(min_tail, len(hs))
    t = hs[k]
    above = len(hs) - np.searchsorted(hs[::-1], t + sigma, side="right")  # count of z > t + sigma
    ok = np.nonzero(above / k >= GAUSS_TAIL_RATIO)[0]
    return float(t[ok[0]]) if len(ok) else float(np.percentile(z, 98))


def _fit_circle(xy: np.ndarray, start: np.ndarray, radius: float, scale: float = 0.005) -> tuple[np.ndarray, float]:
    """Gauss-Newton fit of a circle's centre (radius fixed) with Cauchy weights; the centre and its robust cost."""
    c = np.asarray(start, float).copy()
    for _ in range(12):
        d = xy - c
        dist = np.maximum(np.linalg.norm(d, axis=1), 1e-9)
        r = dist - radius
        J = -d / dist[:, None]
        w = 1.0 / (1.0 + (r / scale) ** 2)  # Cauchy weights: flying pixels and inner walls do not pull the axis
        A = J.T @ (J * w[:, None])
        step = np.linalg.solve(A + 1e-9 * np.eye(2), -(J.T @ (w * r)))
        c = c + step
        if step @ step < 1e-10:  # 0.01 mm
            break
    r = np.linalg.norm(xy - c, axis=1) - radius
    return c, float(np.log1p((r / scale) ** 2).mean())


def _oriented_extent(xy: np.ndarray, top: np.ndarray | None = None) -> tuple[np.ndarray, tuple[float, float], float]:
    """Centre, sides and yaw (rad, in [-pi/2, pi/2)) of the oriented rectangle holding 96 % of the points
    (and 98 % of the top face's, if given: the union of both extents)."""
    hull = cv2.convexHull((top if top is not None else xy).astype(np.float32).reshape(-1, 1, 2))
    _, _, angle = cv2.minAreaRect(hull)
    a = math.radians(angle)
    axes = np.array([[math.cos(a), math.sin(a)], [-math.sin(a), math.cos(a)]])
    proj = xy @ axes.T
    lo, hi = np.percentile(proj, 2, axis=0), np.percentile(proj, 98, axis=0)
    if top is not None:
        tp = top @ axes.T
        lo, hi = np.minimum(lo, np.percentile(tp, 1, axis=0)), np.maximum(hi, np.percentile(tp, 99, axis=0))
    centre = ((lo + hi) / 2) @ axes
    yaw = (a + math.pi / 2) % math.pi - math.pi / 2
    return centre, (float(hi[0] - lo[0]), float(hi[1] - lo[1])), yaw


def _prints(o: PerceivedObject, z: float) -> Any:
    """A perceived proxy's footprint on the table (for the overlap test of scene files)."""
    from bt_pour.scene.footprint import Footprint

    x, y = o.position
    if o.radius is not None:
        return Footprint(x, y, z, 0.0, o.height, radius=float(o.radius))
    return Footprint(x, y, z, o.yaw, o.height, half=(o.size[0] / 2, o.size[1] / 2))  # type: ignore[index]


def _shrunk_clear_of(obj: PerceivedObject, others: list[PerceivedObject], z: float) -> PerceivedObject | None:
    """The object with its footprint shrunk just enough (bisection, at most to 3/4) to clear the others, or None."""
    import dataclasses

    from bt_pour.scene.footprint import largest_clear_scale

    def scaled(f: float) -> PerceivedObject:
        if obj.radius is not None:
            return dataclasses.replace(obj, radius=float(obj.radius) * f)
        sx, sy, sz = obj.size  # type: ignore[misc]
        return dataclasses.replace(obj, size=(sx * f, sy * f, sz))

    # clear by a millimetre: rounding the proxy must not make it touch again
    lo = largest_clear_scale(lambda f: _prints(scaled(f), z), [_prints(k, z) for k in others], 0.75, tol=-0.001)
    if lo is None:
        return None
    out = scaled(lo)
    out.evidence = {**obj.evidence, "shrunk_by": round(1.0 - lo, 3)}
    return out


def _reach(obj: PerceivedObject) -> float:
    """How far an object's footprint reaches from its centre (m)."""
    return float(obj.radius) if obj.radius is not None else math.hypot(obj.size[0], obj.size[1]) / 2  # type: ignore[index]


def _enclosing(a: PerceivedObject, b: PerceivedObject) -> PerceivedObject:
    """One box obstacle enclosing two proxies (axis-aligned), as tall as the taller."""
    pts = []
    for o in (a, b):
        r = _reach(o)
        pts += [(o.position[0] - r, o.position[1] - r), (o.position[0] + r, o.position[1] + r)]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    h = max(a.height, b.height)
    size = (max(xs) - min(xs), max(ys) - min(ys), h)
    return PerceivedObject(
        id="",
        object_class="obstacle",
        label="obstacle",
        color=a.color,
        position=((max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2),
        yaw=0.0,
        height=h,
        size=size,
        score=max(a.score, b.score),
        detector=a.detector,
        points=a.points + b.points,
        box=a.box,
        evidence={"enclosing": [a.label, b.label]},
    )


def assign_ids(
    objects: list[PerceivedObject], previous: dict[str, tuple[str, tuple[float, float]]] | None = None
) -> None:
    """Give every object an id: the previous one of the same class within 5 cm, else class_colour (+ _2, _3 ...).

    New names are handed out left to right from the robot's view (descending y), so the same scene
    always gets the same names.
    """
    taken: set[str] = set()
    prev = dict(previous or {})
    for obj in sorted(objects, key=lambda o: -o.score):
        best, best_d = None, 0.05
        for pid, (pcls, pxy) in prev.items():
            d = math.dist(pxy, obj.position)
            if pcls == obj.object_class and d < best_d and pid not in taken:
                best, best_d = pid, d
        if best is not None:
            obj.id = best
            taken.add(best)
    for obj in sorted(objects, key=lambda o: (-o.position[1], o.position[0])):
        if obj.id:
            continue
        stem = obj.object_class + (f"_{obj.color}" if obj.color and obj.color != "unknown" else "")
        name, n = stem, 1
        while name in taken:
            n += 1
            name = f"{stem}_{n}"
        obj.id = name
        taken.add(name)
