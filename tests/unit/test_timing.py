"""Time parametrisation: limits respected, paths followed, rates capped."""

from __future__ import annotations

import numpy as np
import pytest

from bt_pour.motion.cartesian import TCP_SPEED_CAP
from bt_pour.motion.path import PathPiece
from bt_pour.motion.timing import TimingLimits, parametrize


@pytest.fixture
def limits(robot):
    return TimingLimits.for_robot(robot.velocity_limit, velocity_scaling=0.5)


def test_polyline_is_timed_within_limits_and_stays_on_the_segments(robot, limits):
    wps = np.array([[0, 0, 0, 0, 0, 0], [1.0, -0.5, 0.2, 0, 0.3, 0], [1.0, 0.5, -0.4, 1.0, 0.3, -1.0]])
    traj = parametrize([PathPiece("c", "connect", wps, dense=False)], robot.joint_names, limits)
    assert np.all(np.abs(traj.qd) <= limits.velocity * 1.0001)
    assert np.all(np.abs(traj.qdd) <= limits.acceleration * 1.0001)
    assert traj.q[0] == pytest.approx(wps[0]) and traj.q[-1] == pytest.approx(wps[-1])
    # Every sample lies on one of the two straight segments.
    for q in traj.q:
        d = min(_dist_to_segment(q, wps[0], wps[1]), _dist_to_segment(q, wps[1], wps[2]))
        assert d < 1e-6


def _dist_to_segment(p, a, b):
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
    return float(np.linalg.norm(p - (a + t * (b - a))))


def test_velocity_scaling_scales_the_speed(robot):
    wps = np.array([[0.0] * 6, [1.5, 0, 0, 0, 0, 0]])
    slow = parametrize(
        [PathPiece("c", "connect", wps, dense=False)],
        robot.joint_names,
        TimingLimits.for_robot(robot.velocity_limit, 0.2),
    )
    fast = parametrize(
        [PathPiece("c", "connect", wps, dense=False)],
        robot.joint_names,
        TimingLimits.for_robot(robot.velocity_limit, 0.8),
    )
    assert np.max(np.abs(slow.qd)) <= 0.2 * 3.14 * 1.0001
    assert slow.duration > fast.duration


def test_dense_path_respects_a_task_space_rate(robot, limits):
    n = 50
    wps = np.zeros((n, 6))
    wps[:, 5] = np.linspace(0, 1.2, n)
    tilt = np.linspace(0, 1.2, n)
    piece = PathPiece("tilt", "pour", wps, rate_limits=[(tilt, 0.3, "tilt_rate_rad_s")])
    traj = parametrize([piece], robot.joint_names, limits)
    assert np.max(np.abs(np.diff(traj.q[:, 5]) / traj.dt)) <= 0.3 * 1.01
    assert traj.duration >= 1.2 / 0.3


def test_hold_keeps_still_for_its_time(robot, limits):
    q = np.array([0.1, 0.2, -0.3, 0, 0.5, 0])
    traj = parametrize([PathPiece("h", "hold", np.array([q, q]), hold_s=1.5)], robot.joint_names, limits)
    assert traj.duration == pytest.approx(1.5, abs=limits.dt)
    assert np.allclose(traj.q, q)


def test_invalid_velocity_scaling_is_refused(robot):
    with pytest.raises(ValueError):
        TimingLimits.for_robot(robot.velocity_limit, 1.5)


def test_a_run_of_pieces_is_timed_through_its_waypoints_without_stopping(robot, limits):
    # Two smooth pieces in a row: the arm keeps moving across the junction and arrives sooner.
    t = np.linspace(0.0, 1.0, 60)[:, None]
    d1 = np.array([0.6, -0.3, 0.2, 0.4, 0.3, 0.0])
    d2 = np.array([0.3, 0.4, -0.2, 0.1, 0.0, 0.5])
    first = t * d1
    second = d1 + t * d2 + 0.05 * np.sin(np.pi * t) * np.array([0, 1, 0, 0, 0, 0])
    pieces = [PathPiece("a", "cartesian", first), PathPiece("b", "cartesian", second)]
    traj = parametrize(pieces, robot.joint_names, limits)
    stopping = parametrize(pieces, robot.joint_names, limits, through_waypoints=False)
    assert np.all(np.abs(traj.qd) <= limits.velocity * 1.0001)
    assert np.all(np.abs(traj.qdd) <= limits.acceleration * 1.0001)
    assert traj.q[0] == pytest.approx(first[0]) and traj.q[-1] == pytest.approx(second[-1])
    assert traj.duration <= stopping.duration + 1e-9  # through the waypoint is no slower than stopping there


def _junction_run(robot, limits):
    """Two smooth Cartesian pieces that meet at an angle, timed as one run."""
    t = np.linspace(0.0, 1.0, 60)[:, None]
    d1 = np.array([0.6, -0.3, 0.2, 0.4, 0.3, 0.0])
    second = d1 + t * np.array([0.3, 0.4, -0.2, 0.1, 0.0, 0.5])
    pieces = [PathPiece("a", "cartesian", t * d1), PathPiece("b", "cartesian", second)]
    return parametrize(pieces, robot.joint_names, limits)


