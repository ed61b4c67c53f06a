"""Which resolver answers, and the one shape of its decision: imported by `bt-pour resolve` on its own (light)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

RESOLVERS = ("offline", "claude")


def make_resolver(
    name: str = "offline",
    viewpoint: str = "robot",
    model: str | None = None,
    record: Callable[[dict[str, Any]], None] | None = None,
) -> Any:
    """The resolver asked for: offline (the embedded default) or Claude through the anthropic SDK."""
    if name == "claude":
        import os

        from bt_pour.semantic.claude import DEFAULT_MODEL, ClaudeResolver, ResolverFailure

        if not os.environ.get("ANTHROPIC_API_KEY"):

            class _NoKey:
                """Stands where Claude would: every decision is the missing-key failure."""

                def resolve(self, *_: Any) -> ResolverFailure:
                    return ResolverFailure("PreconditionFailed", "--resolver claude needs ANTHROPIC_API_KEY")

            return _NoKey()
        return ClaudeResolver(model=model or DEFAULT_MODEL, record=record, viewpoint=viewpoint)  # type: ignore[arg-type]
    if name != "offline":
        raise ValueError(f"unknown resolver {name!r} (known: {', '.join(RESOLVERS)})")
    from bt_pour.semantic.offline import OfflineResolver

    return OfflineResolver(viewpoint=viewpoint)


def uniform(decision: dict[str, Any]) -> dict[str, Any]:
    """A decision in the one documented shape (`bt_pour.protocol.contracts.DECISION_SCHEMA`): `unsupported` has
    `reason`; `clarify` has `question` and `candidates`; a resolver that could not decide is `failure` with `code`
    and `reason`."""
    kind = decision.get("kind")
    if kind == "unsupported":
        return {"kind": kind, "reason": decision.get("reason") or decision.get("message") or "not supported"}
    if kind == "failure":
        reason = decision.get("reason") or decision.get("message") or "the resolver could not decide"
        return {"kind": kind, "code": str(decision.get("code") or "ExecutionFailed"), "reason": reason}
    if kind == "clarify":
        return {
            **decision,
            "question": decision.get("question") or decision.get("message") or "which one do you mean?",
            "candidates": list(decision.get("candidates") or []),
        }
    return decision
