"""The MCP server (official `mcp` SDK, low-level API): tools from the manifests, calls into the runtime.

Tools are listed from skill manifests with their generated input/output schemas and annotations;
a call runs in a worker thread (planning is CPU-bound and must not block the event loop), reports
progress while planning and executing, and is cancelled (planner and backend stopped) when the
client cancels the request. A read-only server lists and accepts only read-only tools and `stop`.

What an outside client cannot do (see the README's security section):
- delay `stop`: it runs on its own thread limiter, never behind busy workers; every other call's
  input is bounded (manifest lengths, a small HTTP body limit), so no single call holds the
  interpreter long; and one read-only call computes at a time, back to back at most half the
  time (CPython's GIL shares the interpreter between threads: with computing threads the event
  loop, which serves `stop`, waits its turn behind each of them), while a call waiting for its
  user's answer gives its turn up;
- reach the server from a web page (DNS rebinding): every HTTP bind checks Host against the bind
  address and port and Origin against an allow-list, with or without a token;
- run another session's plan: tickets and audit records carry the connection's id;
- hold connections open: a request must arrive whole (headers and body) within a deadline, and
  the number of connections is capped.
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
import json
import socket
import threading
import time
import uuid
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from typing import Any

import anyio
import anyio.from_thread
import anyio.lowlevel
import anyio.to_thread
import mcp_types as types
from mcp.server.lowlevel import Server

from bt_pour.cancel import CancelToken
from bt_pour.protocol.audit import connection_id
from bt_pour.protocol.contracts import input_schema, output_schema
from bt_pour.protocol.manifest import SkillManifest
from bt_pour.protocol.runtime import ToolRuntime

SERVER_NAME = "bt_pour"
MAX_REQUEST_BODY = 256 * 1024  # bytes; the largest valid call is a few kB (every string is bounded)
READ_ONLY_WORKERS = 16  # threads of read-only calls (waiting for the compute gate or their user)
READ_ONLY_COMPUTING = 1  # of those, computing at once (see ComputeGate)
READ_ONLY_DUTY = 0.5  # and back to back at most half the time
MAX_PAUSE_S = 0.1  # the longest pause between two read-only calls
ACTUATING_WORKERS = 2  # one moves; a second gets Busy at once
STOP_WORKERS = 8  # stop has a limiter of its own: it never waits for a busy worker
REQUEST_TIMEOUT_S = 10.0  # a request's headers and body must arrive within this (slowloris)
MAX_CONNECTIONS = 256  # open HTTP connections; beyond, uvicorn answers 503


class ComputeGate:
    """Calls compute one at a time, and back to back at most `duty` of the time: the rest of the
    interpreter (one GIL) is the event loop's, which serves `stop`. A call waiting on its user
    (elicitation) gives its turn up."""

    def __init__(self, n: int = 1, duty: float = 0.5) -> None:
        self._sem = threading.Semaphore(n)
        self._holding = threading.local()
        self._rest = (1.0 - duty) / duty  # seconds of pause per second computed
        self._free_at = 0.0  # when the next turn may start (after the last one's pause)

    def enter(self, cancel: CancelToken) -> bool:
        """Wait for a turn (and the pause after the last one); False if the call was cancelled first."""
        while not self._sem.acquire(timeout=0.05):
            if cancel.cancelled:
                return False
        pause = self._free_at - time.perf_counter()
        if pause > 0:
            time.sleep(min(pause, MAX_PAUSE_S))
        self._holding.value = time.perf_counter()
        return True

    def leave(self) -> None:
        """Give the turn back; the next one starts after a pause in proportion to this one's length."""
        start = getattr(self._holding, "value", None)
        now = time.perf_counter()
        if start is not None:
            self._free_at = now + self._rest * (now - start)
        self._holding.value = None
        self._sem.release()

    @contextmanager
    def released(self) -> Iterator[None]:
        """Give the turn up while waiting (if this thread holds one), and take one again after."""
        held = getattr(self._holding, "value", None) is not None
        if held:
            self.leave()
        try:
            yield
        finally:
            if held:
                self._sem.acquire()
                self._holding.value = time.perf_counter()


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


def connection_of(ctx: Any, process_id: str) -> str:
    """The id of the connection a request came on: over HTTP from its transport session, else this process's.

    The MCP session id is a capability (whoever knows it speaks for the session), so only a hash of
    it is kept. An HTTP request without one (stateless mode) gets an id of its own.
    """
    request = getattr(ctx, "request", None)
    headers = getattr(request, "headers", None)
    if headers is not None:
        sid = headers.get("mcp-session-id")
        if sid:
            return "http-" + hashlib.sha256(sid.encode("utf-8", "replace")).hexdigest()[:12]
        return "http-once-" + uuid.uuid4().hex[:8]
    return process_id


