"""Perception without rendering: camera model, camera files, depth linearisation and noise, lifting, injection."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import yaml

pytest.importorskip("cv2", reason="the [perception] extra (opencv-python-headless) is not installed")

from bt_pour.failures import FailureCode, FailureError  # noqa: E402
from bt_pour.perception.camera import (  # noqa: E402
    CameraFileError,
    DepthSensor,
    Intrinsics,
    load_camera_file,
    look_at_pose,
    mount_pose,
    save_camera_file,
)
from bt_pour.perception.depth import apply_sensor_model, linearize_depth, stereo_occlusion  # noqa: E402
from bt_pour.perception.detection import Detection, Thresholds  # noqa: E402
from bt_pour.perception.lifting import MAX_HEIGHT_M, Lifter, PerceivedObject, assign_ids  # noqa: E402
from bt_pour.perception.pipeline import perceived_description  # noqa: E402
from bt_pour.protocol.runtime import ToolRuntime  # noqa: E402
from bt_pour.scene.description import Table  # noqa: E402
from tests.helpers import load, synthetic_cylinder  # noqa: E402


def test_packaged_camera_is_a_d435i_colour_stream():
    cam = load_camera_file()
    i = cam.intrinsics
    assert (i.width, i.height) == (640, 480)
    assert i.fx == pytest.approx(615) and i.fy == pytest.approx(615)
    assert (i.cx, i.cy) == (i.width / 2 - 0.5, i.height / 2 - 0.5)
    assert not cam.calibrated  # the extrinsic comes from `bt-pour calibrate`
    assert cam.depth.sigma(1.0) == pytest.approx(0.08 / (446.8 * 0.05))


def test_deprojection_round_trip():
    i = Intrinsics(640, 480, 615.0, 610.0, 321.3, 238.1)
    rng = np.random.default_rng(3)
    uv = rng.uniform([0, 0], [640, 480], size=(500, 2))
    z = rng.uniform(0.3, 2.5, size=500)
    pts = i.deproject(uv, z)
    assert np.allclose(pts[:, 2], z)
    assert np.abs(i.project(pts) - uv).max() < 1e-9
    rx, ry = i.ray_grid()
    assert rx[10, 20] == pytest.approx((20 - i.cx) / i.fx) and ry[10, 20] == pytest.approx((10 - i.cy) / i.fy)


def test_look_at_pose_points_the_optical_axis_at_the_target():
    T = look_at_pose((1.2, 0.1, 0.6), (0.45, 0.0, 0.05))
    z = T.rotation[:, 2]
    to_target = np.array([0.45, 0.0, 0.05]) - np.array([1.2, 0.1, 0.6])
    assert np.allclose(z, to_target / np.linalg.norm(to_target))
    assert T.rotation[2, 1] < 0  # image y (down) points down in the world: the image is upright
    assert np.allclose(T.rotation.T @ T.rotation, np.eye(3)) and np.linalg.det(T.rotation) == pytest.approx(1)
    assert np.allclose(mount_pose(None).translation, (1.05, 0.0, 1.00))


def test_default_mount_sees_every_place_the_trial_worlds_use():
    # footprint extremes the harness's generator can produce (objects up to 9 cm in radius, the outer band), the
    # rims of 22 cm bottles anywhere and the top of T4's 40 cm box between source and target: all well inside
    from bt_pour.eval.worlds import EDGE_BAND, X_RANGE, Y_MAX

    x_lo, x_hi, y_hi = X_RANGE[0] - 0.09, X_RANGE[1] + 0.04 + 0.03, Y_MAX + 0.02 + 0.03
    ground = [(x, y, 0.0) for x in (x_lo, x_hi) for y in (-y_hi, y_hi)]
    bottles = [(x, y, 0.22) for x in (X_RANGE[0] - 0.03, x_hi) for y in (-y_hi, y_hi)]
    box_tops = [(x, y, 0.41) for x in (X_RANGE[0] - 0.06, X_RANGE[1] + 0.06) for y in (-0.1, 0.1)]
    T = mount_pose(None)
    i = load_camera_file().intrinsics
    uv = i.project((np.array(ground + bottles + box_tops) - T.translation) @ T.rotation)
    assert EDGE_BAND[1] < y_hi
    assert uv[:, 0].min() > 30 and uv[:, 0].max() < i.width - 30, uv
    assert uv[:, 1].min() > 30 and uv[:, 1].max() < i.height - 30, uv


def test_depth_linearisation_inverts_the_perspective_buffer():
    near, far = 0.05, 10.0
    z = np.linspace(0.06, 9.5, 200)
    d = (1 / near - 1 / z) / (1 / near - 1 / far)  # standard buffer: 0 at near, 1 at far
    assert np.allclose(linearize_depth(d, near, far, reversed_z=False), z, rtol=1e-9)
    assert np.allclose(linearize_depth(1 - d, near, far, reversed_z=True), z, rtol=1e-9)
    # the form: z = near / (1 - d (1 - near/far))
    assert np.allclose(near / (1 - d * (1 - near / far)), z)


def test_depth_noise_matches_the_stated_model():
    s = DepthSensor(units_m=1e-5, edge_dropout=0.0)
    rng = np.random.default_rng(0)
    for z0 in (0.5, 1.0, 2.0):
        z = np.full((200, 200), z0)
        out = apply_sensor_model(z, s, rng, 615.0).astype(np.float64)
        sigma = float(np.std(out[out > 0]))
        assert sigma == pytest.approx(float(s.sigma(z0)), rel=0.05), z0
        assert abs(float(np.mean(out[out > 0])) - z0) < 3 * float(s.sigma(z0)) / 200
    ratio = float(s.sigma(2.0) / s.sigma(1.0))
    assert ratio == pytest.approx(4.0)  # grows with z^2


def test_depth_is_quantised_and_range_limited():
    s = DepthSensor(subpixel=0.0, edge_dropout=0.0)
    z = np.array([[0.1], [0.5004], [1.23456], [4.0]])
    out = apply_sensor_model(z, s, np.random.default_rng(0), 615.0)
    assert out[0, 0] == 0 and out[3, 0] == 0  # below min_m and beyond max_m: no data
    assert out[1, 0] == pytest.approx(0.500, abs=1e-6) and out[2, 0] == pytest.approx(1.235, abs=1e-6)


def test_stereo_occlusion_is_the_band_left_of_a_near_object():
    z = np.full((4, 100), 1.0)
    z[:, 50:60] = 0.5  # a near object
    occ = stereo_occlusion(z, 615.0, 0.05)
    band = 615.0 * 0.05 * (1 / 0.5 - 1 / 1.0)  # disparity difference: ~31 px
    cols = np.nonzero(occ[0])[0]
    assert cols.max() == 49 and cols.min() == pytest.approx(50 - band, abs=1.5)
    assert not occ[:, 60:].any()


def test_transparent_surfaces_lose_most_depth_in_patches():
    s = DepthSensor()
    z = np.full((120, 160), 0.8)
    glass = np.zeros_like(z, dtype=bool)
    glass[20:100, 40:120] = True
    out = apply_sensor_model(z, s, np.random.default_rng(1), 615.0, transparent=glass)
    lost = float((out[glass] == 0).mean())
    assert lost == pytest.approx(s.transparent_dropout, abs=0.1)
    assert float((out[~glass] == 0).mean()) < 0.01


# -- camera files -----------------------------------------------------------------------------------
def _camera_doc(**extra):
    doc = {"name": "t", "width": 640, "height": 480, "fx": 615.0, "fy": 615.0, "cx": 319.5, "cy": 239.5}
    doc.update(extra)
    return doc


def test_camera_file_round_trip(tmp_path):
    cam = load_camera_file()
    T = look_at_pose((1.1, 0.2, 0.6), (0.4, 0.0, 0.0))
    path = save_camera_file(cam.with_extrinsic(T, {"rms_px": 0.1}), tmp_path / "cam.yaml")
    back = load_camera_file(path)
    assert back.calibrated and np.allclose(back.T_base_camera.homogeneous, T.homogeneous, atol=1e-10)
    assert back.calibration["rms_px"] == 0.1 and back.intrinsics == cam.intrinsics


@pytest.mark.parametrize(
    ("matrix", "words"),
    [
        (np.zeros((4, 4)).tolist(), "invertible"),
        ((np.diag([1.0, 1.0, 1.0, 1.0]) + np.array([[0, 0, 0, 0]] * 3 + [[0.1, 0, 0, 0]])).tolist(), "last row"),
        (np.diag([1.0, 1.0, 1.1, 1.0]).tolist(), "orthonormal"),
        (np.diag([1.0, 1.0, -1.0, 1.0]).tolist(), "determinant +1"),
        ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "4x4"),
    ],
)
def test_bad_extrinsic_is_a_structured_error_naming_the_file(tmp_path, matrix, words):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(_camera_doc(T_base_camera=matrix)))
    with pytest.raises(CameraFileError) as exc:
        load_camera_file(path)
    assert str(path) in str(exc.value) and exc.value.field == "T_base_camera" and words in str(exc.value)
    f = exc.value.as_failure().failure
    assert f.code == FailureCode.SchemaInvalid and f.field == "T_base_camera"


def test_camera_file_field_errors(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(_camera_doc(fx=-3)))
    with pytest.raises(CameraFileError, match="fx"):
        load_camera_file(path)
    with pytest.raises(CameraFileError, match="file not found"):
        load_camera_file(tmp_path / "missing.yaml")


# -- lifting ----------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def calibrated_camera():
    cam = load_camera_file()
    return cam.with_extrinsic(mount_pose(None))


def test_lifting_recovers_a_cylinder_from_an_exact_depth_image(calibrated_camera):
    # an exact depth image comes from a sensor without noise: its camera says so (the top-height estimate
    # reads the depth-noise model of the camera file)
    cam = replace(calibrated_camera, depth=replace(calibrated_camera.depth, subpixel=0.0))
    depth, mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.45, -0.1), 0.035, 0.10)
    ys, xs = np.nonzero(mask)
    det = Detection("cup", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), mask, "red", "test")
    objs, skipped = Lifter(cam, Table()).lift([det], depth)
    assert not skipped and len(objs) == 1
    o = objs[0]
    assert o.id == "cup_red" and o.object_class == "cup"
    assert math.dist(o.position, (0.45, -0.1)) < 0.002
    assert o.radius == pytest.approx(0.035, abs=0.0015)
    assert o.height == pytest.approx(0.10, abs=0.002)
    # the box-only path (a YOLO box, no mask) lands close too
    det_box = Detection("cup", 0.9, det.box, None, "red", "test")
    objs2, _ = Lifter(cam, Table()).lift([det_box], depth)
    assert math.dist(objs2[0].position, (0.45, -0.1)) < 0.006


@pytest.mark.parametrize("seed", range(5))
def test_lifting_height_and_axis_under_the_sensors_depth_noise(calibrated_camera, seed):
    # with the D435i noise model (sigma ~5 mm at 1.2 m, about 4 mm of it vertical from this mount) the highest
    # points lie ~2 sigma above a flat top; the top is read from the noise tail instead, within 2.5 mm
    cam = calibrated_camera
    depth, mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.45, -0.1), 0.035, 0.10)
    noisy = apply_sensor_model(depth, cam.depth, np.random.default_rng(seed), cam.intrinsics.fx)
    ys, xs = np.nonzero(mask)
    det = Detection("cup", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), mask, "red", "test")
    (o,), _ = Lifter(cam, Table()).lift([det], noisy)
    assert o.height == pytest.approx(0.10, abs=0.0025)
    assert math.dist(o.position, (0.45, -0.1)) < 0.003
    assert float(np.percentile(noisy[mask & (noisy > 0)], 2)) > 0  # the sensor model did add noise
    assert np.percentile(np.abs(noisy - depth)[mask & (noisy > 0)], 90) > 0.003


def test_an_object_whose_top_is_out_of_view_reaches_the_tallest_proxy(calibrated_camera):
    # a 0.9 m column at the far side of the workspace: its top is above the image, so the camera cannot rule
    # out any height; the proxy takes the tallest a scene holds and says what was visible
    cam = replace(calibrated_camera, depth=replace(calibrated_camera.depth, subpixel=0.0))
    depth, mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.30, 0.0), 0.04, 0.90)
    assert mask[0].any()  # the image really cuts it
    ys, xs = np.nonzero(mask)
    det = Detection("obstacle", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), mask, "gray", "test")
    (o,), _ = Lifter(cam, Table()).lift([det], depth)
    assert o.evidence["cut_by_border"] == ["top"] and "out of view" in o.evidence["height_from"]
    visible = float(o.evidence["visible_height"])
    assert 0.2 < visible < 0.9  # what the image shows of it
    assert o.height == MAX_HEIGHT_M and o.size[2] == MAX_HEIGHT_M
    assert o.as_dict()["cut_by_border"] == ["top"]


def _column_behind_a_jar(cam):
    """Depth of a 0.40 m column at (0.45, 0) with a wider 0.25 m jar between it and the camera, and the column's
    visible mask: the jar hides the column's lowest ~8 cm from this mount, so no point of it is near the table."""
    column, c_mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.45, 0.0), 0.04, 0.40)
    jar, j_mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.56, 0.0), 0.05, 0.25)
    depth = np.minimum(column, jar)
    visible = c_mask & (column < jar)
    return depth, visible, j_mask & (jar <= column)


