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
- freeze others with a question: the turn belongs to the call (whichever thread asks), a question
  goes only to a client that declared elicitation, one per session, and its wait is bounded
  (`Cancelled` after the answer timeout, or at once on a stop for a pending confirmation);
- reach the server from a web page (DNS rebinding): every HTTP bind checks Host against the bind
  address and port and Origin against an allow-list, with or without a token;
- run another session's plan: tickets and audit records carry the connection's id;
- hold connections open or flood them to deny `stop`: a request must arrive whole within a
  deadline, idle and unauthenticated connections go first, per-client caps, and `stop` has a
  reserved path (admission.py);
- say one thing and run another: a JSON object that gives a key twice is refused.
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

from bt_pour import __version__
from bt_pour.cancel import CancelToken
from bt_pour.failures import FailureCode, FailureError, fail
from bt_pour.protocol.admission import (
    MAX_CALLS_PER_CLIENT,
    MAX_STREAMS,
    MAX_STREAMS_PER_CLIENT,
    STATE_KEY,
    Admission,
    Connection,
    StopHandler,
    guarded_protocol,
    stop_call,
)
from bt_pour.protocol.audit import client_id, connection_id
from bt_pour.protocol.contracts import input_schema, output_schema
from bt_pour.protocol.manifest import SkillManifest
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.protocol.stdio import INVALID_REQUEST, top_level_id
from bt_pour.protocol.wire import duplicate_key

SERVER_NAME = "bt_pour"
MAX_REQUEST_BODY = 256 * 1024  # bytes; the largest valid call is a few kB (every string is bounded)
READ_ONLY_WORKERS = 16  # threads of read-only calls (waiting for the compute gate or their user)
READ_ONLY_COMPUTING = 1  # of those, computing at once (see ComputeGate)
READ_ONLY_DUTY = 0.5  # and back to back at most half the time
MAX_PAUSE_S = 0.1  # the longest pause between two read-only calls
ACTUATING_WORKERS = 2  # one moves; a second gets Busy at once
STOP_WORKERS = 8  # stop has a limiter of its own: it never waits for a busy worker
REQUEST_TIMEOUT_S = 10.0  # a request's headers and body must arrive within this (slowloris)
ANSWER_TIMEOUT_S = 120.0  # the longest wait for a user's answer (a question or a --confirm); then Cancelled
MAX_OPEN_QUESTIONS = 8  # questions waiting for their user at once (one per session), of READ_ONLY_WORKERS
MAX_ANSWER = 500  # characters of a user's answer kept
SESSION_IDLE_S = 600.0  # an HTTP session with no request in flight this long is closed (memory stays bounded)
MAX_SESSIONS = 1024  # open HTTP sessions (a stop needs none: see admission.py)


class Turn:
    """One call's turn at the compute gate: held or given up (while its user is asked), whatever thread it is in."""

    def __init__(self) -> None:
        self.held = False
        self.started = 0.0


class ComputeGate:
    """Calls compute one at a time, and back to back at most `duty` of the time: the rest of the
    interpreter (one GIL) is the event loop's, which serves `stop`. A call waiting on its user
    (elicitation) gives its turn up, from whichever thread asks: a turn belongs to the call."""

    def __init__(self, n: int = 1, duty: float = 0.5) -> None:
        self._sem = threading.Semaphore(n)
        self._rest = (1.0 - duty) / duty  # seconds of pause per second computed
        self._free_at = 0.0  # when the next turn may start (after the last one's pause)

    def enter(self, cancel: CancelToken) -> Turn | None:
        """Wait for a turn (and the pause after the last one); None if the call was cancelled first."""
        turn = Turn()
        return turn if self._take(turn, cancel) else None

    def _take(self, turn: Turn, cancel: CancelToken) -> bool:
        while not self._sem.acquire(timeout=0.05):
            if cancel.cancelled:
                return False
        pause = self._free_at - time.perf_counter()
        if pause > 0:
            time.sleep(min(pause, MAX_PAUSE_S))
        turn.held, turn.started = True, time.perf_counter()
        return True

    def leave(self, turn: Turn | None) -> None:
        """Give the turn back; the next one starts after a pause in proportion to this one's length."""
        if turn is None or not turn.held:
            return
        now = time.perf_counter()
        self._free_at = now + self._rest * (now - turn.started)
        turn.held = False
        self._sem.release()

    @contextmanager
    def released(self, turn: Turn | None, cancel: CancelToken) -> Iterator[None]:
        """Give the call's turn up while it waits (if it holds one), and take one again after (unless cancelled)."""
        held = turn is not None and turn.held
        if held:
            self.leave(turn)
        try:
            yield
        finally:
            if held:
                self._take(turn, cancel)  # type: ignore[arg-type]


