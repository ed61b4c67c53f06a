"""The pour's tilt as a flow-rate schedule: the flow model's relations, its schedule, and a planned T1 pour on it.

The schedule (bt_pour/motion/flow.py `SourceFlow.schedule`, pour.py `flow_schedule`) is the fastest tilt whose
outflow, the excess a quick tilt leaves standing over the lip included, lands inside the target; the hold
lasts until the head has fallen to the material's stop head. These tests replay the model's own equations
at a fine step along the schedule (an independent explicit integration, as the reduced-order world does
it), so a schedule that let the head run past its limit fails here, not only in a physics run.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import bt_pour.motion.pour as pour
from bt_pour.materials import capacity, spill_angle
from bt_pour.motion import flow
from bt_pour.motion.constraints import tilt_of
from bt_pour.motion.pour import flow_schedule, pour_plan
from bt_pour.motion.pour_profiles import PROFILES
from bt_pour.robot.spec import SAFE_Q
from tests.helpers import load

R, DEPTH = 0.032, 0.095  # T1's source cup, inside
WATER = PROFILES["liquid"]


def _replay(volume, lag, times, tilts, dt=1e-3, hold_s=0.0):
    """The weir model integrated explicitly (as the reduced-order world does) along tilt(t): heads and volume left."""
    t_end = times[-1] + hold_s
    v, heads = volume, []
    for t in np.arange(0.0, t_end, dt):
        th = float(np.interp(t, times, tilts)) - lag
        excess = v - capacity(R, DEPTH, th)
        if excess <= 0.0:
            heads.append(0.0)
            continue
        h = excess / flow.surface_area(R, DEPTH, th)
        heads.append(h)
        v -= min(excess, flow.weir_flow(R, th, h, WATER.discharge_coefficient) * dt)
    return np.array(heads), v


def _t1_schedule():
    volume = 0.6 * math.pi * R * R * DEPTH
    start = spill_angle(R, DEPTH, volume) - WATER.spill_margin
    tilts = np.linspace(start, WATER.max_tilt, 111)
    limit = flow.stream_head_limit(R, tilts, 0.03, 0.024, 0.032, WATER.velocity_coefficient, WATER.edge_margin)
    lags = (0.0, math.radians(5.0), math.radians(10.0))
    source = flow.SourceFlow(R, DEPTH, volume, 0.0, WATER.discharge_coefficient, WATER.stop_head, lags)
    sched = source.schedule(tilts, limit, math.radians(60))
    return volume, tilts, limit, lags, sched


def test_the_vectorised_flow_relations_equal_the_scalar_ones():
    tilts = np.radians(np.arange(-10.0, 130.0, 0.7))
    full = math.pi * R * R * DEPTH
    caps = flow.capacities(R, DEPTH, tilts)
    # The closed-form wedge against the scalar quadrature (401 nodes): within the quadrature's own error.
    assert np.max(np.abs(caps - [capacity(R, DEPTH, t) for t in tilts])) < 2e-4 * full
    assert np.allclose(flow.surface_areas(R, DEPTH, tilts), [flow.surface_area(R, DEPTH, t) for t in tilts])
    assert np.allclose(flow.weir_unit(R, tilts, 0.62), [flow.weir_flow(R, t, 1.0, 0.62) for t in tilts])


def test_the_stream_head_limit_lands_the_stream_inside_and_a_higher_head_does_not():
    tilts = np.radians([50.0, 60.0, 80.0, 95.0])
    sin = np.sin(np.minimum(tilts, math.pi / 2))  # the weir's lip rises as s^2 sin(tilt) / 2R up to level
    for drop in (0.03, 0.06):
        limit = flow.stream_head_limit(R, tilts, drop, 0.024, 0.032, 0.9, 0.008)
        assert np.all(limit > 0.005) and np.all(limit <= R * sin / 2 + 1e-12)
        fall = math.sqrt(2 * drop / flow.G)
        x = -0.024 + 0.9 * np.sqrt(2 * flow.G * limit) * fall  # where the stream's middle lands, from the axis
        half = np.minimum(R, np.sqrt(2 * R * limit / sin))
        assert np.all(x <= 0.032 - 0.008 + 1e-6)
        assert np.all(np.hypot(x, flow.STREAM_CORE * half) <= 0.032 - 0.008 / 4 + 1e-6)
    # From 6 cm up, the landing binds before the weir's validity does: 10 % more head lands the core outside.
    inner = limit < R * sin / 2 - 1e-6
    assert np.any(inner)
    h = 1.1 * limit[inner]
    x = -0.024 + 0.9 * np.sqrt(2 * flow.G * h) * fall
    half = np.minimum(R, np.sqrt(2 * R * h / sin[inner]))
    assert np.all((x > 0.024) | (np.hypot(x, flow.STREAM_CORE * half) > 0.032 - 0.008 / 4))


def test_the_schedule_keeps_the_head_under_its_limit_for_every_onset_lag():
    volume, tilts, limit, lags, sched = _t1_schedule()
    assert np.all(np.diff(sched.time) > 0)
    for lag in lags:
        heads, _ = _replay(volume, lag, sched.time, tilts)
        lim_t = np.interp(np.arange(len(heads)) * 1e-3, sched.time, limit)
        # A grid step's arrival may stand up to a step's capacity drop (0.5 deg) above the limit before it drains.
        assert np.max(heads - lim_t) < 1.0e-3, lag
    # At the skill's full rate the whole way, the excess stands far over the limit: the schedule is what holds it.
    fast = tilts[0] + (tilts - tilts[0])
    heads, _ = _replay(volume, 0.0, (fast - tilts[0]) / math.radians(60), tilts)
    assert np.max(heads) > 1.5 * np.max(limit)


def test_a_slower_tilt_than_the_schedule_keeps_the_head_lower_still():
    volume, tilts, limit, lags, sched = _t1_schedule()
    grid = np.linspace(tilts[0], tilts[-1], 200, endpoint=False)
    heads = []
    for stretch in (1.0, 1.4):
        h, _ = _replay(volume, lags[-1], stretch * sched.time, tilts)
        at = np.interp(np.arange(len(h)) * 1e-3, stretch * sched.time, tilts)
        heads.append(np.interp(grid, at, h))
    # Compared at equal tilts: the slower tilt has let more out, so less stands over the lip.
    assert np.all(heads[1] <= heads[0] + 2e-4)
    assert np.mean(heads[1]) < np.mean(heads[0])


def test_the_hold_ends_when_the_head_has_fallen_to_the_stop_head():
    volume, tilts, limit, lags, sched = _t1_schedule()
    assert sched.stop_s > 0.5
    for lag in lags:
        heads, left = _replay(volume, lag, sched.time, tilts, hold_s=sched.stop_s)
        assert heads[-1] <= WATER.stop_head * 1.05, lag
    # Held only half as long, the flow has not stopped yet.
    heads, _ = _replay(volume, 0.0, sched.time, tilts, hold_s=0.5 * sched.stop_s)
    assert heads[-1] > WATER.stop_head * 1.1


def test_the_nominal_lip_starts_at_the_upright_pose_and_comes_down_to_its_floor():
    """The lip table was raised 17 mm at every tilt past 80 deg by its smoothing (47 mm, not 30), and started
    3.5 mm below the upright pour pose's lip (a drop at the first waypoint)."""
    scene = load("t1")
    plan = pour_plan(scene.objects["cup_A"].spec, scene.objects["cup_B"].spec, grasp_z=0.06)
    assert plan.lip_table[0] == pytest.approx(plan.lip_high)
    assert max(plan.lip_table[95:]) == pytest.approx(plan.lip_low, abs=1e-3)
    assert all(a >= b - 1e-12 for a, b in zip(plan.lip_table, plan.lip_table[1:], strict=False))
    assert all(plan.lip_table[d] >= plan.required_lip_height(math.radians(d)) - 1e-9 for d in range(181))


