"""Distance-certified checking: a pinocchio model and coal geometry handed to the compiled checker.

`native_checker` copies the kinematic tree, the convex collision shapes, the pairs with their
margins and the joint limits into `bt_pour._native.Checker`, with the sweep bound of every shape:
over a straight joint-space step dq, no point of shape g moves farther than
sum_j |dq_j| * sweep[g, j], where for a revolute joint j upstream of g sweep[g, j] is the radius of
a sphere about j's origin enclosing g in every configuration (the joint offsets between j and g's
joint plus g's own extent; a prismatic joint between them adds its largest travel), and 1 for a
prismatic joint. The checker re-measures a pair only when the two shapes' summed bounds have used
up its distance, so an edge is proven free, not sampled.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import coal
import numpy as np
import pinocchio as pin

from bt_pour._native import Checker

SPHERE, CAPSULE, CYLINDER, BOX, CONVEX = range(5)
_REVOLUTE = {"JointModelRX": (1, 0, 0), "JointModelRY": (0, 1, 0), "JointModelRZ": (0, 0, 1)}
_PRISMATIC = {"JointModelPX": (1, 0, 0), "JointModelPY": (0, 1, 0), "JointModelPZ": (0, 0, 1)}


class UnsupportedGeometry(ValueError):
    """A joint or shape the compiled checker cannot represent."""


def shape_params(geometry: coal.CollisionGeometry) -> tuple[int, list[float], np.ndarray]:
    """(kind, [a, b, c, sweep radius], vertices) of a coal shape for the compiled checker."""
    none = np.zeros((0, 3))
    if isinstance(geometry, coal.Sphere):
        return SPHERE, [0.0, 0.0, 0.0, geometry.radius], none
    if isinstance(geometry, coal.Capsule):
        return CAPSULE, [geometry.radius, geometry.halfLength, 0.0, geometry.radius], none
    if isinstance(geometry, coal.Cylinder):
        return CYLINDER, [geometry.radius, geometry.halfLength, 0.0, 0.0], none
    if isinstance(geometry, coal.Box):
        return BOX, [*map(float, geometry.halfSide), 0.0], none
    verts = mesh_vertices(geometry)
    if verts is not None:
        # A mesh is checked as its convex hull, which encloses it: never less safe.
        return CONVEX, [0.0, 0.0, 0.0, 0.0], verts
    raise UnsupportedGeometry(f"no compiled support for {type(geometry).__name__}")


def mesh_vertices(geometry: coal.CollisionGeometry) -> np.ndarray | None:
    """The vertices of a coal mesh or convex shape (None if it is neither)."""
    for attr in ("vertices", "points"):
        get = getattr(geometry, attr, None)
        if get is None:
            continue
        try:
            v = np.asarray(get() if callable(get) else get, dtype=float)
        except TypeError:
            continue
        if v.ndim == 2 and v.shape[1] == 3 and len(v):
            return np.ascontiguousarray(v)
    return None


def _joint(model: pin.Model, i: int) -> tuple[int, np.ndarray]:
    """(kind 0 revolute / 1 prismatic, unit axis) of joint i (read once per model)."""
    return _joints(model)[i]


Joints = list[tuple[int, np.ndarray]]  # per joint: (kind 0 revolute / 1 prismatic, unit axis)
Chains = list[list[tuple[int, int, float]]]  # per joint: its chain to the world, see `_model_tables`
_TABLES: dict[int, tuple[pin.Model, Joints, Chains]] = {}


def _joints(model: pin.Model) -> Joints:
    """Every joint's (kind, axis), read once per model."""
    return _model_tables(model)[0]


def _chains(model: pin.Model) -> Chains:
    """Per joint, its chain to the world as (kind, configuration index, the lever it adds above it)."""
    return _model_tables(model)[1]


def _model_tables(model: pin.Model) -> tuple[Joints, Chains]:
    """The joint and chain tables of a model, built once: collision worlds are built per scene revision."""
    hit = _TABLES.get(id(model))
    if hit is None or hit[0] is not model:
        joints: Joints = [(0, np.zeros(3))] + [_read_joint(model, i) for i in range(1, model.njoints)]
        step = [0.0] * model.njoints  # a joint's offset from its parent, plus a prismatic joint's largest travel
        for i in range(1, model.njoints):
            q = model.idx_qs[i]
            reach = 0.0
            if joints[i][0] == 1:
                reach = max(abs(model.lowerPositionLimit[q]), abs(model.upperPositionLimit[q]))
            step[i] = math.hypot(*model.jointPlacements[i].translation) + reach
        chains: Chains = [[]]
        for i in range(1, model.njoints):
            chains.append([(joints[i][0], model.idx_qs[i], step[i]), *chains[model.parents[i]]])
        hit = _TABLES[id(model)] = (model, joints, chains)
    return hit[1], hit[2]


