"""The generated MuJoCo world: kinematics equal pinocchio's, every scene compiles, names are stable."""

from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the [physics] extra (mujoco) is not installed")

from bt_pour.backends.mujoco.model import build_world, build_world_xml, object_body  # noqa: E402
from tests.conftest import SCENES, load  # noqa: E402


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
