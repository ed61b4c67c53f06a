"""The camera model: pinhole intrinsics, depth-sensor constants and the camera-to-base extrinsic, read from a YAML file.

Conventions: image pixel (u, v) has its centre at integer coordinates (OpenCV), so a centred principal
point is cx = W/2 - 0.5, cy = H/2 - 0.5. The camera frame is OpenCV's (x right, y down, z forward);
`T_base_camera` maps camera-frame points to the robot base frame. Depth images hold z (m) along the
optical axis, aligned to the colour image, 0 where the sensor returned nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Annotated, Any

import numpy as np
import pinocchio as pin
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from bt_pour.failures import FailureCode, FailureError, fail
from bt_pour.resources import package_file
from bt_pour.scene.description import WORKSPACE, CameraMount
from bt_pour.yamlfile import YamlFileError, read_yaml

DEFAULT_CAMERA_FILE = "d435i.yaml"
RIGID_TOL = 1e-6  # |R^T R - I| and |det R - 1| allowed in a camera file (files keep 12 significant digits)


class CameraFileError(ValueError):
    """A camera file that cannot be used: names the file, the field and what was expected."""

    def __init__(self, file: str, field: str, expected: str) -> None:
        self.file, self.field, self.expected = file, field, expected
        super().__init__(f"{file}: {field}: {expected}")

    def as_failure(self) -> FailureError:
        """The structured failure (SchemaInvalid naming the file and field)."""
        return fail(FailureCode.SchemaInvalid, str(self), stage="camera file", field=self.field, file=self.file)


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of one image stream (pixels), with Brown-Conrady distortion as OpenCV orders it."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    distortion: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0)

    @property
    def K(self) -> np.ndarray:
        """The 3x3 camera matrix."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def dist(self) -> np.ndarray:
        """Distortion coefficients as a numpy array (k1, k2, p1, p2, k3)."""
        return np.asarray(self.distortion, dtype=float)

    @property
    def fovy_deg(self) -> float:
        """Vertical field of view (deg) for a centred principal point."""
        return math.degrees(2 * math.atan(self.height / 2 / self.fy))

    def project(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates (N, 2) of camera-frame points (N, 3); no distortion (the aligned streams have none)."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        z = p[:, 2]
        return np.stack([self.fx * p[:, 0] / z + self.cx, self.fy * p[:, 1] / z + self.cy], axis=1)

    def deproject(self, uv: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Camera-frame points (N, 3) of pixels (N, 2) at depths z (N,)."""
        uv = np.atleast_2d(np.asarray(uv, dtype=float))
        z = np.asarray(z, dtype=float).reshape(-1)
        return np.stack([(uv[:, 0] - self.cx) * z / self.fx, (uv[:, 1] - self.cy) * z / self.fy, z], axis=1)

    def ray_grid(self) -> tuple[np.ndarray, np.ndarray]:
        """Per-pixel (x/z, y/z) of the image (each H x W), cached by callers to deproject whole depth images."""
        u = (np.arange(self.width, dtype=np.float32) - self.cx) / self.fx
        v = (np.arange(self.height, dtype=np.float32) - self.cy) / self.fy
        return np.broadcast_to(u, (self.height, self.width)), np.broadcast_to(v[:, None], (self.height, self.width))


@dataclass(frozen=True)
class DepthSensor:
    """Constants of the stereo depth sensor whose output is aligned to the colour stream.

    The axial noise is Intel's stereo RMS-error model, sigma_z(z) = z^2 * subpixel / (focal_px * baseline)
    (Grunnet-Jepsen et al., "Tuning depth cameras for best performance", Intel RealSense white paper):
    D435i baseline 50 mm, depth focal length of the 848x480 stream 424 / tan(87 deg / 2) = 446.8 px, and a
    subpixel disparity error of 0.08 px (the paper's typical value for a well-textured scene).
    """

    baseline_m: float = 0.050
    focal_px: float = 446.8
    subpixel: float = 0.08
    units_m: float = 0.001
    min_m: float = 0.28
    max_m: float = 3.0
    edge_dropout: float = 0.5
    discontinuity_m: float = 0.02
    transparent_dropout: float = 0.7
    glossy_dropout: float = 0.25
    # Intel's D400 datasheet: depth RMS error <= 2 % of the range (at 2 m, over 80 % of the field of view); a smooth
    # error, so one look's pixels are off together. Three of it bounds where nearly every pixel's depth lies.
    range_error_rms: float = 0.02

    @property
    def range_bound(self) -> float:
        """The relative range error nearly every pixel's depth stays within (3 x the datasheet's RMS)."""
        return 3.0 * self.range_error_rms

    def sigma(self, z: np.ndarray | float) -> np.ndarray:
        """Axial RMS depth error (m) at depth z (m)."""
        z = np.asarray(z, dtype=float)
        return z * z * self.subpixel / (self.focal_px * self.baseline_m)


@dataclass(frozen=True)
class CameraModel:
    """One camera: its colour intrinsics, its depth sensor, and (once calibrated) where it stands."""

    name: str
    intrinsics: Intrinsics
    depth: DepthSensor = field(default_factory=DepthSensor)
    T_base_camera: pin.SE3 | None = None
    calibration: dict[str, Any] = field(default_factory=dict)
    source: str = "<camera>"

    @property
    def calibrated(self) -> bool:
        """Whether the extrinsic is known."""
        return self.T_base_camera is not None

    def with_extrinsic(self, T_base_camera: pin.SE3, calibration: dict[str, Any] | None = None) -> CameraModel:
        """A copy standing at a new (estimated) pose."""
        return replace(self, T_base_camera=T_base_camera.copy(), calibration=dict(calibration or {}))

    def require_extrinsic(self, stage: str = "camera file") -> pin.SE3:
        """The camera-to-base transform; a PreconditionFailed naming the camera file where it has none."""
        if self.T_base_camera is None:
            raise fail(
                FailureCode.PreconditionFailed,
                f"{self.source}: the camera has no extrinsic (T_base_camera); run `bt-pour calibrate`",
                stage=stage,
                field="T_base_camera",
            )
        return self.T_base_camera

    def to_base(self, points_cam: np.ndarray) -> np.ndarray:
        """Camera-frame points (N, 3) in the base frame."""
        T = self.require_extrinsic()
        return np.asarray(points_cam, dtype=float) @ T.rotation.T + T.translation


# -- the YAML file --------------------------------------------------------------------------------
class _DepthFile(BaseModel):
    model_config = ConfigDict(extra="forbid")
    baseline_m: Annotated[float, Field(gt=0)] = 0.050
    focal_px: Annotated[float, Field(gt=0)] = 446.8
    subpixel: Annotated[float, Field(ge=0)] = 0.08
    units_m: Annotated[float, Field(gt=0)] = 0.001
    min_m: Annotated[float, Field(ge=0)] = 0.28
    max_m: Annotated[float, Field(gt=0)] = 3.0
    edge_dropout: Annotated[float, Field(ge=0, le=1)] = 0.5
    discontinuity_m: Annotated[float, Field(gt=0)] = 0.02
    transparent_dropout: Annotated[float, Field(ge=0, le=1)] = 0.7
    glossy_dropout: Annotated[float, Field(ge=0, le=1)] = 0.25
    range_error_rms: Annotated[float, Field(gt=0, le=0.2)] = 0.02


class _CameraFile(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    width: Annotated[int, Field(gt=0, le=8192)]
    height: Annotated[int, Field(gt=0, le=8192)]
    fx: Annotated[float, Field(gt=0)]
    fy: Annotated[float, Field(gt=0)]
    cx: float
    cy: float
    distortion: list[float] = Field(default_factory=lambda: [0.0] * 5, min_length=4, max_length=8)
    depth: _DepthFile = _DepthFile()
    T_base_camera: list[list[float]] | None = None
    calibration: dict[str, Any] = Field(default_factory=dict)


def default_camera_file() -> Path:
    """The packaged D435i camera file."""
    return package_file(__package__, "data", DEFAULT_CAMERA_FILE)


def rigid_from_matrix(matrix: Any, file: str = "<camera>", field_name: str = "T_base_camera") -> pin.SE3:
    """A rigid transform from a 4x4 matrix, or CameraFileError saying why it is not one."""
    try:
        M = np.asarray(matrix, dtype=float)
    except (TypeError, ValueError):
        raise CameraFileError(file, field_name, "a 4x4 matrix of numbers") from None
    if M.shape != (4, 4):
        raise CameraFileError(file, field_name, f"a 4x4 matrix (got shape {M.shape})")
    if not np.all(np.isfinite(M)):
        raise CameraFileError(file, field_name, "finite numbers")
    if np.abs(M[:3, 3]).max() > WORKSPACE:
        raise CameraFileError(
            file, field_name, f"a translation within {WORKSPACE:g} m of the base (got {M[:3, 3].tolist()})"
        )
    if abs(np.linalg.det(M)) < 1e-9:
        raise CameraFileError(file, field_name, "an invertible transform (its determinant is 0)")
    if not np.allclose(M[3], [0.0, 0.0, 0.0, 1.0], atol=1e-9):
        raise CameraFileError(
            file, field_name, f"a rigid transform: its last row must be [0, 0, 0, 1], got {M[3].tolist()}"
        )
    R = M[:3, :3]
    ortho = float(np.abs(R.T @ R - np.eye(3)).max())
    det = float(np.linalg.det(R))
    if ortho > RIGID_TOL or abs(det - 1.0) > RIGID_TOL:
        raise CameraFileError(
            file,
            field_name,
            f"a rigid transform: its rotation must be orthonormal with determinant +1 "
            f"(|R^T R - I| = {ortho:.3g}, det R = {det:.6g})",
        )
    return pin.SE3(R.copy(), M[:3, 3].copy())


def load_camera_file(path: str | Path | None = None) -> CameraModel:
    """Read and validate a camera file (the packaged D435i one by default); raise CameraFileError naming the field."""
    path = Path(path) if path is not None else default_camera_file()
    file = str(path)
    try:  # the strict reader: a regular file (no device, no FIFO), bounded in size, no aliases, no duplicate keys
        data = read_yaml(path, "camera")
    except YamlFileError as exc:
        raise CameraFileError(file, f"line {exc.line}" if exc.line else "<file>", exc.reason) from None
    if not isinstance(data, dict):
        raise CameraFileError(file, "<root>", "a mapping with name, width, height, fx, fy, cx, cy")
    try:
        doc = _CameraFile.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(p) for p in err["loc"]) or "<root>"
        raise CameraFileError(file, loc, err["msg"].removeprefix("Value error, ")) from None
    intr = Intrinsics(doc.width, doc.height, doc.fx, doc.fy, doc.cx, doc.cy, tuple(doc.distortion))
    T = rigid_from_matrix(doc.T_base_camera, file) if doc.T_base_camera is not None else None
    return CameraModel(doc.name, intr, DepthSensor(**doc.depth.model_dump()), T, dict(doc.calibration), file)


def camera_for_mount(mount: CameraMount | None, scene_file: str | Path | None = None) -> CameraModel:
    """The camera file a scene's camera section names (relative to the scene file), else the packaged one."""
    if mount is None or mount.file is None:
        return load_camera_file()
    p = Path(mount.file)
    if not p.is_absolute() and scene_file is not None:
        p = Path(scene_file).parent / p
    return load_camera_file(p)


def save_camera_file(camera: CameraModel, path: str | Path) -> Path:
    """Write a camera file (with its extrinsic and calibration record, if any)."""
    i, d = camera.intrinsics, camera.depth
    doc: dict[str, Any] = {
        "name": camera.name,
        "width": i.width,
        "height": i.height,
        "fx": float(i.fx),
        "fy": float(i.fy),
        "cx": float(i.cx),
        "cy": float(i.cy),
        "distortion": [float(v) for v in i.distortion],
        "depth": {k: float(getattr(d, k)) for k in _DepthFile.model_fields},
    }
    if camera.T_base_camera is not None:
        doc["T_base_camera"] = [[float(f"{v:.12g}") for v in row] for row in camera.T_base_camera.homogeneous]
    if camera.calibration:
        doc["calibration"] = camera.calibration
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    header = "# Camera file written by `bt-pour calibrate`: intrinsics, depth sensor, T_base_camera (camera -> base).\n"
    path.write_text(header + yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return path


# -- poses ----------------------------------------------------------------------------------------
def look_at_pose(position: Any, target: Any, roll_deg: float = 0.0) -> pin.SE3:
    """T_base_camera (OpenCV axes) of a camera at `position` looking at `target` with the image's up side up."""
    p, t = np.asarray(position, dtype=float), np.asarray(target, dtype=float)
    z = t - p
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-9:  # looking straight down: image right is base -y
        x = np.array([0.0, -1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z], axis=1)
    if roll_deg:
        R = R @ pin.rpy.rpyToMatrix(0.0, 0.0, math.radians(roll_deg))
    return pin.SE3(R, p)


def mount_pose(mount: CameraMount | None) -> pin.SE3:
    """The true T_base_camera of a scene's camera section (the default mount when it has none)."""
    m = mount or CameraMount()
    return look_at_pose(m.position, m.look_at, m.roll_deg)


def mujoco_xyaxes(T_base_camera: pin.SE3) -> tuple[float, ...]:
    """MuJoCo's camera `xyaxes` (x right, y up, looking along -z) for an OpenCV-convention pose."""
    R = T_base_camera.rotation
    return (*R[:, 0], *(-R[:, 1]))


def pose_error(estimate: pin.SE3, truth: pin.SE3) -> tuple[float, float]:
    """Translation (m) and rotation (deg) between two poses."""
    d = truth.inverse() * estimate
    return float(np.linalg.norm(estimate.translation - truth.translation)), float(
        np.degrees(np.linalg.norm(pin.log3(d.rotation)))
    )
