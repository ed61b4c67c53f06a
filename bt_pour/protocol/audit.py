"""Append-only JSON Lines audit log: one record per invocation, on disk before the call returns."""

from __future__ import annotations

import json
import os
import threading
import time
from pathlib import Path
from typing import Any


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
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)

    def append(self, record: dict[str, Any]) -> None:
        """Write one record (a single write() of one line, then fsync)."""
        line = (json.dumps({"time": time.strftime("%Y-%m-%dT%H:%M:%S%z"), **record}, default=str) + "\n").encode()
        with self._lock:
            os.write(self._fd, line)
            os.fsync(self._fd)

    def close(self) -> None:
        """Close the file."""
        with self._lock:
            if self._fd >= 0:
                os.close(self._fd)
                self._fd = -1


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