def test_a_tall_thing_whose_foot_is_hidden_behind_a_nearer_one_is_kept_down_to_the_table(calibrated_camera):
    # A tall box behind a bottle (t4 seed 19, realistic) was set aside as "floating" and the arm drove into it at
    # 131 N: a segment with no point near the table stands behind whatever hides its foot, and the planner must
    # keep clear of all of it.
    cam = replace(calibrated_camera, depth=replace(calibrated_camera.depth, subpixel=0.0))
    depth, visible, jar = _column_behind_a_jar(cam)
    ys, xs = np.nonzero(visible)
    det = Detection("obstacle", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), visible, "gray", "test")
    lifter = Lifter(cam, Table())
    pts, _ = lifter._points(det, depth, 0)
    assert pts[:, 2].min() > Table().height + 0.05  # no point near the table: the old rule's "floating"
    (o,), skipped = lifter.lift([det], depth)
    assert not skipped and o.evidence["foot_hidden"] and o.as_dict()["foot_hidden"]
    assert o.height == pytest.approx(0.40, abs=0.01)  # a proxy from the table up to the top it shows
    assert math.dist(o.position, (0.45, 0.0)) < 0.02
    # with the jar detected too, both are obstacles of the planning scene
    ys, xs = np.nonzero(jar)
    det_jar = Detection("bottle", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), jar, "green", "test")
    objs, _ = Lifter(cam, Table()).lift([det, det_jar], depth)
    assert sorted(o.object_class for o in objs) == ["bottle", "obstacle"]