@pytest.fixture(scope="module")
def t1_pour():
    """The canonical T1 pour planned once (seed 0), with the pour plan its stage used."""
    from bt_pour.engine import Engine
    from bt_pour.planner import MotionPlanner
    from bt_pour.robot.model import default_robot

    plans = []
    real = pour.StagedPour._pour

    def spy(self, state, ctx, plan):
        plans.append((plan, self.max_rate))
        return real(self, state, ctx, plan)

    scene = load("t1")
    e = Engine(scene.copy(), audit_log=False, feasibility_check=False)
    steps = e.template_steps(e.task(["cup_A"], "cup_B"), safe_pose=False)
    pour.StagedPour._pour = spy
    try:
        robot = default_robot()
        out = MotionPlanner(robot).plan_sequence(steps, scene, SAFE_Q, seed=0)
    finally:
        pour.StagedPour._pour = real
    assert out.ok, out.failure
    return robot, scene, out.verified.trajectory, *plans[-1]


def test_the_planned_tilt_never_runs_ahead_of_the_flow_schedule(t1_pour):
    robot, scene, traj, plan, rate = t1_pour
    sched = flow_schedule(plan, rate)
    live = scene.copy()
    seg = None
    for s in traj.segments:
        if "flow-limited tilt" in s.stage:
            seg = s
            break
        if s.event is not None:
            s.event.apply(live)
    assert seg is not None
    ks = range(seg.i0, seg.i1 + 1)
    tilt = np.array([tilt_of((robot.tcp_pose(traj.q[k]) * live.held.tcp_to_object).rotation) for k in ks])
    elapsed = traj.t[seg.i0 : seg.i1 + 1] - traj.t[seg.i0]
    # The planned tilt runs at most 2 % ahead of the schedule's clock (the timing's own slack on a rate cap).
    assert np.all(elapsed >= 0.98 * sched.time_at(tilt) - traj.dt)
    assert tilt[-1] == pytest.approx(plan.max_tilt, abs=math.radians(0.5))


