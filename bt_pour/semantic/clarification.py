"""The clarification track: a constrained loop whose only tools are read-only ones and asking the user.

Its tool executor is a read-only session (the runtime refuses anything else server-side), so
whatever the resolver or a language model decides, this loop cannot move the arm.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from bt_pour.bt.blackboard import TaskState
from bt_pour.bt.executor import Call
from bt_pour.failures import Failure, FailureCode, FailureError, failure_code
from bt_pour.protocol.results import ToolResult
from bt_pour.protocol.runtime import ToolRuntime
from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.decisions import ClarifyDecision, TaskDecision, Unsupported

# Asks the person; None: no answer (the question stays open). May raise FailureError (Cancelled) when the wait
# for an answer is ended: by its bound, a stop or the client going away.
AskUser = Callable[[str, list[str]], str | None]


class ReadOnlySession:
    """Tool calls into the runtime as a read-only session."""

    def __init__(self, runtime: ToolRuntime, session: str = "clarify") -> None:
        self.runtime = runtime
        self.session = session
        self.calls: list[Call] = []

    def call(self, name: str, arguments: dict[str, Any]) -> ToolResult:
        """One read-only call (an actuating one is refused by the runtime)."""
        res = self.runtime.invoke(name, arguments, session=self.session, read_only=True)
        self.calls.append((name, arguments, res))
        return res

    def document(self, name: str, arguments: dict[str, Any]) -> dict[str, Any]:
        """One read-only call, its result as the JSON document a language model reads (a resolver's tool result)."""
        return self.call(name, arguments).wire()


class OfflineClarifier:
    """Ground the question in find_objects, ask the user, resolve the answer; repeat."""

    def __init__(
        self,
        resolver: Any,
        session: ReadOnlySession,
        scene: Callable[[], PlanningScene],
        pending: ClarifyDecision,
        ask: AskUser,
    ) -> None:
        self.resolver, self.session, self.scene, self.pending, self.ask = resolver, session, scene, pending, ask
        self.transcript: list[dict[str, Any]] = []

    def run(self, max_questions: int) -> TaskState | Failure:
        """Settle the task within the allowed questions, or report why not."""
        decision: Any = self.pending
        while isinstance(decision, ClarifyDecision) and len(self.transcript) < max_questions:
            facts = self.session.call("find_objects", {})
            known = {o["id"] for o in (facts.data or {}).get("matches", [])}
            try:
                reply = self.ask(decision.question, [c for c in decision.candidates if c in known])
            except FailureError as exc:  # the wait for an answer ended (timeout, stop, the client went away)
                self.transcript.append({"question": decision.question, "answer": None})
                return exc.failure.written_whole()
            self.transcript.append({"question": decision.question, "answer": reply})
            if reply is None:
                break
            decision = self._next(decision, reply)
        return self._outcome(decision)

    def _next(self, decision: ClarifyDecision, reply: str) -> Any:
        """The decision after one answer: the resolver binds the asked-about slot (or continues its conversation)."""
        return self.resolver.answer(decision, reply, self.scene())

    def _outcome(self, decision: Any) -> TaskState | Failure:
        if isinstance(decision, TaskDecision):
            return decision.task
        if isinstance(decision, Unsupported):
            return Failure(
                code=FailureCode.PreconditionFailed, stage="clarification", message=f"unsupported: {decision.reason}"
            )
        if isinstance(decision, ClarifyDecision):
            return Failure(
                code=FailureCode.Ambiguous,
                stage="clarification",
                message=decision.question,
                evidence={"candidates": decision.candidates, "questions": self.transcript},
            )
        return Failure(
            code=failure_code(getattr(decision, "code", None)),
            stage="clarification",
            message=getattr(decision, "message", "the resolver failed"),
        )


class ModelClarifier(OfflineClarifier):
    """Clarification with a language model: each answer goes back into the model's one open conversation
    (the resolver's `answer`), so the loop is the offline one; the instruction is kept for the record."""

    def __init__(
        self,
        resolver: Any,
        session: ReadOnlySession,
        scene: Callable[[], PlanningScene],
        pending: ClarifyDecision,
        ask: AskUser,
        instruction: str,
    ) -> None:
        super().__init__(resolver, session, scene, pending, ask)
        self.instruction = instruction
