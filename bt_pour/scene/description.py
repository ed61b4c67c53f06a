"""Scene files (scenes/*.yaml) as pydantic models, with errors that name the file and the field."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field, StringConstraints, ValidationError, model_validator

from bt_pour.materials import MATERIAL_KINDS
from bt_pour.robot.spec import default_spec
from bt_pour.scene.footprint import Footprint, overlap
from bt_pour.yamlfile import YamlFileError, read_yaml

OBJECT_ID_PATTERN = r"^[A-Za-z][A-Za-z0-9_\-]{0,63}$"
ObjectId = Annotated[str, StringConstraints(pattern=OBJECT_ID_PATTERN)]

ObjectClass = Literal["cup", "mug", "glass", "bowl", "bottle", "pitcher", "jug", "fruit", "box", "obstacle"]
CONTAINER_CLASSES: frozenset[str] = frozenset({"cup", "mug", "glass", "bowl", "bottle", "pitcher", "jug"})
MOVABLE_CLASSES: frozenset[str] = frozenset({"cup", "mug", "glass", "bottle", "pitcher", "jug", "fruit", "box"})
GRASP_APPROACH_ROOM = 0.010  # m the open fingers keep around an object to approach it
# The widest object (m) the gripper closes on with room to approach (85 mm open: 75 mm).
GRASP_MAX_WIDTH = round(default_spec().gripper.max_opening - GRASP_APPROACH_ROOM, 6)
MAX_OBJECTS = 64  # a stated bound: planning cost grows with the object count; more is refused at load
BELOW_TABLE_TOLERANCE = 1e-3  # m an object's base may sit below the table top (rounding in a file)
MAX_ABOVE_TABLE = 2.0  # m an object's base may sit above the table top (a shelf, a stack; the arm reaches 0.85 m)
WORKSPACE = 10.0  # m: every coordinate of a scene (table centre, camera, where it looks) within this of the base
Coordinate = Annotated[float, Field(ge=-WORKSPACE, le=WORKSPACE)]
Text = Annotated[str, StringConstraints(max_length=500)]
ShortText = Annotated[str, StringConstraints(max_length=64)]
Extent = Annotated[float, Field(gt=0, le=2)]  # m, one side of a box proxy

Material = Literal[
    "water", "juice", "milk", "coffee", "tea", "coffee_beans", "rice", "sugar", "lentils", "eggs", "candy", "none"
]
if set(get_args(Material)) != set(MATERIAL_KINDS):  # the schema's contents are the kinds' contents, checked here
    raise ImportError(f"scene Material {sorted(get_args(Material))} differs from materials.MATERIAL_KINDS")


class SceneError(ValueError):
    """A scene file that cannot be used: names the file, the field and what was expected.

    `out_of_range` says a value was well formed but beyond its bound (a number above its maximum, an object off
    the table or beside its top): a caller reports that as OutOfRange rather than as a malformed scene.
    """

    def __init__(self, file: str, field: str, expected: str, out_of_range: bool = False) -> None:
        self.file, self.field, self.expected, self.out_of_range = file, field, expected, out_of_range
        super().__init__(f"{file}: {field}: {expected}")


class OffTable(ValueError):
    """An object placed beyond the table: off its extent, below its top or too far above it."""


# pydantic's error types of a number beyond an upper bound (its own range checks of a field)
_ABOVE_BOUND = frozenset({"less_than", "less_than_equal"})


class Table(BaseModel):
    """The support surface; its top is at z = height in the robot base frame."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    height: Annotated[float, Field(ge=-1.0, le=1.0)] = 0.0
    size: tuple[Annotated[float, Field(gt=0, le=10)], Annotated[float, Field(gt=0, le=10)]] = (1.3, 1.6)
    center: tuple[Annotated[float, Field(ge=-10, le=10)], Annotated[float, Field(ge=-10, le=10)]] = (0.35, 0.0)
    thickness: Annotated[float, Field(gt=0, le=1)] = 0.04


