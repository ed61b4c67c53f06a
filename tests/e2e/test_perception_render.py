"""Perception on rendered MuJoCo frames (EGL): the simulated camera, ChArUco calibration, detectors, the CLI."""

from __future__ import annotations

import json
import math
import os
from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest

pytest.importorskip("cv2", reason="the [perception] extra (opencv-python-headless) is not installed")
pytest.importorskip("mujoco", reason="the [physics] extra (mujoco) is not installed")
os.environ.setdefault("MUJOCO_GL", "egl")

from bt_pour.failures import FailureCode, FailureError  # noqa: E402
from bt_pour.perception.calibration import (  # noqa: E402
    BoardSpec,
    BoardView,
    calibrate_extrinsic,
    fixture_placements,
)
from bt_pour.perception.camera import load_camera_file, mount_pose, pose_error  # noqa: E402
from bt_pour.perception.pipeline import calibrate_in_simulation, evaluate, perceive_scene  # noqa: E402
from bt_pour.perception.sensor import SimulatedRGBD, egl_unavailable_reason  # noqa: E402
from bt_pour.scene.description import SceneDescription, SceneObject  # noqa: E402
from tests.helpers import SCENES, load, run_cli, run_inproc  # noqa: E402

_NO_EGL = egl_unavailable_reason()
pytestmark = pytest.mark.skipif(_NO_EGL is not None, reason=f"needs offscreen rendering: {_NO_EGL}")

# Stated bound of the colour detector on the shipped scenes (D435i noise model, in-simulation calibration):
# every object found, cylinder axes within 10 mm, box centres within 15 mm, heights within 5 mm.
CYLINDER_BOUND_MM, BOX_BOUND_MM, HEIGHT_BOUND_MM = 10.0, 15.0, 5.0


@pytest.fixture(scope="module")
def calibrated():
    cam = load_camera_file()
    desc = load("default").description
    result, views = calibrate_in_simulation(desc, cam, mount_pose(desc.camera))
    return cam.with_extrinsic(result.T_base_camera, result.record()), result, views


def _sphere_world(x, y, r=0.02):
    fruit = SceneObject.model_validate(
        {"id": "ball", "class": "fruit", "position": [x, y], "radius": r, "height": 2 * r, "color": "red"}
    )
    return SceneDescription(name="ball", objects=[fruit])


@pytest.mark.parametrize(("cx", "cy"), [(319.5, 239.5), (331.0, 228.0)])
def test_rendered_image_follows_the_pinhole_model(cx, cy):
    cam = load_camera_file()
    cam = replace(cam, intrinsics=replace(cam.intrinsics, cx=cx, cy=cy))
    T = mount_pose(None)
    with SimulatedRGBD(_sphere_world(0.5, 0.1), cam, T, noise=False) as s:
        f = s.read()
    mask = f.truth.object_mask("ball")
    ys, xs = np.nonzero(mask)
    centre = T.inverse().act(np.array([0.5, 0.1, 0.02]))
    u, v = cam.intrinsics.project(centre[None])[0]
    assert abs(xs.mean() - u) < 0.5 and abs(ys.mean() - v) < 0.5


def test_rendered_depth_is_metric_z():
    cam = load_camera_file()
    T = mount_pose(None)
    with SimulatedRGBD(SceneDescription(name="empty"), cam, T, noise=False, show_robot=False) as s:
        f = s.read()
    rx, ry = cam.intrinsics.ray_grid()
    d = np.stack([rx, ry, np.ones_like(rx)], axis=-1) @ T.rotation.T
    z_table = -T.translation[2] / d[..., 2]  # z (camera) of the ray's hit on the table plane z = 0
    owner = np.array([o == "table" for o in f.truth.owners] + [False])[f.truth.segmentation]
    err = np.abs(f.depth - z_table)[owner]
    assert owner.sum() > 50_000 and float(err.max()) < 5e-4


def test_charuco_board_pose_and_extrinsic_against_ground_truth(calibrated):
    cam, result, views = calibrated
    spec = BoardSpec()
    T = mount_pose(None)
    assert result.rms_px < 0.3
    t_err, r_err = pose_error(result.T_base_camera, T)
    assert t_err < 0.002 and r_err < 0.1  # the seed reports sub-centimetre, 1-2 deg on the real camera
    placements = dict(fixture_placements(load("default").description.table, spec))
    for v in result.views:
        truth = T.inverse() * placements[v.name] * spec.plate_to_board()
        bt, br = pose_error(v.T_camera_board, truth)
        assert bt < 0.003 and br < 0.5, (v.name, bt, br)


