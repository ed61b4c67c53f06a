"""The generated MuJoCo world: kinematics equal pinocchio's, every scene compiles, names are stable."""

from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the [physics] extra (mujoco) is not installed")

from bt_pour.backends.mujoco.model import build_world, build_world_xml, object_body  # noqa: E402
from tests.helpers import SCENES, load  # noqa: E402


def _arm_qpos_adr(m):
    return [m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"joint{i}")] for i in range(1, 7)]


def test_mjcf_tool_frame_equals_pinocchio_fk_of_the_urdf(robot):
    world = build_world(load("default"))
    m, d = world.model, mujoco.MjData(world.model)
    sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "tcp")
    adr = _arm_qpos_adr(m)
    rng = np.random.default_rng(7)
    worst_p, worst_r = 0.0, 0.0
    for _ in range(300):
        q = rng.uniform(robot.lower, robot.upper)
        d.qpos[adr] = q
        mujoco.mj_kinematics(m, d)
        tcp = robot.tcp_pose(q)
        worst_p = max(worst_p, float(np.linalg.norm(d.site_xpos[sid] - tcp.translation)))
        worst_r = max(worst_r, float(np.linalg.norm(d.site_xmat[sid].reshape(3, 3) - tcp.rotation)))
    assert worst_p < 1e-3
    assert worst_r < 1e-3


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES.glob("*.yaml")))
def test_every_shipped_scene_compiles_with_named_objects(name):
    scene = load(name)
    world = build_world(scene)
    for oid, st in scene.objects.items():
        bid = world.body_id(object_body(oid))
        assert np.allclose(world.model.body_pos[bid], st.pose.translation)
    owners = {world.object_of_geom(g) for g in range(world.model.ngeom)}
    assert set(scene.objects) <= owners and "table" in owners and "robot" in owners


def test_containers_are_open_vessels_with_their_colour():
    scene = load("default")
    xml = build_world_xml(scene)
    world = build_world(scene)
    m = world.model
    walls = [
        g
        for g in range(m.ngeom)
        if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "").startswith("object/cup_red/wall")
    ]
    assert len(walls) == 16  # a ring of thin walls, nothing across the opening
    assert 'name="object/cup_red/bottom"' in xml and "object/cup_red/lid" not in xml
    g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "object/cup_red/bottom")
    r, gr, b, _ = m.geom_rgba[g]
    assert r > 0.7 and gr < 0.3 and b < 0.3
    # The water cup carries its fill as mass: heavier than the empty cup of the same size.
    m_water = m.body_subtreemass[world.body_id(object_body("cup_water"))]
    m_empty = m.body_subtreemass[world.body_id(object_body("cup_red"))]
    assert m_water - m_empty == pytest.approx(1000 * 0.6 * np.pi * 0.032**2 * 0.095, rel=0.02)


def test_cameras_and_a_textured_plane_are_part_of_the_built_world(tmp_path):
    import imageio.v3 as iio

    from bt_pour.backends.mujoco.model import Camera, TexturedPlane

    board = np.zeros((64, 96, 3), dtype=np.uint8)
    board[::16, :] = 255
    board[:, ::16] = 255
    png = tmp_path / "board.png"
    iio.imwrite(png, board)
    cams = [
        Camera("top", (0.45, 0.0, 1.2), target=(0.45, 0.0, 0.0), fovy=50.0),
        Camera("hand", (0.07, 0.0, 0.03), xyaxes=(0, 1, 0, 1, 0, 0), body="xarm_gripper_base_link"),
    ]
    plane = TexturedPlane("board", png, (0.24, 0.16), (0.45, 0.0, 0.0006))
    world = build_world(load("t1"), cameras=cams, planes=[plane])
    m = world.model
    assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, "top") >= 0
    hand = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, "hand")
    assert m.cam_bodyid[hand] == world.body_id("xarm_gripper_base_link")
    g = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "plane/board")
    assert g >= 0 and m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0  # seen, never touched
    assert world.object_of_geom(g) is None
    with pytest.raises(ValueError, match="unknown body"):
        build_world(load("t1"), cameras=[Camera("x", (0, 0, 0), body="no_such_link")])


def test_pour_flow_relations():
    from bt_pour.materials import capacity, spill_angle
    from bt_pour.motion import flow

    r, h = 0.032, 0.095
    assert capacity(r, h, 0.0) == pytest.approx(np.pi * r * r * h)
    caps = [capacity(r, h, np.radians(d)) for d in range(0, 95, 5)]
    assert all(a >= b for a, b in zip(caps, caps[1:], strict=False)) and caps[-1] == 0.0
    v = 0.6 * np.pi * r * r * h
    assert capacity(r, h, spill_angle(r, h, v)) == pytest.approx(v, rel=1e-4)
    # The weir passes four times the flow at twice the head; the inverse gives the head back.
    q1, q2 = flow.weir_flow(r, 1.0, 0.005, 0.62), flow.weir_flow(r, 1.0, 0.010, 0.62)
    assert q2 == pytest.approx(4 * q1)
    assert flow.head_for_flow(r, 1.0, q1, 0.62) == pytest.approx(0.005)
    assert flow.jet_range(1.0, 0.05) == pytest.approx(np.sqrt(2 * 0.05 / 9.81))


