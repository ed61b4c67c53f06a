"""The perception pipeline: camera frame -> detections -> base-frame objects -> a perceived scene ready to inject.

`perceive_scene(world, ...)` is what `bt-pour run --perception`, `bt-pour perceive` and the Engine call:
the world (a scene file) only builds the simulated world the camera looks at; what comes back is
what the robot believes, with the detector named (and marked if it is the oracle). `evaluate`
compares it with the world's ground truth.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pinocchio as pin
from pydantic import ValidationError

from bt_pour.failures import Failure, FailureCode, FailureError, fail
from bt_pour.perception.calibration import (
    BoardSpec,
    BoardView,
    CalibrationResult,
    calibrate_extrinsic,
    fixture_placements,
)
from bt_pour.perception.camera import (
    CameraFileError,
    CameraModel,
    camera_for_mount,
    mount_pose,
    pose_error,
)
from bt_pour.perception.color_detector import ColorDetector, name_color
from bt_pour.perception.detection import DETECTORS, Detection, Detector
from bt_pour.perception.frames import RGBDFrame
from bt_pour.perception.lifting import Lifter, PerceivedObject, RobotSelfFilter
from bt_pour.perception.sensor import LAB, Conditions, Placement, SimulatedRGBD
from bt_pour.robot.model import RobotModel, default_robot
from bt_pour.robot.spec import SAFE_Q
from bt_pour.scene.description import SceneDescription, SceneObject, Table
from bt_pour.scene.planning_scene import PlanningScene


@dataclass
class PerceptionResult:
    """What the camera made of one frame: the perceived scene and how it was reached."""

    description: SceneDescription
    objects: list[PerceivedObject]
    detections: list[Detection]
    skipped: list[dict[str, Any]]
    frame: RGBDFrame
    detector: str
    oracle: bool
    timing: dict[str, float] = field(default_factory=dict)
    calibration: dict[str, Any] | None = None
    extrinsic: pin.SE3 | None = None  # the T_base_camera perception used (estimated, never the true mount)
    tare: dict[str, Any] | None = None  # the depth's measured error, when perception corrected it (`tare.report`)

    def scene(self, source: str | None = None) -> PlanningScene:
        """A new planning scene (new identity and revision) of what was perceived."""
        return PlanningScene.from_description(self.description, source)

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready summary (the oracle is named as such)."""
        return {
            "detector": self.detector
            + (" (oracle: simulator ground truth, not a real detector)" if self.oracle else ""),
            "oracle": self.oracle,
            "frame": {
                "source": self.frame.source,
                "index": self.frame.index,
                "size": list(self.frame.rgb.shape[1::-1]),
            },
            "detections": [d.as_dict() for d in self.detections],
            "objects": [o.as_dict() for o in self.objects],
            "skipped": self.skipped,
            "timing_cpu_s": {k: round(v, 4) for k, v in self.timing.items()},
            "calibration": self.calibration,
            **({"tare": self.tare} if self.tare is not None else {}),
        }


def make_detector(
    name: str, camera: CameraModel, weights: str | None = None, sensor: SimulatedRGBD | None = None
) -> Detector:
    """A detector by name: `color` (default), `yolo` (needs weights) or `oracle` (needs the simulated sensor)."""
    if name == "color":
        return ColorDetector(camera.intrinsics)
    if name == "yolo":
        if not weights:
            raise fail(
                FailureCode.SchemaInvalid, "--detector yolo needs --weights FILE", stage="detector", field="--weights"
            )
        from bt_pour.perception.yolo_detector import YoloDetector

        return YoloDetector(weights)
    if name == "oracle":
        if sensor is None:
            raise fail(
                FailureCode.PreconditionFailed,
                "the oracle detector needs the simulated camera (it reads the simulator's segmentation)",
                stage="detector",
                field="--detector",
            )
        from bt_pour.perception.oracle_detector import OracleDetector

        return OracleDetector(sensor)
    raise fail(
        FailureCode.SchemaInvalid,
        f"unknown detector {name!r} (known: {', '.join(DETECTORS)})",
        stage="detector",
        field="--detector",
    )


