"""A tool call's result as the runtime builds it: typed inside (`ToolResult`, its `Plan` and `Execution`), a JSON
document only where it leaves the runtime (`ToolResult.wire()`, what `ToolRuntime.call` returns and MCP sends).

The documents keep the shapes MCP clients, audit readers and trial records know: `ok`, `tool`, then the failure
or the data, or the plan's report and what running it did.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from bt_pour.failures import Failure


@dataclass
class Plan:
    """What planning a motion call produced: its stage report, time and recovery, and, if it was verified, the
    motion's summary and digest."""

    stages: list[dict[str, Any]]
    planning_time_s: float
    planner_recovery: dict[str, int]
    summary: dict[str, Any] | None = None  # None: the plan failed
    trajectory_sha256: str | None = None
    reobserved: dict[str, Any] | None = None  # a retry's fresh look before planning

    def wire(self, tool: str) -> dict[str, Any]:
        """The plan's part of a result document."""
        out: dict[str, Any] = {"tool": tool, "stages": self.stages}
        if self.summary is None:  # a failed plan keeps its time unrounded (as it always has)
            out |= {"planning_time_s": self.planning_time_s, "planner_recovery": self.planner_recovery}
        else:
            out |= {
                "planning_time_s": round(self.planning_time_s, 4),
                "planner_recovery": self.planner_recovery,
                "summary": self.summary,
                "trajectory_sha256": self.trajectory_sha256,
            }
        if self.reobserved is not None:
            out["reobserved"] = self.reobserved
        return out


@dataclass
class Execution:
    """What running a verified motion did: whether it ran (`executed`) and whether the call succeeded (`ok`: it ran
    and the skill's measured outcome holds), its failure, time, the backend's feedback and what that changed."""

    ok: bool
    executed: bool
    failure: Failure | None = None
    execution_time_s: float | None = None  # None: it never reached the backend
    feedback: dict[str, Any] | None = None
    belief_updated: dict[str, Any] | None = None

    @classmethod
    def refused(cls, failure: Failure) -> Execution:
        """Nothing moved: a stop, the person's no, a failed preflight or an intent that could not be written."""
        return cls(False, False, failure)

    def wire(self) -> dict[str, Any]:
        """The execution's part of a result document."""
        out: dict[str, Any] = {"ok": self.ok, "executed": self.executed}
        if self.execution_time_s is not None:
            out["execution_time_s"] = self.execution_time_s
        if self.feedback is not None:
            out["feedback"] = self.feedback
        if self.failure is not None:
            out["failure"] = self.failure.model_dump(mode="json")
        if self.belief_updated is not None:
            out["belief_updated"] = self.belief_updated
        return out


@dataclass
class ToolResult:
    """One call's result: a failure, a read's data, a plan (and its ticket, for a dry run), or a plan run."""

    tool: str
    failure: Failure | None = None
    data: dict[str, Any] | None = None
    plan: Plan | None = None
    execution: Execution | None = None
    plan_id: str | None = None  # a dry run's ticket, or the ticket execute_plan ran
    summary: dict[str, Any] | None = None  # execute_plan: the summary of the ticket's motion

    @property
    def ok(self) -> bool:
        """Whether the call succeeded."""
        if self.execution is not None:
            return self.execution.ok
        return self.failure is None

    def wire(self) -> dict[str, Any]:
        """The result as the JSON document callers receive (MCP structured content, the audit's source)."""
        if self.execution is not None:
            if self.plan is not None:  # a motion planned and run in one call
                return {**self.plan.wire(self.tool), **self.execution.wire()}
            return {"tool": self.tool, "plan_id": self.plan_id, "summary": self.summary, **self.execution.wire()}
        if self.plan is not None:
            if self.failure is not None:  # the plan failed
                return {"ok": False, "tool": self.tool, "failure": self.failure.model_dump(mode="json"),
                        **{k: v for k, v in self.plan.wire(self.tool).items() if k != "tool"}}  # fmt: skip
            return {"ok": True, **self.plan.wire(self.tool), "executed": False, "plan_id": self.plan_id}
        if self.failure is not None:
            return {"ok": False, "tool": self.tool, "failure": self.failure.model_dump(mode="json")}
        return {"ok": True, "tool": self.tool, "data": self.data}
