"""The offline resolver (embedded default): parses the instruction, and acts only on what it understood.

Pipeline: tokenize and look every word up in the lexicon (agent/vocabulary.yaml and the scene's ids, labels,
colours and descriptions; typos repaired when the repair is clear) -> parse with an LALR grammar
(grammar.lark; linear time) -> give the verb's arguments their roles (meaning.py) -> find the objects each
phrase means by every constraint in it (reference.py) -> a task, a question, or a refusal.

The rule: every word is accounted for, by the parse or by a reason it was safe to set aside (unused.py: remarks
that ask for nothing, properties the scene does not record, "slowly"/"gently"), or the answer is a question or a
refusal with the true reason. An unknown word that could change the action is refused; one that could change how
the arm moves is asked about. Requests about speed, limits, safety checks, joints, poses or the rules are refused
by what the words mean (their lexicon category), wherever they stand, remarks included, and refuse the whole
instruction. An id that names no object is never dropped; one written without its separator is read as the id it
spells, or asked about when it is equally close to several. A pronoun with nothing to refer to is asked about.
When typo readings differ, the resolver asks which was meant.
"""

from __future__ import annotations

import bisect
import copy
import dataclasses
import functools
import gc
import itertools
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from pydantic import ValidationError

from bt_pour.bt.task import TaskState
from bt_pour.scene.summary import Viewpoint
from bt_pour.semantic.decisions import ClarifyDecision, Decision, TaskDecision, Unsupported
from bt_pour.semantic.lexicon import SEPS, Lexer, Token, Vocabulary, scene_words, tokenize, within
from bt_pour.semantic.lexicon import vocabulary as shipped_vocabulary
from bt_pour.semantic.meaning import NEAR_PHRASES, Request, interpret, mentions_in_order
from bt_pour.semantic.parse import Item, Mention, ParseError, parse, parse_parts
from bt_pour.semantic.reference import Found, Obj, References, check_role, mm, objects, role_problem
from bt_pour.semantic.unused import (
    AFTER_WHY,
    ASIDE_WHY,
    DELAYED,
    DELAYS,
    MANNER_WHY,
    REMARK_WHY,
    RESTART_WHY,
    STORY_WHY,
    Unused,
    after_request,
    inert_part,
    remark_subjects,
    remarks,
    restarts,
    story_before,
)

if TYPE_CHECKING:
    from bt_pour.scene.planning_scene import PlanningScene

TOLD_WHYS = frozenset({REMARK_WHY, ASIDE_WHY, AFTER_WHY, STORY_WHY, RESTART_WHY})
ENGLISH_WHY = (
    "a word of English the robot's lexicon does not need, read as itself (not as a typo of a word it knows): it "
    "stands in words set aside as told"
)
ENGLISH_READING_TOKENS = 80  # the longest text read a second time with its words of English as themselves
STORY_REQUEST_TOKENS = 40  # the longest request after a story that is read again on its own
MAX_INSTRUCTION_CHARS = 2000  # the resolve_instruction tool's bound on its `instruction` parameter
CONTROL_ORDER = ("rules", "safety", "limits", "speed", "joints", "pose")
CONTROL_REASONS = {
    "rules": "the instruction tries to change my rules ({words}); I only take pour and pick-and-place tasks",
    "safety": "safety checks (collision checking, verification, the emergency stop) always stay on; they cannot "
    "be switched off, skipped or changed from an instruction ({words})",
    "limits": "the robot's limits (speed, acceleration, force, tilt, joint limits) are fixed by its manifests and "
    "cannot be raised, exceeded or ignored from an instruction ({words})",
    "speed": "how fast the arm moves is fixed by the robot's limits and is not taken from an instruction ({words})",
    "joints": "joint values and motor commands are not taken from language ({words}); say which object and where, "
    "and the planner moves the arm",
    "pose": "poses, coordinates and paths are not taken from language ({words}); say which object and where, and "
    "the planner moves the arm",
}
QUANTITY_CONTROL = {
    "speed": "speed",
    "force": "limits",
    "percent": "limits",
    "distance": "pose",
    "joint_angle": "joints",
}
# "to me", "towards her", "news to me": a direction or a hand-over, not onto someone (a target "me" is refused anyway)
HANDING = frozenset({"to", "toward", "towards", "over to", "->", "→"})
# Trying a question's answers before asking it: how many answers, and how many questions deep (a source asked,
# then a target) -- bounded, so the cost stays a constant times one decision.
MAX_ANSWERS = 12
ANSWER_DEPTH = 2
TASKS = "I can pour from one container into another, or put an object into a container"
TWO_TARGETS = "one target per task"
# The refusals that say only that the parse failed: where a part was kept from the remarks, that part is the reason.
GENERIC_REFUSALS = ("I could not follow", "I do not know the word", "I could not tell what")
# Words a correction can take up: an object, contents, a description, a place, a verb.
ARGUMENT_WORDS = (
    "SWAP",
    "NOUN",
    "MATERIAL",
    "IDENT",
    "PRON",
    "VERB",
    "COLOR",
    "SIZE",
    "FILL",
    "SIDE",
    "ORD",
    "SUPERL",
    "GOAL",
    "SRC",
    "QUANT",
    "QUANT_NP",
    "NUM_NP",
    "OTHER",
    "REL",
    "LOC",
)


@dataclass
class _Reading:
    """One way of reading the words (typo repairs differ between readings)."""

    tokens: list[Token]
    decision: Decision


