"""The MCP server (official `mcp` SDK, low-level API): tools from the manifests, calls into the runtime.

Tools are listed from skill manifests with their generated input/output schemas and annotations;
a call runs in a worker thread (planning is CPU-bound and must not block the event loop), reports
progress while planning and executing, and is cancelled (planner and backend stopped) when the
client cancels the request. A read-only server lists and accepts only read-only tools.
"""

from __future__ import annotations

import ipaddress
import json
from typing import Any

import anyio
import anyio.from_thread
import anyio.lowlevel
import anyio.to_thread
import mcp_types as types
from mcp.server.lowlevel import Server

from bt_pour.cancel import CancelToken
from bt_pour.protocol.contracts import input_schema, output_schema
from bt_pour.protocol.manifest import SkillManifest
from bt_pour.protocol.runtime import ToolRuntime

SERVER_NAME = "bt_pour"


def tool_definition(m: SkillManifest) -> types.Tool:
    """The MCP tool of a manifest."""
    return types.Tool(
        name=m.name,
        description=m.description,
        inputSchema=input_schema(m),
        outputSchema=output_schema(m),
        annotations=types.ToolAnnotations(
            title=m.name.replace("_", " "),
            readOnlyHint=m.read_only,
            destructiveHint=m.kind in ("actuating", "configuring"),
            idempotentHint=m.read_only or m.kind == "stop",
            openWorldHint=m.actuating,
        ),
    )


def build_server(
    runtime: ToolRuntime, read_only: bool = False, confirm: bool = False, session_name: str = "mcp"
) -> Server:
    """An MCP server bound to one runtime."""

    async def list_tools(ctx: Any, params: Any) -> types.ListToolsResult:
        return types.ListToolsResult(tools=[tool_definition(m) for m in runtime.tools(read_only)])

    async def call_tool(ctx: Any, params: types.CallToolRequestParams) -> types.CallToolResult:
        name, arguments = params.name, params.arguments
        # The loop's token lets any thread of this call (a tree's leaf thread too) reach the client.
        loop = anyio.lowlevel.current_token()
        session = f"{session_name}:{ctx.session_id}" if getattr(ctx, "session_id", None) else session_name

        def progress(done: float, total: float | None, message: str) -> None:
            try:
                anyio.from_thread.run(ctx.session.report_progress, done, total, message, token=loop)
            except Exception:  # noqa: BLE001 - a client that went away must not break the motion
                pass

        def ask(tool: str, summary: dict[str, Any]) -> bool:
            schema = {
                "type": "object",
                "properties": {"approve": {"type": "boolean", "title": "Execute this motion?"}},
                "required": ["approve"],
            }
            text = (
                f"{tool}: {summary.get('duration_s')} s of verified motion through "
                f"{', '.join(summary.get('stages', [])[-6:])}; min manipulability "
                f"{summary.get('verification', {}).get('min_manipulability')}. Execute?"
            )
            try:
                res = anyio.from_thread.run(ctx.session.elicit_form, text, schema, token=loop)
            except Exception:  # noqa: BLE001 - no back-channel or the client failed: do not move
                return False
            return res.action == "accept" and bool((res.content or {}).get("approve"))

        def ask_user(question: str, candidates: list[str]) -> str | None:
            schema = {
                "type": "object",
                "properties": {"answer": {"type": "string", "title": question}},
                "required": ["answer"],
            }
            try:
                res = anyio.from_thread.run(ctx.session.elicit_form, question, schema, token=loop)
            except Exception:  # noqa: BLE001 - no back-channel: the question stays open
                return None
            if res.action != "accept":
                return None
            return str((res.content or {}).get("answer") or "") or None

        # The call's own stop flag exists before its worker starts, so a cancellation that arrives
        # at any moment (even before the worker has begun) is seen by every later phase of the call.
        token = CancelToken()
        try:
            result = await anyio.to_thread.run_sync(
                lambda: runtime.call(
                    name,
                    arguments,
                    session=session,
                    read_only=read_only,
                    progress=progress,
                    confirm=ask if confirm else None,
                    ask_user=ask_user,
                    cancel=token,
                ),
                abandon_on_cancel=True,
            )
        except anyio.get_cancelled_exc_class():
            # The client cancelled: stop planning and the arm now; the worker then returns Cancelled
            # and writes its audit record.
            token.cancel("cancelled by the client")
            runtime.call("stop", {}, session=session)
            raise
        text = json.dumps(result, default=str)
        return types.CallToolResult(
            content=[types.TextContent(type="text", text=text)], structuredContent=result, isError=not result["ok"]
        )

    return Server(
        SERVER_NAME,
        version="0.1.0",
        instructions=(
            "Tools of a UF850 pouring robot. Arguments are object ids and bounded numbers only; every motion is "
            "planned, verified and executed by the server. Failures come back as structured data with a code."
        ),
        on_list_tools=list_tools,
        on_call_tool=call_tool,
    )


def is_loopback(host: str) -> bool:
    """Whether a bind address is on this machine only."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


async def serve_stdio(server: Server) -> None:
    """Serve one client over stdin/stdout."""
    from mcp.server.stdio import stdio_server

    async with stdio_server() as (read, write):
        await server.run(read, write, server.create_initialization_options())


def http_app(server: Server, host: str, token: str | None):  # noqa: ANN201 - a Starlette app
    """The streamable-HTTP app, with a bearer-token check on every request when a token is set."""
    from starlette.responses import JSONResponse

    app = server.streamable_http_app(host=host, transport_security=None if is_loopback(host) else _open_hosts())
    if token is None:
        return app

    async def guarded(scope: dict, receive: Any, send: Any) -> None:
        if scope["type"] == "http":
            headers = {k.decode().lower(): v.decode() for k, v in scope.get("headers", [])}
            if headers.get("authorization") != f"Bearer {token}":
                resp = JSONResponse(
                    {"error": "unauthorized", "detail": "missing or wrong bearer token"}, status_code=401
                )
                await resp(scope, receive, send)
                return
        await app(scope, receive, send)

    return guarded


def _open_hosts() -> Any:
    from mcp.server.transport_security import TransportSecuritySettings

    return TransportSecuritySettings(enable_dns_rebinding_protection=False)
