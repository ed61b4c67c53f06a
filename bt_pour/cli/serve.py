"""`bt-pour serve`: the MCP server over stdio or streamable HTTP."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import anyio

from bt_pour.backends.kinematic import KinematicBackend
from bt_pour.cli import physics
from bt_pour.protocol.audit import AuditLog
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.protocol.server import build_server, http_app, is_loopback, serve_stdio
from bt_pour.scene.description import SceneError
from bt_pour.scene.planning_scene import PlanningScene, builtin_scene_path
from bt_pour.semantic.tool import install as install_resolver


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("serve", help="serve the skills as MCP tools (stdio or streamable HTTP)")
    p.add_argument("--transport", choices=["stdio", "http"], default="stdio")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8765)
    p.add_argument("--scene", default=str(builtin_scene_path("default")))
    p.add_argument("--backend", choices=["kinematic", "mujoco"], default="kinematic")
    p.add_argument(
        "--realtime",
        type=float,
        default=0.0,
        metavar="SPEED",
        help="pace the backend at SPEED x real time (0: as fast as possible)",
    )
    physics.add_backend_arguments(p, outcome=False)
    p.add_argument("--token", help="bearer token required on every HTTP request (mandatory off loopback)")
    p.add_argument("--read-only", action="store_true", help="list and accept only read-only tools")
    p.add_argument("--preflight", action="store_true", help="run every motion on the kinematic backend first")
    p.add_argument("--confirm", action="store_true", help="ask the user (MCP elicitation) before any motion")
    p.add_argument("--audit-log", help="JSON Lines audit log (default runs/audit-<time>.jsonl)")
    p.add_argument("--skills", action="append", help="extra skill manifest folder (repeatable)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Start serving; refuse to bind off loopback without a token."""
    if args.transport == "http" and not is_loopback(args.host) and not args.token:
        print(
            f"refusing to serve on {args.host} without --token: off loopback every request must carry a bearer token",
            file=sys.stderr,
        )
        return 2
    try:
        scene = PlanningScene.load(args.scene)
    except SceneError as exc:
        print(f"bad scene: {exc}", file=sys.stderr)
        return 2
    log_path = Path(args.audit_log or f"runs/audit-{time.strftime('%Y%m%d-%H%M%S')}.jsonl")
    dirs = None
    if args.skills:
        from bt_pour.protocol.manifest import default_skill_dirs

        dirs = default_skill_dirs() + [Path(d) for d in args.skills]
    backend = physics.backend_from_args(args, realtime=args.realtime)
    if isinstance(backend, dict):
        print(f"{backend['field']}: {backend['message']}", file=sys.stderr)
        return 2
    runtime = ToolRuntime(
        scene,
        backend or KinematicBackend(speed=args.realtime),
        audit=AuditLog(log_path),
        preflight=args.preflight,
        skill_dirs=dirs,
    )
    install_resolver(runtime)  # the semantic layer's resolve_instruction tool
    server = build_server(
        runtime,
        read_only=args.read_only,
        confirm=args.confirm,
        session_name=f"{args.transport}{'-ro' if args.read_only else ''}",
    )
    print(f"bt-pour serve: {args.transport}, scene {scene.description.name}, audit log {log_path}", file=sys.stderr)
    if args.transport == "stdio":
        anyio.run(serve_stdio, server)
        return 0
    import uvicorn

    app = http_app(server, args.host, args.token)
    print(f"listening on http://{args.host}:{args.port}/mcp", file=sys.stderr, flush=True)
    uvicorn.Server(uvicorn.Config(app, host=args.host, port=args.port, log_level="warning")).run()
    return 0
