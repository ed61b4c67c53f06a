"""Diverse redundancy for the safety gate: python-fcl re-checks the poses the certificate found closest.

The verifier's certificate comes from the compiled checker (its own kinematics and GJK). This
module answers the same question with independent parts: pinocchio places the geometry and FCL's
narrow phase (python-fcl) measures the distance of each pair. The verifier asks it about the
poses of least clearance of every segment; a pair FCL finds in contact, or closer than the bound
the certificate relied on, is a disagreement and the trajectory is not signed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import coal
import fcl
import numpy as np
import pinocchio as pin

from bt_pour.scene.certified import mesh_vertices
from bt_pour.scene.collision import CollisionWorld

# The certificate's bound may exceed FCL's distance by no more than this (FCL's own GJK tolerance).
DISTANCE_TOLERANCE = 1e-4


@dataclass(frozen=True)
class Disagreement:
    """One pair at one configuration where the two narrow phases disagree."""

    pair: int
    q: list[float]
    fcl_distance: float
    certified_bound: float


def fcl_geometry(geometry: coal.CollisionGeometry) -> fcl.CollisionGeometry:
    """The python-fcl twin of a coal shape."""
    if isinstance(geometry, coal.Sphere):
        return fcl.Sphere(float(geometry.radius))
    if isinstance(geometry, coal.Capsule):
        return fcl.Capsule(float(geometry.radius), 2 * float(geometry.halfLength))
    if isinstance(geometry, coal.Cylinder):
        return fcl.Cylinder(float(geometry.radius), 2 * float(geometry.halfLength))
    if isinstance(geometry, coal.Box):
        return fcl.Box(*(2 * np.asarray(geometry.halfSide, float)))
    verts = mesh_vertices(geometry)
    if verts is None:
        raise ValueError(f"python-fcl cross-check has no twin for {type(geometry).__name__}")
    # The compiled checker treats a mesh as its convex hull; FCL gets the same hull.
    from scipy.spatial import ConvexHull

    hull = ConvexHull(verts)
    faces = np.column_stack([np.full(len(hull.simplices), 3), hull.simplices]).ravel()
    return fcl.Convex(verts, len(hull.simplices), faces)


class FclCrossCheck:
    """python-fcl objects for one collision world; measures chosen pairs at chosen configurations."""

    def __init__(self, world: CollisionWorld) -> None:
        self.world = world
        gm = world.geom_model
        self.objects = [fcl.CollisionObject(fcl_geometry(o.geometry), fcl.Transform()) for o in gm.geometryObjects]
        self.pairs = [(cp.first, cp.second) for cp in gm.collisionPairs]
        self.data = world.robot.model.createData()
        self.geom_data = pin.GeometryData(gm)
        self.calls = 0

    def distance(self, q: np.ndarray, pair: int) -> float:
        """FCL's distance of one pair at q (<= 0 in contact)."""
        return self.distances(q, [pair])[0]

    def distances(self, q: np.ndarray, pairs: list[int]) -> list[float]:
        """FCL's distance of each listed pair at q (geometry placed by pinocchio, not the compiled checker)."""
        pin.updateGeometryPlacements(self.world.robot.model, self.data, self.world.geom_model, self.geom_data, q)
        out = []
        for k in pairs:
            a, b = self.pairs[k]
            for g in (a, b):
                m = self.geom_data.oMg[g]
                self.objects[g].setTransform(fcl.Transform(m.rotation, m.translation))
            self.calls += 1
            if fcl.collide(self.objects[a], self.objects[b], fcl.CollisionRequest(), fcl.CollisionResult()):
                out.append(0.0)
                continue
            out.append(
                float(fcl.distance(self.objects[a], self.objects[b], fcl.DistanceRequest(), fcl.DistanceResult()))
            )
        return out

    def disagreements(self, q: np.ndarray, pairs: list[int], bounds: Sequence[float]) -> list[Disagreement]:
        """Pairs FCL finds in contact (within margin) or closer than the certified bound at q (`bounds[i]`
        is the compiled checker's for `pairs[i]`)."""
        out = []
        margins = [self.world.margins[k] for k in pairs]
        for k, d, m, b in zip(pairs, self.distances(q, pairs), margins, bounds, strict=True):
            bound = float(b)
            if d <= m or bound > d + DISTANCE_TOLERANCE:
                out.append(Disagreement(k, [round(float(v), 6) for v in q], round(d, 6), round(bound, 6)))
        return out
