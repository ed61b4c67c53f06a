"""Scene files, the planning scene's revisions and attachments, and collision checking."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from bt_pour.robot.spec import SAFE_Q, default_spec
from bt_pour.scene.collision import CollisionWorld
from bt_pour.scene.description import SceneError, load_scene_file, parse_scene
from tests.helpers import SCENES, load

SHIPPED = ["t1", "t2", "t3", "t4", "fruit", "default"]


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scenes_load_and_start_collision_free(robot, name):
    scene = load(name)
    assert scene.objects
    world = CollisionWorld(robot, scene)
    assert world.is_valid(SAFE_Q), world.contacts(SAFE_Q)


def test_t1_is_the_seed_set_up():
    scene = load("t1")
    a, b = scene.get("cup_A").spec, scene.get("cup_B").spec
    assert a.material == "water" and a.fill > 0
    assert b.is_empty and b.is_container


def test_t4_has_a_tall_obstacle_between_source_and_target():
    scene = load("t4")
    a, b = scene.get("cup_A").pose.translation, scene.get("cup_B").pose.translation
    box = scene.get("tall_box")
    mid = box.pose.translation
    assert box.spec.proxy_height >= 0.3
    # The box sits on the segment between the two cups.
    t = np.dot(mid[:2] - a[:2], b[:2] - a[:2]) / np.dot(b[:2] - a[:2], b[:2] - a[:2])
    closest = a[:2] + t * (b[:2] - a[:2])
    assert 0.2 < t < 0.8 and np.linalg.norm(mid[:2] - closest) < 0.05


@pytest.mark.parametrize(
    ("text", "field", "expected"),
    [
        (
            "name: x\nobjects:\n  - {id: c, class: cup, position: [0.4, 0.1], radius: -1, height: 0.1}\n",
            "objects[0].radius",
            "greater than 0",
        ),
        (
            "name: x\nobjects:\n  - {id: c, class: spoon, position: [0.4, 0.1], radius: 0.03, height: 0.1}\n",
            "objects[0].class",
            "'cup'",
        ),
        (
            "name: x\nobjects:\n  - {id: c, class: cup, position: [0.4], radius: 0.03, height: 0.1}\n",
            "objects[0].position",
            "",
        ),
        (
            "name: x\nobjects:\n  - {id: c, class: cup, position: [0.4, 0.1], radius: 0.03}\n",
            "objects[0]",
            "both radius and height",
        ),
        (
            "name: x\nobjects:\n  - {id: c, class: cup, position: [0.4, 0.1], radius: 0.03, height: 0.1, "
            "colour: red}\n",
            "objects[0].colour",
            "Extra inputs",
        ),
        (
            "name: x\nobjects:\n  - {id: c, class: cup, position: [0.4, 0.1], radius: 0.03, height: 0.1}\n"
            "  - {id: c, class: cup, position: [0.5, 0.1], radius: 0.03, height: 0.1}\n",
            "objects[1].id",
            "duplicate",
        ),
        (
            "name: x\nobjects:\n  - {id: c, class: cup, position: [5.0, 0.1], radius: 0.03, height: 0.1}\n",
            "objects[0].position",
            "off the table",
        ),
        ("name: x\nobjects: [\n", "line", "valid YAML"),
    ],
)
def test_bad_scene_files_name_file_field_and_expectation(tmp_path, text, field, expected):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(SceneError) as err:
        load_scene_file(path)
    assert err.value.file == str(path)
    assert err.value.field.startswith(field)
    assert expected in err.value.expected
    assert str(path) in str(err.value)


def test_missing_scene_file_is_a_scene_error(tmp_path):
    with pytest.raises(SceneError, match="file not found"):
        load_scene_file(tmp_path / "nope.yaml")


def test_every_edit_changes_the_revision():
    scene = load("t1")
    seen = {scene.revision}
    scene.move_object("cup_B", pin.SE3(np.eye(3), np.array([0.5, -0.2, 0.0])))
    seen.add(scene.revision)
    scene.attach("cup_A", pin.SE3.Identity(), 0.07)
    seen.add(scene.revision)
    scene.detach(pin.SE3(np.eye(3), np.array([0.4, 0.2, 0.0])))
    seen.add(scene.revision)
    scene.set_gripper(default_spec().gripper.max_opening)
    seen.add(scene.revision)
    assert len(seen) == 5
    assert scene.copy().revision == scene.revision


def test_held_object_moves_with_the_gripper_and_collides_with_the_world(robot):
    scene = load("t1")
    q = SAFE_Q.copy()
    tcp = robot.tcp_pose(q)
    cup = scene.get("cup_A")
    # Hold cup_A 5 cm below the TCP: it now travels with the hand.
    scene.attach("cup_A", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.05])), 0.07)
    assert not any(o.spec.id == "cup_A" for o in scene.world_objects())
    world = CollisionWorld(robot, scene)
    assert world.is_valid(q)
    held_name = "held:cup_A"
    assert held_name in world.body
    # Put cup_B where the held cup is: collision between the held object and the world.
    pose = scene.held_object_pose(tcp)
    scene.move_object("cup_B", pin.SE3(np.eye(3), pose.translation - np.array([0, 0, 0.02])))
    contacts = CollisionWorld(robot, scene).contacts(q)
    assert any({c.body_a, c.body_b} == {held_name, "cup_B"} for c in contacts)
    del cup


def test_near_coaxial_cylinders_overlapping_deeply_collide(robot):
    """Regression: coal with contacts disabled reported no collision for this overlap."""
    scene = load("t1")
    tcp = robot.tcp_pose(SAFE_Q)
    scene.attach("cup_A", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.05])), 0.07)
    pose = scene.held_object_pose(tcp)
    scene.move_object("cup_B", pin.SE3(np.eye(3), pose.translation - np.array([0, 0, 0.02])))
    world = CollisionWorld(robot, scene)
    assert world.in_collision(SAFE_Q)
    assert any({c.body_a, c.body_b} == {"held:cup_A", "cup_B"} for c in world.contacts(SAFE_Q))


def test_fingers_do_not_collide_with_the_object_they_hold(robot):
    scene = load("t1")
    # The held cup's proxy overlaps the finger pads (it is between them, touching).
    scene.attach("cup_A", pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.0])), 0.07)
    world = CollisionWorld(robot, scene)
    pairs = {(world.body[cp.first], world.body[cp.second]) for cp in world.geom_model.collisionPairs}
    assert not any("finger" in a and b == "held:cup_A" for a, b in pairs)
    assert any(a == "link6" and b == "held:cup_A" for a, b in pairs)


def test_robot_in_an_object_is_a_named_collision(robot):
    scene = load("t1")
    tcp = robot.tcp_pose(SAFE_Q)
    # Off the fingers' axis so the cup does not sit between the open fingers.
    scene.move_object("cup_B", pin.SE3(np.eye(3), tcp.translation - np.array([0, 0.03, 0.05])))
    contacts = CollisionWorld(robot, scene).contacts(SAFE_Q)
    assert any("cup_B" in (c.body_a, c.body_b) for c in contacts)


def test_every_shipped_scene_file_is_listed():
    assert sorted(p.stem for p in SCENES.glob("*.yaml")) == sorted(SHIPPED)


def test_compiled_checker_agrees_with_coal_and_bounds_its_distances(robot):
    world = CollisionWorld(robot, load("t4"))
    rng = np.random.default_rng(0)
    for q in (rng.uniform(robot.lower, robot.upper) for _ in range(400)):
        assert world.in_collision(q) == world.in_collision_coal(q)
        bounds = world.checker.distances(q)
        pin.computeDistances(robot.model, world.data, world.geom_model, world.geom_data, q)
        coal_d = np.array([r.min_distance for r in world.geom_data.distanceResults])
        apart = coal_d > 0
        assert np.all(bounds[apart] <= coal_d[apart] + 1e-7)  # a lower bound
        assert np.all(bounds[apart] >= coal_d[apart] - 1e-4)  # and a tight one


def test_a_certified_edge_is_free_when_sampled_densely(robot):
    world = CollisionWorld(robot, load("t4"), padding=0.004)
    rng = np.random.default_rng(1)
    proven = refuted = 0
    while proven + refuted < 60:
        a = rng.uniform(robot.lower, robot.upper)
        b = a + rng.uniform(-0.8, 0.8, 6)
        if not (world.is_valid(a) and world.is_valid(b)):
            continue
        cert = world.certify(np.array([a, b]))
        dense = [a + (b - a) * u for u in np.linspace(0, 1, 1 + int(np.max(np.abs(b - a)) / np.radians(0.2)))]
        if cert.ok:
            proven += 1
            assert all(world.is_valid(q) for q in dense)
        else:
            refuted += 1
    assert proven > 0


@pytest.mark.parametrize(
    ("obj", "beyond"),
    [
        ({"position": [5.0, 0.0]}, True),  # off the table's extent
        ({"position": [0.4, 0.0, -0.5]}, True),  # below the table top
        ({"position": [0.4, 0.0], "radius": 9.0}, True),  # a number above its maximum
        ({"position": [0.4, 0.0], "radius": -1.0}, False),  # malformed (a size below zero), not beyond a bound
        ({"position": [0.4, 0.0], "colour": "red"}, False),  # an unknown field
    ],
)
def test_a_scene_error_says_by_its_type_whether_a_value_is_out_of_range(obj, beyond):
    """Range errors are told by the error's type (pydantic's bound checks, OffTable), not by matching its text."""
    from bt_pour.failures import FailureCode, FailureError
    from bt_pour.protocol.perceived import validate_perceived_scene

    data = {"name": "s", "objects": [{"id": "a", "class": "cup", "radius": 0.03, "height": 0.1, **obj}]}
    with pytest.raises(SceneError) as exc:
        parse_scene(data, "s.yaml")
    assert exc.value.out_of_range is beyond, exc.value
    with pytest.raises(FailureError) as perceived:
        validate_perceived_scene(data, "camera")
    want = FailureCode.OutOfRange if beyond else FailureCode.InvalidScene
    assert perceived.value.failure.code == want and perceived.value.failure.stage == ("range" if beyond else "schema")


def test_what_the_hand_measures_revises_the_held_object_not_the_fingers():
    """A held cup's measured width and slip are new revisions of the belief made through the scene's own setters
    (`set_spec`, `set_grasp`), not through the gripper setter meant for an empty hand: the opening stays."""
    from types import SimpleNamespace

    from bt_pour.protocol.hand import believe_the_hand

    scene = load("t1")
    spec = scene.objects["cup_A"].spec
    grip = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.05]))
    scene.attach("cup_A", grip, opening=2 * float(spec.radius))
    opening, rev, key = scene.gripper_opening, scene.revision, scene.state_key()
    slipped = np.concatenate([grip.translation + [0.006, 0.0, 0.0], pin.log3(grip.rotation)])
    fb = SimpleNamespace(finger_gap_m=2 * float(spec.radius) + 0.01, payload_kg=None, held_in_tcp=slipped)
    out = believe_the_hand(scene, fb)
    assert set(out) == {"radius", "grasp"} and scene.revision != rev and scene.state_key() != key
    assert scene.gripper_opening == opening and scene.held is not None
    assert np.allclose(scene.held.tcp_to_object.translation, slipped[:3], atol=1e-9)
    assert scene.objects["cup_A"].spec.radius == pytest.approx(float(spec.radius) + 0.005)
    with pytest.raises(ValueError, match="not holding"):
        load("t1").set_grasp(grip)
