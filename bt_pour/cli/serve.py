"""`bt-pour serve`: the MCP server over stdio or streamable HTTP."""

from __future__ import annotations

import argparse
import gc
import os
import sys
from pathlib import Path

from bt_pour.cli import physics

TOKEN_ENV = "BT_POUR_TOKEN"


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("serve", help="serve the skills as MCP tools (stdio or streamable HTTP)")
    p.add_argument("--transport", choices=["stdio", "http"], default="stdio")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8765)
    p.add_argument("--scene", default="default", help="scene file, or a shipped scene's name (default: default)")
    p.add_argument("--backend", choices=["kinematic", "mujoco"], default="kinematic")
    p.add_argument(
        "--realtime",
        type=float,
        default=0.0,
        metavar="SPEED",
        help="pace the backend at SPEED x real time (0: as fast as possible)",
    )
    physics.add_backend_arguments(p, outcome=False)
    p.add_argument(
        "--token",
        help=f"bearer token required on every HTTP request (mandatory off loopback); ${TOKEN_ENV} is read if not "
        "given (better: a command line is visible to every user of the machine)",
    )
    p.add_argument(
        "--allowed-host",
        action="append",
        default=[],
        metavar="HOST",
        help="another Host header name this server answers to (default: the bind address; DNS-rebinding check)",
    )
    p.add_argument(
        "--allowed-origin",
        action="append",
        default=[],
        metavar="ORIGIN",
        help="a browser Origin allowed to call (e.g. http://localhost:6274); others get 403",
    )
    p.add_argument(
        "--request-timeout",
        type=float,
        default=10.0,
        metavar="S",
        help="a request's headers and body must arrive within S seconds (default 10)",
    )
    p.add_argument(
        "--answer-timeout",
        type=float,
        default=120.0,
        metavar="S",
        help="the longest wait for a user's answer (a clarifying question, a --confirm); then Cancelled (default 120)",
    )
    p.add_argument(
        "--session-idle-timeout",
        type=float,
        default=600.0,
        metavar="S",
        help="an HTTP session with no request in flight for S seconds is closed (default 600)",
    )
    p.add_argument("--read-only", action="store_true", help="list and accept only read-only tools")
    p.add_argument("--preflight", action="store_true", help="run every motion on the kinematic backend first")
    p.add_argument("--confirm", action="store_true", help="ask the user (MCP elicitation) before any motion")
    p.add_argument("--audit-log", help="JSON Lines audit log (default: a new file in ~/.local/state/bt_pour/audit)")
    p.add_argument("--skills", action="append", help="extra skill manifest folder (repeatable)")
    p.add_argument(
        "--perception", action="store_true", help="bind the simulated camera: setup_scene {source: camera} perceives"
    )
    p.add_argument("--weights", help="YOLO weights for setup_scene {detector: yolo}")
    p.set_defaults(func=run, outputs=("audit_log",))


def run(args: argparse.Namespace) -> int:
    """Start serving through an Engine; refuse to bind off loopback without a token."""
    import math

    from bt_pour.protocol.server import is_loopback

    args.token = args.token or os.environ.get(TOKEN_ENV) or None
    if not 0 < args.port < 65536:
        print(f"--port {args.port}: must be in 1..65535", file=sys.stderr)
        return 2
    for flag, value, top in (
        ("--request-timeout", args.request_timeout, 600),
        ("--answer-timeout", args.answer_timeout, 3600),
        ("--session-idle-timeout", args.session_idle_timeout, 86400),
    ):
        if not (math.isfinite(value) and 0 < value <= top):
            print(f"{flag} {value:g}: must be in (0, {top}] seconds", file=sys.stderr)
            return 2
    if args.transport == "http" and not is_loopback(args.host) and not args.token:
        print(
            f"refusing to serve on {args.host} without --token: off loopback every request must carry a bearer token",
            file=sys.stderr,
        )
        return 2
    import anyio

    from bt_pour.engine import Engine
    from bt_pour.failures import FailureError
    from bt_pour.protocol.audit import default_audit_path
    from bt_pour.protocol.manifest import ManifestError, default_skill_dirs
    from bt_pour.protocol.server import build_server, direct_stop, http_app, serve_http, serve_stdio
    from bt_pour.scene.description import SceneError

    dirs = default_skill_dirs() + [Path(d) for d in args.skills] if args.skills else None
    try:
        backend, options = physics.backend_options(args, realtime=args.realtime)
    except ValueError as exc:
        print(f"bad arguments: {exc}", file=sys.stderr)
        return 2
    try:
        engine = Engine(
            args.scene,
            backend=backend,
            backend_options=options,
            audit_log=args.audit_log or default_audit_path("serve"),
            preflight=args.preflight,
            skill_dirs=dirs,
            feasibility_check=False,
        )
    except SceneError as exc:
        print(f"bad scene: {exc}", file=sys.stderr)
        return 1
    except ManifestError as exc:
        print(f"bad skills: {exc}", file=sys.stderr)
        return 1
    except FailureError as exc:
        print(f"cannot serve: {exc.failure.message}", file=sys.stderr)
        return 1
    if args.perception:
        engine.offer_camera(weights=args.weights)
    session_name = f"{args.transport}{'-ro' if args.read_only else ''}"
    server = build_server(
        engine.runtime,
        read_only=args.read_only,
        confirm=args.confirm,
        session_name=session_name,
        answer_timeout_s=args.answer_timeout,
    )
    # Everything built so far lives as long as the server: keep it out of the garbage collector's
    # full passes, which otherwise stop the interpreter (stop included) ~0.1 s at a time.
    gc.collect()
    gc.freeze()
    name = engine.scene.description.name
    print(f"bt-pour serve: {args.transport}, scene {name}, audit log {engine.audit_path}", file=sys.stderr)
    if args.transport == "stdio":
        anyio.run(serve_stdio, server)
        return 0
    app = http_app(
        server,
        args.host,
        args.token,
        args.port,
        args.allowed_host,
        args.allowed_origin,
        stop=direct_stop(engine.runtime, session_name),
        session_idle_s=args.session_idle_timeout,
    )
    print(f"listening on http://{args.host}:{args.port}/mcp", file=sys.stderr, flush=True)
    serve_http(app, args.host, args.port, args.request_timeout)
    return 0