def test_board_not_found_names_the_view(calibrated):
    cam, _, views = calibrated
    blank = BoardView("no_board.png", np.full_like(views[0].image, 128), views[0].T_base_plate)
    with pytest.raises(FailureError) as exc:
        calibrate_extrinsic([views[0], blank], BoardSpec(), cam.intrinsics)
    f = exc.value.failure
    assert f.code == FailureCode.PerceptionFailed and f.stage == "calibration" and f.field == "no_board.png"


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES.glob("*.yaml")))
def test_colour_detector_finds_every_object_within_the_bound(calibrated, name):
    cam = calibrated[0]
    world = load(name)
    result = perceive_scene(world, cam, "color", seed=3)
    assert not isinstance(result, type(None)) and hasattr(result, "objects"), result
    assert not result.oracle
    ev = evaluate(result, world)
    assert ev["missed"] == [] and ev["spurious"] == [], ev
    for row in ev["matched"]:
        spec = world.objects[row["truth"]].spec
        bound = CYLINDER_BOUND_MM if spec.is_cylinder else BOX_BOUND_MM
        assert row["position_error_mm"] < bound, row
        assert abs(row["height_error_mm"]) < HEIGHT_BOUND_MM, row
    # the robot is in view and is set aside by the self filter, not injected
    assert all(s["reason"] == "the robot itself" for s in result.skipped)


@pytest.mark.parametrize(
    ("position", "size", "yaw"),
    [((0.3901, 0.1123), (0.0776, 0.0752, 0.0516), 1.3475), ((0.5935, 0.4865), (0.0764, 0.0874, 0.0567), 1.4821)],
)
def test_an_orange_box_whose_lit_top_reads_yellow_is_one_box(calibrated, position, size, yaw):
    # shading puts the lit top face and the darker side face of an orange box in two colour groups; the
    # side face's footprint lies under the top's edge and the two are one box, not a box and an
    # overlapping fruit (which made the whole frame fail: perceived objects may not interpenetrate)
    box = {"id": "box", "class": "box", "position": list(position), "size": list(size), "yaw": yaw}
    world = SceneDescription(name="box", objects=[SceneObject.model_validate({**box, "color": "orange"})])
    result = perceive_scene(world, calibrated[0], "color", seed=3)
    assert hasattr(result, "objects"), result
    (obj,) = result.objects
    assert obj.object_class == "box"
    assert math.dist(obj.position, position) * 1000 < BOX_BOUND_MM


def test_oracle_is_labelled_wherever_shown(calibrated):
    cam = calibrated[0]
    world = load("t1")
    result = perceive_scene(world, cam, "oracle")
    doc = result.as_dict()
    assert doc["oracle"] is True and "oracle" in doc["detector"] and "ground truth" in doc["detector"]
    assert "oracle" in result.description.description
    assert {r["truth"] for r in evaluate(result, world)["matched"]} == set(world.objects)


def test_glass_loses_depth_but_the_sensor_model_is_in_the_sensor_only():
    glass = SceneObject.model_validate(
        {"id": "g", "class": "glass", "position": [0.5, 0.0], "radius": 0.035, "height": 0.12, "color": "white"}
    )
    cam = load_camera_file()
    with SimulatedRGBD(SceneDescription(name="glass", objects=[glass]), cam, mount_pose(None), seed=1) as s:
        f = s.read()
    mask = f.truth.object_mask("g")
    assert mask.sum() > 500
    assert float((f.depth[mask] == 0).mean()) > 0.4  # most of the glass returns nothing
    assert float((f.truth.z_true[mask] == 0).mean()) == 0.0  # the renderer itself saw all of it


def test_perceive_cli_json(tmp_path):
    img = tmp_path / "seen.png"
    r = run_inproc("perceive", "--scene", "scenes/default.yaml", "--json", "--image-out", str(img))
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["ok"] and doc["detector"] == "color" and not doc["oracle"]
    ids = {o["id"] for o in doc["objects"]}
    assert ids == {"cup_blue", "cup_red", "bowl_green", "bottle_orange"}
    ev = doc["errors_vs_ground_truth"]
    assert ev["missed"] == [] and all(row["position_error_mm"] < CYLINDER_BOUND_MM for row in ev["matched"])
    assert doc["calibration"]["in_simulation"] and doc["calibration"]["error_vs_truth"]["translation_mm"] < 2
    import cv2

    pic = cv2.imread(str(img))
    assert pic.shape == (480, 1280, 3) and float(pic.std()) > 20


