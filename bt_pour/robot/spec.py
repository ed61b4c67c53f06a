"""The robot's published kinematics (uf850.yaml) as validated data."""

from __future__ import annotations

from pathlib import Path

import yaml
from pydantic import BaseModel, ConfigDict, Field

from bt_pour import data_path


class JointSpec(BaseModel):
    """One revolute joint: parent -> child transform (URDF xyz/rpy), limits, turning about local z."""

    model_config = ConfigDict(extra="forbid")
    parent: str
    child: str
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    lower: float
    upper: float
    velocity: float = Field(gt=0)
    effort: float = Field(gt=0)


class GripperSpec(BaseModel):
    """The xArm two-finger gripper: mount, TCP offset and opening range."""

    model_config = ConfigDict(extra="forbid")
    name: str
    attach_to: str
    mass: float
    tcp_offset_xyz: tuple[float, float, float]
    max_opening: float = Field(gt=0)
    drive_joint_range: tuple[float, float]
    finger_base_offsets: dict[str, tuple[float, float, float]]


class RobotSpec(BaseModel):
    """The whole robot description file."""

    model_config = ConfigDict(extra="forbid")
    robot: str
    base_link: str
    flange_link: str
    dof: int
    joints: dict[str, JointSpec]
    base_mass: float
    gripper: GripperSpec

    @property
    def joint_names(self) -> list[str]:
        """Joint names in chain order."""
        return list(self.joints)


def default_spec_path() -> Path:
    """Path of the UF850 spec shipped with the package (a copy of shared/robots/uf850.yaml)."""
    return data_path("robot", "data", "uf850.yaml")


def load_spec(path: Path | None = None) -> RobotSpec:
    """Load and validate a robot spec file."""
    path = path or default_spec_path()
    return RobotSpec.model_validate(yaml.safe_load(Path(path).read_text()))
