"""No-task-graph mode with a real language model: Claude makes the tool calls itself, one at a time.

The offline sequencer (`bt_pour.semantic.sequencer`) stands in for this when no key is set. Here the
model is offered the robot's skills as tools (the manifests' own input schemas), is told the bound
task and the scene, and decides what to call and in which order; every call goes through the same
executor (validation, planning, verification, audit) as a tree leaf, and its result goes back to the
model as the tool's result. Nothing else sequences, retries or recovers: that is the model's to do.
"""

from __future__ import annotations

import json
import time
from typing import Any

import anthropic

from bt_pour.protocol.contracts import input_schema
from bt_pour.protocol.manifest import SkillManifest
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.scene.summary import scene_facts
from bt_pour.semantic.sequencer import call_summary

# Tools the model may call: the skills and the read-only queries, not the scene set-up, the plan ticket
# (execute_plan), the resolver or stop (the engine's, not the model's).
NOT_OFFERED = ("setup_scene", "execute_plan", "resolve_instruction", "stop")
SYSTEM = (
    "You control a robot arm through tools. A person's instruction has already been turned into the task "
    "below. Carry it out by calling the tools, one call at a time, in the order the task needs; each tool's "
    "result comes back to you. If a call fails, decide yourself whether to try again, do something else "
    "first, or give up. When the task is done (or cannot be done), answer in text without a tool call."
)


def label(model: str) -> str:
    """How results name this sequencer."""
    return f"Claude ({model}) sequencing its own tool calls (no task graph)"


class ClaudeSequencer:
    """Claude as the no-task-graph sequencer: it chooses every call; the executor makes them."""

    def __init__(self, client: anthropic.Anthropic, model: str, max_calls: int = 24) -> None:
        self.client = client
        self.model = model
        self.max_calls = max_calls  # a bound on the model's calls, so a looping model ends the run

    def run(
        self,
        task: dict[str, Any],
        scene: PlanningScene,
        registry: dict[str, SkillManifest],
        executor: Any,
    ) -> dict[str, Any]:
        """Let the model carry out the task; the same summary as the offline sequencer's `run_sequence`."""
        t0 = time.perf_counter()
        tools = [
            {"name": m.name, "description": m.description, "input_schema": input_schema(m)}
            for m in registry.values()
            if m.name not in NOT_OFFERED
        ]
        content = f"Task (JSON):\n{json.dumps(task)}\n\nScene (grounded facts, JSON):\n{json.dumps(scene_facts(scene))}"
        messages: list[dict[str, Any]] = [{"role": "user", "content": content}]
        made, retries, last_failure = 0, 0, None
        while True:
            try:
                resp = self.client.messages.create(
                    model=self.model, max_tokens=1024, system=SYSTEM, tools=tools, messages=messages
                )
            except anthropic.APIError as exc:
                failure = _failure(f"the model API failed ({type(exc).__name__})")
                return call_summary(False, executor, retries, t0, failure, label(self.model))
            calls = [b for b in resp.content if getattr(b, "type", None) == "tool_use"]
            if not calls:
                # The model says it is done: the run stands or falls with the last call it made.
                ok = made > 0 and last_failure is None
                failure = last_failure if made else _failure("the model made no tool call")
                return call_summary(ok, executor, retries, t0, failure, label(self.model))
            results = []
            for call in calls:
                if made >= self.max_calls:
                    failure = _failure(f"the model went on past {self.max_calls} tool calls")
                    return call_summary(False, executor, retries, t0, failure, label(self.model))
                args = call.input if isinstance(call.input, dict) else {}
                if last_failure is not None and executor.calls and executor.calls[-1][0] == call.name:
                    retries += 1  # the model tries the call that just failed again
                res = executor.call(call.name, args)
                made += 1
                last_failure = None if res.get("ok") else res.get("failure")
                results.append(
                    {
                        "type": "tool_result",
                        "tool_use_id": call.id,
                        "content": json.dumps(res, default=str)[:8000],
                        "is_error": not res.get("ok"),
                    }
                )
            messages += [
                {"role": "assistant", "content": [b.model_dump() for b in resp.content]},
                {"role": "user", "content": results},
            ]


def _failure(message: str) -> dict[str, Any]:
    return {"code": "ExecutionFailed", "stage": "claude sequencer", "message": message}
