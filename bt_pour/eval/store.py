"""The trial log: one JSON line per finished trial, fsynced as it ends, so a killed run resumes and loses nothing."""

from __future__ import annotations

import json
import threading
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from bt_pour.outputs import AppendOnlyLog

TrialKey = tuple[str, str, int, str, str]  # (task family, condition, seed, planner profile, disturbance)


def key_of(record: dict[str, Any]) -> TrialKey:
    """The identity of a trial record (records from before profiles and disturbances are exhaustive / none)."""
    return (
        str(record["task"]),
        str(record["condition"]),
        int(record["seed"]),
        str(record.get("planner_profile", "exhaustive")),
        str(record.get("disturbance", "none")),
    )


class TrialLog:
    """Append-only JSONL of trial records, each written whole or not at all (`outputs.AppendOnlyLog`: a torn last
    line from a kill or a full disk is cut off when the log is opened, a short write is undone)."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._lock = threading.Lock()
        self._log = AppendOnlyLog(self.path, mode=0o644)  # results are for sharing, unlike the audit trail

    def records(self) -> list[dict[str, Any]]:
        """Every complete record, in the order written."""
        return read_trials(self.path)

    def done(self) -> set[TrialKey]:
        """The trials already recorded (what a resumed run skips)."""
        return {key_of(r) for r in self.records()}

    def append(self, record: dict[str, Any]) -> None:
        """Write one record as one line, whole, then fsync."""
        line = (json.dumps(record, sort_keys=True, default=str) + "\n").encode()
        with self._lock:
            self._log.append(line)

    def close(self) -> None:
        """Close the file."""
        with self._lock:
            self._log.close()


def read_trials(path: str | Path) -> list[dict[str, Any]]:
    """The complete records of a trial log; the last record of a trial key wins (none is counted twice)."""
    p = Path(path)
    if not p.exists():
        return []
    out: dict[TrialKey, dict[str, Any]] = {}
    for line in p.read_text().splitlines():
        try:
            rec = json.loads(line)
            out[key_of(rec)] = rec
        except (json.JSONDecodeError, KeyError, TypeError, ValueError):
            continue
    return list(out.values())


def pending(keys: Iterable[TrialKey], done: set[TrialKey]) -> list[TrialKey]:
    """The trials of a plan not yet recorded, in plan order."""
    return [k for k in keys if k not in done]


def record_problem(record: Any) -> str | None:
    """What is wrong with a trial record's shape (None if it is a well-formed record)."""
    if not isinstance(record, dict):
        return "a record is a JSON object"
    for name in ("task", "condition", "planner_profile", "disturbance"):
        if name in record and not isinstance(record[name], str):
            return f"{name} must be a string"
    if not isinstance(record.get("task"), str) or not isinstance(record.get("condition"), str):
        return "task and condition are strings"
    seed = record.get("seed")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        return f"seed must be a non-negative integer, not {seed!r}"
    if not isinstance(record.get("success"), bool):
        return "success must be true or false"
    st = record.get("stamp")
    if not isinstance(st, dict) or not isinstance(st.get("config_sha256"), str) or not isinstance(st.get("code"), str):
        return "the record carries no stamp (code and configuration) of the run that made it"
    return None


def validate_for_resume(path: str | Path, runs: list[Any], allow_mixed: bool = False) -> str | None:
    """Why a log cannot be resumed by these runs (each a TrialOptions), or None: every line must be a well-formed
    record made with the same configuration as the run it belongs to and, unless mixing is allowed, the same code."""
    from bt_pour.eval.harness import stamp

    expected = {o.variant(): stamp(o) for o in runs}
    for i, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            return f"line {i} is not JSON"
        problem = record_problem(rec)
        if problem:
            return f"line {i}: {problem}"
        want = expected.get(key_of(rec)[3:])
        if want is None:
            continue  # another profile or disturbance than this run's: kept, not resumed
        if rec["stamp"]["config_sha256"] != want["config_sha256"]:
            return (
                f"line {i} was made with another configuration ({rec['stamp']['config_sha256']}, this run's is "
                f"{want['config_sha256']}): resume with the same options, or choose another --out"
            )
        if rec["stamp"]["code"] != want["code"] and not allow_mixed:
            return (
                f"line {i} was made by other code ({rec['stamp']['code']}, this is {want['code']}): "
                "re-run at one commit, or pass --mixed-commits"
            )
    return None