def test_perceive_cli_bad_camera_file_is_a_structured_failure(tmp_path):
    bad = tmp_path / "cam.yaml"
    bad.write_text(
        "name: x\nwidth: 640\nheight: 480\nfx: 615\nfy: 615\ncx: 319.5\ncy: 239.5\n"
        "T_base_camera: [[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]\n"
    )
    r = run_cli("perceive", "--scene", "scenes/default.yaml", "--camera-file", str(bad), "--json")
    assert r.returncode == 1 and "Traceback" not in r.stderr
    f = json.loads(r.stdout)["failure"]
    assert f["code"] == "SchemaInvalid" and f["field"] == "T_base_camera" and str(bad) in f["message"]


def test_calibrate_cli_writes_a_camera_file_perceive_then_uses(tmp_path):
    out = tmp_path / "camera.yaml"
    r = run_inproc("calibrate", "--scene", "scenes/default.yaml", "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["rms_px"] < 0.3 and doc["error_vs_truth"]["translation_mm"] < 2 and out.exists()
    r2 = run_inproc("perceive", "--scene", "scenes/t1.yaml", "--camera-file", str(out), "--json")
    assert r2.returncode == 0, r2.stderr
    assert json.loads(r2.stdout)["calibration"]["from_camera_file"] == str(out)


def test_run_with_perception_end_to_end_on_the_default_scene(tmp_path):
    log = tmp_path / "audit.jsonl"
    r = run_inproc(
        "run", "--scene", "scenes/default.yaml", "--perception", "--source", "cup_water", "--target", "cup_red",
        "--json", "--audit-log", str(log),
    )  # fmt: skip
    assert r.returncode == 0, r.stdout + r.stderr
    doc = json.loads(r.stdout)
    assert doc["ok"] and doc["perception"]["detector"] == "color"
    # poses from the camera, names and contents from the scene file's inventory by position
    inv = doc["perception"]["inventory"]
    assert inv["matched"]["cup_blue"] == "cup_water" and inv["matched"]["cup_red"] == "cup_red"
    assert "names, classes, colours and contents from the scene file's inventory" in inv["rule"]
    tools = [json.loads(x) for x in log.read_text().splitlines()]
    first_call = next(r for r in tools if r.get("tool") not in ("scene", None))
    assert first_call["tool"] == "setup_scene" and first_call["arguments"]["source"] == "camera"
    # the camera's own ids are not the scene's names: they are refused, with the names the scene has
    r2 = run_inproc(
        "run", "--scene", "default", "--perception", "--source", "cup_blue", "--target", "cup_red", "--json",
    )  # fmt: skip
    assert r2.returncode == 1 and json.loads(r2.stdout)["failure"]["code"] == "UnknownObject"


def test_language_with_perception_reads_the_inventorys_contents(tmp_path):
    """Issue 27 point 8: "pour the water ..." with --perception was refused (a camera sees no contents)."""
    r = run_inproc(
        "run", "pour the water into the cup on the right", "--scene", "default", "--perception", "--json",
        "--audit-log", str(tmp_path / "a.jsonl"),
    )  # fmt: skip
    doc = json.loads(r.stdout)
    assert r.returncode == 0, doc.get("failure")
    assert doc["task"]["source"] == "cup_water" and doc["task"]["target"] == "cup_red"
    assert doc["outcome"]["success"]


def test_frames_are_deterministic_with_the_seed():
    cam = load_camera_file()
    world = load("t1")
    frames = []
    for _ in range(2):
        with SimulatedRGBD(world, cam, mount_pose(None), seed=11) as s:
            frames.append(s.read())
    assert np.array_equal(frames[0].depth, frames[1].depth) and np.array_equal(frames[0].rgb, frames[1].rgb)
    assert math.isfinite(float(frames[0].depth.mean()))
    assert isinstance(pin.SE3.Identity(), pin.SE3)


def test_setup_scene_from_the_simulated_camera_through_the_runtime():
    from bt_pour.perception.pipeline import simulated_camera
    from bt_pour.protocol.runtime import ToolRuntime

    rt = ToolRuntime(load("default"))
    rt.bind(perception=simulated_camera())
    before = rt.scene.revision
    res = rt.call("setup_scene", {"scene": "t1", "source": "camera", "detector": "oracle"})
    assert res["ok"], res
    assert rt.scene.revision != before and len(rt.scene.objects) == len(load("t1").objects)
    assert res["data"]["perception"]["oracle"] is True and "oracle" in res["data"]["perception"]["detector"]
    again = rt.call("setup_scene", {"scene": "t1", "source": "camera"})  # calibrated once, then kept
    assert again["ok"] and again["data"]["perception"]["calibration"]["in_simulation"]


def test_the_engine_offers_its_camera_to_the_perceive_tools():
    """`bt-pour serve --perception` goes through Engine.offer_camera: setup_scene from the camera then works."""
    from bt_pour.engine import Engine

    with Engine(scene="default", audit_log=False) as engine:
        refused = engine.runtime.call("setup_scene", {"scene": "t1", "source": "camera", "detector": "oracle"})
        assert not refused["ok"]  # no camera offered yet
        engine.offer_camera()
        res = engine.runtime.call("setup_scene", {"scene": "t1", "source": "camera", "detector": "oracle"})
        assert res["ok"], res
        assert len(engine.scene.objects) == len(load("t1").objects)


def test_calibrate_writes_to_the_state_folder_not_where_it_runs(tmp_path):
    """Without --out the camera file goes to $XDG_STATE_HOME/bt_pour/camera.yaml; the folder it runs in stays empty."""
    import os
    import subprocess
    import sys

    work, state = tmp_path / "work", tmp_path / "state"
    work.mkdir()
    env = {**os.environ, "XDG_STATE_HOME": str(state), "BT_POUR_AUDIT_DIR": str(tmp_path / "audit")}
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "bt_pour.cli.main",
            "calibrate",
            "--scene",
            str(SCENES / "default.yaml"),
            "--json",
        ],
        cwd=work,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        stdin=subprocess.DEVNULL,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    written = state / "bt_pour" / "camera.yaml"
    assert json.loads(r.stdout)["camera_file"] == str(written) and written.exists()
    assert not list(work.iterdir())


