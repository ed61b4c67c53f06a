"""Which resolver answers, and the one shape of its decision: imported by `bt-pour resolve` on its own (light)."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Any

from bt_pour.failures import failure_code

# offline is rules; the others are language models behind the one model resolver loop; also "replay:PATH".
RESOLVERS = ("offline", "claude", "openai", "local")


def resolver_name(text: str) -> str:
    """An argparse `type`: a known resolver, or replay:PATH."""
    if text in RESOLVERS or (text.startswith("replay:") and len(text) > len("replay:")):
        return text
    raise argparse.ArgumentTypeError(f"unknown resolver {text!r} (known: {', '.join(RESOLVERS)}, replay:PATH)")


def make_resolver(
    name: str = "offline",
    viewpoint: str = "robot",
    model: str | None = None,
    record: Callable[[dict[str, Any]], None] | None = None,
    **model_options: Any,
) -> Any:
    """The resolver asked for: offline (the embedded default), or a language model (`make_chat_model`'s names and
    options: claude, openai with `base_url`, local with `model_path`, replay:PATH or replay with `exchanges`)."""
    if name == "claude":
        import os

        from bt_pour.semantic.claude import DEFAULT_MODEL, ClaudeResolver, ResolverFailure

        if not os.environ.get("ANTHROPIC_API_KEY"):
            return _Unavailable(ResolverFailure("PreconditionFailed", "--resolver claude needs ANTHROPIC_API_KEY"))
        return ClaudeResolver(model=model or DEFAULT_MODEL, record=record, viewpoint=viewpoint)  # type: ignore[arg-type]
    if name.partition(":")[0] in ("openai", "local", "replay"):
        from bt_pour.semantic.model_resolver import ModelResolver, ResolverFailure
        from bt_pour.semantic.models import ModelUnavailable, make_chat_model

        try:
            chat = make_chat_model(name, model, **model_options)
        except ModelUnavailable as exc:
            return _Unavailable(ResolverFailure("PreconditionFailed", f"--resolver {name}: {exc}"))
        kind = name.partition(":")[0]
        return ModelResolver(chat, kind, record=record, viewpoint=viewpoint)  # type: ignore[arg-type]
    if name != "offline":
        raise ValueError(f"unknown resolver {name!r} (known: {', '.join(RESOLVERS)}, replay:PATH)")
    from bt_pour.semantic.offline import OfflineResolver

    return OfflineResolver(viewpoint=viewpoint)


class _Unavailable:
    """Stands where a model resolver would: every decision is the failure saying why it cannot be had."""

    def __init__(self, failure: Any) -> None:
        self.failure = failure

    def resolve(self, *_: Any) -> Any:
        """The failure (nothing moves)."""
        return self.failure


def uniform(decision: dict[str, Any]) -> dict[str, Any]:
    """A decision in the one documented shape (`bt_pour.protocol.contracts.DECISION_SCHEMA`): `unsupported` has
    `reason`; `clarify` has `question` and `candidates`; a resolver that could not decide is `failure` with `code`
    and `reason`."""
    kind = decision.get("kind")
    if kind == "unsupported":
        return {"kind": kind, "reason": decision.get("reason") or decision.get("message") or "not supported"}
    if kind == "failure":
        reason = decision.get("reason") or decision.get("message") or "the resolver could not decide"
        return {"kind": "failure", "code": failure_code(decision.get("code")).value, "reason": reason}
    if kind == "clarify":
        return {
            **decision,
            "question": decision.get("question") or decision.get("message") or "which one do you mean?",
            "candidates": list(decision.get("candidates") or []),
        }
    return decision