def build_server(
    runtime: ToolRuntime, read_only: bool = False, confirm: bool = False, session_name: str = "mcp"
) -> Server:
    """An MCP server bound to one runtime."""
    process_id = f"{session_name}-{uuid.uuid4().hex[:8]}"
    limiters: dict[str, anyio.CapacityLimiter] = {}
    gate = ComputeGate(READ_ONLY_COMPUTING, READ_ONLY_DUTY)

    def limiter(kind: str) -> anyio.CapacityLimiter:
        # Made on first use, inside the event loop that serves.
        if kind not in limiters:
            total = {"stop": STOP_WORKERS, "read_only": READ_ONLY_WORKERS}.get(kind, ACTUATING_WORKERS)
            limiters[kind] = anyio.CapacityLimiter(total)
        return limiters[kind]

    async def list_tools(ctx: Any, params: Any) -> types.ListToolsResult:
        return types.ListToolsResult(tools=[tool_definition(m) for m in runtime.tools(read_only)])

    async def call_tool(ctx: Any, params: types.CallToolRequestParams) -> types.CallToolResult:
        name, arguments = params.name, params.arguments
        # The loop's token lets any thread of this call (a tree's leaf thread too) reach the client.
        loop = anyio.lowlevel.current_token()
        conn = connection_of(ctx, process_id)
        connection_id.set(conn)  # every audit record this call writes (in any thread) names the connection
        session = f"{session_name}:{conn}"
        m = runtime.registry.get(name)
        kind = "stop" if m is not None and m.kind == "stop" else ("read_only" if m is None or m.read_only else "act")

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
                with gate.released():
                    res = anyio.from_thread.run(ctx.session.elicit_form, question, schema, token=loop)
            except Exception:  # noqa: BLE001 - no back-channel: the question stays open
                return None
            if res.action != "accept":
                return None
            return str((res.content or {}).get("answer") or "") or None

        # The call's own stop flag exists before its worker starts, so a cancellation that arrives
        # at any moment (even before the worker has begun) is seen by every later phase of the call.
        token = CancelToken()

        def work() -> dict[str, Any]:
            gated = kind == "read_only"
            if gated and not gate.enter(token):
                return {"ok": False, "tool": name, "failure": token.failure("queued").failure.model_dump(mode="json")}
            try:
                return runtime.call(
                    name,
                    arguments,
                    session=session,
                    read_only=read_only,
                    progress=progress,
                    confirm=ask if confirm else None,
                    ask_user=ask_user,
                    cancel=token,
                )
            finally:
                if gated:
                    gate.leave()

        try:
            # Held from here, before the worker starts: a stop that arrives first still cancels this call.
            with runtime.receiving(token) if kind == "act" else nullcontext():
                result = await anyio.to_thread.run_sync(work, abandon_on_cancel=True, limiter=limiter(kind))
        except anyio.get_cancelled_exc_class():
            # The client cancelled: stop this call's planning, and the arm if this call moves it (other
            # clients' calls are theirs); the worker then returns Cancelled and writes its audit record.
            runtime.withdraw(token, "cancelled by the client")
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
    """Serve one client over stdin/stdout; every line gets an answer, even one the SDK cannot parse."""
    from bt_pour.protocol.stdio import serve_stdio as serve_checked

    await serve_checked(server, MAX_REQUEST_BODY)


def allowed_hosts(host: str, port: int, extra: list[str] | None = None) -> list[str]:
    """Host header values a request may carry: the bind address and port (and this machine's names for a wildcard)."""
    names = {host}
    if host in ("localhost", "127.0.0.1", "::1"):
        names |= {"localhost", "127.0.0.1", "::1"}
    if host in ("0.0.0.0", "::", ""):
        names |= {"localhost", "127.0.0.1", "::1", socket.gethostname()}
        try:
            names |= {str(ai[4][0]) for ai in socket.getaddrinfo(socket.gethostname(), None)}
        except OSError:
            pass
    out = []
    for n in sorted(names | set(extra or [])):
        if ":" in n and not n.startswith("["):
            n = f"[{n}]"  # an IPv6 literal in a Host header
        out.append(n if n.endswith(f":{port}") else f"{n}:{port}")
    return out


