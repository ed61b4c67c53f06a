"""Entry point of the `bt-pour` command: subcommands register cheaply; each imports what it needs when it runs."""

from __future__ import annotations

import argparse
import atexit
import json
import logging
import os
import sys
import traceback
from importlib import import_module

log = logging.getLogger("bt_pour")
# Each subcommand: the module (and function) that registers its arguments, and its one-line help. Only the
# module of the subcommand being run is imported, so `bt-pour --help` and light commands start fast.
COMMANDS: dict[str, tuple[str, str, str]] = {
    "run": ("bt_pour.cli.run", "add_parser", "resolve an instruction and run its behaviour tree"),
    "plan": ("bt_pour.cli.plan", "add_parser", "plan and verify the canonical task (its tree's steps) without moving"),
    "resolve": ("bt_pour.cli.resolve", "add_parser", "print what an instruction means in a scene"),
    "serve": ("bt_pour.cli.serve", "add_parser", "serve the skills as MCP tools (stdio or streamable HTTP)"),
    "trees": ("bt_pour.cli.run", "add_trees_parser", "validate or show behaviour-tree and state-machine files"),
    "audit": ("bt_pour.cli.audit", "add_parser", "read or replay an audit log"),
    "report": ("bt_pour.cli.report", "add_parser", "write a plan report (stage table, timings, clearance, joints)"),
    "perceive": ("bt_pour.cli.perceive", "add_parser", "detect and lift the scene's objects from the RGB-D camera"),
    "calibrate": ("bt_pour.cli.calibrate", "add_parser", "camera-to-base extrinsics from ChArUco board views"),
    "eval-resolver": ("bt_pour.cli.eval_resolver", "add_parser", "score a resolver on an instruction corpus"),
    "eval": ("bt_pour.cli.eval", "add_parser", "run randomised trials per task and condition; the success tables"),
}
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


class HelpFormatter(argparse.HelpFormatter):
    """argparse's help, with each option's default shown where it says something (not None, False or [])."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        if (
            "default" in text
            or default is None
            or default is False
            or default is argparse.SUPPRESS
            or default == []
            or not action.option_strings
        ):
            return text
        return f"{text} (default: %(default)s)"


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("bt_pour")
    except PackageNotFoundError:  # a checkout on the path, not installed
        from bt_pour import __version__

        return __version__


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser: every subcommand by name and help, with the full arguments of `command` only."""
    parser = argparse.ArgumentParser(prog="bt-pour", description="Safe, language-guided pouring with a UF850.")
    parser.add_argument("--version", action="version", version=f"bt-pour {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (module, fn, text) in COMMANDS.items():
        if name == command:
            getattr(import_module(module), fn)(sub)
        else:
            sub.add_parser(name, help=text)
    return parser


def _check_outputs(args: argparse.Namespace) -> str | None:
    """The first output path a command cannot write (checked before it does any work), as a message."""
    from bt_pour.outputs import OutputPathError, check_output_path, report_format

    for attr in getattr(args, "outputs", ()):
        value = getattr(args, attr, None)
        if value:
            try:
                check_output_path(value, "--" + attr.replace("_", "-"))
                if attr in getattr(args, "report_outputs", ()):
                    report_format(value)
            except OutputPathError as exc:
                return str(exc)
    return None


def main(argv: list[str] | None = None) -> int:
    """Parse and dispatch; unexpected errors become a structured message (traceback in the log), never a traceback."""
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        return _main(argv)
    except KeyboardInterrupt:  # also while the command's modules load: no traceback, the shell's code for SIGINT
        print("interrupted", file=sys.stderr)
        return 130


def _print_failure(args: argparse.Namespace | None, failure: dict, stream: object = None) -> None:
    """A failure as the command prints it: JSON with --json, else one readable `failed: ...` line."""
    out = stream or sys.stdout
    if args is not None and getattr(args, "json", False):
        print(json.dumps({"ok": False, "failure": failure}), file=out)  # type: ignore[arg-type]
        return
    where = failure.get("stage") or failure.get("field")
    text = f"failed: {failure['code']}" + (f" at {where}" if where else "") + f": {failure['message']}"
    print(text, file=out)  # type: ignore[arg-type]


def _main(argv: list[str]) -> int:
    command = next((a for a in argv if not a.startswith("-")), None)
    parser = build_parser(command)
    args = parser.parse_args(argv)
    bad = _check_outputs(args)
    if bad:
        _print_failure(args, {"code": "SchemaInvalid", "stage": "arguments", "message": bad})
        return 1
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (`| head`): stop quietly, as a Unix tool does
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # the interpreter's last flush must not raise again
        return 141  # 128 + SIGPIPE, the shell's code for a pipe closed under a writer
    except Exception as exc:  # noqa: BLE001 - the last line of defence for the command line
        extra = EXTRAS.get((exc.name or "").split(".")[0]) if isinstance(exc, ModuleNotFoundError) else None
        if extra is not None:
            msg = f"this needs bt_pour's optional part [{extra}] ({exc.name} is not installed): "
            failure = {
                "code": "PreconditionFailed",
                "stage": "bt-pour",
                "message": msg + f"pip install 'bt_pour[{extra}]'",
            }
            _print_failure(args, failure)
            return 1
        detail = traceback.format_exc()
        log.error("internal error in bt-pour %s: %s\n%s", args.command, exc, detail)
        path = _crash_log(detail)
        failure = {
            "code": "ExecutionFailed",
            "stage": "bt-pour",
            "message": f"internal error ({type(exc).__name__}: {exc}); traceback in {path}",
        }
        _print_failure(args, failure, sys.stderr)
        return 2


def _crash_log(detail: str) -> str:
    """Keep the traceback of an internal error where a maintainer can find it."""
    from bt_pour.outputs import audit_dir

    try:
        d = audit_dir()
        d.mkdir(parents=True, exist_ok=True)
        path = d / "internal-errors.log"
        with path.open("a", encoding="utf-8") as f:
            f.write(detail + "\n")
        return str(path)
    except OSError:
        return "(unwritable; printed above)" if not print(detail, file=sys.stderr) else ""


def entry() -> None:
    """The `bt-pour` program: main(), then an exit that keeps the bindings' shutdown noise off the terminal.

    OMPL's nanobind bindings report objects still alive when the interpreter is torn down (~28 lines of
    `nanobind: leaked ...` after `serve`, `run --via-mcp` and every MCP Inspector call). They are not leaks of
    ours and nothing can act on them then: once the command has finished and the exit handlers have run,
    the rest of the interpreter's teardown writes to /dev/null.
    """
    code = main()
    sys.stdout.flush()
    sys.stderr.flush()
    atexit._run_exitfuncs()  # the exit handlers (servers to stop, files to close) still report as usual
    sys.stderr.flush()
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 2)
    sys.exit(code)


if __name__ == "__main__":
    entry()