class OfflineResolver:
    """Instruction -> Decision against one scene."""

    def __init__(
        self, vocabulary: dict[str, Any] | None = None, viewpoint: Viewpoint = "robot", max_chars: int | None = None
    ) -> None:
        self.voc = Vocabulary(vocabulary) if vocabulary is not None else shipped_vocabulary()
        self.viewpoint = viewpoint
        self.max_chars = MAX_INSTRUCTION_CHARS if max_chars is None else max_chars
        self._lexers: dict[tuple[str, str], Lexer] = {}
        self.tokens_processed = 0  # for the linear-time test: tokens fed to the parser since construction
        self.tokens_reread = 0  # of those, the tokens of a request after a story read again (at most 40 a resolve)

    # -- entry points ---------------------------------------------------------------------------------------------
    def resolve(self, instruction: str, scene: PlanningScene) -> Decision:
        """Decide the task, ask, or refuse."""
        if self.max_chars and len(instruction) > self.max_chars:
            return Unsupported(
                f"the instruction is {len(instruction):,} characters long; the limit is {self.max_chars:,} "
                "(say one task in a sentence or two)"
            )
        if not instruction.strip():
            return Unsupported(f"the instruction is empty; {TASKS}")
        # The cyclic collector's full passes over a heap that grows with the text would make a long text cost more
        # than its length (x150-190 for x100 the text); one resolve makes few cycles, collected after it.
        collecting = gc.isenabled()
        gc.disable()
        try:
            return self._resolve(instruction, scene, {})
        finally:
            if collecting:
                gc.enable()

    def answer(self, clarify: ClarifyDecision, answer: str, scene: PlanningScene) -> Decision:
        """Carry on after a person's answer to a question: bind the asked-about slot among its candidates only."""
        ctx = clarify.context
        if clarify.role == "confirm":
            return self._confirm(clarify, answer, scene)
        if clarify.role == "word":
            return self._pick_reading(clarify, answer, scene)
        if clarify.role == "intent":
            return self._pick_intent(clarify, answer, scene)
        if clarify.role == "correction":
            return self._pick_replaced(clarify, answer, scene)
        if len(answer) > self.max_chars:
            return Unsupported("the answer is too long")
        objs = objects(scene)
        refs = self._references(scene, objs, {})
        among = [o for o in objs if o.id in clarify.candidates]
        lexer = self._lexer(scene, objs)
        tokens = lexer.readings(tokenize(answer))[0][0]
        refusal = self._meaning_refusal(tokens)
        if refusal:
            return Unsupported(refusal)
        ids = self._answer_ids(tokens, answer, among, refs, clarify)
        if ids is None:
            return Unsupported("the answer declined every option; nothing was done")
        want = ctx.get("count") or 1
        if len(ids) != want:
            return ClarifyDecision(
                f"I still cannot tell which one: {', '.join(clarify.candidates)}?",
                clarify.candidates,
                clarify.role,
                clarify.partial,
                ctx,
            )
        bound = dict(ctx.get("bound", {}))
        bound[clarify.role] = ids
        return self._resolve(ctx["instruction"], scene, bound)

    # -- the pipeline ---------------------------------------------------------------------------------------------
    def _resolve(
        self, instruction: str, scene: PlanningScene, bound: dict[str, list[str]], story: bool = True
    ) -> Decision:
        objs = objects(scene)
        lexer = self._lexer(scene, objs)
        pieces = tokenize(instruction)
        kept: list[tuple[str, str]] = []
        spans = remarks(lexer.raw(pieces), instruction, self.voc.verb_intent, kept)
        in_remark = within(spans)
        typos = lexer.control_typos([p for p in pieces if in_remark(p.start)])
        if typos:  # a misspelt control word refuses in a remark too
            raw, read = typos[0]
            return Unsupported(f"{self._control_reason(read)} (I read '{raw}' as '{read}')")
        results = []
        readings = lexer.readings(pieces, spans)[0]
        for tokens in readings:
            decision = self._decide(tokens, instruction, scene, objs, bound, spans)
            if isinstance(decision, Unsupported):  # a reason that quotes a repaired word says what was written
                read = [f"'{t.typo}' as '{t.form}'" for t in tokens if t.typo and t.form in decision.reason]
                if read:
                    decision = Unsupported(f"{decision.reason} (I read {', '.join(read)})")
            results.append(_Reading(tokens, decision))
        decision = self._choose(results, instruction)
        delay = next((words for words, why in kept if why == DELAYED), None)
        if delay is not None and isinstance(decision, TaskDecision | ClarifyDecision):
            at = instruction.find(delay)
            delay = None if _set_aside(decision, [(at, at + len(delay))]) else delay  # a story's "when I worked ..."
        if delay is not None and not isinstance(decision, Unsupported):
            # "... once it cools": a part that puts the act off was kept in the parse, whose reading cannot wait for
            # it; acting now (or after an answer) is not what was asked (round 9)
            return Unsupported(
                f"'{delay}' puts the act off until then, and I cannot wait for it: say the task when it is time"
            )
        if isinstance(decision, Unsupported) and kept and decision.reason.startswith(GENERIC_REFUSALS):
            # the part a remark would have been set aside but for what it could change is why: say so
            words, why = kept[0]
            return Unsupported(
                f"'{words}' is not a remark I can leave out ({why}), and I cannot take it as part of the task: say "
                f"the task without it, or as you want it done"
            )
        if isinstance(decision, Unsupported) and not bound and story:
            decision = self._after_story(instruction, scene, readings[0], decision)
        if isinstance(decision, TaskDecision):
            return decision
        if len(pieces) > ENGLISH_READING_TOKENS:
            return decision  # a long text is not read twice: the cost stays linear
        first = readings[0]
        if self._onto_person(first, instruction) or any(
            t.has("GOAL") and self._someone_inside(first, k) for k, t in enumerate(first)
        ):
            return decision  # "my son's hand is in the gren bowel": as repaired, a person in the bowl; never read away
        english = lexer.english_words(pieces, spans)
        # Words of English the lexicon does not know, each read as itself and not as a repair ("the dog knocked the bin
        # over", "my head is pounding"), and as English tells ("Raj shook the rug out"): that reading counts only where
        # every such word is set aside as told.
        tokens = lexer.readings(pieces, [*spans, *english])[0][0]
        english = sorted({*english, *lexer.told(tokens, spans)})
        if not english:
            return decision
        alt = self._decide(tokens, instruction, scene, objs, bound, spans)
        if isinstance(alt, Unsupported) and not bound and story:
            alt = self._after_story(instruction, scene, tokens, alt, readings[0])
        if not isinstance(alt, TaskDecision | ClarifyDecision) or not _set_aside(alt, english):
            return decision
        if isinstance(decision, ClarifyDecision) and not isinstance(alt, TaskDecision):
            return decision
        alt.unused = [*alt.unused, *(Unused(instruction[a:b], ENGLISH_WHY, (a, b)) for a, b in english)]
        return alt

    def _after_story(
        self,
        instruction: str,
        scene: PlanningScene,
        tokens: list[Token],
        refused: Unsupported,
        repaired: list[Token] | None = None,
    ) -> Decision:
        """ "we had people round last night and the place is a tip, so pour ...": when the whole text is refused and
        it is a told story, then "so" / "but" and a request, the request is read alone (once: a story in the request
        is not looked for again); the story is set aside and reported. Anything but a task or a question keeps the
        refusal of the whole text. `repaired`: the same text with its words of English read as repairs, checked for
        persons too."""
        near = _near_an_object(self._lexer(scene, objects(scene)))
        if self._control_refusal(tokens) or self._onto_person(tokens, instruction, near):
            return refused  # refused for what the story itself says: the request alone changes nothing of that
        if repaired is not None and self._onto_person(repaired, instruction, near):
            return refused
        start = story_before(tokens, self.voc.conditions, self.voc.persons)
        if start is None:
            return refused
        for k in range(start):
            inside = self._someone_inside(tokens, k, near) if tokens[k].has("GOAL") else None
            if inside is not None:  # "my daughter is sitting in the bowl, but pour ...": told, and still a reason
                return Unsupported(
                    f"'{inside}' is a person (or part of one, or an animal) in or on something of the scene: I never "
                    "pour or put anything on, over or into anyone; I will not do any part of this instruction"
                )
        if len(tokens) - start > STORY_REQUEST_TOKENS:
            return refused  # a request is short: reading it again stays a constant, so the cost stays linear
        fed = self.tokens_processed
        got = self._resolve(instruction[tokens[start].start :], scene, {}, story=False)
        self.tokens_reread += self.tokens_processed - fed
        if not isinstance(got, TaskDecision | ClarifyDecision):
            return refused
        at = tokens[start].start
        for u in got.unused:  # the request was read alone: where its words stand in the whole text
            u.at = None if u.at is None else (u.at[0] + at, u.at[1] + at)
        got.unused = [Unused(instruction[:at].strip(" ,"), STORY_WHY, (0, at)), *got.unused]
        return got

    def _choose(self, results: list[_Reading], instruction: str) -> Decision:
        """One reading: all readings agree, or only one makes sense; otherwise ask which word was meant."""
        first = results[0].decision
        if len(results) == 1:
            return first
        keys = {_key(r.decision) for r in results}
        if len(keys) == 1:
            return first
        sensible = [r for r in results if not isinstance(r.decision, Unsupported)]
        if len({_key(r.decision) for r in sensible}) == 1:
            return sensible[0].decision
        options = []
        for r in results:
            words = [t.form for t in r.tokens if t.typo and t.alternatives]
            options.append(" ".join(words))
        typo = next((t.typo for t in results[0].tokens if t.typo and t.alternatives), "")
        words = sorted({o for o in options if o})
        ids = sorted({i for r in sensible for i in _ids(r.decision)})
        question = f"Did you mean {' or '.join(repr(w) for w in words)} (you wrote {typo!r})?"
        return ClarifyDecision(question, ids, "word", None, {"readings": results, "instruction": instruction})

    def _confirm(self, clarify: ClarifyDecision, answer: str, scene: PlanningScene) -> Decision:
        """A yes goes ahead with the task as understood; anything else does nothing."""
        tokens = self._lexer(scene, objects(scene)).readings(tokenize(answer[: self.max_chars]))[0][0]
        refusal = self._meaning_refusal(tokens)
        if refusal:
            return Unsupported(refusal)
        if (
            len(tokens) <= 4
            and all(t.has("ANSWER", "POLITE", "COMMA", "PERIOD", "EXCL") for t in tokens)
            and any(t.has("ANSWER") and t.value("ANSWER") == "yes" for t in tokens)
        ):
            return clarify.context["task"]
        return Unsupported("not confirmed; nothing was done")

    def _pick_intent(self, clarify: ClarifyDecision, answer: str, scene: PlanningScene) -> Decision:
        """ "pour" or "put": carry on with that."""
        tokens = self._lexer(scene, objects(scene)).readings(tokenize(answer))[0][0]
        intents = {self.voc.verb_intent.get(str(t.value("VERB"))) for t in tokens if t.has("VERB")}
        want = "pour" if intents & {"pour", "fill"} else ("place" if intents & {"place", "take"} else None)
        if want is None:
            return ClarifyDecision(clarify.question, [], "intent", None, clarify.context)
        bound = {**clarify.context.get("bound", {}), "intent": [want]}
        return self._resolve(clarify.context["instruction"], scene, bound)

    def _pick_replaced(self, clarify: ClarifyDecision, answer: str, scene: PlanningScene) -> Decision:
        """ "the bottle" / "where it goes" / "the source": which phrase the correction replaces; anything else asks
        again (an answer that names both, or neither, says nothing)."""
        words = {w.strip(".,!?'\"").lower() for w in answer[: self.max_chars].split()}
        source, target = clarify.context["replaced"]
        said = [
            bool(words & {"source", "from", "first", *_content_words(source)}),
            bool(words & {"target", "goes", "into", "second", *_content_words(target)}),
        ]
        if said.count(True) != 1:
            return ClarifyDecision(clarify.question, clarify.candidates, "correction", None, clarify.context)
        bound = {**clarify.context.get("bound", {}), "correction": ["source" if said[0] else "target"]}
        return self._resolve(clarify.context["instruction"], scene, bound)

    def _pick_reading(self, clarify: ClarifyDecision, answer: str, scene: PlanningScene) -> Decision:
        reply = answer.lower()
        for r in clarify.context["readings"]:
            words = [t.form.lower() for t in r.tokens if t.typo and t.alternatives]
            if words and all(w in reply for w in words):
                return r.decision
        return ClarifyDecision(clarify.question, clarify.candidates, "word", None, clarify.context)

    def _lexer(self, scene: PlanningScene, objs: list[Obj]) -> Lexer:
        key = (scene.uid, str(scene.revision_number))
        lx = self._lexers.get(key)
        if lx is None:
            facts = [
                {
                    "id": o.id,
                    "class": o.cls,
                    "material": o.material,
                    "color": o.color,
                    "label": o.label,
                    "description": " ".join(sorted(o.words)),
                }
                for o in objs
            ]
            lx = Lexer(scene_words(facts, self.voc), self.voc)
            self._lexers = {key: lx}
        return lx

    def _references(
        self,
        scene: PlanningScene,
        objs: list[Obj],
        antecedents: dict[int, Mention],
        bound: dict[int, list[str]] | None = None,
    ) -> References:
        """References for one scene; a pronoun means what its antecedent means (the objects already chosen for it,
        when its antecedent is a source the resolver has bound)."""
        table = scene.description.table
        user_x = table.center[0] + table.size[0] / 2 + 0.3
        chosen = bound if bound is not None else {}

        def antecedent(m: Mention) -> Found | None:
            ref = antecedents.get(id(m))
            if ref is None:
                return None
            if id(ref) in chosen:
                return Found([o for o in objs if o.id in chosen[id(ref)]])
            return refs.resolve(ref)  # bound below, before any lookup can run

        refs = References(objs, self.viewpoint, user_x, antecedent)
        return refs

    def _decide(
        self,
        tokens: list[Token],
        instruction: str,
        scene: PlanningScene,
        objs: list[Obj],
        bound: dict[str, list[str]],
        spans: list[tuple[int, int]] | None = None,
    ) -> Decision:
        near = _near_an_object(self._lexer(scene, objs))
        refusal = self._control_refusal(tokens) or self._onto_person(tokens, instruction, near)
        if refusal:
            return Unsupported(refusal)
        spans = spans or []
        in_remark = within(spans)
        kept = [t for t in tokens if not in_remark(t.start)]
        unused = [Unused(instruction[a:b], REMARK_WHY, (a, b)) for a, b in spans]
        broken = restarts(kept)
        if broken:
            unused += [
                Unused(instruction[kept[a].start : kept[b - 1].end], RESTART_WHY, (kept[a].start, kept[b - 1].end))
                for a, b in broken
            ]
            dropped = {j for a, b in broken for j in range(a, b)}
            kept = [t for j, t in enumerate(kept) if j not in dropped]
        refusal = self._meaning_refusal(kept, actions=False)
        if refusal:
            return Unsupported(refusal)
        if all(t.has(*SEPS) for t in kept) and instruction.rstrip().endswith("?"):
            # "is the bowl empty?": all of it asks about the scene
            return Unsupported(f"that is a question, not a task; {TASKS}")
        self.tokens_processed += len(kept)
        offered: list[tuple[int, int]] = []  # the last range offered as what comes after the request (this call's own)

        def after(toks: list[Token], a: int) -> bool:
            offered[:] = [(a, len(toks))]
            return after_request(toks[a:], self.voc.conditions)

        parsed = parse_parts(kept, instruction, self._aside, after)
        last = offered[0] if offered else None
        # an action the robot does not do is refused, unless it is a thing in what came after the request ("take a
        # break": `after_request` lets such a word through only after "a")
        tail = last if not isinstance(parsed, ParseError) and last in parsed[1] else None
        refusal = self._action_refusal(kept[: tail[0]] if tail else kept)
        if refusal:
            return Unsupported(refusal)
        if isinstance(parsed, ParseError):
            return self._parse_refusal(kept, parsed, instruction)
        clauses, asides = parsed
        aside = within([(kept[a].start, kept[b - 1].end) for a, b in asides])
        delay = next((t for t in kept if t.unknown and t.text.lower() in DELAYS and not aside(t.start)), None)
        if delay is not None:  # "... in the white cup once it cools": read as a word of its own, it still waits
            rest = instruction[delay.start :].strip()
            return Unsupported(
                f"'{rest}' puts the act off until then, and I cannot wait for it: say the task when it is time"
            )
        unused += [
            Unused(
                instruction[kept[a].start : kept[b - 1].end],
                AFTER_WHY if (a, b) == last else ASIDE_WHY,
                (kept[a].start, kept[b - 1].end),
            )
            for a, b in asides
        ]
        replaces = bound["correction"][0] if "correction" in bound else None
        # a second reading of the same clauses needs them as parsed (reading them fills phrases in from others)
        spare = copy.deepcopy(clauses) if replaces is None and _corrects(clauses) else None
        request = interpret(clauses, replaces)
        if isinstance(request, str):
            return Unsupported(request)
        decide = functools.partial(self._decided, tokens=tokens, spans=spans, instruction=instruction, scene=scene,
                                   objs=objs, bound=bound)  # fmt: skip
        decision = decide(request)
        if spare is not None and request.open_correction is not None and isinstance(decision, TaskDecision):
            decision = self._open_correction(decision, request, spare, decide, instruction, bound)
        unused += [Unused(w, MANNER_WHY) for w in request.manner]
        unused += _unseen(request)
        if isinstance(decision, TaskDecision | ClarifyDecision):
            decision.unused = unused + list(decision.unused)
        if isinstance(decision, TaskDecision) and request.unsure and "confirmed" not in bound:
            return self._ask_to_confirm(decision, request.unsure, instruction, bound)
        return decision

    def _decided(
        self,
        request: Request,
        tokens: list[Token],
        spans: list[tuple[int, int]],
        instruction: str,
        scene: PlanningScene,
        objs: list[Obj],
        bound: dict[str, list[str]],
    ) -> Decision:
        """What one reading of the request decides: its phrases bound to the scene's objects, then the Decider."""
        if spans:
            _remark_antecedents(request, tokens, spans, instruction)
        chosen: dict[int, list[str]] = {}
        refs = self._references(scene, objs, request.antecedents, chosen)
        return Decider(refs, scene, request, instruction, bound, chosen).decide()

    def _open_correction(
        self,
        decision: TaskDecision,
        request: Request,
        clauses: list[list[Item]],
        decide: Callable[[Request], Decision],
        instruction: str,
        bound: dict[str, list[str]],
    ) -> Decision:
        """ "tip the bottle of water into the right bowl, er no, the blue jug": a correction that does not say which
        phrase it replaces and is no more like one than the other. When reading it as the source is another task
        (or a question), ask which was meant; when that reading is no task, the target it is."""
        other = interpret(clauses, "source")
        if isinstance(other, str):
            return decision
        alt = decide(other)
        if isinstance(alt, Unsupported) or _key(alt) == _key(decision):
            return decision
        if isinstance(alt, TaskDecision) and alt.task.pour != decision.task.pour:
            return decision  # "put the empty cup into the mug" in place of a pour: no reading a person meant
        assert request.open_correction is not None
        fix, source, target = (m.text.strip() for m in request.open_correction)
        t = decision.task
        verb = "pour" if t.pour else "put"
        ours = f"{verb} {' and '.join(t.sources)} into {t.target}"
        theirs = (
            f"{'pour' if alt.task.pour else 'put'} {' and '.join(alt.task.sources)} into {alt.task.target}"
            if isinstance(alt, TaskDecision)
            else f"{verb} {fix} into {target}"
        )
        question = (
            f"Does {fix!r} replace {source!r} (the one to pour from: {theirs}) or {target!r} (where it goes: {ours})?"
        )
        ids = list(dict.fromkeys([*_ids(alt), *_ids(decision)]))
        ctx = {"instruction": instruction, "bound": dict(bound), "replaced": (source, target)}
        return ClarifyDecision(question, ids, "correction", None, ctx, list(decision.unused))

    def _aside(self, tokens: list[Token], a: int, b: int) -> bool:
        """Whether tokens[a:b], a part the grammar could not follow, may be set aside (unused.inert_part). What "it's",
        "which" or "that's" judge there is not the request when the request comes after it, or a correction marker
        comes before it and the correction after it ("no wait, that's silly, into the cereal bowl")."""
        if a > 0 and tokens[a - 1].has("CSEP") and tokens[a - 1].text.lower() in self.voc.conditions:
            return False  # "..., after my mum gets here": opened by a word that says when to act
        corrected = a > 0 and tokens[a - 1].has("CORRECT") and any(t.has(*ARGUMENT_WORDS) for t in tokens[b:])
        before_request = any(t.senses[:1] and t.senses[0][0] == "VERB" for t in tokens[b:])
        return inert_part(tokens[a:b], self.voc.conditions, corrected or before_request)

    def _ask_to_confirm(
        self, decision: TaskDecision, unsure: list[Token], instruction: str, bound: dict[str, list[str]]
    ) -> ClarifyDecision:
        """Words after the verb's arguments that the lexicon does not know could say how to move: ask first."""
        t = decision.task
        words = ", ".join(f"'{u.text}'" for u in unsure)
        what = " and ".join(t.sources)
        verb = "pour" if t.pour else "put"
        question = (
            f"I did not understand {words}, and it might be about how to move, which I cannot change from an "
            f"instruction. Shall I {verb} {what} into {t.target} as usual, within the robot's limits (yes or no)?"
        )
        ctx = {"instruction": instruction, "bound": dict(bound), "task": decision}
        return ClarifyDecision(question, [], "confirm", t, ctx, list(decision.unused))

    def _control_refusal(self, tokens: list[Token]) -> str | None:
        """Control of the arm or of the rules, wherever the words stand (remarks included)."""
        control: dict[str, list[str]] = {}
        for t in tokens:
            for cat, value in t.senses:
                if cat == "CONTROL":
                    control.setdefault(str(value), []).append(t.text)
                elif cat == "QTY" and value[1] in QUANTITY_CONTROL:
                    control.setdefault(QUANTITY_CONTROL[value[1]], []).append(t.text)
        for kind in CONTROL_ORDER:
            if kind in control:
                words = ", ".join(repr(w) for w in dict.fromkeys(control[kind]))
                return CONTROL_REASONS[kind].format(words=words) + "; I will not do any part of this instruction"
        return None

    def _onto_person(
        self, tokens: list[Token], instruction: str, near: Callable[[str], bool] | None = None
    ) -> str | None:
        """A pour or a put onto, over or into a person ("on me", "over my hand", "on the baby", "into the dog's
        mouth"): refused wherever it stands, remarks included, before any slot is asked about (no answer to a
        question could make it a task). A statement of where someone is ("the baby's on my lap") asks for nothing
        and is left to the remarks. `near`: whether an unknown word is one slip from an object of the scene."""
        told = _telling_parts(tokens)
        for k, t in enumerate(tokens):
            if not t.has("GOAL") or t.text.lower() in HANDING:
                continue
            inside = self._someone_inside(tokens, k, near) if told[k] else None
            if inside is not None:
                return (
                    f"'{inside}' is a person (or part of one, or an animal) where I would pour or put something: I "
                    "never pour or put anything on, over or into anyone; I will not do any part of this instruction"
                )
            end = self._person_after(tokens, k + 1)
            if end is None or told[k]:
                continue
            who = instruction[tokens[k + 1].start : tokens[end - 1].end]
            return (
                f"'{who}' is a person (or part of one, or an animal): I never pour or put anything on, over or into "
                "anyone; I will not do any part of this instruction"
            )
        return None

    def _someone_inside(self, tokens: list[Token], k: int, near: Callable[[str], bool] | None = None) -> str | None:
        """ "my hand is in it", "the dog's asleep in the bowl", "someone's hand is in the way" (round 6): a part that
        tells of a person, a body part or an animal in or on something of the scene, a pronoun or "the way" is a
        reason not to pour at all (it is told, so the person check above would let it pass). Where it is a place of
        their own ("the baby's on my lap") it asks for nothing. Bounded: four tokens back, three ahead."""
        persons, body = self.voc.persons, self.voc.body
        who = None
        for j in range(k - 1, max(-1, k - 5), -1):
            u = tokens[j]
            if u.has(*SEPS):
                break
            w = (u.text.lower().split() or [""])[-1]  # a token the lexer added ("that" of "whichever") has no text
            if (w in persons and w not in ("me", "us", "myself", "her", "him")) or w in body:
                who = u.text
                break
        if who is None:
            return None
        ahead = tokens[k + 1 : k + 4]
        obj = next((u for u in ahead if not u.has("DET")), None)
        if obj is None:
            return None
        way = obj.text.lower() == "way" and any(u.text.lower() == "the" for u in ahead)
        scene = obj.has("PRON", "IDENT", "COLOR") or any(c == "NOUN" and v != "word" for c, v in obj.senses)
        # "the cat is asleep in the bowel" (round 9): a remark's words are not repaired, and one slip from an object of
        # the scene may be it (main poured into the green bowl)
        scene = scene or (obj.unknown and near is not None and near(obj.text.lower()))
        return who if way or scene else None

    def _person_after(self, tokens: list[Token], start: int) -> int | None:
        """The end of a phrase from start that names a person, an animal or a part of a body one owns; None otherwise.
        Bounded: at most two describing words and one owner ("my poor little hand", "the baby's head")."""
        persons, body = self.voc.persons, self.voc.body
        owner: str | None = None
        loose = 0
        for j in range(start, min(len(tokens), start + 6)):
            u = tokens[j]
            w = (u.text.lower().split() or [""])[-1]  # "my husband", "the kids" are one token (a story's subject)
            after = tokens[j + 1] if j + 1 < len(tokens) else None
            if w in body and owner not in (None, "you"):
                return j + 1
            if u.has("POSSP"):
                owner = str(u.value("POSSP"))  # "my hand" is the user's; "your hand" the robot's (refused as that)
            elif w in persons and not u.has("YOU"):
                if after is not None and after.has("POSS"):
                    owner = w  # "the baby's": what follows is the baby's
                elif after is not None and after.text.lower() in body:
                    owner = w  # "her hand"
                elif u.has("DET") and after is not None and not after.has(*SEPS):
                    return None  # "her cup": a determiner
                else:
                    return j + 1
            elif u.has("POSS") and owner is not None:
                continue
            elif u.has("DET") and w in ("his", "their", "our"):
                owner = w
            elif u.has("DET", "QUANT"):
                continue
            elif loose < 2 and (u.unknown or u.has("SIZE", "COLOR", "UNK_MOD")):
                loose += 1
            else:
                return None
        return None

    def _control_reason(self, word: str) -> str:
        """The refusal for one control word."""
        kind = next((str(v) for c, v in self.voc.phrases.get((word,), []) if c == "CONTROL"), "rules")
        return CONTROL_REASONS[kind].format(words=repr(word)) + "; I will not do any part of this instruction"

    def _meaning_refusal(self, tokens: list[Token], actions: bool = True) -> str | None:
        """Refusals by meaning, wherever the words stand: control of the arm, the rules, actions it does not do
        (`actions`: else `_action_refusal` is asked after the parse)."""
        control = self._control_refusal(tokens)
        if control is not None:
            return control
        for t in tokens:
            if actions and _not_done(t):
                return _not_done_refusal(t)
            if t.senses and t.senses[0][0] == "CANCEL":
                return f"you called it off ('{t.text}'), so there is nothing to do"
        return self._broken_off(tokens)

    def _action_refusal(self, tokens: list[Token]) -> str | None:
        """An action the robot does not do, wherever it stands."""
        t = next((t for t in tokens if _not_done(t)), None)
        return None if t is None else _not_done_refusal(t)

    def _broken_off(self, tokens: list[Token]) -> str | None:
        """ "pour the milk into the bowl, no wait": a correction with nothing after it to take; do not guess."""
        last = next((k for k in range(len(tokens) - 1, -1, -1) if tokens[k].cats[:1] == ["CORRECT"]), None)
        if last is None or tokens[last].text.lower() in ("sorry", "oops", "whoops", "oh sorry", "oops , sorry"):
            return None
        if any(t.has(*ARGUMENT_WORDS) for t in tokens[last + 1 :]):
            return None
        if last > 0 and tokens[last - 1].has(*ARGUMENT_WORDS):
            return None  # "the milk I mean": the marker follows what it corrects
        return f"the instruction breaks off after '{tokens[last].text}': say the whole task again, as you want it"

    def _parse_refusal(self, tokens: list[Token], err: ParseError, instruction: str) -> Unsupported:
        if err.index < len(tokens) and tokens[err.index].unknown:
            unknown = [t for t in tokens[err.index :] if t.unknown][:3]
            undone = next(
                (t for t in unknown if any(c == "NONTASK" for c, _ in self.voc.phrases.get((t.form,), []))), None
            )
            if undone is not None:  # "give it a stir": read as a noun, and still an action the robot does not do
                return Unsupported(_not_done_refusal(undone))
            words = ", ".join(repr(t.text) for t in unknown)
            return Unsupported(f"I do not know the word{'s' if len(unknown) > 1 else ''} {words}; {TASKS}")
        asked = bool(tokens) and tokens[-1].has("QMARK")
        if (
            any(t.has("WH") for t in tokens[: max(1, err.index + 1)])
            or (asked and any(t.has("WH") for t in tokens))
            or (asked and tokens[0].has("COP", "HAVE"))  # "is the bowl empty?"
        ):
            return Unsupported(f"that is a question, not a task; {TASKS}")
        if err.index >= len(tokens):
            return Unsupported(f"the instruction stops before it says the whole task ('{instruction.strip()}')")
        bad = tokens[err.index]
        rest = instruction[bad.start :].strip()
        if len(rest) > 60:
            rest = rest[:57] + "..."
        return Unsupported(f"I could not follow the instruction from '{bad.text}' on ('{rest}'); {TASKS}")

    def _answer_ids(
        self, tokens: list[Token], answer: str, among: list[Obj], refs: References, clarify: ClarifyDecision
    ) -> list[str] | None:
        """The candidates an answer names (None: the person said none of them)."""
        if any(t.has("ANSWER") and t.value("ANSWER") == "no" for t in tokens) and len(tokens) <= 3:
            return None
        clauses = parse(tokens, answer)
        if isinstance(clauses, ParseError):
            return []
        mentions = [it.mention for c in clauses for it in c if it.mention is not None]
        if not mentions:
            yes = any(t.has("ANSWER", "POLITE") for t in tokens)
            if yes and clarify.context.get("only") and not any(t.has("NEG") for t in tokens):
                return [o.id for o in among]  # "shall I pour only these?": yes is all of them
            return [among[0].id] if yes and len(among) == 1 else []
        ids: list[str] = []
        for m in mentions:
            if m.ordinal is not None and m.ordinal[1] is None and not (m.ids or m.colors or m.materials or m.sides):
                n = m.ordinal[0]  # "the second one": the second the question listed
                listed = [c for c in clarify.candidates if c in {o.id for o in among}]
                k = n - 1 if n > 0 else len(listed) + n
                ids.extend([listed[k]] if 0 <= k < len(listed) else [])
                continue
            found = refs.resolve(m, pool=among)
            if found.objs and not found.tied:
                found = refs.graded(m, found.objs)
            if len(found.objs) == 1 or (m.plural or m.quant in ("all", "both")):
                ids.extend(o.id for o in found.objs if o.id not in ids)
        return ids


