"""Append-only JSON Lines audit log: one record per invocation, on disk before the call returns.

A motion also leaves an `intent` record, written and fsynced before the arm moves (the runtime
refuses to move if it cannot write it), so a process killed mid-motion still says what was moving.
Every record names the connection it came from (`connection`, from the caller's context) and
stores bounded arguments: a 1 MB string costs the log a few hundred bytes.
"""

from __future__ import annotations

import contextvars
import json
import math
import os
import stat
import threading
import time
from pathlib import Path
from typing import Any

from bt_pour.failures import FailureCode, fail
from bt_pour.outputs import OutputPathError, check_output_path

# The connection a call came from (an MCP connection id, set by the server per request; "local" in process).
connection_id: contextvars.ContextVar[str] = contextvars.ContextVar("bt_pour_connection", default="local")
MAX_TEXT = 200  # characters of a string argument the log keeps
MAX_ITEMS = 32  # items of a list / keys of a mapping the log keeps
MAX_DEPTH = 4


def audit_dir() -> Path:
    """The per-user folder runs write their audit logs to: $BT_POUR_AUDIT_DIR, else $XDG_STATE_HOME/bt_pour/audit
    (default ~/.local/state/bt_pour/audit)."""
    explicit = os.environ.get("BT_POUR_AUDIT_DIR")
    if explicit:
        return Path(explicit)
    state = os.environ.get("XDG_STATE_HOME") or str(Path.home() / ".local" / "state")
    return Path(state) / "bt_pour" / "audit"


def default_audit_path(kind: str = "run") -> Path:
    """A new log file name in the per-user folder, unique per process: `<kind>-<time>-<pid>.jsonl`."""
    return audit_dir() / f"{kind}-{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.jsonl"


class AuditLog:
    """Each record is written, flushed and fsynced under a lock; a killed process leaves whole lines."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._lock = threading.Lock()
        self._fd = -1
        try:
            check_output_path(self.path, "audit log")  # not a directory, not under /proc, /sys or /dev
        except OutputPathError as exc:
            raise fail(FailureCode.ExecutionFailed, f"{exc}; nothing ran", stage="audit", field="audit_log") from None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        except OSError as exc:
            raise fail(
                FailureCode.ExecutionFailed,
                f"cannot open the audit log {self.path}: {exc.strerror or exc}; nothing ran",
                stage="audit",
                field="audit_log",
            ) from None
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            os.close(fd)
            raise fail(
                FailureCode.ExecutionFailed,
                f"the audit log {self.path} is not a regular file; nothing ran",
                stage="audit",
                field="audit_log",
            )
        self._fd = fd

    def append(self, record: dict[str, Any]) -> None:
        """Write one record (a single write() of one line, then fsync); OSError if it did not reach the disk."""
        doc = {"time": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "connection": connection_id.get(), **record}
        line = (json.dumps(doc, default=str) + "\n").encode()
        with self._lock:
            if self._fd < 0:
                raise OSError(f"the audit log {self.path} is closed")
            written = os.write(self._fd, line)
            if written != len(line):
                raise OSError(f"short write to the audit log {self.path} ({written} of {len(line)} bytes)")
            os.fsync(self._fd)

    def close(self) -> None:
        """Close the file."""
        with self._lock:
            if self._fd >= 0:
                os.close(self._fd)
                self._fd = -1


def bounded(value: Any, depth: int = 0) -> Any:
    """A caller's value as the log keeps it: strings, lists and mappings cut to a stated size, always JSON."""
    if isinstance(value, str):
        return value if len(value) <= MAX_TEXT else f"{value[:MAX_TEXT]}...({len(value)} characters)"
    if isinstance(value, bool) or value is None:
        return value
    if isinstance(value, int):
        return value if value.bit_length() <= 64 else f"(an integer of {value.bit_length()} bits)"
    if isinstance(value, float):
        return value if math.isfinite(value) else str(value)
    if depth >= MAX_DEPTH:
        return f"({type(value).__name__}, nested deeper than {MAX_DEPTH})"
    if isinstance(value, dict):
        items = list(value.items())
        out = {bounded(str(k)): bounded(v, depth + 1) for k, v in items[:MAX_ITEMS]}
        if len(items) > MAX_ITEMS:
            out["..."] = f"{len(items) - MAX_ITEMS} more keys"
        return out
    if isinstance(value, list | tuple):
        out_list = [bounded(v, depth + 1) for v in list(value)[:MAX_ITEMS]]
        if len(value) > MAX_ITEMS:
            out_list.append(f"...{len(value) - MAX_ITEMS} more items")
        return out_list
    return bounded(repr(value))


def read_log(path: str | Path) -> list[dict[str, Any]]:
    """Every complete record of a log (a torn last line, if any, is skipped)."""
    out = []
    for line in Path(path).read_text().splitlines():
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return out
