"""Perceived scenes: a scene the camera grounded, checked in the three stages before it becomes the live scene, and
the fresh looks a skill takes (a retry's, an observe_first skill's) applied to the belief.

A perceived scene is all or nothing: a description that fails any stage, or a gripper that still holds something,
changes nothing. A look that failed keeps the belief; a look that changed it makes plans of the old belief stale.
"""

from __future__ import annotations

from typing import Any

from bt_pour.failures import Failure, FailureCode, FailureError, fail
from bt_pour.protocol.hooks import Observe, Perceive
from bt_pour.scene.description import SceneDescription, SceneError, parse_scene
from bt_pour.scene.planning_scene import PlanningScene

# A look before acting takes an object as moved beyond 8 mm: two looks at a still object differ by up to ~6 mm
# (p95 position error 3-4 mm a look, bench/results_perception_trials_after.md), a grasp tolerates ~8 mm.
LOOK_NEWS_M = 0.008


def validate_perceived_scene(description: Any, origin: str) -> SceneDescription:
    """A perceived scene checked in the three stages (schema and range by the scene model, then references:
    unique ids and every object on the table); raises FailureError naming the field."""
    try:
        data = description.model_dump(by_alias=True) if isinstance(description, SceneDescription) else description
        desc = parse_scene(data, origin)
    except SceneError as exc:
        code = FailureCode.OutOfRange if exc.out_of_range else FailureCode.InvalidScene
        raise fail(code, str(exc), stage="range" if exc.out_of_range else "schema", field=exc.field) from None
    t = desc.table
    for i, o in enumerate(desc.objects):
        x, y = o.position[0], o.position[1]
        if abs(x - t.center[0]) > t.size[0] / 2 or abs(y - t.center[1]) > t.size[1] / 2:
            raise fail(
                FailureCode.OutOfRange,
                f"{o.id} at ({x:.3f}, {y:.3f}) is off the table",
                stage="reference",
                field=f"objects[{i}].position",
            )
    return desc


def perceived_scene(description: Any, origin: str, live: PlanningScene) -> PlanningScene:
    """The planning scene of a perceived description, to replace `live`; a FailureError (nothing changes) if the
    description fails a stage or the gripper holds an object (re-grounding needs an empty gripper)."""
    desc = validate_perceived_scene(description, origin)
    if live.held is not None:
        raise fail(
            FailureCode.PreconditionFailed,
            f"the gripper holds {live.held.object_id}; re-grounding the scene needs an empty gripper",
            stage="precondition",
            field="gripper",
        )
    return PlanningScene.from_description(desc, origin)


def from_camera(perception: Perceive | None, name: str, detector: str) -> Any:
    """The camera's grounding of scene `name` with `detector` (an object with `.description` and `.as_dict()`);
    a FailureError if no camera is bound or the camera could not ground it."""
    if perception is None:
        raise fail(
            FailureCode.PreconditionFailed,
            "no camera is bound to this runtime (start it with perception)",
            stage="precondition",
            field="/source",
        )
    result = perception(name, detector)
    if isinstance(result, Failure):
        raise FailureError(result)
    return result


def retry_look(observe: Observe | None, scene: PlanningScene) -> tuple[dict[str, Any], bool]:
    """A retry's fresh look: the scene as the camera sees it now, applied to the belief (the held object kept).
    Returns the look's record and whether the belief was replaced (plans of the old one may not run)."""
    if observe is None:
        return {"by": None, "note": "no camera: the retry re-plans on the same belief"}, False
    seen = observe()
    if isinstance(seen, Failure):
        return {"by": "camera", "failure": seen.model_dump(mode="json"), "note": "the belief is kept"}, False
    desc, report = seen
    return {"by": report.get("detector", "camera"), **scene.apply_observation(desc), **_not_itself(report)}, True


def look_first(observe: Observe, scene: PlanningScene) -> tuple[dict[str, Any], bool]:
    """A skill's look before it acts: what moved beyond a look's own noise, or appeared, enters the belief (a new
    revision); a look with no news changes nothing. Returns the look's record and whether the belief changed."""
    seen = observe()
    if isinstance(seen, Failure):
        return {"by": "camera", "failure": seen.model_dump(mode="json"), "note": "belief kept"}, False
    desc, report = seen
    look = {"by": report.get("detector", "camera"), "before": True, **scene.apply_observation(desc, LOOK_NEWS_M)}
    return look | _not_itself(report), not look.get("no_news")


def _not_itself(report: dict[str, Any]) -> dict[str, Any]:
    """The objects a look saw at another size than the belief's (fused or cut segments it did not take), if any."""
    return {"not_itself_mm": report["not_itself_mm"]} if "not_itself_mm" in report else {}