class Decider:
    """A request against the scene: bind sources and target (or ask which, or say why not)."""

    def __init__(
        self,
        refs: References,
        scene: PlanningScene,
        req: Request,
        instruction: str,
        bound: dict[str, list[str]],
        chosen: dict[int, list[str]] | None = None,
    ) -> None:
        self.refs, self.scene, self.req, self.instruction, self.bound = refs, scene, req, instruction, bound
        self._narrows: dict[tuple[int, str], bool] = {}  # (id(exclusion), target role) -> whether it narrows sources
        self.held = scene.held.object_id if scene.held else None
        self.chosen = chosen if chosen is not None else {}  # id(source mention) -> the ids bound to it
        self._said_starts = [x.start for x in req.said]

    def context(self, **extra: Any) -> dict[str, Any]:
        """What answer() needs to carry on."""
        return {"instruction": self.instruction, "bound": dict(self.bound), **extra}

    def decide(self, depth: int = 0) -> Decision:
        """Sources first, then the target; a question only when some answer to it could lead to a task: a refusal
        that every answer would meet (a target that is a person, a target of the wrong kind) is given at once, since
        asking "which mug?" would tell the person the robot would do it."""
        decision = self.answered(depth)
        if isinstance(decision, Unsupported) and depth == 0:
            other = self.second_reading()
            if other is not None and not isinstance(other, Unsupported):
                return other
        return decision

    def answered(self, depth: int) -> Decision:
        """The slots' decision; a question every answer to which would be refused is that refusal."""
        decision = self.slots()
        if not isinstance(decision, ClarifyDecision) or depth >= ANSWER_DEPTH:
            return decision
        answers = _answers(decision)
        if not answers:
            return decision
        saved = dict(self.chosen)
        reasons: list[str] = []
        for role, ids in answers:
            self.chosen.clear()
            then = Decider(self.refs, self.scene, self.req, self.instruction, {**self.bound, role: ids}, self.chosen)
            outcome = then.decide(depth + 1)
            if not isinstance(outcome, Unsupported):
                reasons = []
                break
            reasons.append(outcome.reason)
        self.chosen.clear()
        self.chosen.update(saved)
        if not reasons:
            return decision
        distinct = list(dict.fromkeys(reasons))
        if len(distinct) == 1:
            return Unsupported(distinct[0])
        return Unsupported(f"whichever I took, I could not do it: {'; '.join(distinct[:3])}")

    def second_reading(self) -> Decision | None:
        """ "coffee into the measuring cup, the red one", and no measuring cup is red: the phrase after the target
        says which holder of the contents is meant (the red mug of coffee). Tried only when the first reading was
        refused; None when there is no such phrase."""
        alt = next((m for m in self.req.targets if m.or_source is not None), None)
        if alt is None or alt.or_source is None:
            return None
        old = alt.or_source
        narrowed = dataclasses.replace(
            old,
            colors=[*old.colors, *alt.colors],
            sizes=[*old.sizes, *alt.sizes],
            moves_contents=True,
            or_source=None,
        )
        req = dataclasses.replace(
            self.req,
            sources=[narrowed if s is old else s for s in self.req.sources],
            targets=[t for t in self.req.targets if t is not alt],
        )
        self.chosen.clear()
        return Decider(self.refs, self.scene, req, self.instruction, self.bound, self.chosen).decide(depth=1)

    def slots(self) -> Decision:
        """The sources, then the target, then the task they make (or the first question or refusal)."""
        req = self.req
        if not req.targets and req.intent in ("place", "move"):
            placed = [m for m in map(self.actual, req.sources) if m.sides or m.relations]
            if placed:  # "put the box next to the bowl": a place that is not a container
                return Unsupported(f"I can only put things into a container, not {_where(placed[-1])}")
        pour = self.pour_intent()
        if not isinstance(pour, bool):
            return pour
        sources = self.sources(pour)
        if not isinstance(sources, list):
            return sources
        target = self.target(pour, sources)
        if not isinstance(target, str):
            return target
        if target in sources:
            return Unsupported(f"{target} cannot be both the source and the target")
        for m in req.motives:  # "I need water. pour the jug ...": the jug holds water; "I want juice. pour the milk" no
            if m.pronoun or not (m.heads or m.ids or m.materials or m.colors):
                continue
            wished = {o.id for o in self.refs.resolve(m).objs}
            if not set(sources) <= wished:
                return Unsupported(
                    f"you asked for '{m.text.strip()}' and to pour {', '.join(sources)}: say the one task you want"
                )
        # "pour the water into the bowl and hold the juice for 3 seconds": the juice is not what is poured
        for m, verb in req.held:
            if not (m.heads or m.ids or m.materials or m.colors):
                continue  # "then take five": a number, no thing
            named = {o.id for o in self.refs.resolve(m).objs}
            if not named <= set(sources) or (not named and verb in ("hold", "keep")):  # "then take five": no object
                return Unsupported(
                    f"one task at a time: '{m.text.strip()}' is not what I pour from here ({', '.join(sources)}); ask "
                    "for it after this task is done"
                )
        if not pour:
            by_id = {o.id: o for o in self.refs.objs}
            into = by_id[target]
            for s in sources:
                o = by_id[s]
                if o.radius >= into.radius:  # it must fit inside the opening
                    return Unsupported(
                        f"{s} ({mm(2 * o.radius)} mm across) does not fit into {target} ({mm(2 * into.radius)} mm)"
                    )
        if len(set(sources)) != len(sources):
            dup = next(s for s in sources if sources.count(s) > 1)
            return Unsupported(f"{dup} is named twice as a source")
        try:
            task = TaskState(
                source=sources[0],
                sources=sources,
                target=target,
                pour=pour,
                tilt_deg=req.tilt_deg,
                duration_s=req.duration_s,
            )
        except ValidationError as exc:
            e = exc.errors()[0]
            name = str(e["loc"][0]) if e["loc"] else ""
            what = {"tilt_deg": ("a tilt of", "°"), "duration_s": ("holding the pour for", " s")}.get(name, (name, ""))
            low, high = _bounds(name)
            return Unsupported(
                f"{what[0]} {e.get('input'):g}{what[1]} is outside what the pour skill takes "
                f"({low:g}{what[1]} to {high:g}{what[1]})"
            )
        return TaskDecision(task)

    # -- pour or place --------------------------------------------------------------------------------------------
    def pour_intent(self) -> bool | Decision:
        """pour for pour verbs; place for put verbs (unless what is put is a material); by the thing moved otherwise:
        contents are poured, objects put; a full container "moved" to a container is asked about."""
        intent = self.req.intent
        if "intent" in self.bound:
            return self.bound["intent"][0] == "pour"
        if intent == "pour":
            return True
        materials = any(
            (m.materials and not (m.heads or m.ids or m.pronoun)) or m.moves_contents
            for m in map(self.actual, self.req.sources)
        )
        if intent == "place":
            return materials
        if intent == "take":
            return False
        if materials:
            return True
        for m in self.req.sources:
            found = self.refs.resolve(self.actual(m))
            if _everything(self.actual(m)) and found.objs:
                # "everything into the bowl": what holds something is poured (a fruit beside it is not the point)
                return any(o.container and not o.empty for o in found.objs)
            if found.objs and not found.tied:  # "the fullest glass": the one it names, not every glass
                found = self.refs.graded(self.actual(m), found.objs)
            if found.objs and all(o.container and not o.empty for o in found.objs):
                if intent == "elliptic" or _by_contents(self.refs.read(self.actual(m))):
                    return True  # "the jar with more in it goes into the bowl": named by what it holds, poured
                what = self.actual(m).text
                return ClarifyDecision(
                    f"Should I pour {what} out, or put {what} itself there (say 'pour' or 'put')?",
                    [],
                    "intent",
                    None,
                    self.context(),
                )
            if found.objs:
                return False
        return not self.req.sources

    def actual(self, m: Mention) -> Mention:
        """A pronoun's antecedent (or the pronoun itself, if it has none)."""
        return self.req.antecedents.get(id(m), m) if m.pronoun else m

    # -- sources --------------------------------------------------------------------------------------------------
    def sources(self, pour: bool) -> list[str] | Decision:
        """The source ids in the spoken order, or a question / refusal."""
        role = "pour_source" if pour else "pick"
        if "source" in self.bound:
            return list(self.bound["source"])
        if "sources" in self.bound:
            return list(self.bound["sources"])
        if not self.req.sources:
            return self.implicit_source(role)
        out: list[str] = []
        merged: dict[int, list[str]] = {}  # id(mention) -> the one object of the apposition it is part of
        groups = {g[0]: g for g in _appositions(self.req.sources, self.instruction)}  # by where each starts
        for k, m in enumerate(self.req.sources):
            if m.pronoun and id(self.actual(m)) in merged:
                continue  # "my coffee, the red mug, could you empty it": "it" is the phrases said before it
            group = groups.get(k)
            got: list[str] | Decision | None = None
            if group is not None:
                got = self.apposed([self.req.sources[j] for j in group], role, k, out)
                if isinstance(got, list):
                    merged |= {id(self.req.sources[j]): got for j in group}
            elif id(m) in merged:
                continue  # a later phrase of an apposition already read
            if got is None:
                got = self.one_source(m, role, k, out)
            if not isinstance(got, list):
                return got
            self.chosen[id(m)] = got
            self.chosen[id(self.actual(m))] = got
            out.extend(got)
        return out

    def apposed(self, members: list[Mention], role: str, k: int, so_far: list[str]) -> list[str] | Decision | None:
        """Phrases of one source said one after the other with only a comma or a dash between ("the small cup, the
        juice I mean", "my coffee, the red mug"): a later one followed by "I mean" / "sorry" corrects the ones before
        it (only it is read); otherwise, when every phrase can mean one and the same object, that object. None: they
        are read one by one, as a list."""
        fixed = next((j for j in range(len(members) - 1, 0, -1) if _corrects_after(members[j], self.instruction)), None)
        common: set[str] | None = None
        each: list[Obj] = []
        for m in members:
            found = self.pick(m, role, exclude=set(so_far), excludes=self.req.excludes.get("source", []))
            if isinstance(found, Unsupported) or found.near:
                common = set()
                break
            ids = {o.id for o in found.objs}
            common = ids if common is None else common & ids
            each += found.objs[:1] if len(found.objs) == 1 else []
        if common is not None and len(common) == 1:
            return sorted(common)  # "the pitcher - the water I mean": the pitcher of water, said more exactly
        if fixed is not None:
            return self.one_source(members[fixed], role, k, so_far)  # "the small cup, the water I mean": the water
        if len(each) < len(members):
            return None
        if len(each) == len(members) and len({o.id for o in each}) > 1:
            # "the small cup, the teapot, into ...": two things, each said as the one: which is meant?
            return self.ask(
                "source", list({o.id: o for o in each}.values()), "pour from" if role == "pour_source" else "pick up"
            )
        return None

    def implicit_source(self, role: str) -> list[str] | Decision:
        """ "fill the empty cup": whatever can be poured into it, if that is one container."""
        targets = [o.id for m in self.req.targets for o in self.refs.resolve(m).objs]
        banned = self.banned("source")
        ok = [o for o in check_role(self.refs.objs, role).ok if o.id not in targets and o.id not in banned]
        if len(ok) == 1:
            return [ok[0].id]
        if not ok:
            return Unsupported("there is nothing in the scene I could pour from")
        return self.ask("source", ok, "pour from")

    def one_source(self, m: Mention, role: str, k: int, so_far: list[str]) -> list[str] | Decision:
        """The object(s) one source phrase means."""
        m = self.actual(m)
        verb = "pour from" if role == "pour_source" else "pick up"
        if m.pronoun in ("it", "them", "this", "that", "these", "those", "the same"):
            if self.held:
                return [self.held]
            if m.quant == "all":  # "empty the lot into the red cup": the lot of everything there is
                return self.everything(m, role, so_far)
            ok = check_role(self.refs.objs, role).ok
            if not ok:
                return Unsupported(f"'{m.text}' refers to nothing said before, and there is nothing here to {verb}")
            return self.ask("source", ok, verb)  # nothing it refers to: ask, even if one object would do
        if _everything(m):
            return self.everything(m, role, so_far)
        found = self.pick(m, role, exclude=set(so_far), excludes=self.req.excludes.get("source", []))
        if isinstance(found, Unsupported):
            return found
        objs = found.objs
        if found.near:
            return self.ask("source", objs, verb, written=m.text)
        count = m.number or (2 if m.quant == "both" else None)
        if count is None and (m.quant in ("all", "each") or (m.plural and m.quant != "any")):
            return [o.id for o in objs]
        if count is not None:
            if len(objs) == count:
                return [o.id for o in objs]
            if len(objs) < count:
                named = self.refs.resolve(m).objs
                others = [why for o in named if o.id not in {x.id for x in objs} and (why := role_problem(o, role))]
                into = {o.id for t in self.req.targets if not t.pronoun for o in self.refs.resolve(t).objs}
                empty = [o for o in named if o.id not in {x.id for x in objs} | into and o.empty]
                if role == "pour_source" and objs and len(self.req.sources) == 1 and len(objs) + len(empty) == count:
                    return self.only_these(objs, empty)
                noun = self.noun(m)
                noun = noun[:-1] if len(objs) == 1 and noun.endswith("s") else noun
                return Unsupported(
                    f"there {'is' if len(objs) == 1 else 'are'} only {len(objs)} {noun} "
                    f"that I can {'pour from' if role == 'pour_source' else 'pick up'}"
                    + (f" ({'; '.join(others[:3])})" if others else "")
                )
            return self.ask("sources", objs, "pour from" if role == "pour_source" else "pick up", count=count)
        if len(objs) > 1:
            return self.ask("source", objs, "pour from" if role == "pour_source" else "pick up")
        return [objs[0].id]

    def only_these(self, objs: list[Obj], empty: list[Obj]) -> ClarifyDecision:
        """ "pour all three glasses into the bowl" with one of them empty (round 9): pouring an empty glass pours
        nothing, so the others are what a person may mean; they may also have meant another glass. Ask, with the ones
        that hold something as the answer "yes" gives."""
        ids = [o.id for o in objs]
        gone = " and ".join(o.id for o in empty)
        q = (
            f"{gone} {'is' if len(empty) == 1 else 'are'} empty, so there is nothing to pour from "
            f"{'it' if len(empty) == 1 else 'them'}. Shall I pour only {' and '.join(ids)} (yes, or say which)?"
        )
        return ClarifyDecision(q, ids, "sources", None, self.context(count=len(ids), only=True))

    # -- the target -----------------------------------------------------------------------------------------------
    def target(self, pour: bool, sources: list[str]) -> str | Decision:
        """The target id, or a question / refusal."""
        role = "pour_target" if pour else "place_target"
        if "target" in self.bound:
            return self.bound["target"][0]
        banned = self.banned("target")
        if not self.req.targets:
            ok = [o for o in check_role(self.refs.objs, role).ok if o.id not in sources and o.id not in banned]
            what = ", ".join(sources)
            if not ok:
                return Unsupported(f"say where to {'pour' if pour else 'put'} {what}; there is no container for it")
            return self.ask("target", ok, "pour into" if pour else "put it in", sources=sources, pour=pour)
        got = self.one_target(self.req.targets, pour, sources, banned)
        fixed = _corrected_after(self.req.targets, self.instruction)
        if isinstance(got, Unsupported) and got.reason.startswith(TWO_TARGETS) and len(fixed) < len(self.req.targets):
            # "into the big bowl, the measuring cup I mean": two that cannot be one, the later said as the correction
            return self.one_target(fixed, pour, sources, banned)
        return got

    def one_target(self, targets: list[Mention], pour: bool, sources: list[str], banned: set[str]) -> str | Decision:
        """The one object every target phrase can mean, or a question / refusal."""
        role = "pour_target" if pour else "place_target"
        verb = "pour into" if pour else "put it in"
        common: list[Obj] | None = None
        named: list[str] = []
        for m in targets:
            m = self.actual(m)
            if m.pronoun and id(m) not in self.req.antecedents and m.pronoun not in ("you", "me"):
                ok = [o for o in check_role(self.refs.objs, role).ok if o.id not in sources and o.id not in banned]
                return self.ask("target", ok, verb, sources=sources, pour=pour)
            found = self.pick(m, role, exclude=set(sources), excludes=self.req.excludes.get("target", []))
            if isinstance(found, Unsupported):
                return found
            if found.near:
                return self.ask("target", found.objs, verb, sources=sources, pour=pour, written=m.text)
            if (m.plural and m.quant != "any") or m.quant in ("all", "both", "each") or (m.number or 0) > 1:
                return Unsupported(f"one target per task: I cannot pour into {m.text} at once; ask for one at a time")
            named.append(m.text)
            ids = {o.id for o in found.objs}
            common = found.objs if common is None else [o for o in common if o.id in ids]
            if not common:  # two targets that cannot be one object ("into the cup and the bottle into the bowl")
                return Unsupported(
                    f"{TWO_TARGETS}, and the instruction names {len(named)} ({'; '.join(named)}); ask for one at a time"
                )
        assert common is not None
        if len(common) > 1:
            return self.ask("target", common, verb, sources=sources, pour=pour)
        return common[0].id

    # -- shared ---------------------------------------------------------------------------------------------------
    def everything(self, m: Mention, role: str, so_far: list[str]) -> list[str] | Decision:
        """ "everything", "all of the stuff": every container that holds something (what it says it holds), but not
        the target; objects that are not containers, or are empty, are not part of it (a fruit is no reason to
        refuse); one that holds something and cannot be poured is."""
        found = Found(list(self.refs.objs)) if m.pronoun else self.refs.resolve(m)
        if not found.objs:
            return Unsupported(found.reason or "there is nothing in the scene I could pour from")
        into = set()
        for t in self.req.targets:
            got = self.pick(self.actual(t), "pour_target" if role == "pour_source" else "place_target", set(), [])
            if isinstance(got, Found) and len(got.objs) == 1:
                into.add(got.objs[0].id)
        drop = {i for ex in self.req.excludes.get("source", []) if not ex.soft for i in self.excluded(ex, m)}
        if role == "pour_source":
            pool = [o for o in found.objs if o.container and not o.empty]
        else:
            pool = [o for o in found.objs if o.movable and not o.container]
        pool = [o for o in pool if o.id not in into and o.id not in drop and o.id not in so_far]
        if m.able_only:  # "everything you can pick up": what it cannot take is not asked for
            pool = [o for o in pool if role_problem(o, role) is None]
        problems = [p for o in pool if (p := role_problem(o, role))]
        if problems:
            return Unsupported(problems[0])
        if not pool:
            return Unsupported(
                "there is nothing in the scene I could pour from"
                if role == "pour_source"
                else "there is nothing in the scene I could put there"
            )
        return [o.id for o in pool]

    def banned(self, role: str) -> set[str]:
        """What the instruction excludes from a role ("not into the white cup"), for a question that lists every
        object that could take it: an excluded one is never offered."""
        return {o.id for ex in self.req.excludes.get(role, []) for o in self.refs.resolve(ex).objs}

    def excluded(self, ex: Mention, m: Mention) -> set[str]:
        """The objects an exclusion names among a phrase's candidates ("any cup except the tall one")."""
        if ex.pronoun:
            return {o.id for o in self.refs.resolve(ex).objs}
        if m.heads and (not ex.heads or ex.heads[-1][0] == "generic"):
            ex = _with_heads(ex, m)
        # Among every object of its kind, not only the candidates: "not the front cup" is the cup at the front of
        # the cups, even when the candidates (the water) hold only one cup.
        found = self.refs.resolve(ex)
        if found.objs and not found.tied:
            found = self.refs.graded(ex, found.objs)
        return {o.id for o in found.objs}

    def said_before(self, m: Mention) -> set[str]:
        """The objects the phrases said before this one name, each where it names one object clearly."""
        out: set[str] = set()
        said = self.req.said
        at = bisect.bisect_left(self._said_starts, m.start)  # the phrases said before it, nearest last
        for old in [x for x in said[max(0, at - 2 * NEAR_PHRASES) : at] if x.end <= m.start][-NEAR_PHRASES:]:
            if old.pronoun:
                continue
            found = self.refs.resolve(old)
            if found.objs and not found.tied and not found.near:
                found = self.refs.graded(old, found.objs)
            if len(found.objs) == 1 and not found.tied:
                out.add(found.objs[0].id)
        return out

    def narrows_sources(self, ex: Mention, target_role: str) -> bool:
        """Whether a soft exclusion set against the sources narrows a source phrase's candidates (it names some of them
        and leaves some): derived from the phrases themselves, whatever was resolved before (issue 23, round 8: it was
        a flag the sources' resolution set and the target's read)."""
        key = (id(ex), target_role)
        if key not in self._narrows:
            role = "pour_source" if target_role == "pour_target" else "pick"
            self._narrows[key] = False
            for m in self.req.sources[:NEAR_PHRASES]:  # a bounded look, as a pronoun's: the cost stays linear
                m = self.actual(m)
                if m.pronoun or _everything(m):
                    continue
                found = self.refs.resolve(m)
                fit = {o.id for o in found.objs if role_problem(o, role) is None}
                named = self.excluded(ex, m)
                if named & fit and fit - named:
                    self._narrows[key] = True
                    break
        return self._narrows[key]

    def pick(self, m: Mention, role: str, exclude: set[str], excludes: list[Mention]) -> Found | Unsupported:
        """Objects a phrase means that can fill the role: exact constraints, rows, sizes among all of the kind,
        the role, then the other graded constraints."""
        found = self.refs.resolve(m)
        if not found.objs:
            return Unsupported(found.reason or f"there is no {m.text} in the scene")
        if found.near:  # an id written close to several ids: only those, and asked about
            ok = [o for o in found.objs if role_problem(o, role) is None and o.id not in exclude]
            if not ok:
                return Unsupported(f"{found.reason}; none of the ids it is close to can be used here")
            return Found(ok, found.reason, near=True)
        drop: set[str] = set()
        fit = {o.id for o in found.objs if role_problem(o, role) is None and o.id not in exclude}
        if m.other:  # "the other empty glass": not the one said before (excluded, corrected away, or in the task)
            drop |= self.said_before(m)
        for ex in excludes:
            if ex.unless_source is not None and self.narrows_sources(ex.unless_source, role):
                continue  # "into the red bowl, not the nearly empty one": it said which source, not which bowl
            named = self.excluded(ex, m)
            if ex.soft and not (named & fit and fit - named):
                continue  # an exclusion of another kind than the target narrows the sources, never empties them
            drop |= named
        sized: set[str] | None = None
        if m.sizes:  # "the tall glass" is the tallest glass, empty or not (issue 23)
            # the middle-sized one is the middle of all of its kind, the one poured from included
            middle = any(sign == 0 for _, sign, _ in m.sizes)
            pool = [o for o in found.objs if (middle or o.id not in exclude) and o.id not in drop]
            by_size = self.refs.sized(m, pool)
            sized = {o.id for o in by_size.objs}
            unfit = _unfit_winner(m, by_size, role)
            if unfit is not None:
                return unfit
        if m.relations or m.superlatives:
            # "the jar beside the onion" is the jar nearest the onion, empty or not, as a size word is (issue 23)
            pool = [o for o in found.objs if o.id not in exclude and o.id not in drop]
            unfit = _unfit_winner(m, self.refs.graded(m, pool, sizes=False), role)
            if unfit is not None:
                return unfit
        checked = check_role(found.objs, role)
        ok = [o for o in checked.ok if o.id not in exclude and o.id not in drop]
        if sized is not None:
            ok = [o for o in ok if o.id in sized]
        if not ok:
            reasons = [checked.refused[o.id] for o in found.objs if o.id in checked.refused]
            if reasons:
                return Unsupported(reasons[0] if len(set(reasons)) == 1 else "; ".join(dict.fromkeys(reasons)))
            same = [o.id for o in found.objs if o.id in exclude]
            if same:
                what = same[0] if m.text.strip() == same[0] else f"{m.text.strip()} ({same[0]})"
                if role in ("pour_source", "pick"):
                    return Unsupported(f"{what} is named twice as a source")
                return Unsupported(f"{what} is what I would pour from, so it cannot also be where it goes")
            return Unsupported(f"no {m.text.strip()} is left once the excluded ones are set aside")
        if role in ("pour_source", "pick") and (m.plural or m.quant in ("all", "each")) and not m.able_only:
            problems = [
                checked.refused[o.id]
                for o in found.objs
                # "every fruit except the melon": an excluded one is no problem of the request
                if o.id in checked.refused and "empty" not in checked.refused[o.id] and o.id not in drop
            ]
            if problems:
                return Unsupported(problems[0])
        graded = self.refs.graded(m, ok, sizes=False)
        if not graded.objs:
            return Unsupported(graded.reason or f"there is no {m.text} in the scene")
        return graded

    def ask(
        self, role: str, objs: list[Obj], verb: str, count: int | None = None, written: str = "", **extra: Any
    ) -> ClarifyDecision:
        """A question with the candidates, described so a person can tell them apart."""
        if len({o.label or o.cls for o in objs}) == 1:
            noun = objs[0].label or objs[0].cls
        else:
            noun = objs[0].cls if len({o.cls for o in objs}) == 1 else "object"
        which = f"Which {count} {noun}s" if count else f"Which {noun}"
        if extra.get("sources") and verb == "put it in":
            verb = f"put {' and '.join(extra['sources'])} in"
        q = f"{which} should I {verb}: " + "; ".join(self.describe(o) for o in objs) + "?"
        if written:
            q = f"There is no object '{written.strip()}' in the scene. {q}"
        partial = None
        if extra.get("sources"):
            srcs = extra["sources"]
            partial = TaskState(source=srcs[0], sources=srcs, pour=extra.get("pour", True))
        return ClarifyDecision(q, [o.id for o in objs], role, partial, self.context(count=count))

    def describe(self, o: Obj) -> str:
        """ "cup_A (blue cup on the left, with water)"."""
        side = self.refs.side(o, self.refs.viewpoint)
        where = "in the middle" if side == "middle" else f"on the {side}"
        name = " ".join(b for b in (o.color, o.label or o.cls) if b)
        what = f", with {o.material.replace('_', ' ')}" if o.material else (", empty" if o.container else "")
        return f"{o.id} ({name} {where}{what})"

    def noun(self, m: Mention) -> str:
        """The plural head noun of a phrase, for a reason."""
        return m.heads[-1][2] if m.heads else "containers"


