"""How leaves reach the tools: in process through the tool runtime (default) or through an MCP session."""

from __future__ import annotations

import threading
from collections.abc import Iterable
from contextlib import ExitStack
from dataclasses import dataclass
from typing import Any, Protocol

from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode
from bt_pour.protocol.results import ToolResult
from bt_pour.protocol.runtime import ToolRuntime


class ToolExecutor(Protocol):
    """Calls a tool by name and returns its typed result (never raises)."""

    def call(self, name: str, arguments: dict[str, Any]) -> ToolResult:
        """Run one tool call."""

    def stop(self) -> None:
        """Halt the arm at once."""

    def known_ids(self) -> set[str]:
        """Object ids in the current scene."""

    def held(self) -> str | None:
        """The id of the held object, if any."""

    @property
    def calls(self) -> list[Call]:
        """Every call made through this executor, in order (what its run's CallLog is made of)."""


Call = tuple[str, dict[str, Any], ToolResult]  # one entry of an executor's call log: name, arguments, result


@dataclass(frozen=True)
class CallLog:
    """What a run called, in order, as every engine (tree, state machine, sequencer) reports it: each call's tool,
    arguments and whether it succeeded (the failure's code if not), and the planning and execution time summed."""

    tool_calls: list[dict[str, Any]]
    planning_time_s: float
    execution_time_s: float

    @classmethod
    def of(cls, calls: Iterable[Call]) -> CallLog:
        """The log of an executor's `calls` (an executor without one called nothing)."""
        entries, plan_t, exec_t = [], 0.0, 0.0
        for name, args, res in calls:
            entry: dict[str, Any] = {"tool": name, "arguments": args, "ok": res.ok}
            if res.failure is not None and not res.ok:
                entry["failure"] = res.failure.code.value
            entries.append(entry)
            plan_t += res.planning_time_s
            exec_t += res.execution_time_s
        return cls(entries, plan_t, exec_t)


def refused_after_stop(name: str) -> ToolResult:
    """The result of a call asked for after its run was stopped: it never reaches the tools."""
    return ToolResult.refused(
        name,
        Failure(
            code=FailureCode.Cancelled,
            stage="executor",
            message=f"{name} not started: the run was stopped; nothing more moves",
        ),
    )


class InProcessExecutor:
    """Tool calls straight into a ToolRuntime (same validation, audit and verification as MCP).

    After `stop()` the executor refuses every further call of its run, so a stop that lands
    between two leaves is not followed by the next motion. Each call's cancel token is held by the
    runtime (`ToolRuntime.receiving`) from before the call starts, taken under the lock `stop` takes,
    so a stop that lands as a leaf's call begins cancels that call too.
    """

    def __init__(self, runtime: ToolRuntime, session: str = "bt") -> None:
        self.runtime = runtime
        self.session = session
        self.calls: list[Call] = []
        self._lock = threading.Lock()
        self.stopped = threading.Event()

    def call(self, name: str, arguments: dict[str, Any]) -> ToolResult:
        """Run one call through the runtime (refused once the run was stopped)."""
        token = CancelToken()
        with ExitStack() as held:
            with self._lock:
                refused = self.stopped.is_set()
                if not refused:
                    held.enter_context(self.runtime.receiving(token))
            if refused:
                res = refused_after_stop(name)
            else:
                res = self.runtime.invoke(name, arguments, session=self.session, cancel=token)
        with self._lock:
            self.calls.append((name, arguments, res))
        return res

    def stop(self) -> None:
        """Refuse further calls and stop through the runtime (always accepted; it cancels the calls under way)."""
        with self._lock:
            self.stopped.set()
        self.runtime.invoke("stop", {}, session=self.session)

    def known_ids(self) -> set[str]:
        """Ids in the runtime's scene."""
        return set(self.runtime.scene.objects)

    def held(self) -> str | None:
        """What the gripper holds."""
        return self.runtime.scene.held.object_id if self.runtime.scene.held else None


class McpExecutor:
    """Tool calls through a real MCP client session to a `bt-pour serve --transport stdio` subprocess.

    The session lives on its own event loop thread (an anyio blocking portal), so leaves call it from
    their worker threads exactly as they call the in-process runtime.
    """

    def __init__(self, server_args: list[str], cwd: str | None = None, env: dict[str, str] | None = None) -> None:
        import sys

        import anyio.from_thread
        from mcp.client.session import ClientSession
        from mcp.client.stdio import StdioServerParameters, stdio_client

        self.calls: list[Call] = []
        self._stack: list[Any] = []
        portal_cm = anyio.from_thread.start_blocking_portal()
        self.portal = portal_cm.__enter__()
        self._stack.append(portal_cm)
        params = StdioServerParameters(
            command=sys.executable, args=["-m", "bt_pour.cli.main", "serve", *server_args], cwd=cwd, env=env
        )
        transport = self.portal.wrap_async_context_manager(stdio_client(params))
        read, write = transport.__enter__()
        self._stack.append(transport)
        session_cm = self.portal.wrap_async_context_manager(ClientSession(read, write))
        self.session = session_cm.__enter__()
        self._stack.append(session_cm)
        self.portal.call(self.session.initialize)
        self._lock = threading.Lock()
        self.stopped = threading.Event()

    def call(self, name: str, arguments: dict[str, Any]) -> ToolResult:
        """One tool call over MCP; its structured content read back as a ToolResult (refused once the run was
        stopped; a missing or malformed document, or a broken session, is a structured failure)."""
        # The check and the request's start are one step under the lock `stop` takes, so a call
        # either is refused or reaches the server ahead of the stop (which then cancels it there).
        with self._lock:
            refused = self.stopped.is_set()
            pending = None if refused else self.portal.start_task_soon(self.session.call_tool, name, arguments)
        if pending is None:
            out = refused_after_stop(name)
            with self._lock:
                self.calls.append((name, arguments, out))
            return out
        try:
            res = pending.result()
            if res.structured_content:
                out = ToolResult.from_wire(res.structured_content, name)
            else:
                out = ToolResult.refused(
                    name, Failure(code=FailureCode.ExecutionFailed, stage="mcp", message="no structured result")
                )
        except Exception as exc:  # noqa: BLE001 - a broken session is a structured failure, not a traceback
            out = ToolResult.refused(
                name,
                Failure(
                    code=FailureCode.ExecutionFailed, stage="mcp", message=f"MCP call failed ({type(exc).__name__})"
                ),
            )
        with self._lock:
            self.calls.append((name, arguments, out))
        return out

    def stop(self) -> None:
        """Stop over MCP (always accepted by the server) and refuse further calls."""
        with self._lock:
            self.stopped.set()
            pending = self.portal.start_task_soon(self.session.call_tool, "stop", {})
        pending.result()

    def _scene(self) -> dict[str, Any]:
        res = self.portal.call(self.session.call_tool, "get_scene", {})
        return (res.structured_content or {}).get("data", {})

    def known_ids(self) -> set[str]:
        """Ids from get_scene."""
        return {o["id"] for o in self._scene().get("objects", [])}

    def held(self) -> str | None:
        """The held object from get_scene."""
        return self._scene().get("held")

    def close(self) -> None:
        """End the session and the server."""
        while self._stack:
            self._stack.pop().__exit__(None, None, None)
