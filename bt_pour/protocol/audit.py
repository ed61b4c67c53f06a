"""Append-only JSON Lines audit log: one record per invocation, on disk before the call returns.

A motion also leaves an `intent` record, written, fsynced and read back before the arm moves (the
runtime refuses to move if it cannot), so a process killed mid-motion still says what was moving.
Every record names the connection it came from (`connection`, from the caller's context).

What one outside client can make the log cost is bounded, in bytes, before anything is written:
an argument's JSON (counted after escaping: one emoji is 12 bytes) keeps at most MAX_VALUE_BYTES,
else it is stored as its digest, length and a prefix; a record at most MAX_RECORD_BYTES; and each
client (its address) writes at most AUDIT_RATE_BYTES_S sustained (AUDIT_BURST_BYTES at once),
all outside clients together GLOBAL_RATE_BYTES_S: past that its calls are refused (`Busy`, stage
`audit`) and counted in one `refused` record a second. The file itself is an AppendOnlyLog: opened
by repairing a torn tail, each record written whole or not at all, 0600, never through a symlink.
"""

from __future__ import annotations

import contextvars
import errno
import hashlib
import json
import math
import os
import threading
import time
from collections import OrderedDict
from pathlib import Path
from typing import Any

from bt_pour.failures import FailureCode, fail
from bt_pour.outputs import AppendOnlyLog, OutputPathError, audit_dir, check_output_path

# The connection a call came from (an MCP connection id, set by the server per request; "local" in process).
connection_id: contextvars.ContextVar[str] = contextvars.ContextVar("bt_pour_connection", default="local")
# Whose audit budget a call spends: the client's address (over HTTP) or the server process (stdio); "local" in process.
client_id: contextvars.ContextVar[str] = contextvars.ContextVar("bt_pour_client", default="local")
MAX_TEXT = 200  # characters of a string argument the log keeps
MAX_ITEMS = 32  # items of a list / keys of a mapping the log keeps
MAX_DEPTH = 4
MAX_VALUE_BYTES = 2048  # JSON bytes (after escaping) one argument keeps; more: digest + prefix
MAX_ARGUMENT_BYTES = 8192  # and all arguments of a call
MAX_PREFIX = 120  # characters of an oversized value's JSON kept beside its digest
MAX_RECORD_BYTES = 64 * 1024  # one record; a larger field is kept as digest + prefix
CORE_FIELDS = ("time", "connection", "type", "session", "call_id", "tool", "result", "trajectory_sha256")
AUDIT_BURST_BYTES = 2 * 1024 * 1024  # what one client may write at once
AUDIT_RATE_BYTES_S = 128 * 1024  # and sustained (a pick's record is ~10 kB)
GLOBAL_BURST_BYTES = 32 * 1024 * 1024  # all outside clients together
GLOBAL_RATE_BYTES_S = 1024 * 1024
MAX_CLIENTS_TRACKED = 4096  # budgets kept (the oldest idle one is forgotten first)


def default_audit_path(kind: str = "run") -> Path:
    """A new log file name in the per-user folder, unique per process: `<kind>-<time>-<pid>.jsonl`."""
    return audit_dir() / f"{kind}-{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}.jsonl"


class _Bucket:
    """A byte budget that refills at a rate up to a burst (a token bucket)."""

    def __init__(self, burst: float, rate: float) -> None:
        self.burst, self.rate = burst, rate
        self.level, self.t = burst, time.monotonic()

    def _refill(self, now: float) -> None:
        self.level = min(self.burst, self.level + (now - self.t) * self.rate)
        self.t = now

    def spend(self, n: int) -> None:
        """Take n bytes (the level may go below zero: the next calls wait it out)."""
        self._refill(time.monotonic())
        self.level -= n

    def wait_s(self) -> float:
        """0 if there is budget left, else the seconds until there is."""
        self._refill(time.monotonic())
        return 0.0 if self.level > 0 else -self.level / self.rate + 1e-3