def jitter(detections: list[Detection], px: float, rng: np.random.Generator, shape: tuple[int, int]) -> None:
    """Move each detection's box and mask by a few pixels (a detector's localisation error), in place."""
    h, w = shape
    for d in detections:
        dx, dy = (int(round(v)) for v in rng.uniform(-px, px, 2))
        x0, y0, x1, y1 = d.box
        d.box = (
            min(max(x0 + dx, 0), w - 1),
            min(max(y0 + dy, 0), h - 1),
            min(max(x1 + dx, 1), w),
            min(max(y1 + dy, 1), h),
        )
        if d.mask is not None:
            m = np.zeros_like(d.mask)
            ys, xs = np.nonzero(d.mask)
            keep = (ys + dy >= 0) & (ys + dy < h) & (xs + dx >= 0) & (xs + dx < w)
            m[ys[keep] + dy, xs[keep] + dx] = True
            d.mask = m


TARE_ROUNDS = 3  # at most this many tares a look (each after asking a depth-using detector again)


def tared_detections(
    frame: RGBDFrame, camera: CameraModel, detector: Detector, table: Table
) -> tuple[np.ndarray, list[Detection], dict[str, Any]]:
    """The look's depth tared against the table, and the detections on it (`bt_pour.perception.tare`).

    A detection that may be the table raised by the error (`tare.raised_table`) has its table-coloured pixels
    measured as table. A detector that segments on depth is asked again on the tared depth (a patch of table the
    smooth error raised off its plane is flat again), and the table tared again without the patches that turned out
    to be table,
    until the boxes settle (at most `TARE_ROUNDS` tares, always measured on the raw depth). A round that finds too
    little table keeps the previous round's tare and detections.
    """
    from bt_pour.perception.tare import measure, raised_table, report, table_range

    raw = frame.depth
    if raw.shape != (camera.intrinsics.height, camera.intrinsics.width):
        raise fail(
            FailureCode.SchemaInvalid,
            f"depth {raw.shape} does not match the camera's {camera.intrinsics.height} x {camera.intrinsics.width}",
            stage="tare",
            field="depth",
        )
    ranges = table_range(camera, table)
    detections = detector.detect(frame.rgb, raw)
    depth, rounds, tare = raw, 0, None
    while True:
        raised = _union(
            [d for d in detections if d.mask is not None and raised_table(d.mask, raw, ranges, camera)], raw.shape
        )
        new = measure(raw, camera, table, _union(detections, raw.shape), ranges, frame.rgb, raised)
        if new is None:  # too little table: the last tare stands, with the detections its depth gave
            break
        tare, rounds = new, rounds + 1
        depth = tare.apply(raw)
        if rounds == TARE_ROUNDS or not getattr(detector, "uses_depth", False):
            break
        if tare.negligible:
            break
        again = detector.detect(frame.rgb, depth)
        if [d.box for d in again] == [d.box for d in detections]:
            break
        detections = again
    return depth, detections, report(tare, raw, rounds)


def _union(detections: list[Detection], shape: tuple[int, int]) -> np.ndarray:
    """The pixels any detection covers."""
    out = np.zeros(shape, dtype=bool)
    for d in detections:
        out |= d.region(shape)
    return out


def perceive_frame(
    frame: RGBDFrame,
    camera: CameraModel,
    detector: Detector,
    world_table: Any,
    name: str = "perceived",
    self_filter: RobotSelfFilter | None = None,
    previous: dict[str, tuple[str, tuple[float, float]]] | None = None,
    box_jitter: tuple[float, np.random.Generator] | None = None,
    known_radius: Callable[[tuple[float, float]], float | None] | None = None,
    corrections: bool = False,
) -> PerceptionResult:
    """Detect, lift and build the perceived scene description of one frame (FailureError on bad input).

    `box_jitter` (pixels, generator) moves each detection as a detector's localisation error would;
    `known_radius` gives an object's stated radius by where it stands (a cut object's footprint is fitted with it);
    `corrections` takes out the biases perception measures of itself: the depth's error, tared against the table
    each look (`tared_detections`), and the width a detector's masks lack (`Detection.edge_loss_px`).
    """
    t0 = time.process_time()
    depth, tare = frame.depth, None
    if corrections:
        depth, detections, tare = tared_detections(frame, camera, detector, world_table)
    else:
        detections = detector.detect(frame.rgb, frame.depth)
    if box_jitter is not None and box_jitter[0] > 0:
        jitter(detections, box_jitter[0], box_jitter[1], frame.depth.shape)
    t1 = time.process_time()
    for d in detections:
        if d.color is None:
            d.color = _box_color(frame.rgb, d)
    lifter = Lifter(camera, world_table, self_filter, known_radius, edge_loss=corrections, body_clear=corrections)
    objects, skipped = lifter.lift(detections, depth, previous)
    t2 = time.process_time()
    desc = perceived_description(name, world_table, objects, detector)
    t3 = time.process_time()
    return PerceptionResult(
        desc,
        objects,
        detections,
        skipped,
        frame,
        detector.name,
        bool(getattr(detector, "is_oracle", False)),
        {"detect": t1 - t0, "lift": t2 - t1, "scene": t3 - t2},
        tare=tare,
    )


