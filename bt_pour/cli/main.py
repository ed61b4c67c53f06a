"""Entry point of the `bt-pour` command: subcommands register cheaply; each imports what it needs when it runs."""

from __future__ import annotations

import argparse
import json
import logging
import sys
import traceback

from bt_pour.cli import audit, calibrate, eval_resolver, perceive, plan, report, resolve, run, serve

log = logging.getLogger("bt_pour")
# Top-level modules of the optional parts, and the extra that installs each.
EXTRAS = {
    "anthropic": "claude",
    "meshcat": "viz",
    "matplotlib": "viz",
    "xarm": "xarm",
    "mujoco": "physics",
    "imageio": "physics",
    "cv2": "perception",
    "ultralytics": "yolo",
    "pyrealsense2": "realsense",
    "ray": "eval",
}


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
    eval_resolver.add_parser(sub)
    return parser


def _check_outputs(args: argparse.Namespace) -> str | None:
    """The first output path a command cannot write (checked before it does any work), as a message."""
    from bt_pour.outputs import OutputPathError, check_output_path

    for attr in getattr(args, "outputs", ()):
        value = getattr(args, attr, None)
        if value:
            try:
                check_output_path(value, "--" + attr.replace("_", "-"))
            except OutputPathError as exc:
                return str(exc)
    return None


def main(argv: list[str] | None = None) -> int:
    """Parse and dispatch; unexpected errors become a structured message (traceback in the log), never a traceback."""
    parser = build_parser()
    args = parser.parse_args(argv)
    bad = _check_outputs(args)
    if bad:
        print(json.dumps({"ok": False, "failure": {"code": "SchemaInvalid", "stage": "arguments", "message": bad}}))
        return 1
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the last line of defence for the command line
        extra = EXTRAS.get((exc.name or "").split(".")[0]) if isinstance(exc, ModuleNotFoundError) else None
        if extra is not None:
            msg = f"this needs bt_pour's optional part [{extra}] ({exc.name} is not installed): "
            failure = {
                "code": "PreconditionFailed",
                "stage": "bt-pour",
                "message": msg + f"pip install 'bt_pour[{extra}]'",
            }
            print(json.dumps({"ok": False, "failure": failure}))
            return 1
        detail = traceback.format_exc()
        log.error("internal error in bt-pour %s: %s\n%s", args.command, exc, detail)
        path = _crash_log(detail)
        err = {
            "ok": False,
            "failure": {
                "code": "ExecutionFailed",
                "stage": "bt-pour",
                "message": f"internal error ({type(exc).__name__}: {exc}); traceback in {path}",
            },
        }
        print(json.dumps(err), file=sys.stderr)
        return 2


def _crash_log(detail: str) -> str:
    """Keep the traceback of an internal error where a maintainer can find it."""
    from bt_pour.protocol.audit import audit_dir

    try:
        d = audit_dir()
        d.mkdir(parents=True, exist_ok=True)
        path = d / "internal-errors.log"
        with path.open("a", encoding="utf-8") as f:
            f.write(detail + "\n")
        return str(path)
    except OSError:
        return "(unwritable; printed above)" if not print(detail, file=sys.stderr) else ""


if __name__ == "__main__":
    sys.exit(main())