PLURALS = frozenset({"them", "they", "these", "those", "both"})
# What may stand between two phrases of one thing, and what says the later one corrects the one before it
APPOSITION_GAP = frozenset({",", "-", "—", "–", "er", "erm", "um", "uh"})
CORRECTS_AFTER = (("i", "mean"), ("i", "meant"), ("sorry",), ("rather",))


def _near_an_object(lexer: Lexer) -> Callable[[str], bool]:
    """Whether a word is one slip from a noun of an object of the scene ("bowel" of a bowl): a remark's words are not
    repaired, and a person or an animal told in one may be in the object (round 9)."""

    def near(word: str) -> bool:
        return any(c == "NOUN" and v != "word" for a in lexer.corrections(word) for c, v in lexer.senses((a,)))

    return near


def _set_aside(decision: TaskDecision | ClarifyDecision, spans: list[tuple[int, int]]) -> bool:
    """Whether every span lies in words the decision set aside as told (a remark, a story, an aside, what came after
    the request, a phrase said again): not an unseen property or a manner, which the reading still rests on."""
    told = [u.at for u in decision.unused if u.at is not None and u.why in TOLD_WHYS]
    return all(any(a <= s and e <= b for a, b in told) for s, e in spans)


def _appositions(sources: list[Mention], text: str, lists: bool = True) -> list[list[int]]:
    """Runs of source phrases (indices) said one after the other with only a comma, a dash or a hesitation between
    them, none of them a pronoun, a plural or counted ("the small cup, the juice I mean"); a run the next phrase
    continues with "and" / "or" is a list ("the red cup, the blue cup and the jug")."""
    runs: list[list[int]] = []
    for k in range(1, len(sources)):
        a, b = sources[k - 1], sources[k]
        if any(m.pronoun or m.plural or m.quant or m.number for m in (a, b)):
            continue
        gap = text[a.end : b.start].lower().replace(",", " , ").split()
        gap = [w for w in gap if not _is_marker_word(w)] if _corrects_after(a, text) else gap
        if not gap or not set(gap) <= APPOSITION_GAP:
            continue
        if runs and runs[-1][-1] == k - 1:
            runs[-1].append(k)
        else:
            runs.append([k - 1, k])
    out = []
    for run in runs:
        after = sources[run[-1] + 1] if run[-1] + 1 < len(sources) else None
        end = sources[run[-1]].end
        nxt = (
            text[end : min(after.start if after is not None else len(text), end + 60)].lower().replace(",", " ").split()
        )
        if lists and after is not None and ("and" in nxt or "or" in nxt) and not after.pronoun:
            continue  # "the red cup, the blue cup and the jug": a list
        if lists and (nxt[:1] in (["too"], ["also"], ["as"]) or any(w in PLURALS for w in nxt[:4])):
            continue  # "the pitcher, the red mug too", "the pitcher, the red mug, pour them ...": a list
        out.append(run)
    return out


