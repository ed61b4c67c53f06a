"""Whole plans on the shipped scenes, and the structured failures of impossible ones."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bt_pour.failures import FailureCode, FailureError
from bt_pour.motion.constraints import tilt_of
from bt_pour.robot.spec import SAFE_Q
from tests.helpers import canonical_steps, load

TASKS = {
    "t1": (["cup_A"], "cup_B", True),
    "t2": (["cup_A", "cup_C", "cup_D"], "bowl_T", True),
    "t3": (["cup_beans"], "bowl_big", True),
    "t4": (["cup_A"], "cup_B", True),
    "fruit": (["apple"], "bowl", False),
    "default": (["cup_water"], "cup_red", True),
}


def plan(planner, name: str, seed: int = 0):
    sources, target, pour = TASKS[name]
    scene = load(name)
    steps = canonical_steps(scene, sources, target, pour=pour)
    return scene, planner.plan_sequence(steps, scene, SAFE_Q, seed=seed)


@pytest.mark.parametrize("name", list(TASKS))
def test_canonical_task_plans_and_verifies(planner, name):
    scene, out = plan(planner, name)
    assert out.ok, out.failure
    traj = out.verified.trajectory
    assert out.verified.revision == scene.revision
    assert traj.q[0] == pytest.approx(SAFE_Q)
    stages = [s.stage for s in traj.segments]
    assert any("grasp" in c for c in out.choices)
    if TASKS[name][2]:
        assert any("tilt" in s for s in stages) and any("return upright" in s for s in stages)


def test_t3_materials_pour_into_their_targets(planner):
    scene = load("t3")
    for src, tgt in (("cup_water", "cup_target"), ("mug_eggs", "bowl_big")):
        out = planner.plan_sequence(canonical_steps(scene, [src], tgt), scene, SAFE_Q)
        assert out.ok, (src, out.failure)


def test_pour_keeps_the_lip_over_the_target_and_tilts_within_bounds(planner, robot):
    scene, out = plan(planner, "t1")
    traj = out.verified.trajectory
    live = scene.copy()
    target = scene.get("cup_B")
    r_t = target.spec.radius
    max_tilt = 0.0
    for seg in traj.segments:
        if seg.kind == "pour":
            src = live.objects[live.held.object_id]
            for k in range(seg.i0, seg.i1 + 1):
                pose = robot.tcp_pose(traj.q[k]) * live.held.tcp_to_object
                tilt = tilt_of(pose.rotation)
                max_tilt = max(max_tilt, tilt)
                axis = pose.rotation[:, 2]
                # Lowest point of the source's rim: the lip.
                down = np.array([0, 0, -1.0]) - axis * np.dot([0, 0, -1.0], axis)
                lip = pose.translation + axis * src.spec.height + (down / (np.linalg.norm(down) or 1)) * src.spec.radius
                if tilt > math.radians(5):
                    assert np.linalg.norm(lip[:2] - target.pose.translation[:2]) < r_t
                    assert lip[2] > target.top_z
        if seg.event is not None:
            seg.event.apply(live)
    from bt_pour.motion.pour_profiles import PROFILES

    # No tilt was asked for: the pour tilts to its material class's maximum (water: 100 deg).
    assert max_tilt == pytest.approx(PROFILES["liquid"].max_tilt, abs=math.radians(1.0))
    assert out.verified.report.max_tilt_outside_pour_deg < 12.0


def test_material_moves_from_source_to_target(planner):
    from bt_pour.backends.kinematic import KinematicBackend

    scene, out = plan(planner, "t1")
    before = scene.get("cup_A").spec.fill
    backend = KinematicBackend()
    res = backend.run(out.verified, scene)
    assert res.ok
    assert scene.get("cup_A").spec.fill == 0.0
    assert scene.get("cup_B").spec.fill == pytest.approx(before)
    assert scene.get("cup_B").spec.material == "water"
    # Put back where it stood, upright.
    assert scene.get("cup_A").pose.translation == pytest.approx(np.array([0.42, 0.20, 0.0]), abs=1e-3)
    assert scene.held is None


def test_fruit_goes_into_the_bowl(planner):
    from bt_pour.backends.kinematic import KinematicBackend

    scene, out = plan(planner, "fruit")
    KinematicBackend().run(out.verified, scene)
    apple, bowl = scene.get("apple"), scene.get("bowl")
    assert apple.inside == "bowl"
    assert np.linalg.norm(apple.pose.translation[:2] - bowl.pose.translation[:2]) < bowl.spec.radius


def test_unknown_id_is_unknown_object():
    with pytest.raises(FailureError) as err:
        canonical_steps(load("t1"), ["cup_Z"], "cup_B")
    assert err.value.failure.code == FailureCode.UnknownObject
    assert err.value.failure.field == "source"


def test_a_target_15_m_away_is_target_unreachable_naming_the_stage(planner):
    scene = load("far")
    out = planner.plan_sequence(canonical_steps(scene, ["cup_far"], "cup_B"), scene, SAFE_Q)
    assert not out.ok
    assert out.failure.code == FailureCode.TargetUnreachable
    assert out.failure.stage == "pick cup_far / grasp poses"
    assert out.failure.evidence["candidates_tried"] > 0 and len(out.failure.evidence["target_xyz"]) == 3


def test_a_boxed_in_source_is_planning_failed_naming_the_stage(planner):
    scene = load("boxed")
    out = planner.plan_sequence(canonical_steps(scene, ["cup_A"], "cup_B"), scene, SAFE_Q)
    assert not out.ok
    assert out.failure.code == FailureCode.PlanningFailed
    assert out.failure.stage.startswith("pick cup_A")
    # the failure says what blocks: the box's walls, sampled over the rejected solutions
    assert any("wall_" in pair for pair in out.failure.evidence["blocked_by"])
    assert "wall_" in out.failure.message


def test_a_cup_near_the_base_is_grasped_from_a_side_the_wrist_can_reach(planner):
    """A mug 36 cm in front of the base (t3 world 5): every height of the cheapest approach directions brings the
    wrist onto the base, so each direction offers one height before any offers a second; the plan is found within
    the stage's candidate budget (all 24 went to two blocked directions before)."""
    from bt_pour.eval.worlds import generate
    from bt_pour.scene.description import parse_scene
    from bt_pour.scene.planning_scene import PlanningScene

    scene = PlanningScene.from_description(parse_scene(generate("t3", 5, "none").scene, "t3 world 5"))
    out = planner.plan("pick", {"object": "mug_eggs"}, scene, SAFE_Q)
    assert out.ok, out.failure
    grasps = next(s for s in out.stages if s["stage"] == "pick mug_eggs / grasp poses")
    assert grasps["tried"] < planner.settings.max_candidates


