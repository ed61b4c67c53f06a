"""The UF850 as a pinocchio model plus its coal collision proxies, kept apart from per-query data."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import pinocchio as pin

from bt_pour.robot.spec import RobotSpec, load_spec
from bt_pour.robot.urdf import (
    FINGER_LINKS,
    FINGER_THICKNESS,
    TCP_LINK,
    default_srdf_path,
    default_urdf_path,
)

_TURNS = 2 * np.pi * np.arange(-2, 3)[None, :]


@dataclass
class RobotModel:
    """Immutable robot description: kinematic model, robot-only collision model, limits, TCP frame."""

    spec: RobotSpec
    urdf_path: Path
    model: pin.Model
    collision_model: pin.GeometryModel
    tcp_frame: int
    flange_frame: int
    finger_geoms: dict[str, int] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self._lower = self.model.lowerPositionLimit.copy()
        self._upper = self.model.upperPositionLimit.copy()

    @property
    def nq(self) -> int:
        """Number of joints."""
        return self.model.nq

    @property
    def joint_names(self) -> list[str]:
        """Actuated joint names in configuration order."""
        return [self.model.names[i] for i in range(1, self.model.njoints)]

    @property
    def lower(self) -> np.ndarray:
        """Lower position limits (rad)."""
        return self.model.lowerPositionLimit.copy()

    @property
    def upper(self) -> np.ndarray:
        """Upper position limits (rad)."""
        return self.model.upperPositionLimit.copy()

    @property
    def velocity_limit(self) -> np.ndarray:
        """Joint velocity limits from the URDF (rad/s)."""
        return self.model.velocityLimit.copy()

    def link_of_geometry(self, geom_id: int) -> str:
        """Name of the link a robot collision geometry belongs to."""
        return self.model.frames[self.collision_model.geometryObjects[geom_id].parentFrame].name

    def finger_placement(self, side: str, opening: float) -> pin.SE3:
        """Placement of one finger pad relative to joint6 for a finger gap (m)."""
        base = self.collision_model.geometryObjects[self.finger_geoms[side]].placement
        sign = 1.0 if side == "left" else -1.0
        shift = sign * (opening - self.spec.gripper.max_opening) / 2
        return pin.SE3(base.rotation, base.translation + base.rotation @ np.array([0.0, shift, 0.0]))

    def new_data(self) -> pin.Data:
        """Fresh kinematic data (one per thread or per query context)."""
        return self.model.createData()

    def tcp_pose(self, q: np.ndarray, data: pin.Data | None = None) -> pin.SE3:
        """TCP pose in the base frame."""
        data = data or self.model.createData()
        pin.framesForwardKinematics(self.model, data, q)
        return data.oMf[self.tcp_frame].copy()

    def flange_pose(self, q: np.ndarray, data: pin.Data | None = None) -> pin.SE3:
        """Flange (link6) pose in the base frame."""
        data = data or self.model.createData()
        pin.framesForwardKinematics(self.model, data, q)
        return data.oMf[self.flange_frame].copy()

    def manipulability(self, q: np.ndarray, data: pin.Data | None = None) -> float:
        """Yoshikawa manipulability sqrt(det(J J^T)) of the TCP's spatial Jacobian."""
        data = data or self.model.createData()
        J = pin.computeFrameJacobian(self.model, data, q, self.tcp_frame, pin.LOCAL_WORLD_ALIGNED)
        return float(np.sqrt(max(np.linalg.det(J @ J.T), 0.0)))

    def within_limits(self, q: np.ndarray, tol: float = 1e-9) -> bool:
        """Whether q lies within the position limits."""
        return bool(
            np.all(q >= self.model.lowerPositionLimit - tol) and np.all(q <= self.model.upperPositionLimit + tol)
        )

    def wrap_to_limits(self, q: np.ndarray, reference: np.ndarray | None = None) -> np.ndarray | None:
        """Shift joints by multiples of 2*pi into their limits; None if impossible.

        Joints that turn more than a full revolution get the representative within limits nearest
        the reference (the configuration the arm moves from): the same pose reached with the least
        turning; a tie goes to the one nearer zero (the middle of a range symmetric about it, as the
        UF850's are). Without a reference, the one nearest zero.
        """
        ref = np.zeros(self.nq) if reference is None else np.asarray(reference, dtype=float)
        base = (np.asarray(q, dtype=float) + np.pi) % (2 * np.pi) - np.pi
        options = base[:, None] + _TURNS  # each joint's value and its neighbours two turns either way
        inside = (options >= self._lower[:, None] - 1e-9) & (options <= self._upper[:, None] + 1e-9)
        if not inside.any(axis=1).all():
            return None
        # Nearest the reference; a tie (within a nanoradian) goes to the one nearer zero.
        score = np.where(inside, np.round(np.abs(options - ref[:, None]), 9) + 1e-12 * np.abs(options), np.inf)
        return options[np.arange(len(base)), np.argmin(score, axis=1)]


def _finger_geometry_ids(model: pin.Model, geom: pin.GeometryModel) -> dict[str, int]:
    out = {}
    for gid, obj in enumerate(geom.geometryObjects):
        link = model.frames[obj.parentFrame].name
        if link in FINGER_LINKS:
            out["left" if link.startswith("left") else "right"] = gid
    return out


def load_robot(
    urdf_path: Path | None = None, srdf_path: Path | None = None, spec: RobotSpec | None = None
) -> RobotModel:
    """Load the UF850 URDF into pinocchio with its collision proxies and the SRDF's disabled pairs."""
    urdf_path = Path(urdf_path or default_urdf_path())
    srdf_path = Path(srdf_path or default_srdf_path())
    model = pin.buildModelFromUrdf(str(urdf_path))
    geom = pin.buildGeomFromUrdf(model, str(urdf_path), pin.COLLISION)
    geom.addAllCollisionPairs()
    pin.removeCollisionPairs(model, geom, str(srdf_path))
    # Geometries of one link never collide with each other.
    for k in reversed(range(len(geom.collisionPairs))):
        cp = geom.collisionPairs[k]
        if geom.geometryObjects[cp.first].parentFrame == geom.geometryObjects[cp.second].parentFrame:
            geom.removeCollisionPair(cp)
    return RobotModel(
        spec=spec or load_spec(),
        urdf_path=urdf_path,
        model=model,
        collision_model=geom,
        tcp_frame=model.getFrameId(TCP_LINK),
        flange_frame=model.getFrameId("link6"),
        finger_geoms=_finger_geometry_ids(model, geom),
    )


@lru_cache(maxsize=1)
def default_robot() -> RobotModel:
    """The shipped UF850 model, loaded once per process."""
    return load_robot()


__all__ = ["RobotModel", "load_robot", "default_robot", "FINGER_THICKNESS"]
