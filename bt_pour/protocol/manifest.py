"""Skill manifests (skills/*.yaml): one per tool, the single source of truth for its contract."""

from __future__ import annotations

import inspect
import math
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from bt_pour.motion.pour_profiles import POUR_CEILING
from bt_pour.motion.templates import TEMPLATES
from bt_pour.resources import MissingData, data_dir
from bt_pour.yamlfile import YamlFileError, read_yaml

ParamType = Literal["object_id", "number", "integer", "boolean", "string", "array"]
ItemType = Literal["object_id", "number", "integer", "boolean", "string"]
OBJECT_ID_MAX_LENGTH = 64  # the scene's id pattern allows 1 + 63 characters
MAX_STRING_LENGTH = 10_000  # no manifest may allow more (the HTTP body limit is far above any bounded call)
MAX_ARRAY_ITEMS = 256
ToolKind = Literal["read_only", "actuating", "configuring", "stop"]
PRECONDITIONS = {"gripper_empty", "holding", "holding_container", "above_target", "fits_target"}
# Built-in handlers: the runtime's own, and resolve_instruction (installed by the semantic layer).
HANDLERS = {"get_scene", "find_objects", "setup_scene", "execute_plan", "stop", "resolve_instruction"}


class ReferenceSpec(BaseModel):
    """What a scene-reference parameter may point at."""

    model_config = ConfigDict(extra="forbid")
    classes: list[str] | None = None
    container: bool = False
    graspable: bool = False
    not_held: bool = False


class ParameterSpec(BaseModel):
    """One typed, bounded parameter."""

    model_config = ConfigDict(extra="forbid")
    type: ParamType
    description: str = ""
    unit: str | None = None
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: float | None = None
    exclusive_maximum: float | None = None
    default: Any = None
    enum: list[Any] | None = Field(default=None, max_length=MAX_ARRAY_ITEMS)
    optional: bool = False
    reference: ReferenceSpec | None = None
    max_length: int | None = Field(default=None, ge=1, le=MAX_STRING_LENGTH)  # strings: longest accepted
    items: ItemType | None = None  # arrays: the type of every item
    max_items: int | None = Field(default=None, ge=1, le=MAX_ARRAY_ITEMS)  # arrays: most items accepted

    @model_validator(mode="after")
    def _consistent(self) -> ParameterSpec:
        if self.reference is not None and self.type != "object_id":
            raise ValueError("only object_id parameters may carry a reference spec")
        bounds = (self.minimum, self.maximum, self.exclusive_minimum, self.exclusive_maximum)
        if any(b is not None for b in bounds) and self.type not in ("number", "integer"):
            raise ValueError("bounds apply to number and integer parameters only")
        # Every string and array is bounded: an unbounded one lets one call cost what it likes.
        strings = self.type == "string" or (self.type == "array" and self.items == "string")
        if strings and self.max_length is None and self.enum is None:
            raise ValueError("a string parameter (or an array of strings) needs max_length (or an enum)")
        if self.max_length is not None and not (strings or "object_id" in (self.type, self.items)):
            raise ValueError("max_length applies to string parameters (and arrays of strings) only")
        if self.type == "array" and (self.items is None or self.max_items is None):
            raise ValueError("an array parameter needs items (its item type) and max_items")
        if self.type != "array" and (self.items is not None or self.max_items is not None):
            raise ValueError("items and max_items apply to array parameters only")
        return self

    @property
    def upper_bound(self) -> float | None:
        """The highest value this parameter accepts, stated as `maximum` or `exclusive_maximum` (None: unbounded)."""
        return self.maximum if self.maximum is not None else self.exclusive_maximum

    @property
    def string_bound(self) -> int | None:
        """The longest string this parameter (or each of its items) accepts: stated, from the enum, or the id bound."""
        if self.type == "object_id" or self.items == "object_id":
            return min(self.max_length or OBJECT_ID_MAX_LENGTH, OBJECT_ID_MAX_LENGTH)
        if self.max_length is not None:
            return self.max_length
        if self.enum is not None and self.type == "string":
            return max((len(str(e)) for e in self.enum), default=1)
        return None

    @property
    def required(self) -> bool:
        """Whether a call must give it."""
        return not self.optional and self.default is None


