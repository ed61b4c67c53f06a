"""Collision checking of the robot against the planning scene with pinocchio + coal.

One `CollisionWorld` is built per scene revision: the robot's proxies, the table, every standing
object and the held object (attached to joint6), with the pairs that matter. Planning queries
(states, straight edges, whole polylines) run in the compiled checker built from the same model
(`bt_pour.scene.certified`): one call per query, edges proven free by distance bounds rather than
sampled. pinocchio + coal's broad-phase manager stays the reference: it names colliding bodies,
measures clearance, and the tests hold the two to each other.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from bt_pour.robot.model import RobotModel
from bt_pour.robot.urdf import FINGER_LINKS
from bt_pour.scene.certified import native_checker
from bt_pour.scene.description import SceneObject
from bt_pour.scene.planning_scene import ObjectState, PlanningScene

# Proxies float this far above their support so an object resting on the table is not "in collision".
SUPPORT_GAP = 0.001
TABLE = "table"
PROBE_SPACING = 0.1  # rad (max-norm) between the states probed along an edge before certifying it
# Open vessels: containers at least this wide (bowls; cups are 33-40 mm) are modelled as a bottom and a
# wall (see is_open_vessel).
OPEN_VESSEL_MIN_RADIUS = 0.05
VESSEL_SEGMENTS = 12
VESSEL_WALL = 0.004  # the proxy's wall encloses a real wall up to this thick (the physics model's is 3 mm)
VESSEL_BOTTOM = 0.006  # and its bottom up to this thick (5 mm in the physics model)
# A faceted real wall stands out past its nominal radius at its segments' corners (the physics model's
# 16 overlapping boxes by up to 2.3 % of r): the proxy's outer faces are this far out.
VESSEL_OUTSET = 0.025


@dataclass(frozen=True)
class Contact:
    """Two bodies in collision (robot link, object id, `table` or `held:<id>`)."""

    body_a: str
    body_b: str

    def as_dict(self) -> dict[str, str]:
        """Plain-data form."""
        return {"body_a": self.body_a, "body_b": self.body_b}


def object_geometry(obj: ObjectState | SceneObject) -> tuple[coal.CollisionGeometry, pin.SE3]:
    """Coal shape of an object's solid proxy and its placement relative to the object frame (base centre)."""
    spec = obj.spec if hasattr(obj, "spec") else obj
    h = spec.proxy_height
    if spec.is_cylinder:
        shape = coal.Cylinder(float(spec.radius), float(h))
    else:
        shape = coal.Box(*map(float, spec.size))
    return shape, pin.SE3(np.eye(3), np.array([0.0, 0.0, h / 2 + SUPPORT_GAP]))


def is_open_vessel(spec: SceneObject) -> bool:
    """Whether a standing container is modelled open (bottom and wall), so held things may reach into it.

    Bowls and other wide containers are: eggs are lowered into them and fruit put inside. Cups stay
    solid (nothing the gripper holds fits through a cup's opening, and a solid proxy is one pair
    instead of a dozen).
    """
    return spec.is_container and spec.is_cylinder and float(spec.radius) >= OPEN_VESSEL_MIN_RADIUS


def vessel_inner_radius(spec: SceneObject) -> float:
    """Distance from an open vessel's axis to its proxy's inner wall faces (the opening's inscribed radius)."""
    return (float(spec.radius) - VESSEL_WALL) * math.cos(math.pi / VESSEL_SEGMENTS)


def object_geometries(obj: ObjectState | SceneObject) -> list[tuple[coal.CollisionGeometry, pin.SE3]]:
    """The proxy shapes of an object relative to its base centre: one solid, or an open vessel's parts.

    An open vessel is a bottom disc and a ring of VESSEL_SEGMENTS wall boxes that enclose the real wall:
    outer faces VESSEL_OUTSET * r beyond the radius, inner faces inside the wall's inner surface at every
    angle (vessel_inner_radius), each box wide enough to meet its neighbours at the outer corners.
    """
    spec = obj.spec if hasattr(obj, "spec") else obj
    if not is_open_vessel(spec):
        return [object_geometry(spec)]
    r, h, n = float(spec.radius), float(spec.proxy_height), VESSEL_SEGMENTS
    inner = vessel_inner_radius(spec)
    outer = r * (1.0 + VESSEL_OUTSET)
    thick = outer - inner
    half_w = outer * math.tan(math.pi / n)
    bottom = coal.Cylinder(outer, VESSEL_BOTTOM)
    out = [(bottom, pin.SE3(np.eye(3), np.array([0.0, 0.0, VESSEL_BOTTOM / 2 + SUPPORT_GAP])))]
    for k in range(n):
        a = 2 * math.pi * k / n
        rot = pin.rpy.rpyToMatrix(0.0, 0.0, a)
        mid = inner + thick / 2
        pos = np.array([mid * math.cos(a), mid * math.sin(a), h / 2 + SUPPORT_GAP])
        out.append((coal.Box(thick, 2 * half_w, h), pin.SE3(rot, pos)))
    return out