def test_pour_plan_keeps_the_stream_inside_and_the_body_clear():
    from bt_pour.motion.pour import pour_plan

    scene = load("t3")
    for src, tgt in (("cup_water", "cup_target"), ("cup_beans", "bowl_big"), ("mug_eggs", "bowl_big")):
        s, t = scene.objects[src].spec, scene.objects[tgt].spec
        plan = pour_plan(s, t, grasp_z=0.065)
        assert 0.0 <= plan.inset <= t.radius - 0.003 - plan.profile.edge_margin + 1e-9
        heights = [plan.lip_height(np.radians(d)) for d in range(0, 181, 5)]
        assert all(a >= b - 1e-9 for a, b in zip(heights, heights[1:], strict=False))  # the lip only comes down
        assert all(plan.lip_height(np.radians(d)) >= plan.required_lip_height(np.radians(d)) - 1e-9 for d in range(181))
        assert plan.fast_tilt < plan.spill_angle <= plan.max_tilt + np.radians(40)
    beans = pour_plan(scene.objects["cup_beans"].spec, scene.objects["bowl_big"].spec)
    assert np.degrees(beans.max_tilt) > 90 + 32  # granular empties only past 90 deg + repose


def _inside(shape, pose, p: np.ndarray, tol: float = 1e-9) -> bool:
    """Whether world point p lies in a coal box or cylinder placed at `pose`."""
    import coal

    loc = pose.rotation.T @ (p - pose.translation)
    if isinstance(shape, coal.Box):
        return bool(np.all(np.abs(loc) <= np.asarray(shape.halfSide) + tol))
    return bool(np.hypot(loc[0], loc[1]) <= shape.radius + tol and abs(loc[2]) <= shape.halfLength + tol)


@pytest.mark.parametrize("name", ["default", "fruit", "t2", "t3", "t4"])
def test_open_vessel_proxies_enclose_the_physical_bowl_and_leave_its_opening_free(name):
    """Every point of a bowl's physical wall and bottom is inside the planner's open proxy; its inside is not."""
    import coal
    import pinocchio as pin

    from bt_pour.scene.collision import SUPPORT_GAP, object_geometries, object_geometry, vessel_inner_radius

    scene = load(name)
    world = build_world(scene)
    m, d = world.model, mujoco.MjData(world.model)
    mujoco.mj_kinematics(m, d)
    bowls = [st for st in scene.objects.values() if st.spec.object_class == "bowl"]
    assert bowls
    grid = np.array([(x, y, z) for x in (-1, 0, 1) for y in (-1, -0.5, 0, 0.5, 1) for z in (-1, 0, 1)], float)
    for st in bowls:
        pieces = object_geometries(st)
        assert len(pieces) > 1, f"{st.spec.id} is modelled solid"
        placed = [(shape, st.pose * local) for shape, local in pieces]
        prefix = f"{object_body(st.spec.id)}/"
        geoms = [
            g
            for g in range(m.ngeom)
            if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "").startswith(prefix) and m.geom_contype[g] != 0
        ]
        assert geoms
        for g in geoms:
            rot, pos, size = d.geom_xmat[g].reshape(3, 3), d.geom_xpos[g], m.geom_size[g]
            if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
                local = grid * size
            else:  # the bottom disc: its rim and axis, top and bottom
                ang = np.linspace(0, 2 * np.pi, 48, endpoint=False)
                ring = [(size[0] * np.cos(a), size[0] * np.sin(a), z * size[1]) for a in ang for z in (-1, 1)]
                local = np.array(ring + [(0, 0, -size[1]), (0, 0, size[1])])
            for p in local @ rot.T + pos:
                # Proxies stand SUPPORT_GAP above the table (the solid one too): resting is not touching.
                p[2] = max(p[2], st.pose.translation[2] + SUPPORT_GAP)
                assert any(_inside(pc, pose, p, 1e-6) for pc, pose in placed), (st.spec.id, g, p)
        # A 1 cm ball inside the opening, half-way up, touches no proxy piece; the solid proxy holds it.
        ball = coal.Sphere(0.01)
        inner = vessel_inner_radius(st.spec)
        for off in ((0.0, 0.0), (inner - 0.012, 0.0), (0.0, -(inner - 0.012))):
            at = st.pose.act(np.array([off[0], off[1], st.spec.proxy_height / 2]))
            ball_pose = pin.SE3(np.eye(3), at)
            for shape, pose in placed:
                res = coal.DistanceResult()
                coal.distance(shape, pose, ball, ball_pose, coal.DistanceRequest(), res)
                assert res.min_distance > 0.0, (st.spec.id, off)
        solid, local = object_geometry(st)
        assert _inside(solid, st.pose * local, st.pose.act(np.array([0.0, 0.0, st.spec.proxy_height / 2])))
