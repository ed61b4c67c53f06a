"""Model exchanges as data: the conversation a model saw, its prompt hash, and the audit record of one turn.

Both model loops (the resolver's and the no-task-graph sequencer's) keep a `Transcript` of their conversation in
one neutral form, whatever the wire format of the model behind it (Messages API, Chat Completions, an embedded
model, a replay), and record every turn with `answer_record` / `error_record`. The prompt hash is taken over that
neutral form, so a recording made with one backend can be replayed by another (`bt_pour.semantic.replay`) and a
changed prompt (system prompt, tools, scene, instruction, a tool's result) is told apart from the recorded one.
Two kinds of value differ on every run without changing what the model is told, and are masked in the hash only:
the scene revision's identity (a random uid and a process-wide counter) and measured computing times.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass, field
from typing import Any

from bt_pour.semantic.chat import ModelTurn, ToolCall

# A scene revision as `str(SceneRevision)` prints it: a 12-hex-digit uid and a counter.
_REVISION = re.compile(r"\b[0-9a-f]{12}:\d+\b")
# A measured time in a JSON result: planning_time_s, execution_time_s, wall_time_s, wall_s, cpu_s, elapsed_s ...
_MEASURED = re.compile(r'("(?:[a-z_]*_)?(?:time|wall|cpu|elapsed)(?:_[a-z]+)*_s"\s*:\s*)-?[0-9.]+(?:[eE][-+]?\d+)?')


def mask(text: str) -> str:
    """The text as the prompt hash sees it: revision identities and measured times replaced by placeholders."""
    return _MEASURED.sub(r"\1 0", _REVISION.sub("<revision>", text))


def answer_of(turn: ModelTurn) -> dict[str, Any]:
    """What the model said in a turn, as data (the part of a turn a later prompt carries)."""
    return {"calls": [{"id": c.id, "name": c.name, "input": c.arguments} for c in turn.calls], "text": turn.text}


def turn_of(record: dict[str, Any]) -> ModelTurn:
    """The turn an answer record holds (the replay's answer)."""
    calls = [
        ToolCall(str(c.get("id")), str(c.get("name")), c.get("input") if isinstance(c.get("input"), dict) else None)
        for c in record.get("tool_calls") or []
    ]
    return ModelTurn(calls, str(record.get("text") or ""), record.get("stop_reason"), dict(record.get("tokens") or {}))


@dataclass
class Transcript:
    """One conversation in neutral form: the system prompt, the tools, the first message, then turns and results."""

    system: str
    tools: list[dict[str, Any]]
    user: str
    steps: list[dict[str, Any]] = field(default_factory=list)

    def add_turn(self, turn: ModelTurn) -> None:
        """The model's turn (its calls and text)."""
        self.steps.append({"model": answer_of(turn)})

    def add_results(self, results: list[tuple[ToolCall, str, bool]]) -> None:
        """The results sent back for a turn's calls."""
        self.steps.append({"results": [{"id": c.id, "text": text, "error": err} for c, text, err in results]})

    def sha256(self) -> str:
        """The prompt hash of the conversation so far (what the model is asked next)."""
        steps = [
            {"results": [{**r, "text": mask(r["text"])} for r in s["results"]]} if "results" in s else s
            for s in self.steps
        ]
        doc = {"system": self.system, "tools": self.tools, "user": mask(self.user), "steps": steps}
        return hashlib.sha256(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()


def answer_record(
    backend: str, label: str, prompt_sha256: str, turn: ModelTurn, tools: list[dict[str, Any]]
) -> dict[str, Any]:
    """The audit record of one answered turn: enough to replay it (calls with ids and inputs, text) and to count
    it (tokens, stop reason)."""
    return {
        "tool": backend,
        "model": label,
        "exchange": "answer",
        "prompt_sha256": prompt_sha256,
        "tools_offered": [t["name"] for t in tools],
        "tool_calls": answer_of(turn)["calls"],
        "text": turn.text,
        "stop_reason": turn.stop_reason,
        "tokens": turn.usage,
        "result": "ok",
    }


def error_record(
    backend: str, label: str, prompt_sha256: str, code: str, message: str, refused: bool = False
) -> dict[str, Any]:
    """The audit record of a turn the model could not give (timeout, rate limit, API error) or declined."""
    return {
        "tool": backend,
        "model": label,
        "exchange": "refusal" if refused else "error",
        "prompt_sha256": prompt_sha256,
        "result": code,
        "message": message,
    }