def test_two_smooth_pieces_pass_their_junction_without_stopping(robot, limits):
    traj = _junction_run(robot, limits)
    assert np.linalg.norm(traj.qd[traj.segments[0].i1]) > 0.05


def _jerk(traj):
    return np.abs(np.diff(traj.qdd, axis=0)) / traj.dt


def test_a_run_keeps_every_joint_within_its_jerk_limit(robot, limits):
    traj = _junction_run(robot, limits)
    assert np.all(_jerk(traj) <= limits.jerk * 1.0001)


@pytest.fixture(scope="module")
def t1_plan(planner):
    from bt_pour.robot.spec import SAFE_Q
    from tests.helpers import canonical_steps, load

    scene = load("t1")
    out = planner.plan_sequence(canonical_steps(scene, ["cup_A"], "cup_B"), scene, SAFE_Q, seed=0)
    assert out.ok, out.failure
    return out.verified.trajectory


def test_a_planned_task_keeps_velocity_acceleration_and_jerk_limits(t1_plan, limits):
    traj = t1_plan
    assert np.all(np.abs(traj.qd) <= limits.velocity * 1.0001)
    assert np.all(np.abs(traj.qdd) <= limits.acceleration * 1.0001)
    assert np.all(_jerk(traj) <= limits.jerk * 1.0001)


def _tcp_speeds(robot, traj) -> dict[str, float]:
    """Each Cartesian segment's fastest TCP speed (m/s)."""
    data = robot.new_data()
    out = {}
    for seg in traj.segments:
        if seg.kind == "cartesian":
            p = np.array([robot.tcp_pose(traj.q[k], data).translation for k in range(seg.i0, seg.i1 + 1)])
            out[seg.stage] = float(np.max(np.linalg.norm(np.diff(p, axis=0), axis=1)) / traj.dt)
    return out


def test_cartesian_moves_reach_the_declared_tcp_speed_cap(robot, t1_plan):
    # ISO 10218-1's reduced speed, declared once (it was 0.1 m/s: the 10 cm lift never went faster).
    lift = _tcp_speeds(robot, t1_plan)["pick cup_A / lift"]
    assert TCP_SPEED_CAP == pytest.approx(0.25)
    assert lift > 0.8 * TCP_SPEED_CAP


def test_cartesian_moves_keep_the_tcp_speed_cap_and_tilts_the_tilt_rate(robot, t1_plan):
    import pinocchio as pin

    traj = t1_plan
    data = robot.new_data()
    rot = [robot.tcp_pose(q, data).rotation for q in traj.q]
    for stage, speed in _tcp_speeds(robot, traj).items():
        assert speed <= TCP_SPEED_CAP * 1.03, stage  # the cap is set on the planned path's length
    for seg in traj.segments:
        # The way back upright from the emptied cup is bounded by the joint limits only (test_pour_schedule).
        if seg.kind == "pour" and "return upright" not in seg.stage:
            # The hand's turn between samples (the tool's z axis lies along the tilt axis: it barely moves).
            turn = [np.linalg.norm(pin.log3(rot[k].T @ rot[k + 1])) / traj.dt for k in range(seg.i0, seg.i1)]
            assert max(turn) <= np.radians(60.0) * 1.03, seg.stage
            assert max(turn) > np.radians(20.0), seg.stage  # it is measured at all


def test_the_arm_keeps_moving_between_a_connection_and_its_cartesian_move(t1_plan):
    traj = t1_plan
    names = [s.stage for s in traj.segments]
    seg = traj.segments[names.index("pick cup_A / move to pre-grasp")]
    assert traj.segments[names.index("pick cup_A / approach")].i0 == seg.i1
    assert np.linalg.norm(traj.qd[seg.i1]) > 1e-3


def test_a_run_timed_again_comes_from_the_memo_and_a_changed_run_does_not(robot, limits):
    from bt_pour.motion.timing import time_run_once

    t = np.linspace(0.0, 1.0, 60)[:, None]
    d1 = np.array([0.6, -0.3, 0.2, 0.4, 0.3, 0.0])
    pieces = [PathPiece("a", "cartesian", t * d1, rate_limits=[(t[:, 0] * 0.1, 0.25, "tcp_speed_m_s")])]
    first = time_run_once(pieces, limits)
    again = time_run_once([PathPiece("a", "cartesian", t * d1, rate_limits=pieces[0].rate_limits)], limits)
    assert all(a is b for a, b in zip(first, again, strict=True))  # equal content: the same timed samples
    assert not first[0].flags.writeable
    slower = [PathPiece("a", "cartesian", t * d1, rate_limits=[(t[:, 0] * 0.1, 0.05, "tcp_speed_m_s")])]
    other = time_run_once(slower, limits)
    assert len(other[0]) > len(first[0])  # a tighter cap is a different run, timed afresh
    traj = parametrize(pieces, robot.joint_names, limits)
    assert np.allclose(traj.q[1:], first[0]) and traj.q.flags.writeable
