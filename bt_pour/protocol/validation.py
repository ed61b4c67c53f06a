"""Three-stage validation of a tool call; the first failure wins and nothing reaches the planner.

1. schema: the tool exists, arguments are an object of the right types, required fields, no extras,
   every string and array within its length bound, and the whole call small and shallow;
2. range: every numeric bound of the manifest (compared exactly: a 400-digit integer is out of range);
3. reference and preconditions: ids exist in the current scene with a fitting class, the target is
   not the held object, the gripper state fits.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import jsonschema
import numpy as np

from bt_pour.failures import FailureCode, fail
from bt_pour.protocol.contracts import input_schema
from bt_pour.protocol.manifest import ParameterSpec, SkillManifest
from bt_pour.protocol.skill_checks import FIT_PRECONDITION, check_fits
from bt_pour.robot.model import RobotModel
from bt_pour.scene.description import GRASP_MAX_WIDTH
from bt_pour.scene.planning_scene import PlanningScene

# No call of any manifest needs more: a bound on the work (and the audit) one call can cause.
MAX_ARGUMENT_NODES = 256
MAX_ARGUMENT_DEPTH = 8
MAX_MESSAGE = 300  # characters of a failure message that quotes a caller's value


@dataclass
class ValidatedCall:
    """A call that passed all three stages, with defaults filled in."""

    manifest: SkillManifest
    arguments: dict[str, Any]
    dry_run: bool = False


class Validator:
    """Validates calls against a manifest registry and the live scene."""

    def __init__(self, registry: dict[str, SkillManifest], robot: RobotModel | None = None) -> None:
        self.registry = registry
        self.robot = robot
        self._validators = {
            name: jsonschema.Draft202012Validator(input_schema(m, bounds=False)) for name, m in registry.items()
        }

    def validate(
        self,
        name: object,
        arguments: object,
        scene: PlanningScene,
        q: np.ndarray | None = None,
        state_checks: bool = True,
    ) -> ValidatedCall:
        """Return the validated call or raise FailureError (SchemaInvalid, OutOfRange, UnknownObject, ...).

        `state_checks=False` leaves out what depends on the gripper's state at the time of the call
        (what is held, preconditions): for the later steps of a sequence planned ahead as a whole.
        """
        if not isinstance(name, str) or name not in self.registry:
            raise fail(
                FailureCode.SchemaInvalid,
                f"unknown tool {shown(name)}; known: {', '.join(sorted(self.registry))}",
                stage="schema",
                field="/name",
            )
        m = self.registry[name]
        args = {} if arguments is None else arguments
        if not isinstance(args, dict):
            raise fail(FailureCode.SchemaInvalid, "arguments must be an object", stage="schema", field="/arguments")
        check_size(args)
        self._schema(name, args)
        self._range(m, args)
        filled = {k: (args[k] if k in args else p.default) for k, p in m.parameters.items()}
        filled = {k: v for k, v in filled.items() if v is not None}
        self._references(m, filled, scene, q, state_checks)
        return ValidatedCall(m, filled, bool(args.get("dry_run", False)))

    def check_fields(self, name: str, fields: dict[str, Any]) -> None:
        """Stages 1 and 2 for some of a call's fields only (a tree's literals): types, no unknown names, bounds.

        Required fields are not asked for here: the rest of the call comes from task slots at run time.
        """
        check_size(fields)
        schema = self._validators[name].schema
        partial = jsonschema.Draft202012Validator({**schema, "required": []})
        self._schema(name, fields, partial)
        self._range(self.registry[name], fields)

    def _schema(self, name: str, args: dict, validator: jsonschema.Draft202012Validator | None = None) -> None:
        validator = validator or self._validators[name]
        errors = sorted(validator.iter_errors(args), key=lambda e: (list(e.absolute_path), e.message))
        if errors:
            e = errors[0]
            path = "/" + "/".join(str(p) for p in e.absolute_path)
            if e.validator == "additionalProperties":
                extra = sorted(set(args) - set(validator.schema["properties"]))
                path, msg = f"/{shown(extra[0], 64)[1:-1]}", f"unexpected field {shown(extra[0], 64)} (allowed: "
                msg += ", ".join(validator.schema["properties"]) + ")"
            elif e.validator == "required":
                # One error per missing field, sorted by message ("'name' is a required property"): the first
                # is the missing field whose repr sorts first.
                absent = [p for p in e.validator_value if isinstance(e.instance, dict) and p not in e.instance]
                missing = min(absent, key=repr, default="?")
                path, msg = f"/{missing}", f"required field {missing!r} is missing"
            elif e.validator == "maxLength":
                msg = f"{len(e.instance)} characters; at most {e.validator_value} are accepted"
            elif e.validator == "maxItems":
                msg = f"{len(e.instance)} items; at most {e.validator_value} are accepted"
            else:
                msg = e.message if len(e.message) <= MAX_MESSAGE else e.message[:MAX_MESSAGE] + "..."
            raise fail(FailureCode.SchemaInvalid, msg, stage="schema", field=path[:100])
        for key, value in args.items():
            if isinstance(value, float) and not math.isfinite(value):
                raise fail(FailureCode.SchemaInvalid, f"{key} must be a finite number", stage="schema", field=f"/{key}")

    @staticmethod
    def _range(m: SkillManifest, args: dict) -> None:
        for key, p in m.parameters.items():
            if key not in args or p.type not in ("number", "integer"):
                continue
            v = args[key]  # int or float: Python compares them exactly, with no overflow
            for bound, ok, word in _bounds(p):
                if not ok(v, bound):
                    raise fail(
                        FailureCode.OutOfRange,
                        f"{key} = {_number(v)}{' ' + p.unit if p.unit else ''} must be {word} {bound:g}",
                        stage="range",
                        field=f"/{key}",
                        value=v if isinstance(v, float) or abs(v) < 2**53 else _number(v),
                        bound=bound,
                    )

    def _references(
        self, m: SkillManifest, args: dict, scene: PlanningScene, q: np.ndarray | None, state_checks: bool = True
    ) -> None:
        held = scene.held.object_id if scene.held and state_checks else None
        for key, p in m.parameters.items():
            if p.reference is None or key not in args:
                continue
            oid = args[key]
            if oid not in scene.objects:
                raise fail(
                    FailureCode.UnknownObject,
                    f"no object {oid!r} in the scene (known: {', '.join(sorted(scene.objects))})",
                    stage="reference",
                    field=f"/{key}",
                )
            spec = scene.objects[oid].spec
            r = p.reference
            if r.classes and spec.object_class not in r.classes:
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{oid} is a {spec.object_class}; {m.name} {key} must be one of {', '.join(r.classes)}",
                    stage="reference",
                    field=f"/{key}",
                )
            if r.container and not spec.is_container:
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{oid} ({spec.object_class}) is not a container",
                    stage="reference",
                    field=f"/{key}",
                )
            if r.graspable and not spec.is_graspable:
                why = (
                    f": {1000 * spec.grasp_width:.0f} mm across, wider than the fingers open"
                    f" ({1000 * GRASP_MAX_WIDTH:.0f} mm)"
                    if spec.grasp_width > GRASP_MAX_WIDTH
                    else ": not a class the gripper picks up"
                )
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{oid} ({spec.object_class}) cannot be grasped{why}",
                    stage="reference",
                    field=f"/{key}",
                    grasp_width_m=round(float(spec.grasp_width), 4),
                )
            if r.not_held and oid == held:
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{oid} is the object being held",
                    stage="reference",
                    field=f"/{key}",
                )
            if r.graspable and oid == held:
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{oid} is already in the gripper",
                    stage="reference",
                    field=f"/{key}",
                )
        if state_checks:
            for pre in m.preconditions:
                self._precondition(pre, m, args, scene, q)

    def _precondition(self, pre: str, m: SkillManifest, args: dict, scene: PlanningScene, q: np.ndarray | None) -> None:
        held = scene.held.object_id if scene.held else None
        if pre == "gripper_empty" and held is not None:
            raise fail(
                FailureCode.PreconditionFailed,
                f"{m.name} needs an empty gripper; holding {held}",
                stage="precondition",
                field="gripper",
            )
        if pre == "holding" and held is None:
            raise fail(
                FailureCode.PreconditionFailed,
                f"{m.name} needs an object in the gripper",
                stage="precondition",
                field="gripper",
            )
        if pre == FIT_PRECONDITION:
            check_fits(held, args.get("target"), scene)
        if pre == "holding_container":
            if held is None or not scene.objects[held].spec.is_container:
                what = f"holding {held}, not a container" if held else "holding nothing"
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{m.name} needs a container in the gripper ({what})",
                    stage="precondition",
                    field="gripper",
                )
        if pre == "above_target" and self.robot is not None and q is not None and held is not None:
            target = scene.objects[args["target"]]
            src = scene.objects[held].spec
            pose = self.robot.tcp_pose(q) * scene.held.tcp_to_object
            lip_xy = pose.translation[:2]
            d = float(np.linalg.norm(lip_xy - target.pose.translation[:2]))
            reach = target.spec.footprint_radius + 2 * src.footprint_radius + 0.02
            if d > reach or pose.translation[2] < target.top_z:
                raise fail(
                    FailureCode.PreconditionFailed,
                    f"{m.name} needs the source held over {target.spec.id}; call move_to_pour first",
                    stage="precondition",
                    field="/target",
                    distance_m=round(d, 3),
                )


def _bounds(p: ParameterSpec):  # noqa: ANN202 - a small private helper yielding (bound, check, word)
    if p.minimum is not None:
        yield p.minimum, lambda v, b: v >= b, "at least"
    if p.maximum is not None:
        yield p.maximum, lambda v, b: v <= b, "at most"
    if p.exclusive_minimum is not None:
        yield p.exclusive_minimum, lambda v, b: v > b, "greater than"
    if p.exclusive_maximum is not None:
        yield p.exclusive_maximum, lambda v, b: v < b, "less than"


def check_size(args: Any) -> None:
    """Refuse a call too large or too deeply nested for any manifest, before anything walks it further."""
    nodes = 0
    stack: list[tuple[Any, int]] = [(args, 1)]
    while stack:
        value, depth = stack.pop()
        nodes += 1
        if nodes > MAX_ARGUMENT_NODES or depth > MAX_ARGUMENT_DEPTH:
            what = f"more than {MAX_ARGUMENT_NODES} values" if nodes > MAX_ARGUMENT_NODES else "nested too deeply"
            raise fail(
                FailureCode.SchemaInvalid,
                f"arguments are {what} (no tool takes more than {MAX_ARGUMENT_NODES} values, "
                f"{MAX_ARGUMENT_DEPTH} levels deep)",
                stage="schema",
                field="/arguments",
            )
        if isinstance(value, dict):
            stack.extend((v, depth + 1) for v in value.values())
        elif isinstance(value, list | tuple):
            stack.extend((v, depth + 1) for v in value)


def shown(value: Any, limit: int = 80) -> str:
    """A caller's value quoted in a message, at most `limit` characters of it."""
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        return _number(value)
    text = repr(value) if len(str(value)) <= 10 * limit else repr(str(value)[: 10 * limit])
    return text if len(text) <= limit else text[: limit - 4] + "...'"


def _number(v: float | int) -> str:
    """A number for a message; an integer too large to print whole is described by its size."""
    if isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > 64:
        return f"{'-' if v < 0 else ''}(an integer of about {int(v.bit_length() * 0.30103) + 1} digits)"
    return f"{v:g}" if isinstance(v, float) else str(v)