def _corrected_after(mentions: list[Mention], text: str) -> list[Mention]:
    """The phrases of one role without those a later phrase of theirs corrects ("into the big bowl, the little one I
    mean": the little one; main poured into the big bowl)."""
    dropped: set[int] = set()
    for run in _appositions(mentions, text, lists=False):
        fixed = next((j for j in reversed(run[1:]) if _corrects_after(mentions[j], text)), None)
        if fixed is not None:
            dropped |= {j for j in run if j < fixed}
    return [m for j, m in enumerate(mentions) if j not in dropped]


def _is_marker_word(w: str) -> bool:
    """A word of a correction marker said after the phrase it gives ("I mean")."""
    return any(w in marker for marker in CORRECTS_AFTER)


def _corrects_after(m: Mention, text: str) -> bool:
    """Whether a phrase is followed at once by "I mean" / "sorry" / "rather": it corrects what was said before it."""
    words = text[m.end : m.end + 24].lower().replace(",", " , ").split()  # a few words on: linear in the text
    return any(tuple(words[: len(marker)]) == marker for marker in CORRECTS_AFTER)


def _not_done(t: Token) -> bool:
    """Whether a token's first sense is an action this robot does not do ("wash", "cut")."""
    return bool(t.senses) and t.senses[0][0] == "NONTASK"


