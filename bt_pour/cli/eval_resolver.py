"""`bt-pour eval-resolver [--corpus DIR] [--resolver offline|claude] [--json]`: score a resolver on a corpus.

Prints per-category accuracy as a decision table (right / asked / refused / wrong-and-acts), how many times it
would have acted where it should not (false acts) and every failure with what it answered and what was
expected. Exit 0 when every case passed, 1 when some failed, 2 when the corpus cannot be read.
"""

from __future__ import annotations

import argparse
import os
from typing import Any

from bt_pour.cli.output import print_json
from bt_pour.semantic.resolvers import RESOLVERS


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register the subcommand."""
    p = sub.add_parser("eval-resolver", help="score a resolver on an instruction corpus (per-category accuracy)")
    p.add_argument("--corpus", default=None, help="corpus folder (default: the shipped agent/corpus)")
    p.add_argument("--resolver", choices=RESOLVERS, default="offline")
    p.add_argument("--model", default=None, help="the model (claude, openai: its name; local: the GGUF file)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Score and print."""
    from bt_pour.scene.description import SceneError
    from bt_pour.semantic.corpus import CorpusError, default_corpus, load_corpus, run_corpus

    folder = args.corpus or default_corpus()
    if args.resolver == "claude" and not os.environ.get("ANTHROPIC_API_KEY"):
        print_json(
            {
                "ok": False,
                "failure": {
                    "code": "PreconditionFailed",
                    "stage": "eval-resolver",
                    "message": "--resolver claude needs ANTHROPIC_API_KEY",
                },
            }
        )
        return 2
    try:
        cases = load_corpus(folder)
    except (CorpusError, OSError) as exc:
        print_json({"ok": False, "failure": {"code": "SchemaInvalid", "stage": "eval-resolver", "message": str(exc)}})
        return 2
    from bt_pour.semantic.resolvers import make_resolver

    resolvers: dict[str, Any] = {}  # one per viewpoint, made when first needed

    def resolve(case: Any, scene: Any) -> dict[str, Any]:
        if case.viewpoint not in resolvers:
            resolvers[case.viewpoint] = make_resolver(args.resolver, case.viewpoint, args.model)
        return resolvers[case.viewpoint].resolve(case.instruction, scene).as_dict()

    try:
        report = run_corpus(folder, resolve, cases)
    except SceneError as exc:
        print_json({"ok": False, "failure": {"code": "SchemaInvalid", "stage": "eval-resolver", "message": str(exc)}})
        return 2
    doc = {"corpus": str(folder), "resolver": args.resolver, **report.as_dict()}
    if args.json:
        print_json(doc)
    else:
        _print(doc)
    return 0 if doc["passed"] == doc["cases"] else 1


def _print(doc: dict[str, Any]) -> None:
    width = max(len(c) for c in doc["categories"])
    print(
        f"{doc['resolver']} resolver on {doc['corpus']}: {doc['passed']}/{doc['cases']} "
        f"({100 * doc['accuracy']:.1f} %), false acts {doc['false_acts']}"
    )
    print(f"  {'category':<{width}}  {'right':>10}  {'asked':>5}  {'refused':>7}  {'wrong-and-acts':>14}")
    for cat, v in doc["categories"].items():
        row = doc["decision_table"][cat]
        right = f"{v['passed']}/{v['total']}"
        print(
            f"  {cat:<{width}}  {right:>10}  {row['asked']:>5}  {row['refused']:>7}  {row['wrong_acts']:>14}"
            f"   {100 * v['passed'] / v['total']:5.1f} %"
        )
    for f in doc["failures"]:
        got = {k: v for k, v in f["got"].items() if k != "kind"}
        view = " (user's view)" if f["viewpoint"] == "user" else ""
        print(
            f"\nFAIL [{f['category']}] {f['scene']}{view}: {f['instruction']!r}\n  got {f['got'].get('kind')}: "
            f"{got}\n  {f['why']}"
        )