def _crowded_t4_steps():
    """T4 realistic world 1 on its true poses, the pour asked for 110 deg (water's own 100 deg fits there)."""
    from bt_pour.eval.harness import _true_world
    from bt_pour.eval.worlds import generate

    scene = _true_world(generate("t4", 1, "realistic"))
    steps = canonical_steps(scene, ["cup_src"], "cup_dst")
    return scene, [(t, {**a, "tilt_deg": 110} if t in ("move_to_pour", "pour") else a) for t, a in steps]


def test_a_pour_no_pose_can_tilt_names_what_the_tilts_run_into(planner, monkeypatch):
    """A target crowded by a tall box and clutter: at the profile's lip height (raising turned off) every pour
    pose's tilt collides, and the failure says with what (counted over the tilts tried), not only that it
    collided."""
    import bt_pour.motion.pour as pour

    monkeypatch.setattr(pour, "RAISED_LIPS", ())
    scene, steps = _crowded_t4_steps()
    out = planner.plan_sequence(steps, scene, SAFE_Q)
    assert not out.ok and out.failure.code == FailureCode.TargetUnreachable
    assert out.failure.stage == "move_to_pour cup_dst / pour poses"
    named = out.failure.evidence["blocked_by"]
    assert any("clutter_" in pair or "box_" in pair for pair in named)
    assert next(iter(named)) in out.failure.message


