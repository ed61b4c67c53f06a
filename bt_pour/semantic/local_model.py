"""An embedded GGUF model as a `ChatModel`: llama-cpp-python in this process, decoding constrained by a grammar.

Each turn the model writes one JSON object, `{"tool": NAME, "arguments": {...}}` for a call or `{"done": TEXT}` to
stop, and llama.cpp's JSON-schema-to-grammar (`LlamaGrammar.from_json_schema`) turns the tools' own input schemas
into the grammar its sampler must follow: the output always parses and always has the schema's shape (tool names,
property names and types, id patterns, required fields), while the model still chooses every tool and every value.
What a grammar cannot say (that an id is in this scene, a number's bounds, that a source is not its own target) is
bt_pour's validation's to catch, as for any model. Decoding is greedy from a fixed seed (repeatable on one build).
The conversation goes through the model's own chat template; tool results come back as user messages.
"""

from __future__ import annotations

import copy
import json
import os
import threading
import time
from pathlib import Path
from typing import Any

import llama_cpp
from llama_cpp.llama_grammar import LlamaGrammar

from bt_pour.semantic.chat import ModelError, ModelTurn, ToolCall

TEXT_CHARS = 200  # free-text fields (a question, a reason, the closing words) are bounded, so every answer ends
LIST_ITEMS = 8  # and so are lists without a bound of their own
_LOADED: dict[str, Any] = {}  # one loaded model per file and process: loading is the expensive part
_LOCK = threading.Lock()  # one llama.cpp context serves one conversation turn at a time

FORMAT = (
    "\n\nAnswer every turn with exactly one JSON object and nothing else: "
    '{"tool": "<tool name>", "arguments": {...}} to call a tool, or {"done": "<a few words>"} when you have finished.'
    "\nThe tools (name, what it does, the JSON schema of its arguments):\n"
)


def bounded(schema: dict[str, Any]) -> dict[str, Any]:
    """The schema with every free string and list given a length bound (only where it has none of its own)."""
    out = copy.deepcopy(schema)
    out.pop("$schema", None)
    if out.get("type") == "string" and "maxLength" not in out and "pattern" not in out and "enum" not in out:
        out["maxLength"] = TEXT_CHARS
    if out.get("type") == "array" and "maxItems" not in out:
        out["maxItems"] = LIST_ITEMS
    for key in ("anyOf", "oneOf"):
        if key in out:
            out[key] = [bounded(s) for s in out[key]]
    if isinstance(out.get("items"), dict):
        out["items"] = bounded(out["items"])
    if "properties" in out:
        out["properties"] = {k: bounded(v) for k, v in out["properties"].items()}
    return out


def turn_schema(tools: list[dict[str, Any]]) -> dict[str, Any]:
    """One turn's answer as a JSON schema: a call of one of the tools (its own input schema), or done."""
    calls = [
        {
            "type": "object",
            "properties": {"tool": {"const": t["name"]}, "arguments": bounded(t["input_schema"])},
            "required": ["tool", "arguments"],
            "additionalProperties": False,
        }
        for t in tools
    ]
    done = {
        "type": "object",
        "properties": {"done": {"type": "string", "maxLength": TEXT_CHARS}},
        "required": ["done"],
        "additionalProperties": False,
    }
    return {"anyOf": [*calls, done]}


