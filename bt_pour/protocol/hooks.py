"""What the tool runtime asks of the layers above it, as one typed object: the person behind a call (confirm, ask),
the camera (a fresh look, a scene from an image), a listener told each phase, and built-in handlers.

The protocol layer imports none of these providers (perception, the semantic layer, the Engine); whoever wires a
runtime gives them at construction (`ToolRuntime(hooks=...)`) or binds them once it has them (`ToolRuntime.bind`).
A call's own confirm and ask (one MCP client's person) apply to that call only, over the runtime-wide ones, held per
thread (`RuntimeHooks.for_call`).
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from bt_pour.failures import Failure
    from bt_pour.scene.description import SceneDescription

# Asked before a verified motion runs: (tool, its summary) -> whether the person agrees.
Confirm = Callable[[str, dict[str, Any]], bool]
# Asked when an instruction is ambiguous: (question, candidates) -> the answer, or None if none came.
AskUser = Callable[[str, list[str]], str | None]
# A fresh look at the world: the scene the camera sees now (named like the live scene) and a report of the look,
# or the Failure of that look.
Observe = Callable[[], "tuple[SceneDescription, dict[str, Any]] | Failure"]
# `setup_scene {source: camera}`: (scene name, detector) -> an object with `.description` (the perceived
# SceneDescription) and `.as_dict()`, or a Failure.
Perceive = Callable[[str, str], Any]
# A built-in read-only tool a higher layer implements (e.g. resolve_instruction): (runtime, arguments, ask_user).
Handler = Callable[..., dict[str, Any]]


@dataclass
class RuntimeHooks:
    """The providers a runtime calls out to; each None (or empty) until a higher layer gives it."""

    confirm: Confirm | None = None
    ask_user: AskUser | None = None
    observe: Observe | None = None  # a retry's (and an observe_first skill's) fresh look
    perception: Perceive | None = None  # the camera for `setup_scene {source: camera}`
    phase: Callable[[str], None] | None = None  # told as each phase of an actuating call begins
    handlers: dict[str, Handler] = field(default_factory=dict)
    _call: threading.local = field(default_factory=threading.local, repr=False, compare=False)

    @contextmanager
    def for_call(self, confirm: Confirm | None, ask_user: AskUser | None) -> Iterator[None]:
        """Within this block (on this thread), the given confirm and ask_user reach the person behind the call;
        an outer call's are kept where none is given, and restored at the end."""
        outer = getattr(self._call, "value", (None, None))
        self._call.value = (confirm or outer[0], ask_user or outer[1])
        try:
            yield
        finally:
            self._call.value = outer

    def person(self) -> tuple[Confirm | None, AskUser | None]:
        """This call's confirm and ask_user, else the runtime-wide ones."""
        confirm, ask = getattr(self._call, "value", (None, None))
        return confirm or self.confirm, ask or self.ask_user
