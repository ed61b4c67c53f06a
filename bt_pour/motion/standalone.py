"""The connector's planner on its own: any URDF plus primitive obstacles (spheres, boxes, cylinders).

    planner = StandalonePlanner("panda_collision.urdf", srdf="panda.srdf",
                                obstacles=[Box((0.5, 0, 0.3), (0.1, 0.6, 0.02))],
                                active_joints=["panda_joint1", ..., "panda_joint7"])
    result = planner.plan(q_start, q_goal, timeout=1.0)   # PlannerResult: path (n, dof) or None

Collision checking is pinocchio + coal with the broad-phase manager; planning is OMPL RRTConnect
with path simplification (`JointSpacePlanner`). `check_path` re-checks any path densely.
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


class StandalonePlanner:
    """Joint-space planning for one URDF among primitive obstacles."""

    def __init__(
        self,
        urdf: str | Path,
        srdf: str | Path | None = None,
        obstacles: Sequence[Obstacle] = (),
        active_joints: Sequence[str] | None = None,
        fixed_q: np.ndarray | None = None,
        resolution: float = math.radians(1.0),
        package_dirs: Sequence[str] = (),
    ) -> None:
        self.model = pin.buildModelFromUrdf(str(urdf))
        self.geom = pin.buildGeomFromUrdf(self.model, str(urdf), pin.COLLISION, package_dirs=list(package_dirs))
        self.geom.addAllCollisionPairs()
        if srdf is not None:
            pin.removeCollisionPairs(self.model, self.geom, str(srdf))
        for k in reversed(range(len(self.geom.collisionPairs))):
            cp = self.geom.collisionPairs[k]
            a, b = self.geom.geometryObjects[cp.first], self.geom.geometryObjects[cp.second]
            if a.parentJoint == b.parentJoint:
                self.geom.removeCollisionPair(cp)
        n_robot = len(self.geom.geometryObjects)
        for i, ob in enumerate(obstacles):
            shape, pose = _shape(ob)
            gid = self.geom.addGeometryObject(pin.GeometryObject(f"obstacle_{i}", 0, 0, pose, shape))
            for r in range(n_robot):
                if self.geom.geometryObjects[r].parentJoint != 0:
                    self.geom.addCollisionPair(pin.CollisionPair(r, gid))
        self.data = self.model.createData()
        self.gdata = pin.GeometryData(self.geom)
        for req in self.gdata.collisionRequests:
            req.enable_contact = True  # see bt_pour.scene.collision: coal misses some deep overlaps otherwise
        self.manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(self.model, self.geom, self.gdata)
        names = [self.model.names[i] for i in range(1, self.model.njoints)]
        self.active = [names.index(j) for j in active_joints] if active_joints else list(range(self.model.nq))
        self.q_full = np.zeros(self.model.nq) if fixed_q is None else np.asarray(fixed_q, float).copy()
        self.resolution = resolution
        self.lower = self.model.lowerPositionLimit[self.active]
        self.upper = self.model.upperPositionLimit[self.active]
        self.checks = 0

    def full(self, q: np.ndarray) -> np.ndarray:
        """The full configuration with the inactive joints at their fixed values."""
        out = self.q_full.copy()
        out[self.active] = q
        return out

    def is_valid(self, q: np.ndarray) -> bool:
        """Collision-free (self and obstacles) and within limits."""
        self.checks += 1
        if np.any(q < self.lower - 1e-9) or np.any(q > self.upper + 1e-9):
            return False
        return not pin.computeCollisions(self.model, self.data, self.manager, self.full(q), True)

    def plan(self, start: np.ndarray, goal: np.ndarray, timeout: float = 1.0) -> PlannerResult:
        """RRTConnect (after a straight-line try) from start to goal."""
        return JointSpacePlanner(self.is_valid, self.lower, self.upper, self.resolution).plan(start, goal, timeout)

    def check_path(self, path: np.ndarray, resolution: float = math.radians(0.5)) -> bool:
        """Whether every point of the polyline, at the given resolution, is valid."""
        return all(self.is_valid(q) for q in interpolate(np.asarray(path, float), resolution))