def test_corrections_leave_an_undisturbed_look_alone_but_for_the_stated_edge_loss(calibrated):
    # no depth field: the tare moves the depth by < 0.2 % and the detector is asked once; the widths, short by
    # the masks' shaded rims, come out closer to the truth with the detector's stated edge loss added back
    cam, world = calibrated[0], load("t4")
    plain = perceive_scene(world, cam, "color", seed=3)
    fixed = perceive_scene(world, cam, "color", seed=3, corrections=True)
    assert plain.tare is None and fixed.tare["applied"] and fixed.tare["rounds"] == 1
    assert fixed.tare["correction_pct_p95"] < 0.2
    err = {}
    for name, result in (("plain", plain), ("fixed", fixed)):
        ev = evaluate(result, world)
        assert ev["missed"] == [] and ev["spurious"] == [], ev
        err[name] = [r["radius_error_mm"] for r in ev["matched"] if "radius_error_mm" in r]
    assert np.median(err["plain"]) < -1.0  # the bias the edge loss states
    assert abs(np.median(err["fixed"])) < 0.6 * abs(np.median(err["plain"])), err


def test_corrections_take_a_smooth_depth_error_out_of_the_lifted_objects(calibrated):
    # a 1 % field (the realistic profile's top) waving 80 px across: the objects' heights above the table (what the
    # depth's error moves most, the edge loss not at all) come out closer with the tare (median ~6 -> ~2 mm), and
    # every object is still found, nothing invented
    from bt_pour.perception.pipeline import PerceptionResult
    from bt_pour.perception.sensor import Conditions

    cam, world = calibrated[0], load("t4")
    field = Conditions(depth_error_pct=1.0, depth_correlation_px=80.0)
    errors: dict[bool, list[float]] = {False: [], True: []}
    for corrections in (False, True):
        for seed in (1, 2, 3):
            result = perceive_scene(world, cam, "color", seed=seed, conditions=field, corrections=corrections)
            assert isinstance(result, PerceptionResult), result
            ev = evaluate(result, world)
            assert ev["missed"] == [] and ev["spurious"] == [], (corrections, seed, ev)
            errors[corrections] += [abs(r["height_error_mm"]) for r in ev["matched"]]
    assert np.median(errors[True]) < 0.5 * np.median(errors[False]), errors


def test_perceive_with_corrections_says_what_it_took_out():
    r = run_inproc("perceive", "--scene", "scenes/t4.yaml", "--perception-corrections")
    assert r.returncode == 0, r.stderr
    assert "tare: over " in r.stdout and "negligible: the detector was not asked again" in r.stdout
    assert "edge loss: " in r.stdout and "cylinder(s) widened" in r.stdout
    doc = json.loads(run_inproc("perceive", "--scene", "scenes/t4.yaml", "--perception-corrections", "--json").stdout)
    assert doc["tare"]["applied"] and doc["tare"]["rounds"] == 1 and "warning" not in doc["tare"]
    assert all(o.get("edge_loss_mm", 0) > 0 for o in doc["objects"] if "radius" in o)


def test_run_refuses_perception_corrections_without_the_camera():
    r = run_inproc("run", "pour the water into the cup on the right", "--perception-corrections", "--json")
    assert r.returncode == 1
    failure = json.loads(r.stdout)["failure"]
    assert failure["code"] == "SchemaInvalid" and failure["field"] == "--perception-corrections"
