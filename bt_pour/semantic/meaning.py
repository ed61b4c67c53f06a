"""Clauses to one request: each verb's frame gives its arguments their roles, pronouns find their antecedents,
and the clauses of one instruction join into one task (or the reason they cannot).

Frames: pour/move/put (theme, goal, source), fill and top up (the object is the target; "with"/"from" the
source), give (recipient first, or "give X to Y"), take/grab/lift (the object, then usually a verb with "it"),
wishes ("could I have X in Y"), "X goes in Y", and clauses without a verb ("juice into the bowl").
"""

from __future__ import annotations

from dataclasses import dataclass, field

from bt_pour.semantic.lexicon import vocabulary
from bt_pour.semantic.parse import Item, Mention

Problem = str  # why the instruction is not a task I can take (an unsupported reason)
NO_TASK = "there is no task in the instruction: I can pour from one container into another, or put something into one"


@dataclass
class Command:
    """One clause's verb and its arguments by role."""

    intent: str | None  # pour place move fill give take have go tilt, or None (no verb)
    verb: str
    themes: list[Mention] = field(default_factory=list)
    goals: list[tuple[str, Mention]] = field(default_factory=list)
    sources: list[Mention] = field(default_factory=list)
    withs: list[Mention] = field(default_factory=list)  # "with X" not after a noun ("fill it up with water")
    recipient: Mention | None = None
    particles: list[str] = field(default_factory=list)
    same_goal: bool = False  # "in" with no object: into the target named before
    quantities: list[tuple[str | None, tuple[float, str]]] = field(default_factory=list)
    top: list[Mention] = field(default_factory=list)  # the clause's arguments, in order


@dataclass
class Request:
    """What the instruction asks for: sources in the spoken order, the target, and bounded skill parameters."""

    intent: str | None  # pour | place | move (by what is moved) | elliptic (no verb) | take (no "where")
    sources: list[Mention]
    targets: list[Mention]
    excludes: dict[str, list[Mention]]  # role -> mentions the person excluded ("not the blue one")
    antecedents: dict[int, Mention]  # id(pronoun mention) -> the mention it refers to
    tilt_deg: float | None = None
    duration_s: float | None = None
    implicit_source: bool = False  # "fill the empty cup": the source is whatever can be poured


def interpret(clauses: list[list[Item]]) -> Request | Problem:
    """The request, or why the clauses do not make one task."""
    commands: list[Command] = []
    excludes: dict[str, list[Mention]] = {"source": [], "target": []}
    for items in [part for c in clauses for part in _split_tilt(c)]:
        got = _command(items, excludes)
        if isinstance(got, str):
            return got
        if got is not None:
            commands.append(got)
    if not commands:
        return NO_TASK
    antecedents = _antecedents(commands)
    return _join(commands, excludes, antecedents)


def _causative(first: Item, second: Item) -> bool:
    """ "have / get / want X poured into Y": the wish's verb gives way to the participle that says what to do."""
    intents = vocabulary().verb_intent
    participle = second.token is not None and second.token.text.lower().endswith(("ed", "put", "set"))
    return intents.get(str(first.value)) in ("have", "take") and participle


def _split_tilt(items: list[Item]) -> list[list[Item]]:
    """ "pour X into Y tilting to 90 degrees": the tilt is a clause of its own."""
    intents = vocabulary().verb_intent
    for i, it in enumerate(items):
        if i > 0 and it.kind == "verb" and intents.get(str(it.value)) == "tilt":
            return [items[:i], items[i:]]
    return [items]


