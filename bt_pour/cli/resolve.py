"""`bt-pour resolve "<instruction>" --scene S --json`: the resolver's decision only; moves nothing."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Any

from bt_pour.cli.output import print_json
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.offline import OfflineResolver


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("resolve", help="print what an instruction means in a scene (task, question or refusal)")
    p.add_argument("instruction")
    p.add_argument("--scene", required=True)
    p.add_argument(
        "--resolver",
        choices=["offline", "claude"],
        default="offline",
        help="claude needs ANTHROPIC_API_KEY (ANTHROPIC_BASE_URL is honoured)",
    )
    p.add_argument("--model", default=None, help="Claude model id (default: Claude Sonnet 4)")
    p.add_argument("--viewpoint", choices=["robot", "user"], default="robot")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run)


def make_resolver(args: argparse.Namespace, record: Callable[[dict], None] | None = None) -> Any:
    """The resolver asked for: offline (default) or Claude through the anthropic SDK."""
    if getattr(args, "resolver", "offline") == "claude":
        import os

        from bt_pour.semantic.claude import DEFAULT_MODEL, ClaudeResolver, ResolverFailure

        if not os.environ.get("ANTHROPIC_API_KEY"):

            class _NoKey:
                def resolve(self, *a: Any) -> ResolverFailure:
                    return ResolverFailure("PreconditionFailed", "--resolver claude needs ANTHROPIC_API_KEY")

            return _NoKey()
        return ClaudeResolver(model=args.model or DEFAULT_MODEL, record=record)
    return OfflineResolver(viewpoint=args.viewpoint)


def run(args: argparse.Namespace) -> int:
    """Resolve and print; exit 0 for a task, 1 otherwise."""
    decision = make_resolver(args).resolve(args.instruction, PlanningScene.load(args.scene))
    doc = decision.as_dict()
    if args.json:
        print_json(doc)
    else:
        print(doc)
    return 0 if doc["kind"] == "task" else 1