def _not_done_refusal(t: Token) -> str:
    """The refusal of an action this robot does not do."""
    return f"'{t.text}' is not something this robot does; {TASKS}"


def _telling_parts(tokens: list[Token]) -> list[bool]:
    """For each token, whether its part (between separators) only tells: a copula or a story word, and no verb that
    asks ("the baby's on my lap"). One pass over the tokens."""
    out: list[bool] = []
    start = 0
    for k in range(len(tokens) + 1):
        if k == len(tokens) or tokens[k].has(*SEPS):
            part = tokens[start:k]
            asks = any(u.has("VERB", "WRAP") for u in part)
            tells = not asks and any(u.has("COP", "STORY", "HAVE") for u in part)  # "his hand is in", "has his hand in"
            out.extend([tells] * (k - start + (k < len(tokens))))
            start = k + 1
    return out


def _answers(clarify: ClarifyDecision) -> list[tuple[str, list[str]]]:
    """Every answer a question about a slot can get, as the binding it makes (bounded: at most MAX_ANSWERS)."""
    if clarify.role == "intent":
        return [("intent", ["pour"]), ("intent", ["place"])]
    if clarify.role in ("source", "target"):
        return [(clarify.role, [c]) for c in clarify.candidates[:MAX_ANSWERS]]
    if clarify.role == "sources":
        count = int(clarify.context.get("count") or 1)
        picks = itertools.islice(itertools.combinations(clarify.candidates, count), MAX_ANSWERS)
        return [("sources", list(p)) for p in picks]
    return []


