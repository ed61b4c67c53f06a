"""RGB-D frames and the frame-source interface shared by the simulated sensor and the RealSense."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from bt_pour.perception.camera import Intrinsics


@dataclass
class GroundTruth:
    """What the simulator knows about a frame; only the oracle detector and the evaluation may read it."""

    segmentation: np.ndarray  # H x W int32: index into `owners`, -1 for background
    owners: list[str | None]  # per index: scene object id, "table", "robot" or None
    z_true: np.ndarray  # H x W float32 rendered depth before the sensor model

    def object_mask(self, object_id: str) -> np.ndarray:
        """Pixels showing one scene object."""
        idx = [i for i, o in enumerate(self.owners) if o == object_id]
        return np.isin(self.segmentation, idx) if idx else np.zeros(self.segmentation.shape, dtype=bool)


@dataclass
class RGBDFrame:
    """One colour image with the depth aligned to it (float32 m, 0 = no data)."""

    rgb: np.ndarray
    depth: np.ndarray
    intrinsics: Intrinsics
    stamp: float
    index: int
    source: str
    truth: GroundTruth | None = field(default=None, repr=False)


@runtime_checkable
class FrameSource(Protocol):
    """A camera: `read` blocks until the next aligned RGB-D frame (or fails with PerceptionFailed on timeout)."""

    name: str
    intrinsics: Intrinsics

    def read(self, timeout_s: float = 5.0) -> RGBDFrame:
        """The next frame."""
        ...

    def close(self) -> None:
        """Release the device or renderer."""
        ...
