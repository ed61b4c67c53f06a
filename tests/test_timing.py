"""Time parametrisation: limits respected, paths followed, rates capped."""

from __future__ import annotations

import numpy as np
import pytest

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