def perceived_description(
    name: str, table: Any, objects: list[PerceivedObject], detector: Detector
) -> SceneDescription:
    """The scene description of perceived objects on the known table (PerceptionFailed naming a bad object)."""
    specs: list[SceneObject] = []
    for obj in objects:
        try:
            specs.append(obj.scene_object())
        except ValidationError as exc:
            err = exc.errors()[0]
            raise fail(
                FailureCode.PerceptionFailed,
                f"{obj.id} ({obj.label!r}): its proxy is not a valid scene object: "
                f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}",
                stage="lifting",
                field=obj.id,
            ) from None
    what = "oracle (simulator ground truth)" if getattr(detector, "is_oracle", False) else detector.name
    try:
        return SceneDescription(
            name=name, description=f"perceived by the camera ({what} detector)", table=table, objects=specs
        )
    except ValidationError as exc:
        err = exc.errors()[0]
        raise fail(FailureCode.PerceptionFailed, f"perceived scene: {err['msg']}", stage="lifting") from None


def _box_color(rgb: np.ndarray, det: Detection) -> str:
    """Colour name of a box-only detection's central part."""
    x0, y0, x1, y1 = det.box
    cx0, cx1 = x0 + (x1 - x0) // 4, x1 - (x1 - x0) // 4
    cy0, cy1 = y0 + (y1 - y0) // 4, y1 - (y1 - y0) // 4
    patch = rgb[cy0 : max(cy1, cy0 + 1), cx0 : max(cx1, cx0 + 1)]
    if det.mask is not None:
        patch = rgb[det.mask]
    hsv = cv2.cvtColor(patch.reshape(-1, 1, 3), cv2.COLOR_RGB2HSV).reshape(-1, 3)
    return name_color(hsv)


# -- calibration in simulation --------------------------------------------------------------------
def calibrate_in_simulation(
    world: SceneDescription,
    camera: CameraModel,
    mount: pin.SE3,
    spec: BoardSpec | None = None,
    seed: int = 0,
    degraded: dict[str, Any] | None = None,
) -> tuple[CalibrationResult, list[BoardView]]:
    """Render the ChArUco board at the fixture poses on the (emptied) table and estimate T_base_camera.

    `degraded` (an evaluation's calibration factor: views, blur_sigma_px, corner_noise_px) makes it a hurried
    recalibration: fewer placements, blurred images, noisy corners; the pipeline is the same.
    """
    spec = spec or BoardSpec()
    empty = SceneDescription(name=f"{world.name} (calibration)", table=world.table)
    placements = fixture_placements(world.table, spec)
    d = degraded or {}
    rng = np.random.default_rng(seed)
    if d.get("views"):  # a hurried recalibration: some of the fixture's placements, which ones drawn
        keep = sorted(rng.choice(len(placements), int(d["views"]), replace=False).tolist())
        placements = [placements[k] for k in keep]
    views = []
    first = Placement("charuco", str(spec.image_file()), spec.plate_size, placements[0][1])
    with SimulatedRGBD(empty, camera, mount, seed=seed, boards=[first]) as sensor:
        for name, pose in placements:
            sensor.move_board("charuco", pose)
            rgb = sensor.read().rgb
            if float(d.get("blur_sigma_px") or 0.0) > 0:
                rgb = cv2.GaussianBlur(rgb, (0, 0), float(d["blur_sigma_px"]))
            views.append(BoardView(name, rgb, pose))
    result = calibrate_extrinsic(views, spec, camera.intrinsics, float(d.get("corner_noise_px") or 0.0), rng)
    return result, views


