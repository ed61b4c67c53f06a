"""What perception's corrections know of the robot itself: a pixel whose depth error moved it along its ray off the
arm is still the arm (the ray-aware self filter), and nothing perceived stands where the robot's body is (proxies
cleared of it at the look's joint state)."""

from __future__ import annotations

import numpy as np
import pytest

from bt_pour.perception.camera import load_camera_file, mount_pose
from bt_pour.perception.lifting import BODY_CLEAR_FLOOR, Lifter, PerceivedObject, RobotSelfFilter
from bt_pour.robot.model import default_robot
from bt_pour.robot.spec import SAFE_Q
from bt_pour.scene.description import Table


@pytest.fixture(scope="module")
def camera():
    return load_camera_file().with_extrinsic(mount_pose(None))


@pytest.fixture(scope="module")
def robot():
    return default_robot()


@pytest.fixture(scope="module")
def along(camera, robot):
    """The self filter at the safe pose, ray-aware from the camera with the depth sensor's bound."""
    viewpoint = camera.T_base_camera.translation
    return RobotSelfFilter(robot, SAFE_Q, viewpoint=viewpoint, range_bound=camera.depth.range_bound)


def _centres(robot) -> np.ndarray:
    """Each robot proxy's centre at the safe pose (a point inside the robot)."""
    import pinocchio as pin

    data, gdata = robot.model.createData(), robot.collision_model.createData()
    pin.updateGeometryPlacements(robot.model, data, robot.collision_model, gdata, np.asarray(SAFE_Q, float))
    return np.array([np.asarray(gdata.oMg[k].translation) for k in range(len(robot.collision_model.geometryObjects))])


def test_a_point_the_depth_error_moved_along_its_ray_off_the_arm_is_still_the_arm(camera, robot, along):
    plain = RobotSelfFilter(robot, SAFE_Q)
    eye = camera.T_base_camera.translation
    moved = []
    for c in _centres(robot):
        ray = c - eye
        for share in np.linspace(0.3, 0.95, 14) * camera.depth.range_bound:
            for sign in (-1.0, 1.0):
                p = eye + ray * (1.0 + sign * share)
                if not plain.on_robot(p[None])[0]:  # off the arm where it is: only its ray says it is the arm
                    moved.append(p)
    assert len(moved) >= 10  # the geometry gives enough such points for the test to mean something
    assert along.on_robot(np.array(moved)).all()
    assert not plain.on_robot(np.array(moved)).any()


def test_points_further_along_the_ray_than_the_bound_or_on_the_table_are_not_the_arm(camera, robot, along):
    eye = camera.T_base_camera.translation
    beyond = []
    for c in _centres(robot):
        p = eye + (c - eye) * (1.0 + 3.0 * camera.depth.range_bound)
        ray_samples = eye + (p - eye)[None] * np.linspace(0.94, 1.06, 25)[:, None]
        if not RobotSelfFilter(robot, SAFE_Q).near(ray_samples).any():
            beyond.append(p)
    table = np.array([[0.5, 0.3, 0.0], [0.45, -0.2, 0.05], [0.6, 0.0, 0.1]])
    assert len(beyond) >= 3
    assert not along.on_robot(np.array(beyond)).any()
    assert not along.on_robot(table).any()


def _box(oid: str, xy: tuple[float, float], size: tuple[float, float, float]) -> PerceivedObject:
    return PerceivedObject(oid, "obstacle", "obstacle", "orange", xy, 0.0, size[2], size=size)


def test_a_proxy_reaching_into_the_robots_base_is_shrunk_clear_of_it(camera, along):
    lifter = Lifter(camera, Table(), along, body_clear=True)
    reaching = _box("obstacle_orange", (0.22, 0.0), (0.34, 0.30, 0.12))
    assert along.touches(*lifter._proxy(reaching, 1.0))
    skipped: list = []
    kept = lifter._clear_of_body([reaching], skipped)
    assert kept == [reaching] and not skipped
    cleared = reaching.evidence["body_cleared_by"]
    assert 0.0 < cleared <= 1.0 - BODY_CLEAR_FLOOR
    assert not along.touches(*lifter._proxy(reaching, 1.0))  # clear at its new size
    assert reaching.size[2] == 0.12  # only its width changed
    # and not smaller than it must be: a little wider and it touches again
    assert along.touches(*lifter._proxy(reaching, 1.02))


def test_a_proxy_the_body_runs_through_is_dropped_with_the_reason(camera, along):
    lifter = Lifter(camera, Table(), along, body_clear=True)
    on_base = _box("obstacle_white", (0.0, 0.0), (0.2, 0.2, 0.3))
    skipped: list = []
    assert lifter._clear_of_body([on_base], skipped) == []
    assert "the robot's body runs through its proxy" in skipped[0]["reason"]


def test_what_stands_clear_of_the_robot_is_left_as_it_is(camera, along):
    lifter = Lifter(camera, Table(), along, body_clear=True)
    cup = PerceivedObject("cup_blue", "cup", "cup", "blue", (0.5, 0.2), 0.0, 0.1, radius=0.035)
    skipped: list = []
    assert lifter._clear_of_body([cup], skipped) == [cup]
    assert cup.radius == 0.035 and "body_cleared_by" not in cup.evidence and not skipped
