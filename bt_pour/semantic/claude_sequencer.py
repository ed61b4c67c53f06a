"""Claude as a `ChatModel` for the no-task-graph sequencer: the Messages API's tool-use wire format.

The loop (what is offered, what is done with each call, the bounds and the audit) is the sequencer's
(`bt_pour.semantic.model_sequencer`); this adapter only speaks the Messages API through the official
`anthropic` SDK and turns its errors into `ModelError`s.
"""

from __future__ import annotations

from typing import Any

import anthropic

from bt_pour.semantic.chat import ModelError, ModelRefused, ModelTurn, ToolCall


class ClaudeChat:
    """Conversations with a Claude model through an `anthropic.Anthropic` client."""

    def __init__(self, client: anthropic.Anthropic, model: str, max_tokens: int = 1024) -> None:
        self.client, self.model, self.max_tokens = client, model, max_tokens

    @property
    def label(self) -> str:
        """The model's name in results."""
        return f"Claude ({self.model})"

    def open(self, system: str, tools: list[dict[str, Any]], user: str) -> ClaudeConversation:
        """A new conversation."""
        return ClaudeConversation(self, system, tools, [{"role": "user", "content": user}])


class ClaudeConversation:
    """One Messages API conversation: the messages so far, one `ask` per turn."""

    def __init__(self, chat: ClaudeChat, system: str, tools: list[dict[str, Any]], messages: list) -> None:
        self.chat, self.system, self.tools, self.messages = chat, system, tools, messages
        self._last: Any = None

    def ask(self) -> ModelTurn:
        """The model's next turn."""
        c = self.chat
        try:
            resp = c.client.messages.create(
                model=c.model, max_tokens=c.max_tokens, system=self.system, tools=self.tools, messages=self.messages
            )
        except anthropic.APITimeoutError:
            raise ModelError("ExecutionFailed", "the model did not answer in time") from None
        except anthropic.RateLimitError:
            raise ModelError("Busy", "the model's rate limit was reached; try again later") from None
        except anthropic.APIStatusError as exc:
            raise ModelError("ExecutionFailed", f"the model API answered {exc.status_code}") from None
        except anthropic.APIError as exc:
            raise ModelError("ExecutionFailed", f"the model API failed ({type(exc).__name__})") from None
        if resp.stop_reason == "refusal":
            raise ModelRefused("Cancelled", "the model declined to carry out the task")
        self._last = resp
        calls = [
            ToolCall(b.id, b.name, b.input if isinstance(b.input, dict) else None)
            for b in resp.content
            if getattr(b, "type", None) == "tool_use"
        ]
        text = " ".join(b.text for b in resp.content if getattr(b, "type", None) == "text")
        usage = getattr(resp, "usage", None)
        tokens = {"input": getattr(usage, "input_tokens", None), "output": getattr(usage, "output_tokens", None)}
        return ModelTurn(calls, text, resp.stop_reason, tokens)

    def answer(self, results: list[tuple[ToolCall, str, bool]]) -> None:
        """The turn's tool results, as one user message after the model's own."""
        blocks = [
            {"type": "tool_result", "tool_use_id": c.id, "content": text, "is_error": err} for c, text, err in results
        ]
        self.messages += [
            {"role": "assistant", "content": [b.model_dump() for b in self._last.content]},
            {"role": "user", "content": blocks},
        ]