def test_a_surface_whose_foot_shows_no_occluder_is_still_floating(calibrated_camera):
    # The top of a cup on its own (a lid, a liquid's surface seen inside a vessel): under its lowest pixels is its
    # own wall, not something nearer, so it is set aside as before
    cam = replace(calibrated_camera, depth=replace(calibrated_camera.depth, subpixel=0.0))
    depth, mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.45, -0.1), 0.035, 0.10)
    T, intr = cam.T_base_camera, cam.intrinsics
    rx, ry = intr.ray_grid()
    pts = (np.stack([rx, ry, np.ones_like(rx)], axis=-1) * depth[..., None]) @ T.rotation.T + T.translation
    top = mask & (pts[..., 2] > 0.095)
    ys, xs = np.nonzero(top)
    det = Detection("cup", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), top, "red", "test")
    objs, skipped = Lifter(cam, Table()).lift([det], depth)
    assert not objs and skipped[0]["reason"].startswith("floating")


def test_empty_depth_box_fails_naming_the_detection(calibrated_camera):
    depth = np.zeros((480, 640), np.float32)
    dets = [Detection("cup", 0.9, (100, 100, 140, 160), None, "red", "test")]
    with pytest.raises(FailureError) as exc:
        Lifter(calibrated_camera, Table()).lift(dets, depth)
    f = exc.value.failure
    assert f.code == FailureCode.PerceptionFailed and f.stage == "lifting" and f.field == "detections[0]"
    assert "empty depth box" in f.message and "'cup'" in f.message