class SceneObject(BaseModel):
    """One object on the table with its collision proxy (a vertical cylinder or a box)."""

    model_config = ConfigDict(extra="forbid", populate_by_name=True, allow_inf_nan=False)
    id: ObjectId
    object_class: ObjectClass = Field(alias="class")
    position: tuple[float, float] | tuple[float, float, float]
    yaw: Annotated[float, Field(ge=-10.0, le=10.0)] = 0.0  # rad
    radius: Annotated[float, Field(gt=0, le=0.5)] | None = None
    height: Annotated[float, Field(gt=0, le=1.0)] | None = None
    size: tuple[Extent, Extent, Extent] | None = None
    material: Material | None = None
    fill: Annotated[float, Field(ge=0, le=1)] = 0.0
    color: ShortText | None = None
    # What a detector (or a person) calls it, in open vocabulary ("apple", "measuring cup"), beside the
    # closed proxy class; the resolver matches words against it.
    label: Annotated[str, StringConstraints(min_length=1, max_length=40, pattern=r"^[A-Za-z][A-Za-z \-']*$")] | None = (
        None
    )
    description: Text | None = None
    # How far the true radius (a box: half-width) may be from the proxy's, as the source states it: a scene file
    # states sizes exactly (0), perception states its bound. A grasp is judged against the width within it.
    size_uncertainty: Annotated[float, Field(ge=0, le=0.05)] = 0.0

    @model_validator(mode="after")
    def _one_proxy(self) -> SceneObject:
        cyl = self.radius is not None or self.height is not None
        if cyl and self.size is not None:
            raise ValueError("give either radius+height (cylinder) or size (box), not both")
        if cyl and (self.radius is None or self.height is None):
            raise ValueError("a cylinder needs both radius and height")
        if not cyl and self.size is None:
            raise ValueError("give radius+height (cylinder) or size [x, y, z] (box)")
        if self.material not in (None, "none") and self.object_class not in CONTAINER_CLASSES | {"box"}:
            raise ValueError(f"material {self.material!r} needs a container, not a {self.object_class}")
        return self

    def base_z(self, table_height: float) -> float:
        """Height of the object's base: its own z if the file gives one, else the table top."""
        return float(self.position[2]) if len(self.position) == 3 else table_height

    def footprint(self, table_height: float) -> Footprint:
        """The proxy as an upright footprint (for the overlap check of a scene file)."""
        x, y = self.position[0], self.position[1]
        z = self.base_z(table_height)
        if self.is_cylinder:
            return Footprint(x, y, z, self.yaw, self.proxy_height, radius=float(self.radius))  # type: ignore[arg-type]
        sx, sy, _ = self.size  # type: ignore[misc]
        return Footprint(x, y, z, self.yaw, self.proxy_height, half=(sx / 2, sy / 2))

    @property
    def is_cylinder(self) -> bool:
        """Whether the proxy is a vertical cylinder."""
        return self.radius is not None

    @property
    def proxy_height(self) -> float:
        """Height of the proxy (m)."""
        return float(self.height if self.is_cylinder else self.size[2])  # type: ignore[index]

    @property
    def footprint_radius(self) -> float:
        """Radius of a circle enclosing the footprint (m)."""
        if self.is_cylinder:
            return float(self.radius)  # type: ignore[arg-type]
        return math.hypot(self.size[0], self.size[1]) / 2  # type: ignore[index]

    @property
    def grasp_width(self) -> float:
        """Width the fingers close to on a side grasp (m)."""
        if self.is_cylinder:
            return 2 * float(self.radius)  # type: ignore[arg-type]
        return float(min(self.size[0], self.size[1]))  # type: ignore[index]

    @property
    def is_container(self) -> bool:
        """Whether it has an opening something can be poured or placed into."""
        return self.object_class in CONTAINER_CLASSES

    @property
    def is_graspable(self) -> bool:
        """Whether the gripper can pick it: a movable class narrow enough for the fingers."""
        return self.object_class in MOVABLE_CLASSES and self.grasp_width <= GRASP_MAX_WIDTH

    @property
    def is_empty(self) -> bool:
        """Whether it holds nothing."""
        return self.fill <= 0.0 or self.material in (None, "none")


