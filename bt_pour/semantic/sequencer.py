"""No-task-graph mode: the semantic side sequences the tool calls itself, without the canonical tree.

This offline sequencer stands in for a language model that plans its own calls (clearly labelled
as such in every result). It uses the same tools, validation, verification, retry policy and safe
pose as the engine; only the task graph is missing, so it cannot resume, branch or recover
except by the fixed rules written here.
"""

from __future__ import annotations

import time
from typing import Any

from bt_pour.failures import TRANSIENT, FailureCode

LABEL = "offline sequencer (stands in for a language model sequencing its own tool calls)"


def run_sequence(
    steps: list[tuple[str, dict[str, Any]]],
    executor: Any,
    retry: bool = True,
    safe_pose: bool = True,
    attempts: int = 3,
) -> dict[str, Any]:
    """Make the calls in order; on a transient failure retry the same call (after the safe pose).

    `steps` is the call list a model would write for the task: the canonical task's calls
    (`bt_pour.bt.steps.tree_steps`), with nothing of the tree's structure around them.
    """
    t0 = time.perf_counter()
    retries = 0
    for name, args in steps:
        if name == "go_to_safe_pose" and not safe_pose:
            continue
        for attempt in range(attempts if retry else 1):
            res = executor.call(name, args)
            if res.get("ok"):
                break
            code = FailureCode(res["failure"]["code"])
            if code not in TRANSIENT or not retry or attempt + 1 >= attempts:
                return call_summary(False, executor, retries, t0, res["failure"])
            retries += 1
            if safe_pose and name not in ("pour", "go_to_safe_pose"):
                executor.call("go_to_safe_pose", {})
    return call_summary(True, executor, retries, t0, None)


def call_summary(
    ok: bool, executor: Any, retries: int, t0: float, failure: dict | None, sequencer: str = LABEL
) -> dict[str, Any]:
    """The run's summary from the executor's record of calls: what was called, how it went, the times."""
    calls = [
        {"tool": n, "arguments": a, "ok": r.get("ok"), **({"failure": r["failure"]["code"]} if not r.get("ok") else {})}
        for n, a, r in executor.calls
    ]
    return {
        "ok": ok,
        "mode": "no-task-graph",
        "sequencer": sequencer,
        "failure": failure,
        "tool_calls": calls,
        "retries_used": retries,
        "planning_time_s": round(sum(r.get("planning_time_s", 0) or 0 for _, _, r in executor.calls), 4),
        "execution_time_s": round(sum(r.get("execution_time_s", 0) or 0 for _, _, r in executor.calls), 4),
        "wall_time_s": round(time.perf_counter() - t0, 3),
    }
