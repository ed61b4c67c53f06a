"""A local stand-in for the Anthropic Messages API on 127.0.0.1: scripted replies, recorded requests."""

from __future__ import annotations

from typing import Any

from tests.fake_api import ScriptedAPI


def tool_use(name: str, args: Any, stop: str = "tool_use", uid: str = "toolu_1") -> dict[str, Any]:
    """A Messages API reply whose content is one tool call."""
    return {
        "id": "msg_fake",
        "type": "message",
        "role": "assistant",
        "model": "claude-sonnet-4-20250514",
        "content": [{"type": "tool_use", "id": uid, "name": name, "input": args}],
        "stop_reason": stop,
        "stop_sequence": None,
        "usage": {"input_tokens": 120, "output_tokens": 30},
    }


def text_reply(text: str, stop: str = "end_turn") -> dict[str, Any]:
    """A reply with text only."""
    return {
        "id": "msg_fake",
        "type": "message",
        "role": "assistant",
        "model": "claude-sonnet-4-20250514",
        "content": [{"type": "text", "text": text}],
        "stop_reason": stop,
        "stop_sequence": None,
        "usage": {"input_tokens": 100, "output_tokens": 10},
    }


class FakeMessagesAPI(ScriptedAPI):
    """A Messages API server that serves scripted replies (`ScriptedAPI`; a route may replay recorded answers by
    instruction), with Anthropic's error shape."""

    error_body = {"type": "error", "error": {"type": "api_error", "message": "boom"}}
