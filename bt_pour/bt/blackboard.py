"""The typed task state of DESIGN.md on the py_trees blackboard; bad writes are rejected at write time."""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Any

import py_trees
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from bt_pour.failures import FailureCode, fail
from bt_pour.scene.description import ObjectId

NAMESPACE = "/task"


class TaskState(BaseModel):
    """What the semantic layer may write: which objects, whether to pour, bounded skill parameters."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)
    source: ObjectId | None = None
    target: ObjectId | None = None
    pour: bool = True
    sources: list[ObjectId] = Field(default_factory=list)
    tilt_deg: Annotated[float, Field(ge=0, le=135)] | None = None
    duration_s: Annotated[float, Field(gt=0, le=10)] | None = None


SLOT_TYPES: dict[str, str] = {
    "source": "object_id",
    "target": "object_id",
    "pour": "boolean",
    "sources": "list",
    "tilt_deg": "number",
    "duration_s": "number",
}
ID_SLOTS = {"source", "target"}


def slot_key(slot: str) -> str:
    """Blackboard key of a slot name like `task.target`."""
    return NAMESPACE + "/" + slot.removeprefix("task.")


class TaskBlackboard:
    """Writes task slots to the blackboard after checking their type and that ids exist in the scene."""

    def __init__(self, known_ids: Callable[[], set[str]]) -> None:
        self.known_ids = known_ids
        self.client = py_trees.blackboard.Client(name="task state")
        for slot in SLOT_TYPES:
            self.client.register_key(slot_key(slot), access=py_trees.common.Access.WRITE)
        self.client.register_key(NAMESPACE + "/last_failure", access=py_trees.common.Access.WRITE)

    def write(self, slot: str, value: Any) -> None:
        """Set one slot; raise FailureError (SchemaInvalid / UnknownObject) and change nothing if it is bad."""
        name = slot.removeprefix("task.")
        if name not in SLOT_TYPES:
            raise fail(FailureCode.SchemaInvalid, f"no task slot {slot!r} (slots: {', '.join(SLOT_TYPES)})", field=slot)
        try:
            checked = TaskState.model_validate({name: value})
        except ValidationError as exc:
            raise fail(FailureCode.SchemaInvalid, f"{slot}: {exc.errors()[0]['msg']}", field=slot) from None
        ids = [value] if name in ID_SLOTS and value is not None else (value if name == "sources" else [])
        known = self.known_ids()
        for oid in ids:
            if oid not in known:
                raise fail(FailureCode.UnknownObject, f"{slot}: no object {oid!r} in the scene", field=slot)
        self.client.set(slot_key(name), getattr(checked, name))

    def write_state(self, state: TaskState) -> None:
        """Write every slot of a task state."""
        for name in SLOT_TYPES:
            value = getattr(state, name)
            if value is not None:
                self.write(name, value)

    def read(self) -> TaskState:
        """The task state as it stands on the blackboard."""
        data = {}
        storage = py_trees.blackboard.Blackboard.storage
        for name in SLOT_TYPES:
            key = slot_key(name)
            if key in storage:
                data[name] = storage[key]
        return TaskState.model_validate(data)

    @staticmethod
    def clear() -> None:
        """Remove the task state (a fresh run)."""
        for name in [*SLOT_TYPES, "last_failure"]:
            py_trees.blackboard.Blackboard.unset(slot_key(name))
