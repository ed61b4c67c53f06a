"""The `resolve_instruction` tool: the resolver and its clarification track behind the MCP server.

Questions go to the connected client's user through the runtime's `ask_user` (MCP elicitation
when served); the read-only tools it consults are a read-only runtime session. It moves nothing.
The decision has one shape: `task` with slots, `clarify` with `question` and `candidates`, or
`unsupported` with `reason`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from bt_pour.failures import FailureCode, fail
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.semantic.resolution import resolve_task
from bt_pour.semantic.resolvers import make_resolver


def resolve_instruction(
    runtime: ToolRuntime,
    args: dict[str, Any],
    ask: Callable[[str, list[str]], str | None] | None,
    max_questions: int = 2,
) -> dict[str, Any]:
    """The decision as data: a task (slots), or why not (a question left open, or a refusal)."""
    res = resolve_task(make_resolver("offline"), runtime, args["instruction"], ask, max_questions)
    if res.failure is not None and res.failure.code == FailureCode.Cancelled:  # the question went unanswered
        raise fail(FailureCode.Cancelled, res.failure.message or "no answer", stage="clarification")
    return {"decision": res.decision, "questions": res.questions}


def install(runtime: ToolRuntime) -> None:
    """Register the handler on a runtime."""
    runtime.handlers["resolve_instruction"] = resolve_instruction
