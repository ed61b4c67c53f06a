"""What perception's corrections know of the robot itself: a pixel whose depth error moved it along its ray off the
arm is still the arm (the ray-aware self filter), and nothing perceived stands where the robot's body is (proxies
cleared of it at the look's joint state)."""

from __future__ import annotations

import numpy as np
import pytest

from bt_pour.perception.camera import load_camera_file, mount_pose
from bt_pour.perception.lifting import BODY_CLEAR_FLOOR, BODY_CLEARANCE_M, Lifter, PerceivedObject, RobotSelfFilter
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
    # one segment of the arm's image: some of its points on the arm where they are, the rest moved along their rays
    segment = np.vstack([_centres(robot), np.array(moved)])
    assert along.on_robot(segment).all()
    assert not plain.on_robot(np.array(moved)).any()


def test_a_segment_with_no_point_on_the_robot_keeps_every_point(robot, along):
    # a cup's top beside the base: some of its points lie within the ray band of the robot's proxies (joined to a
    # point of the arm's image they would go), but none touches the robot where it is, so none is taken away
    plain = RobotSelfFilter(robot, SAFE_Q)
    a = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    for x in np.arange(0.12, 0.30, 0.01):
        cup = np.column_stack([x + 0.03 * np.cos(a), 0.03 * np.sin(a), np.full(24, 0.10)])
        if not plain.near(cup).any() and along.on_robot(np.vstack([_centres(robot)[:1], cup]))[1:].any():
            break
    else:
        pytest.fail("no cup position both clear of the robot and inside its ray band")
    assert not along.on_robot(cup).any()


def test_points_further_along_the_ray_than_the_bound_or_on_the_table_are_not_the_arm(camera, robot, along):
    eye = camera.T_base_camera.translation
    beyond = []
    for c in _centres(robot):
        p = eye + (c - eye) * (1.0 + 3.0 * camera.depth.range_bound)
        b = camera.depth.range_bound
        ray_samples = eye + (p - eye)[None] * np.linspace(1.0 - b, 1.0 + b, 25)[:, None]
        if not RobotSelfFilter(robot, SAFE_Q).near(ray_samples).any():
            beyond.append(p)
    table = np.array([[0.5, 0.3, 0.0], [0.45, -0.2, 0.05], [0.6, 0.0, 0.1]])
    assert len(beyond) >= 3
    assert not along.on_robot(np.array(beyond)).any()
    assert not along.on_robot(table).any()


def _box(oid: str, xy: tuple[float, float], size: tuple[float, float, float]) -> PerceivedObject:
    """A perceived obstacle box at xy, yaw 0."""
    return PerceivedObject(oid, "obstacle", "obstacle", "orange", xy, 0.0, size[2], size=size)


def test_a_proxy_reaching_into_the_robots_base_is_cut_clear_from_the_robots_side(camera, along):
    lifter = Lifter(camera, Table(), along, body_clear=True)
    reaching = _box("obstacle_orange", (0.22, 0.0), (0.34, 0.30, 0.12))
    far_side = 0.22 + 0.34 / 2
    assert along.touching(*lifter._proxy(reaching), 0.0) is not None
    skipped: list = []
    kept = lifter._clear_of_body([reaching], skipped)
    assert kept == [reaching] and not skipped
    assert 0.0 < reaching.evidence["body_cleared_by"] <= 1.0 - BODY_CLEAR_FLOOR
    assert reaching.as_dict()["body_cleared_by"] == reaching.evidence["body_cleared_by"]  # reported with the object
    assert reaching.position[0] + reaching.size[0] / 2 == pytest.approx(far_side)  # the far side where it was seen
    assert reaching.size[1:] == (0.30, 0.12)  # only its depth toward the robot changed
    assert along.touching(*lifter._proxy(reaching), BODY_CLEARANCE_M) is None  # clear at its new size
    # and cut no more than it must: 2 mm deeper toward the robot and it is within the clearance again
    deeper = _box("probe", (reaching.position[0] - 0.001, 0.0), (reaching.size[0] + 0.002, 0.30, 0.12))
    assert along.touching(*lifter._proxy(deeper), BODY_CLEARANCE_M) is not None


def test_a_cup_just_clear_of_the_base_keeps_its_size_and_place(camera, along):
    lifter = Lifter(camera, Table(), along, body_clear=True)
    probe = PerceivedObject("probe", "cup", "cup", "blue", (0.30, 0.0), 0.0, 0.1, radius=0.035)
    while along.touching(*lifter._proxy(probe), BODY_CLEARANCE_M + 0.003) is None:  # walk it in to 8 mm clear
        probe.position = (probe.position[0] - 0.001, 0.0)
    cup = PerceivedObject("cup_blue", "cup", "cup", "blue", (probe.position[0] + 0.001, 0.0), 0.0, 0.1, radius=0.035)
    skipped: list = []
    assert lifter._clear_of_body([cup], skipped) == [cup] and not skipped
    assert cup.radius == 0.035 and cup.position == (probe.position[0] + 0.001, 0.0)


def test_a_top_the_image_cut_off_is_checked_at_its_visible_height(camera, along):
    # seen 0.35 m tall with its top out of view: its proxy reaches the tallest a scene holds (1 m), which the raised
    # arm is inside; that guess says nothing of where the robot is, so the footprint is kept
    lifter = Lifter(camera, Table(), along, body_clear=True)
    box = _box("box_tall", (0.25, 0.0), (0.10, 0.08, 1.0))
    box.evidence["visible_height"] = 0.35
    assert along.touching(*lifter._proxy(box), BODY_CLEARANCE_M) is not None  # the 1 m column meets the arm
    skipped: list = []
    assert lifter._clear_of_body([box], skipped) == [box] and not skipped
    assert box.size == (0.10, 0.08, 1.0) and "body_cleared_by" not in box.evidence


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
