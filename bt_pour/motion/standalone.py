"""The connector's planner on its own: any URDF plus primitive obstacles (spheres, boxes, cylinders).

    planner = StandalonePlanner("panda.urdf", srdf="panda.srdf",
                                obstacles=[Box((0.5, 0, 0.3), (0.1, 0.6, 0.02))],
                                active_joints=["panda_joint1", ..., "panda_joint7"],
                                package_dirs=[...])
    result = planner.plan(q_start, q_goal, timeout=1.0)   # PlannerResult: path (n, dof) or None

Collision checking is the compiled checker (`bt_pour.scene.certified`): states in one call, and
every edge OMPL asks about (tree extensions, the straight-line try, each shortcut) proven free by
distance bounds in one call, so a returned path is collision-free between its waypoints, not only
at samples. Meshes are checked as their convex hulls (which enclose them). pinocchio + coal's
broad-phase manager on the original geometry stays the reference: `check_path` re-samples a path
with it, `certify` proves a whole polyline with the compiled checker.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import coal
import numpy as np
import pinocchio as pin

from bt_pour.motion.connect import JointSpacePlanner, PlannerResult, interpolate
from bt_pour.scene.certified import native_checker


@dataclass(frozen=True)
class Sphere:
    """A sphere obstacle."""

    center: tuple[float, float, float]
    radius: float


@dataclass(frozen=True)
class Box:
    """A box obstacle (full side lengths), optionally rotated (roll, pitch, yaw)."""

    center: tuple[float, float, float]
    size: tuple[float, float, float]
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Cylinder:
    """A cylinder obstacle along its local z."""

    center: tuple[float, float, float]
    radius: float
    length: float
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)


Obstacle = Sphere | Box | Cylinder


def _shape(ob: Obstacle) -> tuple[coal.CollisionGeometry, pin.SE3]:
    rpy = getattr(ob, "rpy", (0.0, 0.0, 0.0))
    pose = pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.asarray(ob.center, float))
    if isinstance(ob, Sphere):
        return coal.Sphere(ob.radius), pose
    if isinstance(ob, Box):
        return coal.Box(*ob.size), pose
    return coal.Cylinder(ob.radius, ob.length), pose


def convex_hull(geometry: coal.CollisionGeometry) -> coal.CollisionGeometry:
    """A mesh's convex hull (coal's qhull build; primitives unchanged): what the compiled checker tests."""
    if not isinstance(geometry, coal.BVHModelBase):
        return geometry
    geometry.buildConvexHull(False, "Qt")
    return geometry.convex


class StandalonePlanner:
    """Joint-space planning for one URDF among primitive obstacles, with certified edges."""

    def __init__(
        self,
        urdf: str | Path,
        srdf: str | Path | None = None,
        obstacles: Sequence[Obstacle] = (),
        active_joints: Sequence[str] | None = None,
        fixed_q: np.ndarray | None = None,
        package_dirs: Sequence[str] = (),
        padding: float = 0.0,
        range: float | None = 1.0,  # noqa: A002 - OMPL's name for the extension step
        probe_spacing: float = 0.1,
        lazy: bool = True,
    ) -> None:
        self.model = pin.buildModelFromUrdf(str(urdf))
        self.geom = pin.buildGeomFromUrdf(self.model, str(urdf), pin.COLLISION, package_dirs=list(package_dirs))
        self.geom.addAllCollisionPairs()
        if srdf is not None:
            pin.removeCollisionPairs(self.model, self.geom, str(srdf))
        for k in reversed(range_(len(self.geom.collisionPairs))):
            cp = self.geom.collisionPairs[k]
            a, b = self.geom.geometryObjects[cp.first], self.geom.geometryObjects[cp.second]
            if a.parentJoint == b.parentJoint:
                self.geom.removeCollisionPair(cp)
        n_robot = len(self.geom.geometryObjects)
        for i, ob in enumerate(obstacles):
            shape, pose = _shape(ob)
            gid = self.geom.addGeometryObject(pin.GeometryObject(f"obstacle_{i}", 0, 0, pose, shape))
            for r in range_(n_robot):
                if self.geom.geometryObjects[r].parentJoint != 0:
                    self.geom.addCollisionPair(pin.CollisionPair(r, gid))
        self.data = self.model.createData()
        self.gdata = pin.GeometryData(self.geom)
        for req in self.gdata.collisionRequests:
            req.enable_contact = True  # see bt_pour.scene.collision: coal misses some deep overlaps otherwise
        self.manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(self.model, self.geom, self.gdata)
        names = [self.model.names[i] for i in range_(1, self.model.njoints)]
        self.active = [names.index(j) for j in active_joints] if active_joints else list(range_(self.model.nq))
        self.active_q = [int(self.model.idx_qs[j + 1]) for j in self.active]
        self.q_full = np.zeros(self.model.nq) if fixed_q is None else np.asarray(fixed_q, float).copy()
        self.lower = self.model.lowerPositionLimit[self.active_q]
        self.upper = self.model.upperPositionLimit[self.active_q]
        self.range = range
        self.lazy = lazy
        # The compiled checker sees meshes as their convex hulls: never less safe than the meshes.
        hulls = self.geom.copy()
        for obj in hulls.geometryObjects:
            obj.geometry = convex_hull(obj.geometry)
        pairs = [(cp.first, cp.second) for cp in self.geom.collisionPairs]
        self.checker = native_checker(
            self.model,
            hulls,
            pairs,
            [padding] * len(pairs),
            active=self.active_q,
            q_fixed=self.q_full,
            lower=self.lower,
            upper=self.upper,
        )
        # Most edges a planner asks about collide: states along each edge are probed first (about
        # OMPL's default resolution) so those fail in a few checks; the probes only reject, a
        # certificate accepts.
        self.checker.set_probe_spacing(probe_spacing)
        self.checks = 0

    def full(self, q: np.ndarray) -> np.ndarray:
        """The full configuration with the inactive joints at their fixed values."""
        out = self.q_full.copy()
        out[self.active_q] = q
        return out

    def is_valid(self, q: np.ndarray) -> bool:
        """Within limits and collision-free (self and obstacles), by the compiled checker."""
        self.checks += 1
        return self.checker.valid(np.ascontiguousarray(q, dtype=float))

    def motion_valid(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight joint-space edge a -> b is proven collision-free."""
        self.checks += 1
        return self.checker.motion_valid(np.ascontiguousarray(a, dtype=float), np.ascontiguousarray(b, dtype=float))

    def motion_probe(self, a: np.ndarray, b: np.ndarray, clearance: float = 0.0) -> bool:
        """Whether a -> b is `clearance` free at its ends and probes (sampled, not proven: a lazy search's test)."""
        self.checks += 1
        a, b = np.ascontiguousarray(a, dtype=float), np.ascontiguousarray(b, dtype=float)
        return self.checker.motion_probe(a, b, clearance)

    def planner(self) -> JointSpacePlanner:
        """The OMPL RRTConnect planner wired to the compiled checker (lazy search, proven answer)."""
        return JointSpacePlanner(
            self.is_valid,
            self.lower,
            self.upper,
            range=self.range,
            motion_valid=self.motion_valid,
            work=lambda: self.checker.evaluations,
            motion_probe=self.motion_probe if self.lazy else None,
        )

    def plan(self, start: np.ndarray, goal: np.ndarray, timeout: float = 1.0) -> PlannerResult:
        """RRTConnect (after a straight-line try) from start to goal, every edge certified."""
        return self.planner().plan(start, goal, timeout)

    def certify(self, path: np.ndarray) -> bool:
        """Whether the compiled checker proves the whole polyline free (convex hulls, no sampling)."""
        q = np.ascontiguousarray(path, dtype=float)
        if not all(self.checker.valid(x) for x in q):
            return False
        return bool(self.checker.certify(q, 1e-6, 200_000)[0])

    def in_collision_coal(self, q: np.ndarray) -> bool:
        """The reference answer on the original geometry (meshes): coal's broad phase and narrow phase."""
        return bool(pin.computeCollisions(self.model, self.data, self.manager, self.full(q), True))

    def check_path(self, path: np.ndarray, resolution: float = math.radians(0.5)) -> bool:
        """Whether every point of the polyline, at the given resolution, is within limits and free for coal."""
        for q in interpolate(np.asarray(path, float), resolution):
            if np.any(q < self.lower - 1e-9) or np.any(q > self.upper + 1e-9) or self.in_collision_coal(q):
                return False
        return True


range_ = range  # the constructor's `range` argument (OMPL's name) shadows the builtin there