def test_object_outside_the_table_fails_and_nothing_is_lifted(calibrated_camera):
    cam = calibrated_camera
    small = Table(size=(0.5, 0.5), center=(0.25, 0.0))  # ends at x = 0.5
    depth, mask = synthetic_cylinder(cam.T_base_camera, cam.intrinsics, (0.62, 0.0), 0.035, 0.10)
    ys, xs = np.nonzero(mask)
    det = Detection("cup", 0.9, (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1), mask, "blue", "test")
    with pytest.raises(FailureError) as exc:
        Lifter(cam, small).lift([det], depth)
    f = exc.value.failure
    assert f.code == FailureCode.PerceptionFailed and f.field == "cup_blue" and "outside the table" in f.message


def test_uncalibrated_camera_cannot_lift():
    with pytest.raises(FailureError) as exc:
        Lifter(load_camera_file(), Table())
    assert exc.value.failure.field == "T_base_camera"


def test_ids_are_stable_across_frames_and_unique():
    def obj(cls, color, x, y):
        return PerceivedObject("", cls, cls, color, (x, y), 0.0, 0.1, radius=0.03)

    first = [obj("cup", "white", 0.4, 0.2), obj("cup", "white", 0.4, -0.2), obj("bowl", "green", 0.6, 0.0)]
    assign_ids(first)
    assert [o.id for o in first] == ["cup_white", "cup_white_2", "bowl_green"]
    previous = {o.id: (o.object_class, o.position) for o in first}
    # next frame: listed in another order, slightly moved; a new cup appears between them
    second = [obj("cup", "white", 0.403, -0.198), obj("cup", "white", 0.5, 0.0), obj("cup", "white", 0.399, 0.202)]
    assign_ids(second, previous)
    assert [o.id for o in second] == ["cup_white_2", "cup_white_3", "cup_white"]