def test_a_target_crowded_at_the_lip_height_gets_the_whole_pour_raised_over_the_clutter(planner, robot):
    """The same world with RAISED_LIPS: the pour pose generator offers the poses again with the pour lifted, and
    the staged pour, reading the lift from the pose, keeps the lip that much higher at every tilt (and verifies)."""
    import bt_pour.motion.pour as pour
    from bt_pour.motion.context import PlanContext
    from bt_pour.motion.path import PlanState

    scene, steps = _crowded_t4_steps()
    out = planner.plan_sequence(steps, scene, SAFE_Q)
    assert out.ok, out.failure
    chosen = [c for c in out.choices if "lip raised" in c]
    assert chosen, out.choices
    raised = float(chosen[0].split("lip raised ")[1].split(" cm")[0]) / 100
    assert raised in pour.RAISED_LIPS
    # The pour pose's lip stands `raised` over the nominal upright lip; every tilt's lip keeps the raised table.
    piece = next(p for p in out.pieces if p.kind == "pour")
    state = PlanState(piece.waypoints[0], piece.scene)
    ctx = PlanContext(robot)
    nominal = pour.held_pour_plan(piece.scene, "cup_dst", math.radians(110))
    _, _, lip, rim = pour.pour_frame(ctx, state, "cup_dst")
    assert pour.raised_lip(nominal, float(lip[2]) - rim) == raised
    up = pour.held_pour_plan(piece.scene, "cup_dst", math.radians(110), raised=raised)
    assert up.lip_low == pytest.approx(nominal.lip_low + raised)
    assert min(up.lip_table) >= min(nominal.lip_table) + raised - 1e-9


def test_the_raise_a_pour_pose_was_made_for_is_read_back_from_its_height():
    """`raised_lip` is the inverse of the generator's lift: half a step decides, a few mm of residual do not."""
    import bt_pour.motion.pour as pour

    scene = load("t1")
    src, tgt = scene.objects["cup_A"].spec, scene.objects["cup_B"].spec
    nominal = pour.pour_plan(src, tgt)
    for r in (0.0, *pour.RAISED_LIPS):
        for residual in (-0.004, 0.0, 0.004):
            assert pour.raised_lip(nominal, nominal.lip_high + r + residual) == r
    assert pour.raised_lip(nominal, nominal.lip_high + 0.5) == 0.0  # no step that far: not a raised pose
    with pytest.raises(ValueError):
        pour.pour_plan(src, tgt, raised=0.03, lowered=math.radians(60))


def test_seeds_change_the_candidates_tried_first(planner):
    choices = {tuple(plan(planner, "t1", seed)[1].choices) for seed in range(1, 6)}
    assert len(choices) > 1


def test_every_plan_has_a_stage_report(planner):
    _, out = plan(planner, "t1")
    names = [s["stage"] for s in out.stages]
    for expected in (
        "pick cup_A / grasp poses",
        "pick cup_A / approach",
        "pick cup_A / move to pre-grasp",
        "move_to_pour cup_B / pour poses",
        "pour into cup_B / tilt and hold",
        "place original spot / place poses",
    ):
        assert expected in names
    assert all({"stage", "tried", "result", "time_s"} <= set(s) for s in out.stages)


@pytest.mark.long
@pytest.mark.parametrize("name", ["t1", "t2", "t3", "t4", "fruit"])
def test_twenty_seeds_all_succeed(planner, name):
    failures = []
    for seed in range(20):
        _, out = plan(planner, name, seed)
        if not out.ok:
            failures.append((seed, str(out.failure)))
    assert not failures


@pytest.mark.long
@pytest.mark.parametrize("name", ["t1", "t4"])
def test_a_hundred_seeds_all_succeed(planner, name):
    # Issue 14's sweep: no seed may fail (planning budgets are work and CPU based, not wall clock).
    # Seeds 0-19 are test_twenty_seeds_all_succeed's; together the two cover 0-99.
    failures = []
    for seed in range(20, 100):
        _, out = plan(planner, name, seed)
        if not out.ok:
            failures.append((seed, out.failure.stage, out.failure.message))
    assert not failures


