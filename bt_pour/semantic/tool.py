"""The `resolve_instruction` tool: the offline resolver and its clarification track behind the MCP server.

Questions go to the connected client's user through the runtime's `ask_user` (MCP elicitation
when served); the read-only tools it consults are a read-only runtime session. It moves nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.semantic.clarification import OfflineClarifier, ReadOnlySession
from bt_pour.semantic.decisions import Clarify, TaskDecision
from bt_pour.semantic.offline import OfflineResolver


def resolve_instruction(
    runtime: ToolRuntime,
    args: dict[str, Any],
    ask: Callable[[str, list[str]], str | None] | None,
    max_questions: int = 2,
) -> dict[str, Any]:
    """The decision as data: a task (slots), or why not (a question left open, or a refusal)."""
    resolver = OfflineResolver()
    decision = resolver.resolve(args["instruction"], runtime.scene)
    questions: list[dict[str, Any]] = []
    if isinstance(decision, Clarify) and ask is not None:
        clarifier = OfflineClarifier(
            resolver, ReadOnlySession(runtime, session="resolve_instruction"), lambda: runtime.scene, decision, ask
        )
        out = clarifier.run(max_questions)
        questions = clarifier.transcript
        if not isinstance(out, dict):
            decision = TaskDecision(out)
        else:
            return {
                "decision": {
                    "kind": "clarify" if out.get("code") == "Ambiguous" else "unsupported",
                    "message": out.get("message"),
                },
                "questions": questions,
            }
    return {"decision": decision.as_dict(), "questions": questions}


def install(runtime: ToolRuntime) -> None:
    """Register the handler on a runtime."""
    runtime.handlers["resolve_instruction"] = resolve_instruction