class SkillManifest(BaseModel):
    """A tool: description, parameters, preconditions, whether it moves the robot, what it binds to."""

    model_config = ConfigDict(extra="forbid")
    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    description: str
    kind: ToolKind
    template: str | None = None
    handler: str | None = None
    parameters: dict[str, ParameterSpec] = Field(default_factory=dict)
    preconditions: list[str] = Field(default_factory=list)
    # Look before acting: with a camera bound, the skill takes a fresh look before it plans (the world may have
    # moved since the last look: a nudged cup, something set down in the way) and plans on what it sees.
    observe_first: bool = False
    source: str | None = None

    @model_validator(mode="before")
    @classmethod
    def _ceiling_named(cls, data: Any) -> Any:
        """`maximum: ceiling` on a pour quantity is the pour's own bound (POUR_CEILING), stated once, not copied."""
        params = data.get("parameters") if isinstance(data, dict) else None
        if not isinstance(params, dict):
            return data
        named = {}
        for name, spec in params.items():
            if isinstance(spec, dict) and spec.get("maximum") == "ceiling":
                if name not in POUR_CEILING:
                    raise ValueError(
                        f"parameters.{name}.maximum: 'ceiling' is the pour's bound, which only "
                        f"{', '.join(POUR_CEILING)} have"
                    )
                spec = {**spec, "maximum": POUR_CEILING[name]}
            named[name] = spec
        return {**data, "parameters": named}

    @model_validator(mode="after")
    def _binding(self) -> SkillManifest:
        if (self.template is None) == (self.handler is None):
            raise ValueError("give exactly one of template (a stage template) or handler (a built-in)")
        unknown = set(self.preconditions) - PRECONDITIONS
        if unknown:
            raise ValueError(f"unknown preconditions {sorted(unknown)}; known: {sorted(PRECONDITIONS)}")
        if self.handler is not None and self.handler not in HANDLERS:
            raise ValueError(f"handler: unknown built-in {self.handler!r} (known: {', '.join(sorted(HANDLERS))})")
        if self.template is not None:
            self._matches_template()
        if self.template == "pour":
            _check_pour_bounds(self)
        return self

    def _matches_template(self) -> None:
        """The template exists and takes exactly the manifest's parameters (checked at load, not at call time)."""
        fn = TEMPLATES.get(self.template)
        if fn is None:
            raise ValueError(f"template: no stage template {self.template!r} (known: {', '.join(sorted(TEMPLATES))})")
        sig = list(inspect.signature(fn).parameters.values())[2:]  # after (scene, settings)
        takes = {p.name for p in sig}
        needs = {p.name for p in sig if p.default is inspect.Parameter.empty}
        extra = sorted(set(self.parameters) - takes)
        if extra:
            raise ValueError(
                f"parameters.{extra[0]}: template {self.template!r} takes no such argument "
                f"(it takes: {', '.join(sorted(takes)) or 'none'})"
            )
        missing = sorted(needs - set(self.parameters))
        if missing:
            raise ValueError(f"parameters: template {self.template!r} needs {', '.join(missing)}")

    @property
    def read_only(self) -> bool:
        """Whether the tool only reads."""
        return self.kind == "read_only"

    @property
    def actuating(self) -> bool:
        """Whether the tool moves the robot."""
        return self.kind == "actuating"


class ManifestError(ValueError):
    """A manifest that cannot be used: names the file and the problem."""


def default_skill_dirs() -> list[Path]:
    """The shipped skills/ folder."""
    return [data_dir("skills")]


def load_manifests(dirs: list[Path] | None = None) -> dict[str, SkillManifest]:
    """Every manifest in the folders (later folders may add skills, not redefine them)."""
    out: dict[str, SkillManifest] = {}
    try:
        folders = dirs or default_skill_dirs()
    except MissingData as exc:
        raise ManifestError(str(exc)) from None
    for d in folders:
        if not Path(d).is_dir():
            raise ManifestError(f"{d}: {'is not a folder' if Path(d).exists() else 'skills folder not found'}")
        for path in sorted(Path(d).glob("*.yaml")):
            try:
                data = read_yaml(path, "skill manifest")
                if not isinstance(data, dict):
                    raise ManifestError(f"{path}: a manifest is a mapping with name, description, kind, ...")
                m = SkillManifest.model_validate({**data, "source": str(path)})
            except ValidationError as exc:
                e = exc.errors()[0]
                loc = ".".join(str(x) for x in e["loc"])
                raise ManifestError(
                    f"{path}: {loc + ': ' if loc else ''}{e['msg'].removeprefix('Value error, ')}"
                ) from None
            except YamlFileError as exc:
                raise ManifestError(str(exc)) from None
            if m.name in out:
                raise ManifestError(f"{path}: skill {m.name!r} is already defined in {out[m.name].source}")
            out[m.name] = m
    if not out:
        raise ManifestError(f"{', '.join(str(d) for d in folders)}: no skill manifests (*.yaml) found")
    return out


# POUR_CEILING (bt_pour.motion.pour_profiles): the verifier's pour bounds, whatever a manifest says.
# The pour template's parameters whose bound the verifier enforces on the motion itself.
_POUR_BOUNDS = {"tilt_deg": ("pour_tilt_max", math.radians), "duration_s": ("pour_hold_max", float),
                "max_rate_deg_s": ("pour_rate_max", math.radians)}  # fmt: skip


def _check_pour_bounds(m: SkillManifest) -> None:
    """A manifest bound to the pour template may expose its bounded quantities only within the ceiling."""
    for param in _POUR_BOUNDS:
        spec = m.parameters.get(param)
        if spec is None:
            continue  # not exposed: its calls use the material's value, within the ceiling
        bound, ceiling = spec.upper_bound, POUR_CEILING[param]
        if bound is None or bound > ceiling:
            got = "no maximum" if bound is None else f"maximum {bound:g}"
            raise ValueError(
                f"parameters.{param}: {got}; the pour's bound is {ceiling:g} (the robot's and the materials'), "
                "and a manifest may only narrow it"
            )


def pour_limits(registry: dict[str, SkillManifest]) -> dict[str, Any]:
    """The verifier's pour bounds: the ceiling, narrowed to the loosest maximum the pour manifests allow.

    Every pour manifest's bounds are within the ceiling (refused at load otherwise); a quantity a manifest
    does not expose takes the ceiling for it (its calls use the material's value, which is within it).
    """
    out = {key: convert(POUR_CEILING[param]) for param, (key, convert) in _POUR_BOUNDS.items()}
    pours = [m for m in registry.values() if m.template == "pour"]
    for param, (key, convert) in _POUR_BOUNDS.items():
        bounds = []
        for m in pours:
            spec = m.parameters.get(param)
            bound = spec.upper_bound if spec is not None else None
            bounds.append(POUR_CEILING[param] if bound is None else min(bound, POUR_CEILING[param]))
        if bounds:
            out[key] = convert(max(bounds))
    return out