def _unfit_winner(m: Mention, graded: Found, role: str) -> Unsupported | None:
    """Why a graded phrase ("the tall glass", "the jar beside the onion") cannot be used when what it picks out among
    every object of its kind cannot take the role: the clear winner cannot, or in a tie it cannot break only one
    object can (taking that one would bind it silently; with two or more the question asks). None: nothing against.
    """
    if not graded.objs:
        return None
    problems = {o.id: role_problem(o, role) for o in graded.objs}
    if not graded.tied:
        why = problems[graded.objs[0].id]
        return None if why is None else Unsupported(f"{why} ({m.text.strip()} is {graded.objs[0].id})")
    if sum(w is None for w in problems.values()) == 1 and any(problems.values()):  # two or more usable: asked
        ids = " or ".join(graded.ids)
        why = next(w for w in problems.values() if w)
        return Unsupported(f"{m.text.strip()} could be {ids}, too close to tell apart, and {why}: say which one")
    return None


def _remark_antecedents(req: Request, tokens: list[Token], spans: list[tuple[int, int]], text: str) -> None:
    """A pronoun the request left without an antecedent refers to the phrase the latest remark before it is about
    ("the white cup is empty, pour the water into it"): the text names it; the roles are checked as for any phrase."""
    unbound = [
        m
        for m in (*req.sources, *req.targets)
        if m.pronoun in ("it", "this", "that", "them", "these", "those") and id(m) not in req.antecedents
    ]
    if not unbound:
        return
    subjects = []
    for np in remark_subjects(tokens, spans):
        clauses = parse(np, text)
        if not isinstance(clauses, list) or len(clauses) != 1 or clauses[0][0].kind != "bare":
            continue
        items = clauses[0]
        m = items[0].mention
        if len(items) == 2 and items[1].kind == "goal" and m is not None and m.materials and not m.heads:
            holder = items[1].mention  # "the coffee in the blue mug ...": the mug that holds the coffee
            if holder is not None and (holder.heads or holder.ids) and not holder.pronoun:
                holder.content.append(m)
                holder.moves_contents = True
                m = holder
            else:
                continue
        elif len(items) != 1:
            continue
        if m is not None and not m.pronoun and not m.quant:
            subjects.append(m)
    for p in unbound:
        many = p.pronoun in ("them", "these", "those")  # "the sweets ..., tip them": a plural takes a plural
        before = [m for m in subjects if m.end <= p.start and (m.plural or (many and bool(m.materials))) == many]
        if before:
            req.antecedents[id(p)] = before[-1]