def calibrated_camera_for(
    world: SceneDescription,
    scene_file: str | Path | None = None,
    seed: int = 0,
    camera: CameraModel | None = None,
    degraded: dict[str, Any] | None = None,
) -> CameraModel:
    """The camera (default: the world's) with its extrinsic estimated in simulation (ChArUco) if it lacks one.

    A camera given keeps its own intrinsics: only the extrinsic is estimated.
    """
    cam = camera or camera_for_mount(world.camera, scene_file)
    if cam.calibrated:
        return cam
    mount = mount_pose(world.camera)
    result, _ = calibrate_in_simulation(world, cam, mount, seed=seed, degraded=degraded)
    t_err, r_err = pose_error(result.T_base_camera, mount)
    record = {
        **result.record(),
        "in_simulation": True,
        "error_vs_truth": {"translation_mm": round(t_err * 1000, 3), "rotation_deg": round(r_err, 4)},
        **({"degraded": {k: v for k, v in degraded.items() if k != "seed"}} if degraded else {}),
    }
    return cam.with_extrinsic(result.T_base_camera, record)


# -- the entry point ------------------------------------------------------------------------------
def perceive_scene(
    world: PlanningScene | SceneDescription,
    camera: CameraModel | None = None,
    detector: str = "color",
    weights: str | None = None,
    q: np.ndarray | None = None,
    seed: int = 0,
    robot: RobotModel | None = None,
    scene_file: str | Path | None = None,
    conditions: Conditions = LAB,
    known_radius: Callable[[tuple[float, float]], float | None] | None = None,
    corrections: bool = False,
) -> PerceptionResult | Failure:
    """Look at the simulated world with its camera and return what the robot perceives, or a structured Failure.

    The world's YAML poses build only the simulated world. The camera's extrinsic comes from its
    camera file; an uncalibrated camera is calibrated first, in simulation, with the ChArUco board
    (the true mount, from the scene's `camera:` section, is used only to render). `conditions` are the look's
    light, highlights, depth error and detector jitter (the lab's by default); `corrections` see `perceive_frame`.
    """
    try:
        live = world if isinstance(world, PlanningScene) else PlanningScene.from_description(world)
        desc = live.description
        mount = mount_pose(desc.camera)
        calibration = None
        cam = camera or camera_for_mount(desc.camera, scene_file)
        if not cam.calibrated:
            cam = calibrated_camera_for(desc, scene_file, seed, cam)
            calibration = cam.calibration
        q = SAFE_Q if q is None else np.asarray(q, float)
        with SimulatedRGBD(live, cam, mount, q=q, seed=seed, conditions=conditions) as sensor:
            frame = sensor.read()
            det = make_detector(detector, cam, weights, sensor)
            # with the corrections, a pixel is the robot if its ray meets the robot within the depth's error bound
            ray_aware = {"viewpoint": cam.T_base_camera.translation, "range_bound": cam.depth.range_bound}
            self_filter = RobotSelfFilter(robot or default_robot(), q, **(ray_aware if corrections else {}))
            out = perceive_frame(
                frame,
                cam,
                det,
                desc.table,
                f"{desc.name} (perceived)",
                self_filter,
                box_jitter=(conditions.box_jitter_px, sensor.rng),
                known_radius=known_radius,
                corrections=corrections,
            )
        out.calibration = calibration or (
            {"from_camera_file": cam.source, **cam.calibration} if cam.calibration else None
        )
        out.extrinsic = cam.T_base_camera
        return out
    except FailureError as exc:
        return exc.failure
    except CameraFileError as exc:
        return exc.as_failure().failure


def simulated_camera(
    camera: CameraModel | None = None, weights: str | None = None, seed: int = 0, corrections: bool = False
) -> Callable[[str, str], PerceptionResult | Failure]:
    """A camera for `ToolRuntime.perception`: perceive the shipped scene `name` (its simulated world) with a detector.

    An uncalibrated camera is calibrated once per scene (each scene has its own mount), and the estimate is kept;
    `corrections` see `perceive_frame`.
    """
    from bt_pour.resources import builtin_scene

    calibrated: dict[str, CameraModel] = {}  # scene name -> its camera with the estimated extrinsic

    def provide(name: str, detector: str) -> PerceptionResult | Failure:
        world = PlanningScene.load(builtin_scene(name))
        out = perceive_scene(world, calibrated.get(name, camera), detector, weights, seed=seed, corrections=corrections)
        if (
            isinstance(out, PerceptionResult)
            and name not in calibrated
            and out.calibration
            and out.extrinsic is not None
        ):
            cam = camera or camera_for_mount(world.description.camera)
            calibrated[name] = cam.with_extrinsic(out.extrinsic, out.calibration)
        return out

    return provide


