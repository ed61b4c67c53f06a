"""Flat sequence: the canonical tree's nominal calls replayed in order, without the tree (no language model).

This is not the seed's "LLM without task graph": the calls are the tree's own, in the tree's order, so it
cannot misorder, skip, repeat or forget a call, and it is never compared with the seed's LLM row. It
measures what the tree's structure adds beyond its call list and its recovery: the same tools,
validation, verification, and the tree's retry and safe-pose recovery (`bt_pour.bt.recovery`), with
nothing to resume at or branch on.
"""

from __future__ import annotations

import time
from typing import Any

from bt_pour.bt.executor import CallLog, ToolExecutor

LABEL = "flat sequence (the canonical tree's calls replayed in order without the tree; no language model)"


def run_sequence(steps: list[tuple[str, dict[str, Any]]], executor: ToolExecutor) -> dict[str, Any]:
    """Make the calls in order through `executor` (a RecoveringExecutor applies the tree's recovery); stop at the
    first call that still fails."""
    t0 = time.perf_counter()
    for name, args in steps:
        res = executor.call(name, args)
        if not res.ok:
            return call_summary(False, executor, t0, res.failure_document())
    return call_summary(True, executor, t0, None)


def call_summary(
    ok: bool, executor: ToolExecutor, t0: float, failure: dict[str, Any] | None, sequencer: str = LABEL
) -> dict[str, Any]:
    """The run's summary from the executor's record of calls: what was called, how it went, the times."""
    log = CallLog.of(executor.calls)
    return {
        "ok": ok,
        "sequencer": sequencer,
        "failure": failure,
        "tool_calls": log.tool_calls,
        "retries_used": int(getattr(executor, "retries_used", 0)),
        "planning_time_s": round(log.planning_time_s, 4),
        "execution_time_s": round(log.execution_time_s, 4),
        "wall_time_s": round(time.perf_counter() - t0, 3),
    }
