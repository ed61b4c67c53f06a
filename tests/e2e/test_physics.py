"""The MuJoCo physics backend: real grasping, real material transfer, skills that check their outcome.

Fast tests use the reduced-order material model (a few seconds each); particle runs are `long`.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the [physics] extra (mujoco) is not installed")

from bt_pour.backends.mujoco.backend import MujocoBackend  # noqa: E402
from bt_pour.backends.outcome import OutcomeThresholds, measure_world, trial_outcome  # noqa: E402
from bt_pour.protocol.runtime import ToolRuntime  # noqa: E402
from bt_pour.resources import SHIPPED_POURS  # noqa: E402
from tests.helpers import load  # noqa: E402

T1_DEFAULT = [
    ("pick", {"object": "cup_water"}),
    ("move_to_pour", {"target": "cup_red"}),
    ("pour", {"target": "cup_red"}),
]


def _run(rt, calls):
    out = []
    for tool, args in calls:
        res = rt.call(tool, args)
        out.append(res)
        if not res["ok"]:
            break
    return out


def _runtime(scene_name, material="reduced", seed=0):
    scene = load(scene_name)
    backend = MujocoBackend(material_model=material, seed=seed)
    return ToolRuntime(scene, backend, seed=seed), backend, scene.copy()


def test_held_cup_survives_lift_carry_and_110_deg_tilt_without_slipping():
    rt, be, _ = _runtime("t1")
    res = _run(
        rt,
        [
            ("pick", {"object": "cup_A"}),
            ("move_to_pour", {"target": "cup_B"}),
            ("pour", {"target": "cup_B", "tilt_deg": 110}),
        ],
    )
    assert [r["ok"] for r in res] == [True, True, True], [r.get("failure") for r in res]
    pick = res[0]["feedback"]["grasps"][0]
    assert pick["held"] and pick["evidence"]["object_rise_m"] > 0.09  # lifted 10 cm with the hand
    slips = [g["evidence"]["slip_deg"] for r in res for g in r["feedback"]["grasps"]]
    assert max(slips) < 5.0, slips
    # The hand really tilted the cup to 110 deg (measured in the world, not the plan).
    assert res[2]["feedback"]["pours"][0]["left_in_source"] < 0.05


def test_t1_water_pour_on_the_default_scene_lands_in_the_reduced_order_model():
    fractions = []
    for _ in range(2):
        rt, be, start = _runtime("default")
        res = _run(rt, [*T1_DEFAULT, ("place", {})])
        assert all(r["ok"] for r in res), [r.get("failure") for r in res]
        out = trial_outcome(measure_world(be, rt.scene, start, [("cup_water", "cup_red")]))
        assert out.success, out.lines()
        fractions.append(out.world.pours[0].in_target)
    assert fractions[0] >= 0.95
    # The simulation is deterministic; OMPL's sampler is seeded once per process, so the second plan's
    # connections differ slightly and so does the last digit of the measurement.
    assert abs(fractions[0] - fractions[1]) < 0.005


def test_a_pour_at_a_target_15_cm_away_from_where_the_plan_thinks_fails_with_the_outcome_block():
    rt, be, start = _runtime("default")
    be.bind_scene(rt.scene)
    be.displace("cup_red", 0.0, -0.15)  # the world differs from the planning scene
    res = _run(rt, T1_DEFAULT)
    assert res[-1]["tool"] == "pour"
    assert res[-1]["ok"] is False and res[-1]["failure"]["code"] == "Spilled"
    out = trial_outcome(measure_world(be, rt.scene, start, [("cup_water", "cup_red")]), OutcomeThresholds())
    assert out.world.pours[0].in_target < 0.20
    assert not out.success
    lines = out.lines()
    assert lines[0].startswith("outcome: FAILED") and "% in target" in lines[1] and "thresholds:" in lines[-1]


def test_a_grasp_on_an_object_displaced_3_cm_yields_grasp_failed_with_evidence():
    rt, be, _ = _runtime("t1")
    be.bind_scene(rt.scene)
    radial = rt.scene.objects["cup_A"].pose.translation[:2]
    d = 0.03 * radial / np.linalg.norm(radial)
    be.displace("cup_A", float(d[0]), float(d[1]))  # 3 cm further from the robot than the scene says
    observed = []
    rt.bind(observe=lambda: observed.append(rt.scene.revision) or (rt.scene.description, {"detector": "test stand-in"}))
    res = rt.call("pick", {"object": "cup_A"})
    assert res["ok"] is False
    f = res["failure"]
    assert f["code"] == "GraspFailed" and f["evidence"]["object"] == "cup_A"
    assert "finger_gap_m" in f["evidence"] and "pad_force_n" in f["evidence"]
    assert rt.scene.held is None  # the planning scene does not claim it is held
    # The retry re-observes the scene before it re-plans.
    rt.call("pick", {"object": "cup_A"})
    assert observed


def test_eggs_dropped_from_20_cm_count_as_broken_and_from_1_cm_do_not():
    for height, broken in ((0.20, True), (0.01, False)):
        scene = load("t3")
        be = MujocoBackend()
        be.bind_scene(scene)
        sim, mat = be.sim, be.material
        bowl = sim.object_pose("bowl_big").translation
        for k, b in enumerate(mat.pieces["mug_eggs"]):
            adr = sim.model.jnt_qposadr[sim.model.body_jntadr[b]]
            dadr = sim.model.jnt_dofadr[sim.model.body_jntadr[b]]
            sim.data.qpos[adr : adr + 3] = bowl + np.array([0.03 * (2 * k - 1), 0.0, 0.005 + 0.023 + height])
            sim.data.qvel[dadr : dadr + 6] = 0.0
        mujoco.mj_forward(sim.model, sim.data)
        for _ in range(int(0.6 / sim.model.opt.timestep)):
            sim.step()
            mat.substep(sim)
        m = mat.measure(sim, "mug_eggs", "bowl_big")
        assert m.in_target == 1.0, height
        assert (m.broken == m.pieces) is broken, (height, mat.peak_forces("mug_eggs"))


def test_a_nudged_mug_takes_its_eggs_along_and_stays_upright():
    # someone bumps the table: the mug slides 4 cm with its eggs, it is not pulled out from under them
    scene = load("t3")
    be = MujocoBackend()
    be.bind_scene(scene)
    sim, mat = be.sim, be.material
    before = sim.object_pose("mug_eggs").translation.copy()
    eggs = [sim.data.xpos[b].copy() for b in mat.pieces["mug_eggs"]]
    be.displace("mug_eggs", 0.03, 0.025)
    for _ in range(int(0.3 / sim.model.opt.timestep)):
        sim.step()
        mat.substep(sim)
    pose = sim.object_pose("mug_eggs")
    moved = pose.translation - before
    assert np.allclose(moved[:2], (0.03, 0.025), atol=0.004) and abs(moved[2]) < 0.003
    assert pose.rotation[2, 2] > math.cos(math.radians(3))  # upright: its axis within 3 deg of vertical
    for b, at in zip(mat.pieces["mug_eggs"], eggs, strict=True):
        assert np.allclose(sim.data.xpos[b][:2] - at[:2], (0.03, 0.025), atol=0.01)  # each egg went along


def test_kinematic_backend_reports_the_trivial_truth():
    scene = load("t1")
    rt = ToolRuntime(scene)
    res = _run(
        rt, [("pick", {"object": "cup_A"}), ("move_to_pour", {"target": "cup_B"}), ("pour", {"target": "cup_B"})]
    )
    assert all(r["ok"] for r in res)
    fb = res[0]["feedback"]
    assert fb["measured_by"].startswith("planned state") and fb["grasps"][0]["held"]
    assert res[2]["feedback"]["pours"][0]["in_target"] == 1.0


def _egl_available() -> bool:
    try:
        from bt_pour.backends.mujoco.render import gl_context

        gl_context(16, 16).free()
        return True
    except Exception:  # noqa: BLE001
        return False


@pytest.mark.slow
@pytest.mark.skipif(not _egl_available(), reason="no offscreen OpenGL (EGL or OSMesa) on this machine")
def test_video_writes_a_playable_mp4_with_non_blank_frames(tmp_path):
    import imageio.v3 as iio

    path = tmp_path / "run.mp4"
    scene = load("t1")
    be = MujocoBackend(video=str(path), video_fps=10.0)
    rt = ToolRuntime(scene, be)
    assert rt.call("pick", {"object": "cup_A"})["ok"]
    be.close()
    frames = iio.imread(path)
    assert frames.ndim == 4 and frames.shape[0] >= 20 and frames.shape[-1] == 3
    assert frames.shape[2] == 2 * frames.shape[1] * 4 // 3  # overview | wrist, side by side
    assert float(frames[len(frames) // 2].std()) > 10.0  # not a blank frame
    assert float(np.abs(frames[-1].astype(float) - frames[0].astype(float)).mean()) > 1.0  # the arm moved


@pytest.mark.long
@pytest.mark.parametrize("seed", [0, 1, 2])  # the particles' packing jitter and the plan's connections differ
def test_t1_water_pour_on_the_default_scene_lands_with_particles(seed):
    rt, be, start = _runtime("default", material="particles", seed=seed)
    res = _run(rt, T1_DEFAULT)
    assert all(r["ok"] for r in res), [r.get("failure") for r in res]
    out = trial_outcome(measure_world(be, rt.scene, start, [("cup_water", "cup_red")]))
    assert out.world.pours[0].in_target >= 0.95, out.lines()


def test_outcome_thresholds_are_flags_printed_with_the_result():
    t = OutcomeThresholds(min_fraction=0.9, max_source_tilt_deg=5, max_source_offset_m=0.02)
    assert t.flags() == "--min-transfer 0.9 --max-source-tilt 5 --max-source-offset 0.02"
    assert math.isclose(OutcomeThresholds().min_fraction, 0.8)


@pytest.mark.long
@pytest.mark.parametrize("material", ["reduced", "particles"])
@pytest.mark.parametrize(("scene", "source", "target"), SHIPPED_POURS)
def test_every_shipped_pour_lands_95_percent_and_breaks_no_egg(scene, source, target, material):
    rt, be, start = _runtime(scene, material=material)
    calls = [("pick", {"object": source}), ("move_to_pour", {"target": target}), ("pour", {"target": target})]
    res = _run(rt, [*calls, ("place", {})])
    assert all(r["ok"] for r in res), [r.get("failure") for r in res]
    out = trial_outcome(measure_world(be, rt.scene, start, [(source, target)]))
    p = out.world.pours[0]
    assert p.in_target >= 0.95 and p.broken == 0, out.lines()
    assert out.success, out.lines()


def test_a_perceived_scene_is_a_new_belief_not_a_new_world():
    rt, be, _ = _runtime("t1")
    truth = be.sim.object_pose("cup_A").translation.copy()
    world = be.world_scene()  # what a camera sees: the simulated world, not the belief
    data = rt.scene.description.model_dump(by_alias=True, exclude_none=True)
    for o in data["objects"]:
        if o["id"] == "cup_A":
            o["position"] = [o["position"][0] + 0.01, o["position"][1]]
    res = rt.setup_perceived(data, "test: shifted belief (stand-in for a camera)")
    assert res.ok, res
    assert rt.scene.objects["cup_A"].pose.translation[0] == pytest.approx(truth[0] + 0.01)
    assert rt.call("pick", {"object": "cup_A"})["ok"]
    assert world.objects["cup_A"].pose.translation[0] == pytest.approx(truth[0])  # the world's own truth


@pytest.mark.parametrize("seed", [8, 59])
def test_eggs_are_poured_from_inside_the_bowls_opening_and_none_breaks(seed):
    """T3 egg worlds: seed 8 broke an egg when poured over the rim (51.6 N at the bowl floor vs the 45 N mark);
    seed 59 broke both in the mug at the lift (the upper egg slid off the lower one and wedged the pair)."""
    import bt_pour.motion.pour as pour
    from bt_pour.eval.harness import TrialOptions, run_trial

    plans: list = []
    real = pour.StagedPour._pour

    def spy(self, state, ctx, plan):
        plans.append(plan)
        return real(self, state, ctx, plan)

    pour.StagedPour._pour = spy
    try:
        record = run_trial("t3", "ours", seed, TrialOptions(perception=None))
    finally:
        pour.StagedPour._pour = real
    assert record["success"], record.get("failure")
    (p,) = record["outcome"]["pours"]
    assert p["pieces"] == 2 and p["broken"] == 0 and p["in_target"] == 1.0
    assert plans and all(plan.opening is not None for plan in plans)  # from inside the opening, hand behind
    leave = slice(90, int(np.degrees(plans[-1].max_tilt)) + 1)  # where the eggs roll out (95-115 deg measured)
    assert max(plans[-1].lip_table[leave]) < 0.03  # no palm-clearing lift (to ~4 cm) while they leave