# -- ground truth comparison ----------------------------------------------------------------------
def _footprint_outline(spec: SceneObject, xy: np.ndarray, yaw: float) -> np.ndarray:
    """Corners of a box footprint, or 32 points round a cylinder's, in the base frame."""
    if spec.is_cylinder:
        a = np.linspace(0, 2 * math.pi, 32, endpoint=False)
        return xy + float(spec.radius) * np.stack([np.cos(a), np.sin(a)], axis=1)
    hx, hy = spec.size[0] / 2, spec.size[1] / 2  # type: ignore[index]
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    return xy + local @ np.array([[c, s], [-s, c]])


def enclosing_inflation(
    obj: PerceivedObject, spec: SceneObject, true_xy: np.ndarray, true_yaw: float
) -> tuple[float, float]:
    """Smallest growth of the perceived proxy (footprint, height; m, >= 0) that makes it hold the true object.

    A measure of perception error in the planner's terms: how far the true object reaches outside what
    the robot believes.
    """
    pts = _footprint_outline(spec, np.asarray(true_xy, float), true_yaw)
    centre = np.asarray(obj.position)
    height_short = max(0.0, spec.proxy_height - obj.height)
    if obj.radius is not None:
        return max(0.0, float(np.max(np.linalg.norm(pts - centre, axis=1))) - float(obj.radius)), height_short
    c, s = math.cos(obj.yaw), math.sin(obj.yaw)
    local = (pts - centre) @ np.array([[c, -s], [s, c]])
    out = np.abs(local) - np.array([obj.size[0] / 2, obj.size[1] / 2])  # type: ignore[index]
    return max(0.0, float(np.max(out))), height_short


def evaluate(result: PerceptionResult, world: PlanningScene) -> dict[str, Any]:
    """Per object: the world object it matches (nearest, same footprint), position and orientation error.

    Orientation error is taken modulo the proxy's symmetry: none for an upright cylinder (rotationally
    symmetric, upright by construction), 180° for a box (90° if its footprint is square).
    """
    truth = {oid: st for oid, st in world.objects.items()}
    pairs = []
    for obj in result.objects:
        for oid, st in truth.items():
            d = math.dist(obj.position, st.pose.translation[:2])
            pairs.append((d, obj.id, oid))
    pairs.sort()
    used_p, used_t, rows = set(), set(), []
    by_id = {o.id: o for o in result.objects}
    for d, pid, oid in pairs:
        if pid in used_p or oid in used_t or d > 0.10:
            continue
        used_p.add(pid)
        used_t.add(oid)
        obj, st = by_id[pid], truth[oid]
        spec = st.spec
        row: dict[str, Any] = {
            "perceived": pid,
            "truth": oid,
            "class_ok": obj.object_class == spec.object_class,
            "class": obj.object_class,
            "true_class": spec.object_class,
            "position_error_mm": round(d * 1000, 2),
            "height_error_mm": round((obj.height - spec.proxy_height) * 1000, 2),
        }
        if spec.is_cylinder and obj.radius is not None:
            row["radius_error_mm"] = round((obj.radius - float(spec.radius)) * 1000, 2)
        row["orientation_error_deg"] = _yaw_error(obj, spec, st.pose)
        R = st.pose.rotation
        need = enclosing_inflation(obj, spec, st.pose.translation[:2], math.atan2(R[1, 0], R[0, 0]))
        row["enclosing_margin_mm"] = [round(1000 * need[0], 1), round(1000 * need[1], 1)]
        rows.append(row)
    pos = [r["position_error_mm"] for r in rows]
    return {
        "matched": rows,
        "missed": sorted(set(truth) - used_t),
        "spurious": sorted(set(by_id) - used_p),
        "median_position_error_mm": float(np.median(pos)) if pos else None,
        "max_position_error_mm": float(np.max(pos)) if pos else None,
        "oracle": result.oracle,
    }


def _yaw_error(obj: PerceivedObject, spec: SceneObject, pose: pin.SE3) -> float | None:
    """Yaw error of a box, comparing the directions of the long sides (modulo 180°, or 90° if nearly square)."""
    if spec.is_cylinder or obj.size is None:
        return None
    true_yaw = math.atan2(pose.rotation[1, 0], pose.rotation[0, 0])
    if spec.size[1] > spec.size[0]:
        true_yaw += math.pi / 2
    est_yaw = obj.yaw + (math.pi / 2 if obj.size[1] > obj.size[0] else 0.0)
    sym = math.pi / 2 if abs(spec.size[0] - spec.size[1]) < 0.015 else math.pi
    e = (est_yaw - true_yaw) % sym
    return round(math.degrees(min(e, sym - e)), 2)
