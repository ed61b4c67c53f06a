"""Tick a loaded tree to completion without blocking (py_trees tick_tock), report tick states, summarise."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import py_trees
from py_trees.common import Status

from bt_pour.bt.blackboard import FAILURE_KEY, reader, slot_key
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


class TreeRun:
    """One run of a loaded tree, ticked by py_trees' `tick_tock` until the root leaves RUNNING.

    `interrupt()` (from any thread) ends the run: no further tick, the running leaf's call is
    stopped through the executor, and the run reports Cancelled.
    """

    def __init__(
        self,
        tree: LoadedTree,
        executor: ToolExecutor,
        period_s: float = 0.01,
        timeout_s: float = 600.0,
        on_tick: Callable[[int, str], None] | None = None,
    ) -> None:
        self.tree, self.executor = tree, executor
        self.period_s, self.timeout_s, self.on_tick = period_s, timeout_s, on_tick
        self.bt = py_trees.trees.BehaviourTree(tree.root)
        self.ticks = 0
        self._why: str | None = None
        self._last = ""
        self._t0 = 0.0

    def interrupt(self, why: str = "stopped on request") -> None:
        """Stop ticking and stop the arm."""
        if self._why is None:
            self._why = why
        self.bt.interrupt()
        self.executor.stop()

    def _post_tick(self, bt: py_trees.trees.BehaviourTree) -> None:
        self.ticks += 1
        line = compact_state(self.tree.root)
        if self.on_tick is not None and line != self._last:
            self.on_tick(self.ticks, line)
            self._last = line
        if self._why is not None:
            bt.interrupt()
        elif time.perf_counter() - self._t0 > self.timeout_s and self.tree.root.status == Status.RUNNING:
            self.interrupt(f"run exceeded {self.timeout_s:g} s")

    def run(self) -> RunSummary:
        """Tick to the end; Ctrl-C or interrupt() stop the arm and end the run as Cancelled."""
        self._t0 = time.perf_counter()
        self.bt.setup()  # no timeout: py_trees times setup with SIGINT, which only works on the main thread
        try:
            if self._why is None:
                self.bt.tick_tock(
                    period_ms=max(1, int(self.period_s * 1000)),
                    stop_on_terminal_state=True,
                    post_tick_handler=self._post_tick,
                )
        except KeyboardInterrupt:
            self.interrupt("interrupted (Ctrl-C)")
        except BaseException:
            # A stop of the whole program (`bt-pour eval`'s RunInterrupted, SystemExit): the arm stops, and
            # the stop goes on up instead of ending this run as a failure.
            self.executor.stop()
            raise
        root = self.tree.root
        failure: dict[str, Any] | None = None
        if self._why is not None or root.status == Status.RUNNING:
            self.executor.stop()
            root.stop(Status.INVALID)
            why = self._why or "the run ended while a step was running"
            failure = {"code": "Cancelled", "stage": "runner", "message": f"{why}; the arm was stopped"}
            status = Status.FAILURE
        else:
            status = root.status
        if status == Status.FAILURE and failure is None:
            failure = _last_failure(self.tree)
        calls = []
        plan_t = exec_t = 0.0
        for name, args, res in getattr(self.executor, "calls", []):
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
            retries_used=sum(r.retries_used for r in self.tree.retries),
            planning_time_s=plan_t,
            execution_time_s=exec_t,
            wall_time_s=time.perf_counter() - self._t0,
            ticks=self.ticks,
        )


def _last_failure(tree: LoadedTree) -> dict[str, Any] | None:
    """The failure the last failing leaf wrote in the tree's namespace."""
    key = slot_key(FAILURE_KEY, tree.namespace)
    client = reader("run summary", [key])
    return client.get(key) if client.exists(key) else None


def run_tree(
    tree: LoadedTree,
    executor: ToolExecutor,
    period_s: float = 0.01,
    timeout_s: float = 600.0,
    on_tick: Callable[[int, str], None] | None = None,
) -> RunSummary:
    """Tick a tree to completion (see TreeRun)."""
    return TreeRun(tree, executor, period_s, timeout_s, on_tick).run()
