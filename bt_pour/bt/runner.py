"""Tick a loaded tree to completion without blocking, print compact tick states, summarise the run."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import py_trees
from py_trees.common import Status

from bt_pour.bt.blackboard import NAMESPACE
from bt_pour.bt.executor import ToolExecutor
from bt_pour.bt.loader import LoadedTree


@dataclass
class RunSummary:
    """What a run did."""

    ok: bool
    status: str
    failure: dict[str, Any] | None
    tool_calls: list[dict[str, Any]] = field(default_factory=list)
    retries_used: int = 0
    planning_time_s: float = 0.0
    execution_time_s: float = 0.0
    wall_time_s: float = 0.0
    ticks: int = 0

    def as_dict(self) -> dict[str, Any]:
        """Plain data."""
        return {
            "ok": self.ok,
            "status": self.status,
            "failure": self.failure,
            "tool_calls": self.tool_calls,
            "retries_used": self.retries_used,
            "planning_time_s": round(self.planning_time_s, 4),
            "execution_time_s": round(self.execution_time_s, 4),
            "wall_time_s": round(self.wall_time_s, 3),
            "ticks": self.ticks,
        }


def compact_state(root: py_trees.behaviour.Behaviour) -> str:
    """One line: the active path of the tree with each node's status mark."""
    marks = {Status.RUNNING: "*", Status.SUCCESS: "+", Status.FAILURE: "x", Status.INVALID: "-"}
    parts = []
    for node in root.iterate():
        if node.status in (Status.RUNNING,) or (node.status == Status.FAILURE and not node.children):
            parts.append(f"{marks[node.status]}{node.name}")
    return " > ".join(reversed(parts[-4:])) if parts else f"{marks[root.status]}{root.name}"


def run_tree(
    tree: LoadedTree,
    executor: ToolExecutor,
    period_s: float = 0.01,
    timeout_s: float = 600.0,
    on_tick: Callable[[int, str], None] | None = None,
) -> RunSummary:
    """Tick until the root leaves RUNNING; Ctrl-C stops the arm and ends the run as Cancelled."""
    bt = py_trees.trees.BehaviourTree(tree.root)
    t0 = time.perf_counter()
    last = ""
    ticks = 0
    status = Status.INVALID
    failure: dict[str, Any] | None = None
    try:
        while True:
            bt.tick()
            ticks += 1
            status = tree.root.status
            line = compact_state(tree.root)
            if on_tick is not None and line != last:
                on_tick(ticks, line)
                last = line
            if status != Status.RUNNING:
                break
            if time.perf_counter() - t0 > timeout_s:
                tree.root.stop(Status.INVALID)
                failure = {"code": "Cancelled", "stage": "runner", "message": f"run exceeded {timeout_s} s"}
                break
            time.sleep(period_s)
    except KeyboardInterrupt:
        executor.stop()
        tree.root.stop(Status.INVALID)
        failure = {"code": "Cancelled", "stage": "runner", "message": "interrupted (Ctrl-C); the arm was stopped"}
        status = Status.FAILURE
    if status == Status.FAILURE and failure is None:
        failure = py_trees.blackboard.Blackboard.storage.get(NAMESPACE + "/last_failure")
    calls = []
    plan_t = exec_t = 0.0
    if hasattr(executor, "calls"):
        for name, args, res in executor.calls:
            calls.append(
                {
                    "tool": name,
                    "arguments": args,
                    "ok": res.get("ok"),
                    **({"failure": res["failure"]["code"]} if not res.get("ok") else {}),
                }
            )
            plan_t += res.get("planning_time_s", 0.0) or 0.0
            exec_t += res.get("execution_time_s", 0.0) or 0.0
    return RunSummary(
        ok=status == Status.SUCCESS,
        status=status.value,
        failure=failure,
        tool_calls=calls,
        retries_used=sum(r.retries_used for r in tree.retries),
        planning_time_s=plan_t,
        execution_time_s=exec_t,
        wall_time_s=time.perf_counter() - t0,
        ticks=ticks,
    )