def test_class_thresholds_filter_per_class():
    th = Thresholds({"fruit": 0.8})
    dets = [Detection("fruit", 0.7, (0, 0, 1, 1)), Detection("cup", 0.7, (0, 0, 1, 1))]
    assert [d.label for d in th.filter(dets)] == ["cup"]


# -- injection through setup_scene ------------------------------------------------------------------
class _ColorDetectorName:
    name = "color"
    is_oracle = False


def _perceived(scene):
    objs = [
        PerceivedObject("cup_blue", "cup", "cup", "blue", (0.42, 0.22), 0.0, 0.1, radius=0.035, score=0.9),
        PerceivedObject("cup_red", "cup", "cup", "red", (0.45, -0.2), 0.0, 0.1, radius=0.035, score=0.9),
    ]
    return perceived_description("default (perceived)", scene.description.table, objs, _ColorDetectorName())


def test_perceived_scene_is_a_new_revision_and_stale_plans_are_refused(tmp_path):
    from bt_pour.protocol.audit import AuditLog, read_log

    log = tmp_path / "audit.jsonl"
    rt = ToolRuntime(load("default"), audit=AuditLog(log))
    ticket = rt.call("pick", {"object": "cup_water", "dry_run": True})
    assert ticket["ok"], ticket
    before = rt.scene.revision
    res = rt.setup_perceived(_perceived(rt.scene), "camera:test", {"detector": "color", "oracle": False, "objects": []})
    assert res.ok, res
    assert rt.scene.revision != before and set(rt.scene.objects) == {"cup_blue", "cup_red"}
    stale = rt.call("execute_plan", {"plan_id": ticket["plan_id"]})
    assert not stale["ok"] and stale["failure"]["code"] == "PreconditionFailed"
    rec = [r for r in read_log(log) if r["tool"] == "setup_scene"][-1]
    assert rec["arguments"]["source"] == "camera" and rec["result"] == "ok"


