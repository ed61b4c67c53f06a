"""Entry point of the `bt-pour` command."""

from __future__ import annotations

import argparse
import json
import sys

from bt_pour.cli import audit, calibrate, perceive, plan, report, resolve, run, serve


def build_parser() -> argparse.ArgumentParser:
    """All subcommands."""
    parser = argparse.ArgumentParser(prog="bt-pour", description="Safe, language-guided pouring with a UF850.")
    sub = parser.add_subparsers(dest="command", required=True)
    plan.add_parser(sub)
    serve.add_parser(sub)
    audit.add_parser(sub)
    run.add_parser(sub)
    run.add_trees_parser(sub)
    resolve.add_parser(sub)
    report.add_parser(sub)
    perceive.add_parser(sub)
    calibrate.add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Parse and dispatch; unexpected errors become a structured message, never a traceback."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence for the command line
        err = {
            "ok": False,
            "failure": {"code": "ExecutionFailed", "stage": "bt-pour", "message": f"internal error: {exc}"},
        }
        print(json.dumps(err), file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