def _command(items: list[Item], excludes: dict[str, list[Mention]]) -> Command | Problem | None:
    verbs = [it for it in items if it.kind == "verb"]
    causative = len(verbs) == 2 and _causative(verbs[0], verbs[1])
    if causative:
        items = [it for it in items if it is not verbs[0]]  # "I'd like the water poured into the cup"
        verbs = verbs[1:]
    if len(verbs) > 1:
        return f"I could not follow the two verbs '{verbs[0].token.text}' and '{verbs[1].token.text}' in one clause"
    verb = verbs[0] if verbs else None
    lemma = str(verb.value) if verb else ""
    intent = vocabulary().verb_intent.get(lemma) if verb else None
    cmd = Command(intent, verb.token.text if verb else "")
    groups: list[list[Mention]] = []
    pre: list[Mention] = []
    linked = False
    last_role = "source"
    seen_verb = False
    negated = False
    seq = False  # the link since the last argument was a sequence word ("then") or "too"
    last_kind = ""
    for it in items:
        k = it.kind
        if k == "verb":
            seen_verb = True
            if groups:
                pre = [m for g in groups for m in g]
                groups = []
            continue
        if k == "neg":
            negated = True
            continue
        if k == "link":
            linked = True
            seq = seq or it.token is not None and it.token.has("SEQ")
            continue
        if k in ("polite", "adverb", "answer"):
            seq = seq or k == "adverb"  # "and the juice too"
            continue
        if k == "particle":
            cmd.particles.append(str(it.value))
            continue
        if k == "goal_same":
            cmd.same_goal = True
            continue
        if k == "amount":
            return f"I cannot pour a part of the contents ('{it.token.text}'): the pour empties the container I hold"
        if k == "quantity":
            cmd.quantities.append(it.value)
            continue
        m = it.mention
        assert m is not None
        cmd.top.append(m)
        if k == "bare" and _summary(m) and sum(len(g) for g in groups) >= 2:
            continue  # "the coffee, then the milk, all into the mug": "all" sums up the list
        if (
            k == "bare"
            and linked
            and last_kind == "goal"
            and not seq
            and not _material_only(m)
            and not _goal_follows(items, it)
        ):
            cmd.goals.append(("and", m))  # "into the cup and the bowl": a second goal
            last_role = "target"
        elif k == "bare":
            if groups and linked:
                groups[-1].append(m)
            else:
                groups.append([m])
            last_role = "source"
        elif k == "goal":
            cmd.goals.append((str(it.value), m))
            last_role = "target"
        elif k == "source":
            cmd.sources.append(m)
            last_role = "source"
        elif k == "with_arg":
            cmd.withs.append(m)
            last_role = "source"
        elif k == "exclude":
            excludes[last_role].append(m)
        linked = False
        seq = False
        last_kind = k
    if negated and (seen_verb or not cmd.top):
        return "you asked me not to do it, so there is nothing to do"
    if verb is None and not cmd.top:
        return None if not cmd.particles and not cmd.quantities else _stray(items)
    if causative and pre:  # what the wish was about is what the participle acts on
        groups, pre = [pre + [m for g in groups for m in g]], []
    return _frame(cmd, pre, groups)


def _material_only(m: Mention) -> bool:
    """A mention of contents only ("the juice"), which can be poured but not poured into."""
    return bool(m.materials) and not (m.heads or m.ids or m.pronoun)


def _goal_follows(items: list[Item], it: Item) -> bool:
    """Whether this phrase is another thing to pour, not another goal: a goal comes after it in its clause ("and
    the juice into the cup"), or "too" / "also" / "as well" does ("and the cup too")."""
    after = items[items.index(it) + 1 :]
    if after and after[0].kind == "adverb" and str(after[0].value) in ("too", "also", "as well"):
        return True
    return any(x.kind == "goal" for x in after)


def _summary(m: Mention) -> bool:
    """A bare "all" / "both" that only sums up the phrases before it."""
    return m.quant in ("all", "both") and not (m.heads or m.ids or m.materials or m.colors or m.relations or m.sides)


def _stray(items: list[Item]) -> Problem:
    words = " ".join(it.token.text for it in items if it.token is not None)
    return f"I could not follow '{words}': there is no object or verb in it"