class AuditLog:
    """Each record is written whole, flushed and fsynced under a lock; a killed process leaves whole lines."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._lock = threading.Lock()
        self._file: AppendOnlyLog | None = None
        try:
            check_output_path(self.path, "audit log")  # not a directory, not under /proc, /sys or /dev
        except OutputPathError as exc:
            raise fail(FailureCode.ExecutionFailed, f"{exc}; nothing ran", stage="audit", field="audit_log") from None
        try:
            self._file = AppendOnlyLog(self.path)
        except OSError as exc:
            why = exc.strerror or str(exc)
            if exc.errno == errno.ELOOP:  # ELOOP: O_NOFOLLOW met a symlink put there meanwhile
                why = "is a symbolic link (refused)"
            raise fail(
                FailureCode.ExecutionFailed,
                f"cannot open the audit log {self.path}: {why}; nothing ran",
                stage="audit",
                field="audit_log",
            ) from None
        self._budgets: OrderedDict[str, _Bucket] = OrderedDict()
        self._global = _Bucket(GLOBAL_BURST_BYTES, GLOBAL_RATE_BYTES_S)
        self._refused: dict[str, dict[str, Any]] = {}  # per client: calls refused since its last `refused` record

    @property
    def _fd(self) -> int:
        # The file descriptor (tests replace it to simulate a full disk).
        return self._file._fd if self._file is not None else -1

    def append(self, record: dict[str, Any], verify: bool = False) -> int:
        """Write one record (one whole line, then fsync; `verify` reads it back); OSError if it did not reach the
        disk, and then nothing of it is in the file. Returns the bytes written."""
        doc = {"time": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "connection": connection_id.get(), **record}
        line = (bounded_record(doc) + "\n").encode()
        with self._lock:
            if self._file is None or self._file.closed:
                raise OSError(f"the audit log {self.path} is closed")
            self._file.append(line, verify=verify)
            self._spend(len(line))
        return len(line)

    # -- what one client may cost -------------------------------------------------------------------
    def _bucket(self, who: str) -> _Bucket:
        b = self._budgets.get(who)
        if b is None:
            b = self._budgets[who] = _Bucket(AUDIT_BURST_BYTES, AUDIT_RATE_BYTES_S)
            while len(self._budgets) > MAX_CLIENTS_TRACKED:
                self._budgets.popitem(last=False)
        self._budgets.move_to_end(who)
        return b

    def _spend(self, n: int) -> None:
        who = client_id.get()
        if who == "local":  # this process's own runs (CLI, eval, tests) are not an outside client
            return
        self._bucket(who).spend(n)
        self._global.spend(n)

    def over_budget(self) -> float:
        """0 if the calling client may still write; else the seconds until it may (its calls are refused)."""
        who = client_id.get()
        if who == "local":
            return 0.0
        with self._lock:
            return max(self._bucket(who).wait_s(), self._global.wait_s())

    def refused(self, tool: str) -> None:
        """Count a call refused for the audit budget; one `refused` record a second says how many (and which)."""
        who = client_id.get()
        with self._lock:
            r = self._refused.setdefault(who, {"calls": 0, "tools": {}, "since": time.time(), "written": 0.0})
            r["calls"] += 1
            r["tools"][tool] = r["tools"].get(tool, 0) + 1
            if len(r["tools"]) > MAX_ITEMS:  # tool names are the caller's: keep the count, not every name
                r["tools"] = {"(various)": sum(r["tools"].values())}
            if time.monotonic() - r["written"] < 1.0:
                return
            pending = self._refused.pop(who)
        self._write_refused(who, pending)

    def _write_refused(self, who: str, r: dict[str, Any]) -> None:
        record = {
            "type": "refused",
            "client": who,
            "result": "Busy",
            "reason": "the client's audit budget is spent",
            "calls": r["calls"],
            "tools": r["tools"],
            "first": time.strftime("%Y-%m-%dT%H:%M:%S%z", time.localtime(r["since"])),
        }
        try:
            self.append(record)
        except OSError:
            pass  # the count stays lost only with the disk; the calls were refused either way
        with self._lock:
            self._refused.setdefault(who, {"calls": 0, "tools": {}, "since": time.time(), "written": 0.0})
            self._refused[who]["written"] = time.monotonic()
            if not self._refused[who]["calls"]:
                self._refused[who]["since"] = time.time()

    def close(self) -> None:
        """Write what refusals are still uncounted, then close the file."""
        with self._lock:
            pending = {w: r for w, r in self._refused.items() if r["calls"]}
            self._refused.clear()
        for who, r in pending.items():
            self._write_refused(who, r)
        with self._lock:
            if self._file is not None:
                self._file.close()


def _json_len(value: Any) -> int:
    return len(json.dumps(value, default=str))


def _digest(value: Any, shown: Any) -> dict[str, Any]:
    """An oversized value as the log keeps it: the sha256 of its JSON, its length and a prefix."""
    try:
        text = json.dumps(value, default=repr, sort_keys=True)
    except (ValueError, TypeError, RecursionError):  # e.g. an integer past Python's digit limit
        text = json.dumps(shown, default=repr, sort_keys=True)
    return {
        "sha256": hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest(),
        "json_bytes": len(text),
        "prefix": json.dumps(shown, default=str)[:MAX_PREFIX],
    }


def audit_arguments(value: Any) -> Any:
    """A call's arguments as the log keeps them: bounded in counts and, after JSON escaping, in bytes."""
    shown = bounded(value)
    fits = _json_len(shown) <= MAX_VALUE_BYTES  # the JSON text is measured once: it is the costly part
    if fits or not isinstance(value, dict):
        return shown if fits else _digest(value, shown)
    out: dict[str, Any] = {}
    for k, v in list(value.items())[:MAX_ITEMS]:
        key = bounded(str(k))
        if _json_len(key) > MAX_PREFIX:
            key = f"{str(k)[:16]}...#{hashlib.sha256(str(k).encode('utf-8', 'surrogatepass')).hexdigest()[:12]}"
        bv = bounded(v)
        out[key] = bv if _json_len(bv) <= MAX_VALUE_BYTES else _digest(v, bv)
    if len(value) > MAX_ITEMS:
        out["..."] = f"{len(value) - MAX_ITEMS} more keys"
    return out if _json_len(out) <= MAX_ARGUMENT_BYTES else _digest(value, shown)


def bounded_record(doc: dict[str, Any]) -> str:
    """A record as one JSON line of at most MAX_RECORD_BYTES: its largest fields become digests if it is over."""
    text = json.dumps(doc, default=str)
    if len(text) <= MAX_RECORD_BYTES:
        return text
    doc = dict(doc)
    sizes = sorted(((_json_len(v), k) for k, v in doc.items() if k not in CORE_FIELDS), reverse=True)
    for _, key in sizes:
        doc[key] = _digest(doc[key], bounded(doc[key]))
        text = json.dumps(doc, default=str)
        if len(text) <= MAX_RECORD_BYTES:
            return text
    core = {k: bounded(doc[k]) for k in CORE_FIELDS if k in doc}  # only caller-chosen core values can be this big
    return json.dumps({**core, "oversized": _digest(doc, core)}, default=str)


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
