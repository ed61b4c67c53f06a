"""A language model's side of a tool-using conversation, whatever its wire format: what the model loops use.

The loops (the resolver's `bt_pour.semantic.model_resolver`, the no-task-graph sequencer's
`bt_pour.semantic.model_sequencer`) hold what is offered, what is done with each call and the bounds; a
`ChatModel` adapter (Claude, an OpenAI-compatible server, an embedded GGUF model, a replay of recorded answers)
holds one wire format and turns its errors into `ModelError`s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol


@dataclass
class ToolCall:
    """One call the model asked for: its id in the conversation, the tool, and the arguments (None if malformed)."""

    id: str
    name: str
    arguments: dict[str, Any] | None


@dataclass
class ModelTurn:
    """What the model answered in one turn: tool calls (maybe none), its text, tokens and the stop reason."""

    calls: list[ToolCall]
    text: str = ""
    stop_reason: str | None = None
    usage: dict[str, int | None] = field(default_factory=dict)


class ModelError(Exception):
    """The model could not be asked (timeout, rate limit, API error, refusal): a structured failure, nothing moves."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code, self.message = code, message


class Conversation(Protocol):
    """One conversation with a model, in its own wire format."""

    def ask(self) -> ModelTurn:
        """The model's next turn (ModelError if it cannot be had)."""

    def answer(self, results: list[tuple[ToolCall, str, bool]]) -> None:
        """Send the results of the turn's calls back: (call, result text, is_error) each."""


class ChatModel(Protocol):
    """A model that can hold a tool-using conversation."""

    label: str

    def open(self, system: str, tools: list[dict[str, Any]], user: str) -> Conversation:
        """Start a conversation: the system prompt, the tools (name, description, input_schema), the first message."""


class ModelRefused(ModelError):
    """The model declined (a refusal stop, a content filter): the resolver calls it unsupported, nothing moves."""