def _frame(cmd: Command, pre: list[Mention], groups: list[list[Mention]]) -> Command | Problem:
    """Give the arguments their roles by the verb's frame."""
    intent = cmd.intent
    if intent == "give":
        if len(groups) >= 2:
            cmd.recipient = groups[0][0]
            groups = [groups[1] + [m for g in groups[2:] for m in g]]
        if cmd.recipient is not None and cmd.recipient.pronoun in ("me", "you"):
            return "I cannot hand things to people; I can pour into a container or put something into one"
        if cmd.recipient is not None:
            cmd.goals.insert(0, ("to", cmd.recipient))
        cmd.intent = intent = "move"
    if intent == "fill":
        if not groups and not cmd.goals:
            return "say which container to fill"
        target = groups[0][0] if groups else cmd.goals[0][1]
        rest = (groups[0][1:] if groups else []) + [m for g in groups[1:] for m in g]
        what = [*target.content, *cmd.withs, *rest]  # "fill the cup with water (and milk)"
        target.content = []
        if cmd.sources:  # "fill the cup with water from the jug": the jug, holding water
            for m in what:
                if m.materials and not (m.heads or m.ids or m.pronoun):
                    cmd.sources[0].content.append(m)
                    cmd.sources[0].moves_contents = True
                else:
                    return f"I could not follow '{m.text}' with '{cmd.sources[0].text}': say where to fill from once"
            cmd.themes = list(cmd.sources)
        else:
            cmd.themes = what
        cmd.sources = []
        cmd.goals = [("into", target)] + cmd.goals[1 if not groups else 0 :]
        cmd.intent = "pour"
        return cmd
    if intent in ("go",):
        cmd.themes = pre + [m for g in groups for m in g]
        cmd.intent = "move"
        return cmd
    if pre:
        return f"I could not follow '{pre[0].text}' before the verb '{cmd.verb}'"
    if cmd.withs:
        return f"I could not follow 'with {cmd.withs[0].text}' here"
    if len(groups) > 1:
        a, b = groups[0][-1], groups[1][0]
        return f"I could not tell what '{a.text}' and '{b.text}' are to each other (say 'into' or 'from')"
    cmd.themes = groups[0] if groups else []
    # "pour the water in the blue cup into the bowl": the first goal says where the theme is.
    if (
        len(cmd.goals) == 2
        and cmd.goals[0][0] in ("in", "inside")
        and cmd.goals[1][0] not in ("in", "inside", "and")
        and cmd.themes
        and cmd.goals[0][1].start > cmd.themes[-1].start
        and len(cmd.themes) == 1
    ):
        where = cmd.goals.pop(0)[1]
        cmd.sources.append(where)
    if cmd.sources and cmd.themes:
        # "pour the water from the blue cup": the theme is what the source holds.
        for src in cmd.sources:
            for t in cmd.themes:
                if t.materials and not (t.heads or t.ids or t.pronoun):
                    src.content.append(t)
                    src.moves_contents = True
                elif t.quant == "all" and not t.described_beyond_quantity:
                    continue  # "pour everything from the blue cup"
                else:
                    return f"I could not follow '{t.text}' from '{src.text}': say what to pour, or where from, once"
        cmd.themes = list(cmd.sources)
        cmd.sources = []
    elif cmd.sources:
        cmd.themes = list(cmd.sources)
        cmd.sources = []
    return cmd


