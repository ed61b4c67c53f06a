"""How leaves reach the tools: in process through the tool runtime (default) or through an MCP session."""

from __future__ import annotations

import threading
from collections.abc import Iterable
from contextlib import ExitStack
from dataclasses import dataclass
from typing import Any, Protocol

from bt_pour.cancel import CancelToken
from bt_pour.failures import Failure, FailureCode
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


Call = tuple[str, dict[str, Any], dict[str, Any]]  # one entry of an executor's call log: name, arguments, result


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
            entries.append(
                {"tool": name, "arguments": args, "ok": res.get("ok"),
                 **({"failure": res["failure"]["code"]} if not res.get("ok") else {})}
            )  # fmt: skip
            plan_t += res.get("planning_time_s", 0.0) or 0.0
            exec_t += res.get("execution_time_s", 0.0) or 0.0
        return cls(entries, plan_t, exec_t)


def refused_after_stop(name: str) -> dict[str, Any]:
    """The result of a call asked for after its run was stopped: it never reaches the tools."""
    return {
        "ok": False,
        "tool": name,
        "failure": Failure(
            code=FailureCode.Cancelled,
            stage="executor",
            message=f"{name} not started: the run was stopped; nothing more moves",
        ).document(),
    }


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

    def call(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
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
                res = self.runtime.call(name, arguments, session=self.session, cancel=token)
        with self._lock:
            self.calls.append((name, arguments, res))
        return res

    def stop(self) -> None:
        """Refuse further calls and stop through the runtime (always accepted; it cancels the calls under way)."""
        with self._lock:
            self.stopped.set()
        self.runtime.call("stop", {}, session=self.session)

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

    def call(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
        """One tool call over MCP; the structured result (refused once the run was stopped)."""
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
            out = dict(
                res.structured_content
                or {
                    "ok": False,
                    "failure": Failure(
                        code=FailureCode.ExecutionFailed, stage="mcp", message="no structured result"
                    ).document(),
                }
            )
        except Exception as exc:  # noqa: BLE001 - a broken session is a structured failure, not a traceback
            out = {
                "ok": False,
                "failure": Failure(
                    code=FailureCode.ExecutionFailed, stage="mcp", message=f"MCP call failed ({type(exc).__name__})"
                ).document(),
            }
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