def transport_security(host: str, port: int, hosts: list[str] | None = None, origins: list[str] | None = None) -> Any:
    """DNS-rebinding protection for one bind: Host must name this server; Origin, if sent, must be allowed."""
    from mcp.server.transport_security import TransportSecuritySettings

    allowed = allowed_hosts(host, port, hosts)
    return TransportSecuritySettings(
        enable_dns_rebinding_protection=True,
        allowed_hosts=allowed,
        allowed_origins=[f"http://{h}" for h in allowed] + list(origins or []),
    )


def http_app(
    server: Server,
    host: str,
    token: str | None,
    port: int = 8765,
    hosts: list[str] | None = None,
    origins: list[str] | None = None,
) -> Any:
    """The streamable-HTTP app: Host/Origin checked on every bind, bodies bounded, a bearer token if set."""
    from starlette.responses import JSONResponse

    app = server.streamable_http_app(
        host=host,
        transport_security=transport_security(host, port, hosts, origins),
        max_request_body_size=MAX_REQUEST_BODY,
    )
    if token is None:
        return app
    expected = token.encode("utf-8")

    async def guarded(scope: dict, receive: Any, send: Any) -> None:
        if scope["type"] == "http":
            status, why = _check_bearer(scope.get("headers", []), expected)
            if status != 200:
                error = "bad request" if status == 400 else "unauthorized"
                headers = {"WWW-Authenticate": 'Bearer realm="bt_pour"'} if status == 401 else None
                await JSONResponse({"error": error, "detail": why}, status_code=status, headers=headers)(
                    scope, receive, send
                )
                return
        await app(scope, receive, send)

    return guarded


def _check_bearer(headers: list[tuple[bytes, bytes]], expected: bytes) -> tuple[int, str]:
    """200 if exactly one `Authorization: Bearer <token>` header carries the token (compared in constant time)."""
    values = [v for k, v in headers if k.lower() == b"authorization"]
    if len(values) != 1:
        return 401, "missing or wrong bearer token" if not values else "more than one Authorization header"
    try:
        value = values[0].decode("ascii")
    except UnicodeDecodeError:
        return 400, "the Authorization header is not ASCII"
    scheme, _, credentials = value.strip().partition(" ")
    if scheme.lower() != "bearer":  # auth schemes are case-insensitive (RFC 7235)
        return 401, "missing or wrong bearer token"
    if not hmac.compare_digest(credentials.strip().encode("ascii"), expected):
        return 401, "missing or wrong bearer token"
    return 200, ""


def serve_http(app: Any, host: str, port: int, request_timeout_s: float = REQUEST_TIMEOUT_S) -> None:
    """Run the app under uvicorn with a request-read deadline and a connection cap (no slowloris)."""
    import uvicorn

    config = uvicorn.Config(
        app,
        host=host,
        port=port,
        log_level="warning",
        http=timed_protocol(request_timeout_s),
        limit_concurrency=MAX_CONNECTIONS,
    )
    uvicorn.Server(config).run()


def timed_protocol(request_timeout_s: float) -> type:
    """uvicorn's h11 protocol with a deadline for reading each request (headers and body) from the client."""
    import h11
    from uvicorn.protocols.http.h11_impl import H11Protocol

    class TimedH11Protocol(H11Protocol):
        """A connection is closed if a request has not arrived whole `request_timeout_s` after it began waiting."""

        def connection_made(self, transport: Any) -> None:
            """Arm the deadline for the first request."""
            self._read_deadline: Any = None
            super().connection_made(transport)
            self._arm()

        def handle_events(self) -> None:
            """Parse what arrived; once the client has sent a whole request, its deadline is off."""
            super().handle_events()
            if self.conn.their_state in (h11.DONE, h11.MUST_CLOSE, h11.CLOSED, h11.ERROR):
                self._disarm()

        def on_response_complete(self) -> None:
            """Waiting for the next request on this connection: a new deadline."""
            self._arm()
            super().on_response_complete()

        def connection_lost(self, exc: Exception | None) -> None:
            """No deadline for a closed connection."""
            self._disarm()
            super().connection_lost(exc)

        def _arm(self) -> None:
            self._disarm()
            self._read_deadline = self.loop.call_later(request_timeout_s, self._too_slow)

        def _disarm(self) -> None:
            if getattr(self, "_read_deadline", None) is not None:
                self._read_deadline.cancel()
                self._read_deadline = None

        def _too_slow(self) -> None:
            self._read_deadline = None
            if not self.transport.is_closing():
                self.transport.close()

    return TimedH11Protocol
