"""How leaves reach the tools: in process through the tool runtime (default) or through an MCP session."""

from __future__ import annotations

import threading
from typing import Any, Protocol

from bt_pour.protocol.runtime import ToolRuntime


class ToolExecutor(Protocol):
    """Calls a tool by name and returns its structured result (never raises)."""

    def call(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
        """Run one tool call."""

    def stop(self) -> None:
        """Halt the arm at once."""

    def known_ids(self) -> set[str]:
        """Object ids in the current scene."""

    def held(self) -> str | None:
        """The id of the held object, if any."""


class InProcessExecutor:
    """Tool calls straight into a ToolRuntime (same validation, audit and verification as MCP)."""

    def __init__(self, runtime: ToolRuntime, session: str = "bt") -> None:
        self.runtime = runtime
        self.session = session
        self.calls: list[tuple[str, dict[str, Any], dict[str, Any]]] = []
        self._lock = threading.Lock()

    def call(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
        """Run one call through the runtime."""
        res = self.runtime.call(name, arguments, session=self.session)
        with self._lock:
            self.calls.append((name, arguments, res))
        return res

    def stop(self) -> None:
        """Stop through the runtime (always accepted)."""
        self.runtime.call("stop", {}, session=self.session)

    def known_ids(self) -> set[str]:
        """Ids in the runtime's scene."""
        return set(self.runtime.scene.objects)

    def held(self) -> str | None:
        """What the gripper holds."""
        return self.runtime.scene.held.object_id if self.runtime.scene.held else None