def test_the_hold_lasts_until_the_model_replayed_on_the_timed_tilt_stops_and_the_pour_is_short(t1_pour):
    """The hold is the flow model replayed along the tilt as timed (explicitly here, at 1 ms) until the head is
    down to the stop head, plus the margin: for every onset lag. The timed tilt follows the schedule from behind,
    so that is shorter than the schedule's own stop time (which the hold was, 0.3 s longer on T1)."""
    robot, scene, traj, plan, rate = t1_pour
    assert (plan.source_radius, plan.source_depth) == pytest.approx((R, DEPTH))
    sched = flow_schedule(plan, rate)
    live = scene.copy()
    ks = []
    for s in traj.segments:
        if s.stage.startswith("pour into") and s.kind == "pour" and "return upright" not in s.stage:
            ks += list(range(s.i0 if not ks else s.i0 + 1, s.i1 + 1))
        elif not ks and s.event is not None:
            s.event.apply(live)  # the grasp: the cup is held from here
    obj = live.held.tcp_to_object
    tilts = np.array([tilt_of((robot.tcp_pose(traj.q[k]) * obj).rotation) for k in ks])
    times = traj.t[ks] - traj.t[ks[0]]
    hold = next(s for s in traj.segments if s.kind == "hold")
    flowing = traj.t[hold.i1] - traj.t[hold.i0] - plan.profile.hold_margin_s
    for lag in np.radians([0.0, 5.0, 10.0]):
        heads, _ = _replay(plan.source_volume, lag, times, tilts, hold_s=flowing)
        assert heads[-1] <= WATER.stop_head * 1.05, lag
    heads, _ = _replay(plan.source_volume, math.radians(10.0), times, tilts, hold_s=flowing - 0.3)
    assert heads[-1] > WATER.stop_head * 1.05  # and not much longer than it needs
    assert flowing < sched.stop_s - 0.2
    # The whole pour stage (tilt, hold, back upright) in planned motion time: 18.1 s with issue 10's pour, 8.75 s
    # before issue 25's second round (110 deg, the schedule's own stop time, back upright at 60 deg/s).
    pour_s = sum(traj.t[s.i1] - traj.t[s.i0] for s in traj.segments if s.stage.startswith("pour into"))
    assert pour_s < 8.5