class OpenQuestions:
    """Questions waiting for their user: at most one per session and MAX_OPEN_QUESTIONS in all (each holds a
    read-only worker thread while it waits, and READ_ONLY_WORKERS - MAX_OPEN_QUESTIONS stay for everyone)."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self._lock = threading.Lock()
        self._sessions: set[str] = set()

    @contextmanager
    def ask(self, session: str) -> Iterator[bool]:
        """True (and the place held until the answer) if this session may ask now."""
        with self._lock:
            ok = session not in self._sessions and len(self._sessions) < self.limit
            if ok:
                self._sessions.add(session)
        try:
            yield ok
        finally:
            if ok:
                with self._lock:
                    self._sessions.discard(session)


def can_elicit(ctx: Any) -> bool:
    """Whether the client declared the elicitation capability (form mode) at initialisation."""
    try:
        wanted = types.ClientCapabilities(elicitation=types.ElicitationCapability())
        return bool(ctx.session.check_client_capability(wanted))
    except Exception:  # noqa: BLE001 - no session, or a transport that cannot tell: do not ask
        return False


async def elicit_bounded(ctx: Any, message: str, schema: dict[str, Any], cancel: CancelToken, timeout_s: float) -> Any:
    """Ask the client's user; the answer, or FailureError(Cancelled) if none came within `timeout_s` or the call
    was cancelled (a stop, the client's cancel) meanwhile: a question never holds anything unboundedly."""
    result: Any = None
    with anyio.move_on_after(timeout_s) as deadline:
        async with anyio.create_task_group() as tg:

            async def watch() -> None:
                while not cancel.cancelled:
                    await anyio.sleep(0.05)
                tg.cancel_scope.cancel()

            async def ask() -> None:
                nonlocal result
                result = await ctx.session.elicit_form(message, schema)
                tg.cancel_scope.cancel()

            tg.start_soon(watch)
            tg.start_soon(ask)
    if result is not None:
        return result
    if cancel.cancelled:
        why = f"{cancel.reason or 'stopped on request'} while waiting for the user's answer"
        raise fail(FailureCode.Cancelled, why)
    why = f"no answer from the user within {timeout_s:g} s" if deadline.cancelled_caught else "the question ended"
    raise fail(FailureCode.Cancelled, why)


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


def client_of(ctx: Any, process_id: str) -> str:
    """Whose audit budget a request spends: the peer address over HTTP (sessions are free to make), else the process."""
    request = getattr(ctx, "request", None)
    client = getattr(request, "client", None)
    if client is not None and getattr(client, "host", None):
        return peer_client(client.host)
    return process_id


def peer_client(host: str) -> str:
    """The audit-budget id of an HTTP peer's address (a call over the SDK's session and a direct stop alike)."""
    return f"http-peer-{host}"


def connection_of(ctx: Any, process_id: str) -> str:
    """The id of the connection a request came on: over HTTP from its transport session, else this process's.

    The MCP session id is a capability (whoever knows it speaks for the session), so only a hash of
    it is kept. An HTTP request without one (stateless mode) gets an id of its own.
    """
    request = getattr(ctx, "request", None)
    headers = getattr(request, "headers", None)
    if headers is not None:
        return http_connection(headers.get("mcp-session-id"))
    return process_id


def http_connection(session_id: str | None) -> str:
    """The connection id of an HTTP request with this MCP session id (a hash: the id is a capability), or one of
    its own for a request without one (stateless mode)."""
    if session_id:
        return "http-" + hashlib.sha256(session_id.encode("utf-8", "replace")).hexdigest()[:12]
    return "http-once-" + uuid.uuid4().hex[:8]


def tool_result(result: dict[str, Any]) -> types.CallToolResult:
    """A call's result document as MCP's CallToolResult: the document as structured content and as text."""
    return types.CallToolResult(
        content=[types.TextContent(type="text", text=json.dumps(result, default=str))],
        structuredContent=result,
        isError=not result["ok"],
    )


def build_server(
    runtime: ToolRuntime,
    read_only: bool = False,
    confirm: bool = False,
    session_name: str = "mcp",
    answer_timeout_s: float = ANSWER_TIMEOUT_S,
) -> Server:
    """An MCP server bound to one runtime."""
    process_id = f"{session_name}-{uuid.uuid4().hex[:8]}"
    limiters: dict[str, anyio.CapacityLimiter] = {}
    gate = ComputeGate(READ_ONLY_COMPUTING, READ_ONLY_DUTY)
    questions = OpenQuestions(MAX_OPEN_QUESTIONS)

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
        client_id.set(client_of(ctx, process_id))  # and spends the audit budget of the client's address
        session = f"{session_name}:{conn}"
        m = runtime.registry.get(name)
        kind = "stop" if m is not None and m.kind == "stop" else ("read_only" if m is None or m.read_only else "act")

        def progress(done: float, total: float | None, message: str) -> None:
            try:
                anyio.from_thread.run(ctx.session.report_progress, done, total, message, token=loop)
            except Exception:  # noqa: BLE001 - a client that went away must not break the motion
                pass

        # The call's own stop flag exists before its worker starts, so a cancellation that arrives
        # at any moment (even before the worker has begun) is seen by every later phase of the call.
        token = CancelToken()
        turn: list[Turn | None] = [None]  # this call's compute turn (the asking thread may be another one)

        def elicit(message: str, schema: dict[str, Any], stage: str) -> Any:
            """The user's answer, bounded; FailureError(Cancelled) naming the stage when the wait ends without one."""
            try:
                return anyio.from_thread.run(elicit_bounded, ctx, message, schema, token, answer_timeout_s, token=loop)
            except FailureError as exc:
                raise fail(FailureCode.Cancelled, f"{exc.failure.message}; nothing moved", stage=stage) from None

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
            if not can_elicit(ctx):
                raise fail(
                    FailureCode.Cancelled,
                    "this server confirms every motion (--confirm) and the client did not declare elicitation; "
                    "nothing moved",
                    stage="confirmation",
                )
            try:
                res = elicit(text, schema, "confirmation")
            except FailureError:
                raise
            except Exception:  # noqa: BLE001 - the client failed or went away: do not move
                return False
            return res.action == "accept" and bool((res.content or {}).get("approve"))

        def ask_user(question: str, candidates: list[str]) -> str | None:
            schema = {
                "type": "object",
                "properties": {"answer": {"type": "string", "title": question, "maxLength": MAX_ANSWER}},
                "required": ["answer"],
            }
            if not can_elicit(ctx):
                return None  # nobody to ask: the question comes back in the decision
            with questions.ask(session) as may:
                if not may:
                    return None  # this session already waits on one, or too many wait: the question comes back
                try:
                    with gate.released(turn[0], token):  # others' read-only calls go on while this one waits
                        res = elicit(question, schema, "clarification")
                except FailureError:
                    raise
                except Exception:  # noqa: BLE001 - no back-channel: the question stays open
                    return None
            if res.action != "accept":
                return None
            answer = str((res.content or {}).get("answer") or "")[:MAX_ANSWER]
            return answer or None

        def work() -> dict[str, Any]:
            gated = kind == "read_only"
            if gated:
                turn[0] = gate.enter(token)
                if turn[0] is None:
                    failure = token.failure("queued").failure.model_dump(mode="json")
                    return {"ok": False, "tool": name, "failure": failure}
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
                    gate.leave(turn[0])

        try:
            # Held from here, before the worker starts: a stop that arrives first still cancels this call.
            with runtime.receiving(token) if kind == "act" else nullcontext():
                result = await anyio.to_thread.run_sync(work, abandon_on_cancel=True, limiter=limiter(kind))
        except anyio.get_cancelled_exc_class():
            # The client cancelled: stop this call's planning, and the arm if this call moves it (other
            # clients' calls are theirs); the worker then returns Cancelled and writes its audit record.
            runtime.withdraw(token, "cancelled by the client")
            raise
        return tool_result(result)

    return Server(
        SERVER_NAME,
        version=__version__,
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
    stop: StopHandler | None = None,
    session_idle_s: float = SESSION_IDLE_S,
) -> Any:
    """The streamable-HTTP app behind a guard: Host/Origin checked on every bind, bodies bounded, a bearer token if
    set, a key given twice refused, the caps of admission.py per client, and `stop` served on a reserved path."""
    from mcp.server.transport_security import TransportSecurityMiddleware
    from starlette.requests import Request
    from starlette.responses import JSONResponse

    security = transport_security(host, port, hosts, origins)
    app = server.streamable_http_app(
        host=host,
        transport_security=security,
        max_request_body_size=MAX_REQUEST_BODY,
        session_idle_timeout=session_idle_s,
        max_sessions=MAX_SESSIONS,
    )
    checks = TransportSecurityMiddleware(security)
    expected = token.encode("utf-8") if token is not None else None

    async def refuse(scope: dict, send: Any, status: int, error: str, detail: str, close: bool = False) -> None:
        headers = {"WWW-Authenticate": 'Bearer realm="bt_pour"'} if status == 401 else {}
        if status == 503:
            headers["Retry-After"] = "1"
        if close:
            headers["Connection"] = "close"  # h11 closes the connection after this answer
        await JSONResponse({"error": error, "detail": detail}, status_code=status, headers=headers)(scope, _empty, send)

    async def guarded(scope: dict, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await app(scope, receive, send)
            return
        conn: Connection | None = (scope.get("state") or {}).get(STATE_KEY)
        if expected is not None:
            status, why = _check_bearer(scope.get("headers", []), expected)
            if status != 200:
                error = "bad request" if status == 400 else "unauthorized"
                await refuse(scope, send, status, error, why, close=True)  # unauthenticated: closed at once
                return
        if conn is not None:
            conn.authenticated = True
        method = scope.get("method")
        peer = conn.peer if conn is not None else "?"
        if method == "GET":
            # No event store: nothing to resume. The SDK answered a Last-Event-ID with no response at all (500).
            scope = {**scope, "headers": [(k, v) for k, v in scope.get("headers", []) if k.lower() != b"last-event-id"]}
            if conn is not None and (
                conn.reserved or conn.admission.streams(peer) >= MAX_STREAMS_PER_CLIENT
                or conn.admission.streams() >= MAX_STREAMS
            ):  # fmt: skip
                await refuse(scope, send, 503, "busy", "too many open streams; POST requests are served", close=True)
                return
        if method == "POST":
            body = await _read_body(receive, MAX_REQUEST_BODY)
            if body is None:
                await refuse(scope, send, 413, "too large", f"a request body is at most {MAX_REQUEST_BODY} bytes", True)
                return
            receive = _replay(body, receive)
            dup = duplicate_key(body)
            if dup is not None:
                err = rpc_error(INVALID_REQUEST, f"invalid request: duplicate key {dup[:60]!r}", body)
                await JSONResponse(err, status_code=400)(scope, _empty, send)
                return
            call = stop_call(body) if stop is not None else None
            if call is not None:
                bad = await checks.validate_request(Request(scope, receive), is_post=True)
                if bad is not None:
                    await bad(scope, _empty, send)
                    return
                result = await stop(call[1], scope)  # type: ignore[misc]
                await JSONResponse({"jsonrpc": "2.0", "id": call[0], "result": result})(scope, _empty, send)
                return
            if conn is not None and conn.reserved:
                await refuse(scope, send, 503, "busy", "the server is full; this connection may only stop", True)
                return
            if conn is not None and conn.admission.calls(peer) >= MAX_CALLS_PER_CLIENT:
                await refuse(scope, send, 503, "busy", f"at most {MAX_CALLS_PER_CLIENT} requests in progress")
                return
        if conn is None:
            await app(scope, receive, send)
            return
        conn.requests += 1
        conn.streaming = method == "GET"
        try:
            await app(scope, receive, send)
        finally:
            conn.requests -= 1
            conn.streaming = False

    return guarded


async def _empty() -> dict[str, Any]:
    return {"type": "http.request", "body": b"", "more_body": False}


async def _read_body(receive: Any, limit: int) -> bytes | None:
    """The whole request body, or None past `limit` bytes."""
    body = bytearray()
    while True:
        message = await receive()
        if message["type"] != "http.request":
            return bytes(body)
        body.extend(message.get("body", b""))
        if len(body) > limit:
            return None
        if not message.get("more_body", False):
            return bytes(body)


def _replay(body: bytes, receive: Any) -> Any:
    """A receive that gives the body already read, then what the client sends next (its disconnect)."""
    sent = False

    async def replay() -> dict[str, Any]:
        nonlocal sent
        if not sent:
            sent = True
            return {"type": "http.request", "body": body, "more_body": False}
        return await receive()

    return replay


def rpc_error(code: int, message: str, body: bytes) -> dict[str, Any]:
    """A JSON-RPC error answering a request body (with its id when it can be read)."""
    return {
        "jsonrpc": "2.0",
        "id": top_level_id(body.decode("utf-8", "replace")),
        "error": {"code": code, "message": message},
    }


def direct_stop(runtime: ToolRuntime, session_name: str = "http") -> StopHandler:
    """`stop` served by the guard itself: validated, run and audited by the runtime like any call, on a limiter of
    its own, with no SDK session in between (an emergency stop works from a lost or never-made session too)."""
    limiter: list[anyio.CapacityLimiter] = []

    async def handle(arguments: dict[str, Any], scope: dict) -> dict[str, Any]:
        from starlette.requests import Request

        request = Request(scope)  # the headers and the peer as the SDK's requests read them
        conn = http_connection(request.headers.get("mcp-session-id"))
        peer = request.client.host if request.client is not None else "?"

        def work() -> dict[str, Any]:
            connection_id.set(conn)
            client_id.set(peer_client(peer))
            return runtime.call("stop", arguments, session=f"{session_name}:{conn}")

        if not limiter:
            limiter.append(anyio.CapacityLimiter(STOP_WORKERS))
        result = await anyio.to_thread.run_sync(work, limiter=limiter[0])
        return tool_result(result).model_dump(by_alias=True, mode="json", exclude_none=True)

    return handle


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


def serve_http(
    app: Any, host: str, port: int, request_timeout_s: float = REQUEST_TIMEOUT_S, admission: Admission | None = None
) -> None:
    """Run the app under uvicorn with a request-read deadline and admission (no slowloris, no flood denies stop)."""
    import uvicorn

    config = uvicorn.Config(
        app,
        host=host,
        port=port,
        log_level="warning",
        http=guarded_protocol(request_timeout_s, admission or Admission()),
        limit_concurrency=None,  # admission decides (uvicorn's cap answered every request past it with 503)
    )
    uvicorn.Server(config).run()