class CameraMount(BaseModel):
    """Where the eye-to-hand RGB-D camera stands in the base frame: its optical centre and the point it looks at.

    This is the simulated world's true mount; perception never reads it (it estimates the mount by
    calibration). `file` names a camera file (intrinsics, depth noise) instead of the packaged D435i one.
    """

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    # Default: a tripod just beyond the table's far end, 1 m above its top, looking down ~56 deg at the
    # workspace: every footprint, bottle rim and tall-box top the trial worlds use stays >= 35 px inside the image.
    position: tuple[Coordinate, Coordinate, Coordinate] = (1.05, 0.0, 1.00)
    look_at: tuple[Coordinate, Coordinate, Coordinate] = (0.40, 0.0, 0.10)
    roll_deg: Annotated[float, Field(ge=-180, le=180)] = 0.0
    file: str | None = None

    @model_validator(mode="after")
    def _looks_somewhere(self) -> CameraMount:
        if math.dist(self.position, self.look_at) < 0.05:
            raise ValueError("look_at must be at least 5 cm from position")
        return self


class SceneDescription(BaseModel):
    """A whole scene file."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: ShortText
    description: Text = ""
    table: Table = Table()
    objects: list[SceneObject] = Field(default_factory=list, max_length=MAX_OBJECTS)
    camera: CameraMount | None = None  # optional; perception uses CameraMount() when absent

    @model_validator(mode="after")
    def _consistent(self) -> SceneDescription:
        seen: set[str] = set()
        for i, o in enumerate(self.objects):
            if o.id in seen:
                raise ValueError(f"objects[{i}].id: duplicate id {o.id!r}")
            seen.add(o.id)
            tx, ty = self.table.center
            sx, sy = self.table.size
            x, y = o.position[0], o.position[1]
            if not (abs(x - tx) <= sx / 2 and abs(y - ty) <= sy / 2):
                raise OffTable(f"objects[{i}].position: {o.id!r} at ({x}, {y}) is off the table")
            if len(o.position) == 3 and o.position[2] < self.table.height - BELOW_TABLE_TOLERANCE:
                raise OffTable(
                    f"objects[{i}].position: {o.id!r} at z = {o.position[2]} is below the table top "
                    f"(z = {self.table.height})"
                )
            if len(o.position) == 3 and o.position[2] > self.table.height + MAX_ABOVE_TABLE:
                raise OffTable(
                    f"objects[{i}].position: {o.id!r} at z = {o.position[2]:.6g} is more than {MAX_ABOVE_TABLE:g} m "
                    f"above the table top (z = {self.table.height})"
                )
        prints = [o.footprint(self.table.height) for o in self.objects]
        for i, a in enumerate(prints):
            for j in range(i):
                if overlap(a, prints[j]):
                    raise ValueError(
                        f"objects[{i}].position: {self.objects[i].id!r} overlaps {self.objects[j].id!r}; "
                        "objects may touch but not interpenetrate"
                    )
        return self


def _loc(loc: tuple) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        elif part in ("function-after", "tuple[float, float]", "tuple[float, float, float]") or "[" in str(part):
            continue
        else:
            out += ("." if out else "") + str(part)
    return out or "<root>"


def parse_scene(data: object, file: str = "<scene>") -> SceneDescription:
    """Validate scene data; raise SceneError naming the file, field and expectation."""
    objects = data.get("objects") if isinstance(data, dict) else None
    if isinstance(objects, list) and len(objects) > MAX_OBJECTS:  # refused before validating thousands
        raise SceneError(file, "objects", f"at most {MAX_OBJECTS} objects (this scene has {len(objects)})")
    try:
        return SceneDescription.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        msg = err["msg"].removeprefix("Value error, ")
        field = _loc(tuple(err["loc"]))
        if field == "<root>" and ": " in msg and msg.split(": ", 1)[0].startswith("objects"):
            field, msg = msg.split(": ", 1)
        beyond = err["type"] in _ABOVE_BOUND or isinstance((err.get("ctx") or {}).get("error"), OffTable)
        raise SceneError(file, field, msg, out_of_range=beyond) from None


def load_scene_file(path: str | Path) -> SceneDescription:
    """Read and validate a scene YAML file."""
    path = Path(path)
    try:
        data = read_yaml(path, "scene")
    except YamlFileError as exc:
        raise SceneError(str(path), f"line {exc.line}" if exc.line else "<file>", exc.reason) from None
    if not isinstance(data, dict):
        raise SceneError(str(path), "<root>", "a mapping with name, table and objects")
    data.setdefault("name", path.stem)  # a user's own scene may leave the name out
    return parse_scene(data, str(path))
