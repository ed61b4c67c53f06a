"""A local stand-in for an OpenAI-compatible Chat Completions server on 127.0.0.1: scripted replies, recorded
requests (what ollama, vLLM, the llama.cpp server or OpenAI would be asked)."""

from __future__ import annotations

import json
from typing import Any

from tests.fake_api import ScriptedAPI


def completion(message: dict[str, Any], finish: str, usage: tuple[int, int] = (120, 30)) -> dict[str, Any]:
    """A chat.completion object with one choice."""
    return {
        "id": "chatcmpl-fake",
        "object": "chat.completion",
        "created": 0,
        "model": "fake-model",
        "choices": [{"index": 0, "message": {"role": "assistant", **message}, "finish_reason": finish}],
        "usage": {"prompt_tokens": usage[0], "completion_tokens": usage[1], "total_tokens": sum(usage)},
    }


def tool_call(name: str, args: Any, uid: str = "call_1", raw: str | None = None) -> dict[str, Any]:
    """A reply whose message is one tool call (`raw`: the arguments string as sent, e.g. malformed JSON)."""
    fn = {"name": name, "arguments": raw if raw is not None else json.dumps(args)}
    return completion({"content": None, "tool_calls": [{"id": uid, "type": "function", "function": fn}]}, "tool_calls")


def tool_calls(*calls: tuple[str, Any, str]) -> dict[str, Any]:
    """A reply with several tool calls in one message: (name, args, id) each."""
    tcs = [{"id": u, "type": "function", "function": {"name": n, "arguments": json.dumps(a)}} for n, a, u in calls]
    return completion({"content": None, "tool_calls": tcs}, "tool_calls")


def text_reply(text: str, finish: str = "stop") -> dict[str, Any]:
    """A reply with text only."""
    return completion({"content": text}, finish, (100, 10))


def refusal_reply(reason: str) -> dict[str, Any]:
    """A structured-outputs refusal."""
    return completion({"content": None, "refusal": reason}, "stop", (100, 5))


class FakeChatCompletions(ScriptedAPI):
    """A Chat Completions server at /v1 that serves scripted replies (`ScriptedAPI`), with OpenAI's error shape."""

    error_body = {"error": {"message": "boom", "type": "server_error", "code": None}}
    url_path = "/v1"
