"""The canonical task sequences as template steps: pour (pick, move_to_pour, pour, place back) and pick-and-place."""

from __future__ import annotations

from typing import Any

from bt_pour.failures import FailureCode, fail
from bt_pour.scene.planning_scene import PlanningScene

Step = tuple[str, dict[str, Any]]


def check_object(
    scene: PlanningScene, object_id: str, field: str, graspable: bool = False, container: bool = False
) -> None:
    """Raise UnknownObject or PreconditionFailed if an id is absent or of the wrong kind."""
    if object_id not in scene.objects:
        known = ", ".join(sorted(scene.objects))
        raise fail(FailureCode.UnknownObject, f"no object {object_id!r} in the scene (known: {known})", field=field)
    spec = scene.objects[object_id].spec
    if graspable and not spec.is_graspable:
        raise fail(FailureCode.PreconditionFailed, f"{object_id} ({spec.object_class}) cannot be grasped", field=field)
    if container and not spec.is_container:
        raise fail(FailureCode.PreconditionFailed, f"{object_id} ({spec.object_class}) is not a container", field=field)


def canonical_steps(
    scene: PlanningScene,
    sources: list[str],
    target: str,
    pour: bool = True,
    tilt_deg: float = 100.0,
    duration_s: float = 2.0,
) -> list[Step]:
    """Pick -> move_to_pour -> pour -> place back, for each source in turn; or pick -> place into target."""
    check_object(scene, target, "target", container=pour)
    steps: list[Step] = []
    for i, src in enumerate(sources):
        check_object(scene, src, f"sources[{i}]" if len(sources) > 1 else "source", graspable=True, container=pour)
        if src == target:
            raise fail(FailureCode.PreconditionFailed, "source and target are the same object", field="target")
        steps.append(("pick", {"object": src}))
        if pour:
            steps.append(("move_to_pour", {"target": target, "tilt_deg": tilt_deg}))
            steps.append(("pour", {"target": target, "tilt_deg": tilt_deg, "duration_s": duration_s}))
            steps.append(("place", {}))
        else:
            steps.append(("place", {"target": target}))
    return steps
