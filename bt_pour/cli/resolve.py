"""`bt-pour resolve "<instruction>" --scene S --json`: the resolver's decision only; moves nothing."""

from __future__ import annotations

import argparse

from bt_pour.cli.output import print_json
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.offline import OfflineResolver


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("resolve", help="print what an instruction means in a scene (task, question or refusal)")
    p.add_argument("instruction")
    p.add_argument("--scene", required=True)
    p.add_argument("--resolver", choices=["offline"], default="offline")
    p.add_argument("--viewpoint", choices=["robot", "user"], default="robot")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Resolve and print; exit 0 for a task, 1 otherwise."""
    decision = OfflineResolver(viewpoint=args.viewpoint).resolve(args.instruction, PlanningScene.load(args.scene))
    doc = decision.as_dict()
    if args.json:
        print_json(doc)
    else:
        print(doc)
    return 0 if doc["kind"] == "task" else 1
