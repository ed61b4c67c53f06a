"""The detector interface: `detect(rgb, depth=None) -> [Detection]`, with class-specific confidence thresholds."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from bt_pour.failures import FailureCode, fail

# Minimum score per class; a class not listed uses DEFAULT_THRESHOLD. Obstacles are kept at a lower
# score (missing one is worse than a spurious proxy), fruit needs more (a red cup is not an apple).
DEFAULT_THRESHOLDS: dict[str, float] = {
    "cup": 0.35,
    "mug": 0.35,
    "glass": 0.30,
    "bowl": 0.35,
    "bottle": 0.35,
    "pitcher": 0.35,
    "jug": 0.35,
    "fruit": 0.45,
    "box": 0.35,
    "obstacle": 0.20,
}
DEFAULT_THRESHOLD = 0.40
DETECTORS = ("color", "yolo", "oracle")


@dataclass
class Detection:
    """One object in the image: class label, confidence, pixel box (x0, y0, x1, y1; x1/y1 exclusive), optional mask."""

    label: str
    score: float
    box: tuple[int, int, int, int]
    mask: np.ndarray | None = None
    color: str | None = None
    detector: str = ""
    extra: dict[str, object] = field(default_factory=dict)
    edge_loss_px: float = 0.0  # what the detector's masks lack of a silhouette's width (px; its stated bias)

    @property
    def width(self) -> int:
        """Box width (px)."""
        return self.box[2] - self.box[0]

    @property
    def height(self) -> int:
        """Box height (px)."""
        return self.box[3] - self.box[1]

    def region(self, shape: tuple[int, int]) -> np.ndarray:
        """Boolean mask of the pixels the detection covers (its mask, else its box)."""
        if self.mask is not None:
            return self.mask
        out = np.zeros(shape, dtype=bool)
        x0, y0, x1, y1 = self.box
        out[max(y0, 0) : max(y1, 0), max(x0, 0) : max(x1, 0)] = True
        return out

    def as_dict(self) -> dict[str, object]:
        """JSON-ready summary (no mask)."""
        return {
            "label": self.label,
            "score": round(float(self.score), 3),
            "box": [int(v) for v in self.box],
            "color": self.color,
            "detector": self.detector,
            "mask_px": int(self.mask.sum()) if self.mask is not None else None,
        }


@runtime_checkable
class Detector(Protocol):
    """Anything that finds objects in a colour image (depth aligned to it, when the detector uses it)."""

    name: str
    is_oracle: bool

    def detect(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> list[Detection]:
        """Detections above their class's confidence threshold."""
        ...


class Thresholds:
    """Class-specific confidence thresholds."""

    def __init__(self, per_class: dict[str, float] | None = None, default: float = DEFAULT_THRESHOLD) -> None:
        self.per_class = {**DEFAULT_THRESHOLDS, **(per_class or {})}
        self.default = default

    def keep(self, det: Detection) -> bool:
        """Whether a detection's score reaches its class's threshold."""
        return det.score >= self.per_class.get(det.label, self.default)

    def filter(self, dets: list[Detection]) -> list[Detection]:
        """The detections that pass."""
        return [d for d in dets if self.keep(d)]


def check_image(rgb: object, depth: object = None) -> tuple[np.ndarray, np.ndarray | None]:
    """The colour image as H x W x 3 uint8 and the depth as H x W float, or a SchemaInvalid failure."""
    if not isinstance(rgb, np.ndarray) or rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        shape = getattr(rgb, "shape", None)
        raise fail(
            FailureCode.SchemaInvalid,
            f"rgb must be an H x W x 3 uint8 image (got {shape})",
            stage="detector",
            field="rgb",
        )
    if depth is None:
        return rgb, None
    if not isinstance(depth, np.ndarray) or depth.shape != rgb.shape[:2]:
        shape = getattr(depth, "shape", None)
        raise fail(
            FailureCode.SchemaInvalid,
            f"depth must be H x W aligned to the colour image {rgb.shape[:2]} (got {shape})",
            stage="detector",
            field="depth",
        )
    return rgb, depth.astype(np.float32, copy=False)