def test_bad_perceived_scene_changes_nothing(tmp_path):
    rt = ToolRuntime(load("default"))
    before, objects = rt.scene.revision, set(rt.scene.objects)
    desc = _perceived(rt.scene).model_dump(by_alias=True)
    desc["objects"][1]["position"] = [3.0, 0.0]  # off the table
    res = rt.setup_perceived(desc, "camera:test")
    assert not res.ok and res.failure is not None
    assert res.failure.code == "OutOfRange" and "objects[1].position" in (res.failure.field or "")
    desc["objects"][1]["position"] = [0.45, -0.2]
    desc["objects"][1]["radius"] = -1
    res = rt.setup_perceived(desc, "camera:test")
    assert not res.ok and res.failure is not None and res.failure.code == "InvalidScene"
    assert rt.scene.revision == before and set(rt.scene.objects) == objects


def test_setup_scene_from_camera_over_the_tool_interface():
    rt = ToolRuntime(load("default"))
    res = rt.call("setup_scene", {"scene": "default", "source": "camera"})
    assert not res["ok"] and res["failure"]["code"] == "PreconditionFailed"  # no camera bound
    bad = rt.call("setup_scene", {"scene": "default", "source": "camera", "detector": "magic"})
    assert bad["failure"]["code"] == "SchemaInvalid" and bad["failure"]["field"] == "/detector"

    class Report:
        description = _perceived(rt.scene)

        def as_dict(self):
            return {"detector": "color", "oracle": False, "objects": []}

    rt.bind(perception=lambda name, det: Report())
    ok = rt.call("setup_scene", {"scene": "default", "source": "camera"})
    assert ok["ok"] and ok["data"]["perception"]["detector"] == "color"
    assert set(rt.scene.objects) == {"cup_blue", "cup_red"}


def _feats(**kw):
    base = {"top": 0.098, "width": 0.073, "length": 0.066, "rect_fill": 0.79, "points": 1600.0}
    return {**base, **kw}


def test_a_mug_filled_to_its_rim_is_a_container_and_a_fruit_is_not():
    # features measured on the trial worlds from the default mount: T3's mug of eggs shows a domed top (its
    # content), like a fruit, but straight walls; a fruit narrows toward its top (taper 0.83-0.91 measured)
    from bt_pour.perception.color_detector import _classify

    assert _classify(_feats(rim_ratio=0.55, taper=1.03))[0] == "cup"  # eggs in a mug
    assert _classify(_feats(rim_ratio=0.95, taper=1.0))[0] == "cup"  # an empty cup: its rim shows
    fruit = _feats(top=0.077, width=0.058, length=0.054, rim_ratio=0.56)
    assert _classify({**fruit, "taper": 0.914})[0] == "fruit"
    assert _classify({**fruit, "taper": float("nan")})[0] == "fruit"  # too few points to tell: the rim decides


def test_white_and_gray_go_by_the_median_value():
    # a white cup's walls from the default mount (V 140-168, saturation ~0) and a gray box whose lit top face
    # is a third of its pixels (V 190) over darker sides (V ~98)
    from bt_pour.perception.color_detector import name_color

    white = np.column_stack([np.zeros(300), np.full(300, 10), np.linspace(140, 168, 300)]).astype(np.uint8)
    gray = np.column_stack([np.zeros(300), np.full(300, 5), np.r_[np.full(200, 98), np.full(100, 190)]])
    assert name_color(white) == "white"
    assert name_color(gray.astype(np.uint8)) == "gray"


def test_black_objects_are_detected_their_noisy_hue_cuts_nothing():
    """Two black bottles in a cluttered world (t4 world 1): a dark pixel's hue is noise, so it is achromatic and
    draws no colour boundary; each bottle is one detection, named black (they were speckled away before)."""
    from bt_pour.eval.harness import _true_world
    from bt_pour.eval.worlds import generate
    from bt_pour.perception.pipeline import perceive_scene

    world = _true_world(generate("t4", 1, "clutter"))
    truth = [o for o in world.objects.values() if o.spec.color == "black"]
    assert len(truth) == 2
    seen = perceive_scene(world, seed=1)
    black = [o for o in seen.objects if o.color == "black" and o.object_class == "bottle"]
    assert len(black) == 2
    for o in truth:
        assert min(math.dist(o.pose.translation[:2], b.position) for b in black) < 0.01
