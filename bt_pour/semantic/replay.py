"""Recorded model exchanges answered again, offline and deterministically: a replay `ChatModel`.

Every exchange a model loop makes is recorded (`bt_pour.semantic.exchange`: the prompt hash of the conversation in
its neutral form, the calls and text of the answer, or the error). A replay keeps the same neutral transcript of
its own conversation and, at each turn, gives the recorded answer whose prompt hash is the hash of what it is
asked now; the k-th time one prompt is asked it gives the k-th answer recorded for it. A prompt no record matches
(another system prompt, other tools, another scene or instruction, a tool result that came out differently) is
refused with a structured failure, so nothing acts on an answer given to a different question. No model is asked.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from bt_pour.semantic.chat import ModelError, ModelRefused, ModelTurn, ToolCall
from bt_pour.semantic.exchange import Transcript, turn_of


class ReplayError(Exception):
    """The recording cannot be read (a missing file, a line that is not JSON): names the file and line."""


def exchanges_in(records: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """The model exchanges among records: audit records with an `exchange`, or trial records' `model_exchanges`."""
    out: list[dict[str, Any]] = []
    for rec in records:
        if isinstance(rec.get("model_exchanges"), list):
            out += [r for r in rec["model_exchanges"] if isinstance(r, dict) and r.get("exchange")]
        elif rec.get("exchange") and rec.get("prompt_sha256"):
            out.append(rec)
    return out


def read_records(path: str | Path) -> list[dict[str, Any]]:
    """Every JSON line of a file, or of every *.jsonl file in a folder (sorted by name)."""
    p = Path(path)
    if not p.exists():
        raise ReplayError(f"{p}: no such file or folder of recorded exchanges")
    files = sorted(p.glob("*.jsonl")) if p.is_dir() else [p]
    out: list[dict[str, Any]] = []
    for f in files:
        for n, line in enumerate(f.read_text().splitlines(), 1):
            if not line.strip():
                continue
            try:
                doc = json.loads(line)
            except json.JSONDecodeError as exc:
                raise ReplayError(f"{f}:{n}: not a JSON record ({exc.msg})") from None
            if isinstance(doc, dict):
                out.append(doc)
    return out


class ExchangeStore:
    """Recorded answers by prompt hash, each handed out once, in recorded order."""

    def __init__(self, exchanges: Iterable[dict[str, Any]], source: str = "recorded exchanges") -> None:
        self.source = source
        self.answers: dict[str, list[dict[str, Any]]] = {}
        self.models: list[str] = []
        for rec in exchanges:
            self.answers.setdefault(str(rec["prompt_sha256"]), []).append(rec)
            if rec.get("model") and rec["model"] not in self.models:
                self.models.append(str(rec["model"]))
        self.given: dict[str, int] = {}

    @classmethod
    def load(cls, path: str | Path) -> ExchangeStore:
        """The exchanges recorded in an audit log, a trial log, or a folder of them."""
        return cls(exchanges_in(read_records(path)), str(path))

    def take(self, prompt_sha256: str) -> dict[str, Any]:
        """The next recorded answer to this prompt (ModelError if there is none)."""
        recorded = self.answers.get(prompt_sha256, [])
        k = self.given.get(prompt_sha256, 0)
        if k >= len(recorded):
            why = (
                f"answered {len(recorded)} time(s) in the recording, asked again"
                if recorded
                else "no recorded exchange has this prompt hash: the recording is of a different prompt (system "
                "prompt, tools, scene, instruction or a tool's result)"
            )
            raise ModelError("PreconditionFailed", f"replay of {self.source}: prompt {prompt_sha256[:16]}: {why}")
        self.given[prompt_sha256] = k + 1
        return recorded[k]


class ReplayChat:
    """A `ChatModel` that answers from recorded exchanges only."""

    def __init__(self, store: ExchangeStore) -> None:
        self.store = store

    @property
    def label(self) -> str:
        """Names what is replayed: the recorded model, and that no model was asked."""
        recorded = ", ".join(self.store.models) or "a model"
        return f"replay of {recorded} (recorded exchanges from {self.store.source}; no model asked)"

    def open(self, system: str, tools: list[dict[str, Any]], user: str) -> ReplayConversation:
        """A new conversation."""
        return ReplayConversation(self.store, Transcript(system, tools, user))


class ReplayConversation:
    """One replayed conversation: the neutral transcript so far, the recorded answer to each prompt."""

    def __init__(self, store: ExchangeStore, transcript: Transcript) -> None:
        self.store, self.neutral = store, transcript

    def ask(self) -> ModelTurn:
        """The recorded answer to the conversation as it stands (its error or refusal, if that was recorded)."""
        rec = self.store.take(self.neutral.sha256())
        if rec.get("exchange") == "refusal":
            raise ModelRefused(str(rec.get("result") or "Cancelled"), str(rec.get("message") or "declined"))
        if rec.get("exchange") == "error":
            raise ModelError(str(rec.get("result") or "ExecutionFailed"), str(rec.get("message") or "model error"))
        turn = turn_of(rec)
        self.neutral.add_turn(turn)
        return turn

    def answer(self, results: list[tuple[ToolCall, str, bool]]) -> None:
        """The results, into the transcript the next prompt hash is taken over."""
        self.neutral.add_results(results)
