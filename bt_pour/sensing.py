"""The camera on its own, without a robot or a task: perceive a scene's simulated world, calibrate the extrinsic.

What `bt-pour perceive` and `bt-pour calibrate` run (the CLI parses and prints; this module wires the perception
pipeline to files), callable from Python the same way. A run that starts from the camera goes through
`Engine.perceive` instead. Bad input raises nothing past these functions' callers but a `FailureError` naming
the file and field; nothing is written unless every step succeeded.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bt_pour.failures import Failure, FailureCode, fail
from bt_pour.outputs import state_dir
from bt_pour.scene.description import SceneError
from bt_pour.yamlfile import YamlFileError, read_yaml

MAX_VIEWS = 64  # board views in one calibration (each is an image decoded in memory)


def perceive_scene_file(
    scene: str,
    detector: str = "color",
    weights: str | None = None,
    camera_file: str | None = None,
    seed: int = 0,
    image_out: str | None = None,
    corrections: bool = False,
) -> dict[str, Any]:
    """What the camera sees of a scene's simulated world and how far that is from the truth, as one document:
    {"ok": True, detections, "errors_vs_ground_truth", "image"?} or {"ok": False, "failure": ...}."""
    from bt_pour.perception.camera import CameraFileError, load_camera_file
    from bt_pour.perception.pipeline import evaluate, perceive_scene
    from bt_pour.scene.names import scene_path
    from bt_pour.scene.planning_scene import PlanningScene

    try:
        world = PlanningScene.load(scene_path(scene))
    except SceneError as exc:
        return _failed(Failure(code=FailureCode.InvalidScene, field=f"{exc.file}: {exc.field}", message=exc.expected))
    try:
        camera = load_camera_file(camera_file) if camera_file else None
    except CameraFileError as exc:
        return _failed(exc.as_failure().failure)
    result = perceive_scene(
        world, camera, detector, weights, seed=seed, scene_file=world.source, corrections=corrections
    )
    if isinstance(result, Failure):
        return _failed(result)
    errors = evaluate(result, world)
    doc: dict[str, Any] = {"ok": True, "scene": scene, **result.as_dict(), "errors_vs_ground_truth": errors}
    if image_out:
        from bt_pour.perception.draw import write_overlay

        doc["image"] = write_overlay(result, image_out, errors)
    return doc


def _failed(failure: Failure) -> dict[str, Any]:
    return {"ok": False, "failure": failure.model_dump(mode="json")}


def board_views(path: str) -> list[Any]:
    """Board views of a real camera from a YAML file, `{views: [{image: PATH, T_base_plate: 4x4}]}` (a
    FailureError naming the file and field; every image bounded before it is decoded)."""
    from bt_pour.perception.calibration import BoardView
    from bt_pour.perception.camera import CameraFileError, rigid_from_matrix
    from bt_pour.perception.image_file import read_rgb_image

    try:
        doc = read_yaml(path, "views file")
    except YamlFileError as exc:
        raise fail(FailureCode.SchemaInvalid, str(exc), field="--views") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("views"), list) or not doc["views"]:
        raise fail(FailureCode.SchemaInvalid, f"{path}: views: a non-empty list", field="views")
    if len(doc["views"]) > MAX_VIEWS:
        raise fail(FailureCode.SchemaInvalid, f"{path}: views: at most {MAX_VIEWS} views", field="views")
    out = []
    for i, v in enumerate(doc["views"]):
        where = f"views[{i}]"
        if not isinstance(v, dict) or "image" not in v or "T_base_plate" not in v:
            raise fail(FailureCode.SchemaInvalid, f"{path}: {where}: image and T_base_plate", field=where)
        if not isinstance(v["image"], str) or not v["image"] or len(v["image"]) > 4096:
            raise fail(FailureCode.SchemaInvalid, f"{path}: {where}.image: a file name", field=f"{where}.image")
        img_path = Path(v["image"]) if Path(v["image"]).is_absolute() else Path(path).parent / v["image"]
        img = read_rgb_image(img_path, f"{where}.image")  # bounded before decoding; no FIFO, no device
        try:
            pose = rigid_from_matrix(v["T_base_plate"], path, f"{where}.T_base_plate")
        except CameraFileError as exc:
            raise exc.as_failure() from None
        out.append(BoardView(img_path.name, img, pose))
    return out


def calibrate_camera(
    scene: str | None = None,
    views: str | None = None,
    camera_file: str | None = None,
    out: str | Path | None = None,
    seed: int = 0,
) -> dict[str, Any]:
    """Estimate the camera-to-base extrinsic from ChArUco views (the scene's simulated board, or a real camera's
    `views` file), write the camera file (default: camera.yaml in the state folder) and describe it; raises
    FailureError with nothing written."""
    from bt_pour.perception.calibration import BoardSpec, calibrate_extrinsic
    from bt_pour.perception.camera import (
        CameraFileError,
        camera_for_mount,
        load_camera_file,
        mount_pose,
        pose_error,
        save_camera_file,
    )
    from bt_pour.perception.pipeline import calibrate_in_simulation
    from bt_pour.scene.description import load_scene_file
    from bt_pour.scene.names import scene_path as find_scene

    spec = BoardSpec()
    try:
        path = str(find_scene(scene or "default"))
        desc = load_scene_file(path)
    except SceneError as exc:
        raise fail(FailureCode.InvalidScene, exc.expected, field=f"{exc.file}: {exc.field}") from None
    try:
        camera = load_camera_file(camera_file) if camera_file else camera_for_mount(desc.camera, path)
    except CameraFileError as exc:
        raise exc.as_failure() from None
    truth = None
    if views:
        result = calibrate_extrinsic(board_views(views), spec, camera.intrinsics)
        source = views
    else:
        mount = mount_pose(desc.camera)
        result, _ = calibrate_in_simulation(desc, camera, mount, spec, seed=seed)
        t_err, r_err = pose_error(result.T_base_camera, mount)
        truth = {"translation_mm": round(t_err * 1000, 3), "rotation_deg": round(r_err, 4)}
        source = f"simulation of {path}"
    record = {**result.record(), "source": source}
    if truth:
        record["error_vs_truth"] = truth
    written = save_camera_file(
        camera.with_extrinsic(result.T_base_camera, record), out if out is not None else state_dir() / "camera.yaml"
    )
    T = result.T_base_camera
    return {
        "ok": True,
        "camera_file": str(written),
        "rms_px": round(result.rms_px, 4),
        "views": [{"name": v.name, "corners": v.corners, "rms_px": round(v.rms_px, 4)} for v in result.views],
        "T_base_camera": [[round(float(x), 6) for x in row] for row in T.homogeneous],
        "error_vs_truth": truth,
    }