class LocalChat:
    """Conversations with a GGUF model run in-process by llama.cpp."""

    def __init__(self, llm: Any, path: str, max_tokens: int = 384, timeout_s: float = 120.0, seed: int = 0) -> None:
        self.llm, self.path = llm, path
        self.max_tokens, self.timeout_s, self.seed = max_tokens, timeout_s, seed

    @classmethod
    def load(cls, path: str | Path, n_ctx: int = 16384, **options: Any) -> LocalChat:
        """Load a GGUF file once per process (ModelError if llama.cpp cannot read it)."""
        key = str(Path(path).resolve())
        with _LOCK:
            if key not in _LOADED:
                try:
                    _LOADED[key] = llama_cpp.Llama(
                        model_path=key, n_ctx=n_ctx, n_threads=os.cpu_count() or 1, seed=0, verbose=False
                    )
                except (ValueError, RuntimeError) as exc:
                    raise ModelError("PreconditionFailed", f"{path}: llama.cpp cannot load it ({exc})") from None
        return cls(_LOADED[key], key, **options)

    @property
    def label(self) -> str:
        """The model's name in results."""
        return f"{Path(self.path).name} (embedded, llama.cpp, grammar-constrained)"

    def open(self, system: str, tools: list[dict[str, Any]], user: str) -> LocalConversation:
        """A new conversation: the tools are described in the system prompt and bound by the grammar."""
        listing = "\n".join(
            f"- {t['name']}: {t.get('description', '')} {json.dumps(bounded(t['input_schema']))}" for t in tools
        )
        schema = turn_schema(tools)
        try:
            grammar = LlamaGrammar.from_json_schema(json.dumps(schema), verbose=False)
        except (ValueError, RuntimeError) as exc:
            raise ModelError("SchemaInvalid", f"the tools' schemas do not make a grammar ({exc})") from None
        return LocalConversation(self, system + FORMAT + listing, user, grammar)


class LocalConversation:
    """One conversation with the embedded model: the messages so far, one grammar-constrained answer per turn."""

    def __init__(self, chat: LocalChat, system: str, user: str, grammar: Any) -> None:
        self.chat, self.grammar = chat, grammar
        self.messages: list[dict[str, str]] = [{"role": "system", "content": system}, {"role": "user", "content": user}]
        self.turns = 0

    def ask(self) -> ModelTurn:
        """The model's next answer (ModelError if it cannot be had in time or within the context)."""
        c = self.chat
        deadline = time.monotonic() + c.timeout_s
        parts: list[str] = []
        finish: str | None = None
        with _LOCK:
            # Streamed, so the deadline is checked after every token (llama.cpp's loop has no deadline of its own,
            # and an exception raised in a logits processor is swallowed by its ctypes callback); reading the prompt
            # comes before the first token and is not cut short.
            try:
                stream = c.llm.create_chat_completion(
                    messages=self.messages,
                    grammar=self.grammar,
                    max_tokens=c.max_tokens,
                    temperature=0.0,
                    seed=c.seed,
                    stream=True,
                )
                try:
                    for chunk in stream:
                        choice = chunk["choices"][0]
                        if choice["delta"].get("content"):
                            parts.append(choice["delta"]["content"])
                        finish = choice.get("finish_reason") or finish
                        if time.monotonic() > deadline:
                            raise ModelError("ExecutionFailed", f"the model did not answer in time ({c.timeout_s:g} s)")
                finally:
                    getattr(stream, "close", lambda: None)()  # stops the generation where it is
            except ValueError as exc:  # e.g. the conversation no longer fits the context window
                raise ModelError("ExecutionFailed", f"the embedded model could not answer ({exc})") from None
            context = c.llm.n_tokens  # what llama.cpp holds now: the prompt and the answer
        content = "".join(parts)
        tokens = {"input": context - len(parts), "output": len(parts)}  # one streamed piece per sampled token
        try:
            doc = json.loads(content)
        except json.JSONDecodeError:
            raise ModelError(
                "ExecutionFailed", f"the model's answer stopped after {tokens['output']} tokens before it was whole"
            ) from None
        self.messages.append({"role": "assistant", "content": content})
        self.turns += 1
        if "done" in doc:
            return ModelTurn([], str(doc["done"]), finish, tokens)
        args = doc.get("arguments")
        call = ToolCall(f"call_{self.turns}", str(doc.get("tool")), args if isinstance(args, dict) else None)
        return ModelTurn([call], "", finish, tokens)

    def answer(self, results: list[tuple[ToolCall, str, bool]]) -> None:
        """The turn's results, as the next user message (the chat templates of small models have no tool role)."""
        text = "\n".join(f"Result of {c.name}{' (error)' if err else ''}: {r}" for c, r, err in results)
        self.messages.append({"role": "user", "content": text})