def _join(
    commands: list[Command], excludes: dict[str, list[Mention]], antecedents: dict[int, Mention]
) -> Request | Problem:
    """One request from the clauses: a grab and then a pour of "it" is one task; later clauses add sources."""
    intent: str | None = None
    sources: list[Mention] = []
    targets: list[Mention] = []
    carried: list[Mention] = []
    tilt: float | None = None
    duration: float | None = None
    implicit = False
    for cmd in commands:
        got = _quantities(cmd)
        if isinstance(got, str):
            return got
        if got[0] is not None:
            tilt = got[0]
        if got[1] is not None:
            duration = got[1]
        if cmd.intent == "tilt":
            continue
        away = [p for p in cmd.particles if p in ("back", "away", "aside")]
        if away:
            return f"I can only pour into, or put things into, a container the instruction names ('{away[0]}')"
        if cmd.intent == "take" and not cmd.goals:
            if not cmd.themes:
                return f"say what to {cmd.verb}"
            carried = list(cmd.themes)
            continue
        themes = cmd.themes
        if not themes and carried:
            themes = carried
        for t in themes:
            ref = antecedents.get(id(t))
            if ref is not None and any(ref is g for g in targets):
                return (
                    f"one task at a time: '{t.text}' in '{cmd.verb} {t.text}' is what the first part pours into; "
                    "ask for the second part after the first is done"
                )
        if cmd.same_goal and not cmd.goals:
            if not targets:
                return f"say where to {cmd.verb or 'pour'} it ('in' what?)"
            cmd.goals = [("into", targets[-1])]
        if carried and themes and all(t.pronoun in ("it", "them") for t in themes):
            for t in themes:
                antecedents.setdefault(id(t), carried[0])
        carried = []
        step = cmd.intent if cmd.intent not in ("take", "have") else "move"
        if step is not None:
            if intent is None or intent == "move":
                intent = step if step != "move" or intent is None else intent
            elif step not in ("move", intent):
                return "one task at a time: the instruction asks both to pour and to put something somewhere"
        if not themes and cmd.intent == "pour" and cmd.goals:
            implicit = True
        sources.extend(themes)
        targets.extend(m for _, m in cmd.goals)
    if carried and not sources:
        return Request("take", carried, [], excludes, antecedents, tilt, duration)
    if not sources and not implicit and not targets:
        return NO_TASK
    # No verb at all ("juice into the bowl"): what is moved decides, as for "move", but a full container is poured.
    return Request(intent or "elliptic", sources, targets, excludes, antecedents, tilt, duration, implicit)


def _quantities(cmd: Command) -> tuple[float | None, float | None] | Problem:
    """Bounded skill parameters from quantities: the pour's tilt angle and how long it holds."""
    tilt = duration = None
    for prep, (num, kind) in cmd.quantities:
        if kind == "angle" and (cmd.intent in ("tilt", "pour") or prep in ("to", "at")):
            tilt = num
        elif kind == "time" and prep in ("for", None):
            duration = num
        elif kind in ("volume", "weight"):
            return "I cannot pour a measured amount: the pour empties the container I hold"
        else:
            return f"I could not use the quantity '{num:g} {kind}' here"
    return tilt, duration


def mentions_in_order(m: Mention) -> list[Mention]:
    """A mention and every mention inside it (landmarks, contents, possessor), in the order written."""
    out = [m]
    for inner in [
        *([m.possessor] if m.possessor else []),
        *([m.partitive] if m.partitive else []),
        *m.content,
        *m.without,
        *[lm for r in m.relations for lm in r.landmarks],
    ]:
        out.extend(mentions_in_order(inner))
    return sorted(out, key=lambda x: (x.start, -x.end))


def _antecedents(commands: list[Command]) -> dict[int, Mention]:
    """What each pronoun refers to: the latest mention before it that is not one of its clause's other arguments
    (a pronoun inside a phrase, "the cup next to it", may refer to its clause's other arguments)."""
    flat: list[tuple[Mention, int, Mention]] = []  # (mention, command index, its top-level argument)
    for ci, cmd in enumerate(commands):
        for top in cmd.top:
            for m in mentions_in_order(top):
                flat.append((m, ci, top))
    flat.sort(key=lambda t: t[0].start)
    out: dict[int, Mention] = {}
    for i, (m, ci, top) in enumerate(flat):
        if m.pronoun not in ("it", "them", "this", "that", "these", "those", "the same"):
            continue
        direct = m is top
        for prev, pci, ptop in reversed(flat[:i]):
            if prev.pronoun in ("you", "me") or prev is m:
                continue
            if ptop is top:
                continue  # its own phrase ("the cup next to it" cannot mean that cup)
            if direct and pci == ci and prev is ptop:
                continue  # another argument of the same verb ("pour the water into it")
            out[id(m)] = out.get(id(prev), prev) if prev.pronoun else prev
            break
    return out