def _turn_rates(robot, traj, seg) -> np.ndarray:
    """How fast the hand turns (rad/s, the angle between consecutive TCP orientations) over a segment."""
    import pinocchio as pin

    r = [robot.tcp_pose(traj.q[k]).rotation for k in range(seg.i0, seg.i1 + 1)]
    return np.array([np.linalg.norm(pin.log3(a.T @ b)) for a, b in zip(r[:-1], r[1:], strict=True)]) / traj.dt


def test_the_emptied_source_returns_upright_at_the_joint_limits_and_the_verifier_holds_a_full_one(t1_pour):
    """The 60 deg/s bound is the material's: the tilts keep it, the way back from the emptied cup goes faster
    (it was held to it: 2.6 s back); the verifier, held to the manifest's rate, passes that return only because
    the scene books the source empty, and fails the same motion where the pour left material in it."""
    import dataclasses

    from bt_pour.planner import MotionPlanner
    from bt_pour.verify.verifier import Verifier

    robot, scene, traj, plan, rate = t1_pour
    tilts = [s for s in traj.segments if s.kind == "pour" and "return upright" not in s.stage]
    back = [s for s in traj.segments if "return upright" in s.stage]
    assert max(_turn_rates(robot, traj, s).max() for s in tilts) <= rate * 1.03
    assert max(_turn_rates(robot, traj, s).max() for s in back) > rate * 1.1
    v = MotionPlanner(robot).verifier
    strict = Verifier(robot, v.limits, dataclasses.replace(v.settings, pour_rate_max=rate))
    assert strict.check(traj, scene).ok
    half = [
        dataclasses.replace(s, event=dataclasses.replace(s.event, fraction=0.5)) if s.kind == "hold" else s
        for s in traj.segments
    ]
    failures = strict.check(dataclasses.replace(traj, segments=half), scene).failures
    assert [f.message for f in failures] == ["pour tilt rate beyond the pour skill's bound"]
    assert "return upright" in failures[0].stage
    # Only a pour's own event exempts the way back: a source that was empty from the start is held to the bound
    # on its tilt like any other.
    dry = scene.copy()
    dry.set_fill(_pour_source(traj), 0.0)
    slow = Verifier(robot, v.limits, dataclasses.replace(v.settings, pour_rate_max=math.radians(10.0)))
    failures = slow.check(traj, dry).failures
    assert [f.message for f in failures] == ["pour tilt rate beyond the pour skill's bound"]
    assert "tilt to the spill angle" in failures[0].stage


def _pour_source(traj) -> str:
    """The source of a trajectory's pour (its hold's event)."""
    return next(s.event.source for s in traj.segments if s.kind == "hold")


def test_a_hold_asked_shorter_than_the_flow_keeps_the_way_back_at_the_materials_rate():
    """A `duration_s` that ends the hold before the model's flow has stopped leaves material in the cup: back
    upright at the skill's rate, not at the joint limits."""
    from bt_pour.engine import Engine
    from bt_pour.planner import MotionPlanner
    from bt_pour.robot.model import default_robot

    scene = load("t1")
    e = Engine(scene.copy(), audit_log=False, feasibility_check=False)
    steps = e.template_steps(e.task(["cup_A"], "cup_B"), safe_pose=False)
    steps = [(t, {**a, "duration_s": 0.3} if t == "pour" else a) for t, a in steps]
    robot = default_robot()
    out = MotionPlanner(robot).plan_sequence(steps, scene, SAFE_Q, seed=0)
    assert out.ok, out.failure
    traj = out.verified.trajectory
    hold = next(s for s in traj.segments if s.kind == "hold")
    assert traj.t[hold.i1] - traj.t[hold.i0] == pytest.approx(0.3, abs=traj.dt)
    back = [s for s in traj.segments if "return upright" in s.stage]
    assert max(_turn_rates(robot, traj, s).max() for s in back) <= math.radians(60.0) * 1.03
