"""Uncertainty margins: perceived proxies grown by how far off perception measurably is, so plans keep clear.

A perceived object is where the camera put it, give or take the perception error. The margin of a
class is the 95th percentile, over the harness's trial worlds, of the inflation that makes the
perceived proxy enclose the true object — on the footprint (a cylinder's radius, each side of a
box) and on the height — measured by `bench/bench_perception_trials.py --write-margins` and kept
in `data/margins.yaml` with its provenance. A class the file does not list gets the largest margin
of any listed class.

Scope: the margin grows the objects the arm only has to avoid (obstacles, boxes too wide to grasp,
anything neither a container nor graspable). An object the gripper may close on or pour into keeps
its measured size: its footprint is the grasp width (a 68 mm cup grown by 5 mm would exceed the
75 mm the gripper takes) and the pour's opening, its height the pour's lip; the planner's own
collision padding (4 mm) is what keeps the arm off it. `scope="all"` grows every object regardless.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import yaml

from bt_pour.failures import FailureCode, fail
from bt_pour.scene.description import CONTAINER_CLASSES, GRASP_MAX_WIDTH, MOVABLE_CLASSES, SceneObject

if TYPE_CHECKING:
    from bt_pour.perception.lifting import PerceivedObject

MarginScope = Literal["avoided", "all"]
SCOPES: tuple[str, ...] = ("avoided", "all")


@lru_cache(maxsize=1)
def measured_margins() -> dict[str, Any]:
    """The measured margins file (data/margins.yaml): provenance and per class footprint_m, height_m."""
    return yaml.safe_load(resources.files(__package__).joinpath("data", "margins.yaml").read_text())


@dataclass(frozen=True)
class UncertaintyMargin:
    """How much to grow perceived proxies: per class (footprint, height) in metres, and to which objects."""

    per_class: dict[str, tuple[float, float]] = field(default_factory=dict)
    default: tuple[float, float] = (0.0, 0.0)
    scope: MarginScope = "avoided"
    source: str = "none"

    @classmethod
    def measured(cls, scope: MarginScope = "avoided") -> UncertaintyMargin:
        """The margins measured on the trial worlds (p95 of the enclosing inflation, per class)."""
        doc = measured_margins()
        per = {k: (float(v["footprint_m"]), float(v["height_m"])) for k, v in doc["classes"].items()}
        worst = (max(v[0] for v in per.values()), max(v[1] for v in per.values()))
        src = f"measured: {doc['statistic']} ({doc['worlds']}, {doc['measured']})"
        return cls(per, worst, scope, src)

    @classmethod
    def uniform(cls, metres: float, scope: MarginScope = "avoided") -> UncertaintyMargin:
        """The same margin on footprint and height for every class."""
        return cls({}, (metres, metres), scope, f"uniform {metres * 1000:.1f} mm")

    @classmethod
    def resolve(cls, setting: Any, scope: str = "avoided") -> UncertaintyMargin:
        """A margin from a setting: "measured" (default), "none"/None/0, a number of metres, or a margin."""
        if scope not in SCOPES:
            raise fail(
                FailureCode.SchemaInvalid,
                f"margin scope must be one of {', '.join(SCOPES)} (got {scope!r})",
                stage="perception",
                field="margin_scope",
            )
        if isinstance(setting, UncertaintyMargin):
            return setting
        if setting is None or setting == "none":
            return cls(scope=scope)  # type: ignore[arg-type]
        if setting == "measured":
            return cls.measured(scope)  # type: ignore[arg-type]
        try:
            metres = float(setting)
        except (TypeError, ValueError):
            metres = -1.0
        if not 0.0 <= metres <= 0.1:
            raise fail(
                FailureCode.SchemaInvalid,
                f"margin must be 'measured', 'none' or metres in [0, 0.1] (got {setting!r})",
                stage="perception",
                field="margin",
            )
        return cls(scope=scope) if metres == 0 else cls.uniform(metres, scope)  # type: ignore[arg-type]

    @property
    def active(self) -> bool:
        """Whether any proxy grows."""
        return any(v != (0.0, 0.0) for v in self.per_class.values()) or self.default != (0.0, 0.0)

    def for_object(self, object_class: str, grasp_width: float) -> tuple[tuple[float, float], str]:
        """The (footprint, height) growth of one object and why (0, 0 with the reason when it is not grown)."""
        if not self.active:
            return (0.0, 0.0), "no margin"
        manipulated = object_class in CONTAINER_CLASSES or (
            object_class in MOVABLE_CLASSES and grasp_width <= GRASP_MAX_WIDTH
        )
        if self.scope == "avoided" and manipulated:
            return (0.0, 0.0), "may be grasped or poured into: its measured size is the grasp and pour geometry"
        m = self.per_class.get(object_class, self.default)
        return m, "measured p95 of its class" if object_class in self.per_class else "largest measured margin"

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready summary."""
        return {
            "source": self.source,
            "scope": self.scope,
            "per_class_mm": {k: [round(1000 * a, 1), round(1000 * b, 1)] for k, (a, b) in self.per_class.items()},
            "default_mm": [round(1000 * self.default[0], 1), round(1000 * self.default[1], 1)],
        }


def apply_margin(objects: list[PerceivedObject], margin: UncertaintyMargin) -> None:
    """Set each perceived object's margin (and why) from the setting; the planning proxies grow accordingly."""
    for obj in objects:
        obj.margin, obj.margin_reason = margin.for_object(obj.object_class, obj.grasp_width)


def _footprint_outline(spec: SceneObject, xy: np.ndarray, yaw: float) -> np.ndarray:
    """Corners of a box footprint, or 32 points round a cylinder's, in the base frame."""
    if spec.is_cylinder:
        a = np.linspace(0, 2 * math.pi, 32, endpoint=False)
        return xy + float(spec.radius) * np.stack([np.cos(a), np.sin(a)], axis=1)
    hx, hy = spec.size[0] / 2, spec.size[1] / 2  # type: ignore[index]
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    return xy + local @ np.array([[c, s], [-s, c]])


def enclosing_inflation(
    obj: PerceivedObject, spec: SceneObject, true_xy: np.ndarray, true_yaw: float
) -> tuple[float, float]:
    """Smallest growth of the measured proxy (footprint, height; m, >= 0) that makes it hold the true object."""
    pts = _footprint_outline(spec, np.asarray(true_xy, float), true_yaw)
    centre = np.asarray(obj.position)
    height_short = max(0.0, spec.proxy_height - obj.height)
    if obj.radius is not None:
        return max(0.0, float(np.max(np.linalg.norm(pts - centre, axis=1))) - float(obj.radius)), height_short
    c, s = math.cos(obj.yaw), math.sin(obj.yaw)
    local = (pts - centre) @ np.array([[c, -s], [s, c]])
    out = np.abs(local) - np.array([obj.size[0] / 2, obj.size[1] / 2])  # type: ignore[index]
    return max(0.0, float(np.max(out))), height_short