def test_a_tilt_that_brings_the_palm_over_the_rim_gets_a_lip_that_clears_it():
    """T3 seed 1 (beans into a bowl, 130 deg): with the nominal lip every pour pose's tilt brings the palm
    into the bowl's rim (TargetUnreachable before); the generator then tries the palm-clearing profile."""
    import bt_pour.motion.pour as pour
    from bt_pour.eval.harness import TrialOptions, run_trial

    lifts: list[float] = []
    real = pour.held_pour_plan

    def spy(scene, target_id, tilt, hold_s=None, clear_palm=False, **kw):
        plan = real(scene, target_id, tilt, hold_s, clear_palm, **kw)
        if clear_palm:
            nominal = real(scene, target_id, tilt, hold_s)
            for d in range(181):  # the palm's profile asks at least the nominal's, and its table keeps to it
                need_n, need_p = nominal.required_lip_height(np.radians(d)), plan.required_lip_height(np.radians(d))
                assert need_p >= need_n - 1e-9 and plan.lip_table[d] >= need_p - 1e-9
            lifts.append(max(plan.required_lip_height(np.radians(d)) - nominal.lip_table[d] for d in range(181)))
        return plan

    pour.held_pour_plan = spy
    try:  # the harness's trial (its seed orders the candidates), planned and run on the kinematic backend
        record = run_trial("t3", "ours", 1, TrialOptions(backend="kinematic", perception=None))
    finally:
        pour.held_pour_plan = real
    assert record["success"], record.get("failure")
    assert lifts and max(lifts) > 0.003  # somewhere in the tilt the palm needs the lip higher than the nominal


def test_the_safe_pose_rises_over_an_obstacle_under_it():
    """T4 seed 5: the tall box stands under the safe position, where the held cup would meet it; the safe
    pose generator takes the same position higher up (PlanningFailed before)."""
    from bt_pour.engine import Engine
    from bt_pour.eval.worlds import generate
    from bt_pour.scene.description import parse_scene

    trial = generate("t4", 5)
    engine = Engine(parse_scene(trial.scene), audit_log=False)
    try:
        result = engine.run(trial.instruction)
    finally:
        engine.close()
    assert result.ok, result.failure


def test_the_lowered_pours_vectorised_lip_rule_equals_the_per_tilt_rule():
    """The lowered egg pour's lip rule, vectorised over tilts and insets for the inset search, agrees with the
    per-tilt rule the lip table and its checks use."""
    import math

    import pinocchio as pin

    from bt_pour.motion import pour
    from bt_pour.scene.description import parse_scene

    scene = parse_scene(
        {
            "name": "lowered pour",
            "objects": [
                {
                    "id": "mug",
                    "class": "mug",
                    "position": [0.5, 0.1],
                    "radius": 0.036,
                    "height": 0.095,
                    "material": "eggs",
                    "fill": 0.5,
                },
                {"id": "bowl", "class": "bowl", "position": [0.5, -0.2], "radius": 0.085, "height": 0.07},
            ],
        },
        "test",
    )
    src, tgt = (o for o in scene.objects)
    heading = pour.LOWERED_HEADINGS[0]
    # The TCP at the mug's axis, 45 mm up, the tool horizontal along the heading, the fingers closing across it.
    tool = np.array([math.cos(heading), math.sin(heading), 0.0])
    closing = np.cross([0.0, 0.0, 1.0], tool)
    rot = np.column_stack([np.cross(closing, tool), closing, tool])
    hand = pin.SE3(rot, np.array([0.0, 0.0, 0.045]))
    plan = pour.pour_plan(src, tgt, grasp_z=0.045, hand=hand, lowered=heading)
    assert plan.opening is not None and plan.inset_table  # over the opening, the lip sliding as it tilts
    tilts = np.radians(np.arange(0, 181, 15))
    insets = np.array([plan.inset_at(t) for t in tilts])
    vec = pour._needs(plan, tilts, insets)
    for i, t in enumerate(tilts):
        assert vec[i, i] == pytest.approx(plan.required_lip_height(t), abs=1e-12)