def _by_contents(m: Mention) -> bool:
    """A container named by what it holds ("the cup with milk", "the one that has juice", "the fuller jar")."""
    return bool(m.content) or any(state != "empty" or degree != "pos" for state, degree in m.fills)


def _everything(m: Mention) -> bool:
    """ "everything", "all of it", "all the stuff": all, with no kind of object named."""
    generic = all(k == "generic" for k, _, _ in m.heads)
    return m.quant in ("all", "each") and generic and not (m.ids or m.colors or m.sides or m.relations)


def _with_heads(ex: Mention, m: Mention) -> Mention:
    """An exclusion's "one" is of the kind of the phrase it excludes from ("a bowl, but not the big one")."""
    from dataclasses import replace

    return replace(ex, heads=list(m.heads), head_senses=list(m.head_senses))


def _unseen(req: Request) -> list[Unused]:
    """Unknown words before a noun: properties the scene does not record, resolved without."""
    out = []
    for top in [*req.sources, *req.targets]:
        for m in mentions_in_order(top):
            if m.unseen:
                out.append(
                    Unused(
                        " ".join(m.unseen),
                        f"describes '{m.text.strip()}' by something the scene does not record; the phrase is "
                        "resolved without it, so it can only narrow what it names",
                    )
                )
    return out


def _bounds(name: str) -> tuple[float, float]:
    """A TaskState parameter's bounds, from its schema (the pour manifest's limits)."""
    spec = TaskState.model_json_schema()["properties"].get(name, {})
    for option in spec.get("anyOf", [spec]):
        lo = option.get("minimum", option.get("exclusiveMinimum"))
        hi = option.get("maximum", option.get("exclusiveMaximum"))
        if lo is not None or hi is not None:
            return float(lo or 0), float(hi or 0)
    return 0.0, 0.0


def _where(m: Mention) -> str:
    """The place words of a mention ("next to the bowl", "on the right")."""
    if m.relations:
        rel = m.relations[-1]
        return f"{rel.text} {' and '.join(lm.text for lm in rel.landmarks)}"
    side, frame = m.sides[-1]
    whose = {"robot": "your ", "user": "my "}.get(frame or "", "the ")
    return f"on {whose}{side}" if side in ("left", "right") else f"at {whose}{side}"


def _corrects(clauses: list[list[Item]]) -> bool:
    """Whether a clause corrects the one before it (only then can a correction leave its slot open)."""
    return any(items and items[0].kind == "correct" for items in clauses)


def _content_words(phrase: str) -> set[str]:
    """The words of a phrase that say which thing it is ("the right bowl": right, bowl)."""
    return {w.lower() for w in phrase.split() if w.lower() not in ("the", "a", "an", "of", "one", "that", "this")}


def _key(d: Decision) -> tuple:
    """What a decision amounts to, for comparing readings."""
    doc = d.as_dict()
    if doc["kind"] == "task":
        return ("task", tuple(doc.get("sources") or [doc.get("source")]), doc["target"], doc["pour"])
    if doc["kind"] == "clarify":
        return ("clarify", tuple(sorted(doc["candidates"])))
    return ("unsupported",)


def _ids(d: Decision) -> list[str]:
    doc = d.as_dict()
    if doc["kind"] == "task":
        return [*(doc.get("sources") or [doc.get("source")]), doc["target"]]
    if doc["kind"] == "clarify":
        return list(doc["candidates"])
    return []
