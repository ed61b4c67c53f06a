"""Disturbance factors: each changes what it claims and nothing else, from stated ranges, seeded per trial."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bt_pour.eval.disturbances import DisturbanceError, draw, names, spec
from bt_pour.eval.disturbed import CLUTTER, KINDRED, task_ids
from bt_pour.eval.worlds import FAMILIES, generate

TASKS = ("t1", "t2", "t3", "t4")


def test_every_range_has_its_source_and_both_levels():
    doc = spec()
    for fname, factor in doc["factors"].items():
        assert factor.get("what"), fname
        for key, val in factor.items():
            if isinstance(val, dict):
                assert val["source"] and "realistic" in val and "harsh" in val, (fname, key)
    profiles, factors = names()
    assert set(profiles) >= {"none", "realistic", "harsh"} and set(doc["profiles"]["realistic"]) == set(factors)


def test_a_draw_lies_in_its_stated_range_and_a_factor_alone_draws_what_it_draws_in_a_profile():
    doc = spec()
    for seed in range(20):
        alone = draw("physics", "t1", seed).get("physics")
        inside = draw("realistic", "t1", seed).get("physics")
        assert alone == inside
        for key, val in doc["factors"]["physics"].items():
            if isinstance(val, dict) and isinstance(val["realistic"], list):
                lo, hi = val["realistic"]
                assert lo <= alone[key] <= hi, (key, alone[key])
    with pytest.raises(DisturbanceError, match="unknown disturbance"):
        draw("earthquake", "t1", 0)


def test_the_same_seed_gives_the_same_disturbed_world():
    for task in FAMILIES:
        for seed in (0, 7):
            a, b = generate(task, seed, "realistic"), generate(task, seed, "realistic")
            assert a.digest == b.digest and a.world == b.world and a.events == b.events
    assert generate("t1", 0, "realistic").digest != generate("t1", 0).digest


def _objects(scene: dict) -> dict[str, dict]:
    return {o["id"]: o for o in scene["objects"]}


@pytest.mark.parametrize("task", TASKS)
def test_clutter_only_adds_distractors_the_instruction_cannot_mean(task):
    for seed in range(8):
        base, cl = generate(task, seed), generate(task, seed, "clutter")
        before, told, world = _objects(base.scene), _objects(cl.scene), _objects(cl.world or cl.scene)
        assert {k: v for k, v in told.items() if k in before} == before  # nothing that was there moved or changed
        added = [o for k, o in told.items() if k not in before]
        v = cl.disturbance["values"]["clutter"]
        assert len(added) <= v["distractors"] and told == world  # the scene file lists what stands on the table
        task_classes = {c for i in task_ids(base) for c in KINDRED.get(before[i]["class"], {before[i]["class"]})}
        for o in added:
            assert (
                o["class"] not in task_classes
                and not o.get("material")
                and o["color"] not in (before[i].get("color") for i in task_ids(base))
            )
            assert any(o["class"] == c["class"] for c in CLUTTER)
        near = cl.tags["clutter"]["near_source_m"]
        assert near is None or 0.03 <= near <= 0.05


@pytest.mark.parametrize("task", TASKS)
def test_physics_changes_the_true_vessels_and_contacts_not_what_the_robot_is_told(task):
    for seed in range(6):
        base, ph = generate(task, seed), generate(task, seed, "physics")
        assert ph.scene == base.scene  # the scene file keeps the nominal fills and sizes
        v = ph.disturbance["values"]["physics"]
        world = _objects(ph.world)
        for oid, o in _objects(base.scene).items():
            w = world[oid]
            assert w["position"] == o["position"]  # nothing moved
            if o["class"] in ("cup", "mug", "glass"):
                assert w["radius"] == pytest.approx(min(0.0375, o["radius"] * v["radius_scale"]), abs=1e-4)
                assert w["height"] == pytest.approx(o["height"] * v["height_scale"], abs=1e-4)
                if o.get("fill") and o.get("material") != "eggs":
                    assert w["fill"] == pytest.approx(v["fill"], abs=1e-3)
        assert ph.physics["pad_friction"] == v["pad_friction"] and ph.physics["noslip_iterations"] == 0
        assert set(ph.physics["vessel_mass_kg"]) == {
            i for i, o in world.items() if o["class"] in ("cup", "mug", "glass")
        }


def test_the_physics_overrides_reach_the_simulation():
    pytest.importorskip("mujoco")
    from bt_pour.backends.mujoco.model import physics_settings

    base = physics_settings()
    s = physics_settings(
        {"pad_friction": 0.55, "torsional_m": 0.003, "noslip_iterations": 0, "grip_force_scale": 0.9,
         "table_friction": 0.45, "vessel_mass_kg": {"cup_A": 0.12}}
    )  # fmt: skip
    assert s["gripper"]["pad"]["friction"][:2] == [0.55, 0.003] and s["solver"]["noslip_iterations"] == 0
    assert s["gripper"]["force_limit"] == pytest.approx(0.9 * base["gripper"]["force_limit"])
    assert s["objects"]["table_friction"][0] == 0.45 and base["gripper"]["pad"]["friction"][0] == 1.0  # a copy
    from bt_pour.backends.mujoco.sim import Simulation
    from bt_pour.robot.spec import SAFE_Q
    from tests.helpers import load

    sim = Simulation(load("t1"), SAFE_Q, s)
    whole = sim.model.body_subtreemass[sim.body["cup_A"]]
    assert 0.12 <= whole <= 0.12 + 0.4  # the stated shell mass plus the water it holds


def test_the_field_of_view_factor_cuts_the_stated_fraction_of_the_object():
    from bt_pour.eval.disturbed import _y_for_cut
    from bt_pour.perception.camera import camera_for_mount, mount_pose

    cam, T = camera_for_mount(None), mount_pose(None)
    cuts = 0
    for task in TASKS:
        for seed in range(40):
            t = generate(task, seed, "field_of_view")
            fov = t.tags["field_of_view"]
            if not fov.get("cut"):
                continue
            cuts += 1
            o = _objects(t.scene)[fov["object"]]
            x, y = o["position"]
            # project the object's silhouette: the share beyond the image border is the drawn one
            us = []
            for dz in (0.2, 0.5, 0.8):
                for dy in np.linspace(-o["radius"], o["radius"], 9):
                    pc = T.actInv(np.array([x, y + dy, dz * o["height"]]))
                    us.append(cam.intrinsics.fx * pc[0] / pc[2] + cam.intrinsics.cx)
            lo, hi = min(us), max(us)
            outside = max(0.0, hi - (cam.intrinsics.width - 1), 0.0 - lo) / (hi - lo)
            assert outside == pytest.approx(fov["width_cut"], abs=0.02)
            assert _objects(t.world or t.scene)[fov["object"]]["position"] == o["position"]
            assert _y_for_cut(T, cam.intrinsics, x, o["radius"], o["height"], fov["width_cut"], math.copysign(1, y))
    assert 0.05 <= cuts / (4 * 40) <= 0.25  # about the stated share of trials (15 %), where a spot is free


def test_the_moving_world_plans_a_nudge_and_an_obstacle_without_moving_anything_yet():
    for seed in range(10):
        base, mw = generate("t1", seed), generate("t1", seed, "moving_world")
        assert mw.scene == base.scene and (mw.world is None or mw.world == base.scene)
        v = mw.disturbance["values"]["moving_world"]
        if "displace" in mw.events:
            d = mw.events["displace"]
            assert math.hypot(d["dx"], d["dy"]) == pytest.approx(v["displace_m"], abs=2e-4)
            assert d["object"] == base.pours[0][0]
        if "appear" in mw.events:
            a = mw.events["appear"]
            assert a["parked_z"] < 0 and a["spec"]["class"] == "obstacle"


def test_perception_conditions_change_the_image_and_the_depth_as_stated():
    pytest.importorskip("mujoco")
    pytest.importorskip("cv2")
    from bt_pour.perception.sensor import Conditions, SimulatedRGBD, egl_unavailable_reason

    if egl_unavailable_reason():
        pytest.skip(egl_unavailable_reason())
    from bt_pour.perception.camera import camera_for_mount, mount_pose
    from tests.helpers import load

    scene, cam, mount = load("t1"), camera_for_mount(None), mount_pose(None)
    with SimulatedRGBD(scene, cam, mount, seed=1, noise=False) as lab:
        ref = lab.read()
    with SimulatedRGBD(scene, cam, mount, seed=1, noise=False, conditions=Conditions(light_scale=0.7)) as dim:
        dark = dim.read()
    ratio = dark.rgb.astype(float).sum() / ref.rgb.astype(float).sum()
    assert 0.66 <= ratio <= 0.74  # the light scaled the image by 0.7 (rounding, clipping)
    field = Conditions(depth_error_pct=1.0, depth_correlation_px=80)
    with SimulatedRGBD(scene, cam, mount, seed=1, conditions=field) as a, SimulatedRGBD(scene, cam, mount, seed=1) as b:
        da, db = a.read().depth, b.read().depth
    ok = (da > 0) & (db > 0)
    rel = (da[ok] - db[ok]) / db[ok]
    assert 0.006 <= float(np.std(rel)) <= 0.014  # a 1 % field (and the sensor's own noise beside it)


def test_a_degraded_recalibration_makes_its_own_error_through_the_pipeline():
    pytest.importorskip("cv2")
    pytest.importorskip("mujoco")
    from bt_pour.perception.pipeline import calibrated_camera_for
    from bt_pour.perception.sensor import egl_unavailable_reason
    from tests.helpers import load

    if egl_unavailable_reason():
        pytest.skip(egl_unavailable_reason())
    desc = load("t1").description
    lab = calibrated_camera_for(desc, seed=0)
    rough = calibrated_camera_for(desc, seed=0, degraded={"views": 3, "blur_sigma_px": 0.4, "corner_noise_px": 1.0})
    e_lab = lab.calibration["error_vs_truth"]["translation_mm"]
    e_rough = rough.calibration["error_vs_truth"]["translation_mm"]
    assert rough.calibration["degraded"]["views"] == 3 and len(rough.calibration["per_view_rms_px"]) == 3
    assert e_rough > e_lab  # fewer, blurred, noisier views: a larger error, made by the pipeline, not drawn


def test_a_failed_recalibration_is_tried_once_per_block_and_fails_every_trial_of_it(monkeypatch):
    """The same degraded views fail the same way: the block's trials all fail, and the pipeline runs once."""
    from bt_pour.eval import harness
    from bt_pour.failures import FailureCode, FailureError, fail
    from bt_pour.perception import pipeline

    calls = []

    def calibrate(desc, seed, degraded):
        calls.append(seed)
        raise fail(FailureCode.PreconditionFailed, "too few ChArUco corners", stage="calibration")

    monkeypatch.setattr(pipeline, "calibrated_camera_for", calibrate)
    monkeypatch.setattr(harness, "_CALIBRATED", {})
    trials = [t for t in (generate("t1", s, disturbance="realistic") for s in range(12)) if t.disturbance]
    block = [t for t in trials if (t.disturbance["values"].get("calibration") or {}).get("block") is not None]
    same = [t for t in block if t.disturbance["values"]["calibration"] == block[0].disturbance["values"]["calibration"]]
    assert len(same) >= 2, "the test needs two trials of one calibration block"
    for t in same:
        with pytest.raises(FailureError, match="too few ChArUco corners"):
            harness._sensor(t)
    assert len(calls) == 1
