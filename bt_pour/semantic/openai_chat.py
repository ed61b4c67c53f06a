"""Any OpenAI-compatible server as a `ChatModel`: the Chat Completions API's tool calls, through the `openai` SDK.

OpenAI itself, vLLM, ollama, the llama.cpp server and LM Studio all speak this wire format. The tools go out as
strict function tools by default (OpenAI's structured outputs: the server constrains the arguments to the schema;
servers without it ignore the flag and bt_pour's validation still checks every argument): strict mode needs every
property listed as required, so an optional one is sent as nullable and a null the model gives for it is dropped
again before the loop sees it. Timeouts, rate limits, API errors, a server that cannot be reached and refusals
become `ModelError`s; arguments that are not a JSON object come back as a malformed call (arguments None).
"""

from __future__ import annotations

import copy
import json
from typing import Any

import openai

from bt_pour.semantic.chat import ModelError, ModelRefused, ModelTurn, ToolCall

DEFAULT_MODEL = "gpt-4o-mini"
_DROP = ("default", "title", "$schema")  # keywords strict mode does not take (the loop's validation keeps them)


def strict_schema(schema: dict[str, Any]) -> dict[str, Any]:
    """A JSON schema in the form strict function tools need: closed objects, every property required, the
    optional ones nullable."""
    out = {k: v for k, v in copy.deepcopy(schema).items() if k not in _DROP}
    for key in ("anyOf", "oneOf", "allOf"):
        if key in out:
            out[key] = [strict_schema(s) for s in out[key]]
    if "items" in out and isinstance(out["items"], dict):
        out["items"] = strict_schema(out["items"])
    if out.get("type") == "object" or "properties" in out:
        props = out.get("properties", {})
        required = set(out.get("required", []))
        out["properties"] = {
            name: (strict_schema(p) if name in required else _nullable(strict_schema(p))) for name, p in props.items()
        }
        out["required"] = list(props)
        out["additionalProperties"] = False
    return out


def _nullable(schema: dict[str, Any]) -> dict[str, Any]:
    variants = schema.get("anyOf")
    if variants is not None and any(v.get("type") == "null" for v in variants):
        return schema
    described = {"description": schema["description"]} if "description" in schema else {}
    return {"anyOf": [schema, {"type": "null"}], **described}


class OpenAIChat:
    """Conversations with a model behind an OpenAI-compatible Chat Completions endpoint."""

    def __init__(
        self,
        client: openai.OpenAI,
        model: str = DEFAULT_MODEL,
        max_tokens: int = 1024,
        strict: bool = True,
        temperature: float | None = 0.0,
    ) -> None:
        self.client, self.model, self.max_tokens = client, model, max_tokens
        self.strict = strict  # strict function tools (structured outputs) where the server has them
        self.temperature = temperature  # 0: the most repeatable answers a server gives (not a guarantee)

    @property
    def label(self) -> str:
        """The model's name in results, with the server it runs on."""
        return f"{self.model} (OpenAI-compatible, {self.client.base_url})"

    def open(self, system: str, tools: list[dict[str, Any]], user: str) -> OpenAIConversation:
        """A new conversation."""
        return OpenAIConversation(self, system, tools, user)


class OpenAIConversation:
    """One Chat Completions conversation: the messages so far, one `ask` per turn."""

    def __init__(self, chat: OpenAIChat, system: str, tools: list[dict[str, Any]], user: str) -> None:
        self.chat = chat
        self.messages: list[dict[str, Any]] = [{"role": "system", "content": system}, {"role": "user", "content": user}]
        self.optional = {t["name"]: _optional(t["input_schema"]) for t in tools}
        self.tools = [
            {
                "type": "function",
                "function": {
                    "name": t["name"],
                    "description": t.get("description", ""),
                    "parameters": strict_schema(t["input_schema"]) if chat.strict else t["input_schema"],
                    **({"strict": True} if chat.strict else {}),
                },
            }
            for t in tools
        ]

    def ask(self) -> ModelTurn:
        """The model's next turn."""
        c = self.chat
        extra: dict[str, Any] = {} if c.temperature is None else {"temperature": c.temperature}
        try:
            # tool_choice "auto" is the API's default with tools, said explicitly: some servers (llama-cpp-python's)
            # offer the tools only when it is given
            resp = c.client.chat.completions.create(
                model=c.model,
                messages=self.messages,
                tools=self.tools,
                tool_choice="auto",
                max_tokens=c.max_tokens,
                **extra,
            )
        except openai.APITimeoutError:
            raise ModelError("ExecutionFailed", "the model did not answer in time") from None
        except openai.RateLimitError:
            raise ModelError("Busy", "the model's rate limit was reached; try again later") from None
        except openai.APIStatusError as exc:
            raise ModelError("ExecutionFailed", f"the model API answered {exc.status_code}") from None
        except openai.APIConnectionError:
            raise ModelError("ExecutionFailed", f"the model server at {c.client.base_url} cannot be reached") from None
        except openai.APIError as exc:
            raise ModelError("ExecutionFailed", f"the model API failed ({type(exc).__name__})") from None
        if not resp.choices:
            raise ModelError("ExecutionFailed", "the model server answered without a choice")
        choice = resp.choices[0]
        msg = choice.message
        if getattr(msg, "refusal", None) or choice.finish_reason == "content_filter":
            raise ModelRefused("Cancelled", f"the model declined: {msg.refusal or 'content filter'}")
        raw = list(msg.tool_calls or [])
        calls = [ToolCall(t.id, t.function.name, self._arguments(t.function.name, t.function.arguments)) for t in raw]
        sent: dict[str, Any] = {"role": "assistant", "content": msg.content}
        if raw:  # the calls go back as the server sent them (a malformed one too: its result says what was wrong)
            sent["tool_calls"] = [
                {"id": t.id, "type": "function", "function": t.function.model_dump(include={"name", "arguments"})}
                for t in raw
            ]
        self.messages.append(sent)
        usage = resp.usage
        tokens = {"input": getattr(usage, "prompt_tokens", None), "output": getattr(usage, "completion_tokens", None)}
        return ModelTurn(calls, msg.content or "", choice.finish_reason, tokens)

    def _arguments(self, name: str, raw: str | None) -> dict[str, Any] | None:
        """The call's arguments as an object (None if they are not one); nulls strict mode forced on optional
        properties dropped."""
        try:
            args = json.loads(raw or "")
        except json.JSONDecodeError:
            return None
        if not isinstance(args, dict):
            return None
        optional = self.optional.get(name, set())
        return {k: v for k, v in args.items() if not (v is None and k in optional)}

    def answer(self, results: list[tuple[ToolCall, str, bool]]) -> None:
        """The turn's tool results, one `tool` message per call (an error says so: the format has no flag)."""
        for call, text, err in results:
            content = f"error: {text}" if err else text
            self.messages.append({"role": "tool", "tool_call_id": call.id, "content": content})


def _optional(schema: dict[str, Any]) -> set[str]:
    return set(schema.get("properties", {})) - set(schema.get("required", []))