def _read_joint(model: pin.Model, i: int) -> tuple[int, np.ndarray]:
    j = model.joints[i]
    name = j.shortname()
    if name in _REVOLUTE:
        return 0, np.array(_REVOLUTE[name], float)
    if name in _PRISMATIC:
        return 1, np.array(_PRISMATIC[name], float)
    if name == "JointModelRevoluteUnaligned":
        return 0, np.asarray(j.extract().axis, float)
    if name == "JointModelPrismaticUnaligned":
        return 1, np.asarray(j.extract().axis, float)
    raise UnsupportedGeometry(f"joint {model.names[i]} is a {name}; the compiled checker takes 1-DoF joints")


def sweep_bounds(
    model: pin.Model,
    geom_model: pin.GeometryModel,
    bounds: np.ndarray,
    active: Sequence[int],
) -> np.ndarray:
    """(geometries, active joints): how far any point of each shape can move per radian (or metre) of each joint."""
    col = {q: k for k, q in enumerate(active)}
    chain = _chains(model)
    out = np.zeros((len(geom_model.geometryObjects), len(active)))
    for g, obj in enumerate(geom_model.geometryObjects):
        # Walking up from the shape's own joint, the lever about each joint grows by the offsets below it.
        lever = math.hypot(*obj.placement.translation) + float(bounds[g])
        for kind, q, step in chain[obj.parentJoint]:
            if q in col:
                out[g, col[q]] = 1.0 if kind == 1 else lever
            lever += step
    return out


def native_checker(
    model: pin.Model,
    geom_model: pin.GeometryModel,
    pairs: Sequence[tuple[int, int]],
    margins: Sequence[float],
    active: Sequence[int] | None = None,
    q_fixed: np.ndarray | None = None,
    lower: np.ndarray | None = None,
    upper: np.ndarray | None = None,
) -> Checker:
    """The compiled checker for this model, geometry and pairs (configurations in the `active` joints)."""
    nj = model.njoints
    parents = np.array([0] + [model.parents[i] for i in range(1, nj)], dtype=np.int64)
    kinds = np.zeros(nj, dtype=np.int64)
    axes = np.zeros((nj, 3))
    jrot = np.tile(np.eye(3), (nj, 1, 1))
    jtrans = np.zeros((nj, 3))
    qidx = np.full(nj, -1, dtype=np.int64)
    for i in range(1, nj):
        kinds[i], axes[i] = _joint(model, i)
        jrot[i] = model.jointPlacements[i].rotation
        jtrans[i] = model.jointPlacements[i].translation
        qidx[i] = model.idx_qs[i]
    objs = geom_model.geometryObjects
    ng = len(objs)
    gjoint = np.array([o.parentJoint for o in objs], dtype=np.int64)
    gkind = np.zeros(ng, dtype=np.int64)
    gparams = np.zeros((ng, 4))
    grot = np.zeros((ng, 3, 3))
    gtrans = np.zeros((ng, 3))
    gverts: list[np.ndarray] = []
    extent = np.zeros(ng)
    for g, o in enumerate(objs):
        kind, params, verts = shape_params(o.geometry)
        gkind[g], gparams[g] = kind, params
        grot[g], gtrans[g] = o.placement.rotation, o.placement.translation
        gverts.append(np.ascontiguousarray(verts, dtype=float))
        a, b, c, r = params
        extent[g] = {
            SPHERE: r,
            CAPSULE: b + r,
            CYLINDER: float(np.hypot(a, b)),
            BOX: float(np.linalg.norm([a, b, c])),
        }.get(kind, float(np.max(np.linalg.norm(verts, axis=1))) if len(verts) else 0.0)
    act = list(range(model.nq)) if active is None else [int(a) for a in active]
    q_full = np.zeros(model.nq) if q_fixed is None else np.asarray(q_fixed, float)
    lo = model.lowerPositionLimit[act] if lower is None else np.asarray(lower, float)
    hi = model.upperPositionLimit[act] if upper is None else np.asarray(upper, float)
    sweep = sweep_bounds(model, geom_model, extent, act)
    return Checker(
        parents,
        kinds,
        axes,
        np.ascontiguousarray(jrot),
        jtrans,
        qidx,
        gjoint,
        gkind,
        gparams,
        np.ascontiguousarray(grot),
        gtrans,
        gverts,
        np.asarray(pairs, dtype=np.int64).reshape(-1, 2),
        np.asarray(margins, float),
        np.ascontiguousarray(sweep),
        np.asarray(act, dtype=np.int64),
        np.ascontiguousarray(q_full),
        np.ascontiguousarray(lo, dtype=float),
        np.ascontiguousarray(hi, dtype=float),
    )