@dataclass(frozen=True)
class Certificate:
    """The compiled checker's verdict on a polyline.

    `ok`: proven collision-free. Otherwise `u` is the path position (row index + fraction) where the
    proof stopped, `pair` the collision pair, and `kind` 1 if that pair is within its margin there,
    2 if the clearance was too small to prove anything (or the evaluation cap was hit).
    `pair_min`/`pair_min_u`: each pair's smallest distance bound met along the path, and where.
    """

    ok: bool
    u: float
    pair: int
    kind: int
    evaluations: int
    pair_min: np.ndarray
    pair_min_u: np.ndarray


class CollisionWorld:
    """Robot + scene collision model for one scene revision; not thread-safe (owns its data)."""

    def __init__(self, robot: RobotModel, scene: PlanningScene, padding: float = 0.0) -> None:
        self.robot = robot
        self.revision = scene.revision
        self.padding = padding
        model = robot.model
        gm = robot.collision_model.copy()
        self.n_robot = len(gm.geometryObjects)
        self.body: list[str] = [robot.link_of_geometry(i) for i in range(self.n_robot)]
        finger_ids = {i for i in range(self.n_robot) if self.body[i] in FINGER_LINKS}

        # Fingers sit at the current finger gap.
        for side, gid in robot.finger_geoms.items():
            gm.geometryObjects[gid].placement = robot.finger_placement(side, scene.gripper_opening)

        world_ids: list[int] = []
        t = scene.description.table
        table = coal.Box(t.size[0], t.size[1], t.thickness)
        table_pose = pin.SE3(np.eye(3), np.array([t.center[0], t.center[1], t.height - t.thickness / 2]))
        world_ids.append(gm.addGeometryObject(pin.GeometryObject(TABLE, 0, 0, table_pose, table)))
        self.body.append(TABLE)
        for st in scene.world_objects():
            for k, (shape, local) in enumerate(object_geometries(st)):
                name = st.spec.id if k == 0 else f"{st.spec.id}#{k}"
                world_ids.append(gm.addGeometryObject(pin.GeometryObject(name, 0, 0, st.pose * local, shape)))
                self.body.append(st.spec.id)

        held_id = None
        if scene.held is not None:
            st = scene.objects[scene.held.object_id]
            shape, local = object_geometry(st)
            tcp_in_j6 = model.frames[robot.tcp_frame].placement
            j6 = model.frames[robot.tcp_frame].parentJoint
            placement = tcp_in_j6 * scene.held.tcp_to_object * local
            held_id = gm.addGeometryObject(
                pin.GeometryObject(f"held:{st.spec.id}", j6, robot.tcp_frame, placement, shape)
            )
            self.body.append(f"held:{st.spec.id}")
        self.held_geometry = held_id

        base_ids = {i for i in range(self.n_robot) if self.body[i] == robot.spec.base_link}
        # The robot's own (self-collision) pairs come first, then robot/held object vs world.
        pairs: list[tuple[int, int]] = [(cp.first, cp.second) for cp in gm.collisionPairs]
        new_from = len(pairs)
        for r in range(self.n_robot):
            for w in world_ids:
                if r in base_ids and self.body[w] == TABLE:
                    continue  # the base stands on the table
                pairs.append((r, w))
        if held_id is not None:
            pairs.extend((w, held_id) for w in world_ids)
            pairs.extend((r, held_id) for r in range(self.n_robot) if r not in finger_ids)
        for pa, pb in pairs[new_from:]:
            gm.addCollisionPair(pin.CollisionPair(pa, pb))
        table_id = world_ids[0]
        # Padding keeps planned motion clear of the world. Self pairs are enclosed by conservative
        # proxies already, and the held object starts and ends resting on the table.
        exempt_held = {held_id, table_id} if held_id is not None else None
        self.margins = [
            0.0 if (pa < self.n_robot and pb < self.n_robot) or {pa, pb} == exempt_held else padding for pa, pb in pairs
        ]
        self.pairs = pairs
        self.geom_model = gm
        self._geom_data: pin.GeometryData | None = None
        self._data: pin.Data | None = None
        self._manager: object | None = None
        inf = np.full(model.nq, np.inf)
        # Joint limits are not a collision: the checker here answers for geometry only.
        self.checker = native_checker(model, gm, pairs, self.margins, lower=-inf, upper=inf)
        # Edges (joint space and upright chart) are probed every PROBE_SPACING before they are
        # certified: most edges a planner tries collide, and a probe finds that in one state check.
        self.checker.set_probe_spacing(PROBE_SPACING)
        self.checks = 0

    # -- the coal reference, built on first use (planning and verifying rarely need it) ------------
    @property
    def geom_data(self) -> pin.GeometryData:
        """pinocchio geometry data with one collision request per pair (margins as the checker's)."""
        if self._geom_data is None:
            gd = pin.GeometryData(self.geom_model)
            for req, margin in zip(gd.collisionRequests, self.margins, strict=True):
                req.security_margin = margin
                # coal 3.0 misses deep overlaps of near-coaxial cylinders (a cup held right above
                # another) when contacts are off: GJK stops early. With contacts on, EPA settles it.
                req.enable_contact = True
            self._geom_data = gd
        return self._geom_data

    @property
    def data(self) -> pin.Data:
        """pinocchio kinematic data for the coal queries."""
        if self._data is None:
            self._data = self.robot.model.createData()
        return self._data

    @property
    def manager(self) -> object:
        """coal's broad-phase manager over this world (the reference state check)."""
        if self._manager is None:
            self._manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(
                self.robot.model, self.geom_model, self.geom_data
            )
        return self._manager

    # -- queries ----------------------------------------------------------------------------------
    def in_collision(self, q: np.ndarray) -> bool:
        """Whether any checked pair is within its margin at q (compiled checker, stops at the first hit)."""
        self.checks += 1
        return not self.checker.valid(np.ascontiguousarray(q, dtype=float))

    def is_valid(self, q: np.ndarray) -> bool:
        """Collision-free at q (with this world's padding)."""
        self.checks += 1
        return self.checker.valid(np.ascontiguousarray(q, dtype=float))

    def motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight joint-space segment a -> b is proven collision-free."""
        self.checks += 1
        return self.checker.motion_valid(np.ascontiguousarray(a, dtype=float), np.ascontiguousarray(b, dtype=float))

    def motion_probe(self, a: np.ndarray, b: np.ndarray, clearance: float = 0.0) -> bool:
        """Whether a -> b is `clearance` free at its ends and at probes every PROBE_SPACING: sampled,
        not proven (a lazy search's edge test; its answer is then proven with `motion_valid`)."""
        self.checks += 1
        a, b = np.ascontiguousarray(a, dtype=float), np.ascontiguousarray(b, dtype=float)
        return self.checker.motion_probe(a, b, clearance)

    def certify(self, path: np.ndarray, min_gap: float = 1e-6, max_evaluations: int = 200_000) -> Certificate:
        """Prove the polyline through the rows of `path` collision-free, or say where the proof fails."""
        self.checks += 1
        q = np.ascontiguousarray(path, dtype=float)
        ok, u, pair, kind, evals, pmin, pu = self.checker.certify(q, min_gap, max_evaluations)
        return Certificate(ok, float(u), int(pair), int(kind), int(evals), pmin, pu)

    def in_collision_coal(self, q: np.ndarray) -> bool:
        """The reference answer: coal's broad phase and narrow phase, stopping at the first hit."""
        return bool(pin.computeCollisions(self.robot.model, self.data, self.manager, q, True))

    def pair_bodies(self, k: int) -> Contact:
        """The two bodies of collision pair k."""
        a, b = self.pairs[k]
        return Contact(self.body[a], self.body[b])

    def contacts(self, q: np.ndarray) -> list[Contact]:
        """Every colliding pair at q, named by body."""
        self.checks += 1
        pin.computeCollisions(self.robot.model, self.data, self.geom_model, self.geom_data, q, False)
        out = []
        for k, cp in enumerate(self.geom_model.collisionPairs):
            if self.geom_data.collisionResults[k].isCollision():
                a, b = self.body[cp.first], self.body[cp.second]
                c = Contact(a, b)
                if c not in out:
                    out.append(c)
        return out

    def clearance(self, q: np.ndarray) -> tuple[float, Contact | None]:
        """Smallest distance between any checked pair at q, and that pair."""
        pin.computeDistances(self.robot.model, self.data, self.geom_model, self.geom_data, q)
        best, pair = np.inf, None
        for k, cp in enumerate(self.geom_model.collisionPairs):
            d = self.geom_data.distanceResults[k].min_distance
            if d < best:
                best, pair = d, Contact(self.body[cp.first], self.body[cp.second])
        return float(best), pair
