"""Clauses to one request: each verb's frame gives its arguments their roles, pronouns find their antecedents,
and the clauses of one instruction join into one task (or the reason they cannot).

Frames: pour/move/put (theme, goal, source), fill and top up (the object is the target; "with"/"from" the
source), give (recipient first, or "give X to Y"), take/grab/lift (the object, then usually a verb with "it"),
wishes ("could I have X in Y"), "X goes in Y", goal statements and passives ("I want the tea to end up in the
mug", "the bowl needs filling with rice", "the milk needs to be poured into the bowl"), the container first ("the
bowl needs the milk", "the cup should have the water in it"), and clauses without a verb ("juice into the bowl").

Between clauses: a clause after a correction marker replaces what it corrects ("into the left cup, sorry, I meant
the right one"); "not X, Y" excludes X and gives Y X's role; a negated clause with a verb excludes its objects when
another clause says what to do ("don't pour the beans, pour the water ..."), and otherwise asks for nothing; a
phrase said first and taken up by a pronoun is that pronoun's antecedent, not a second object ("the rice — tip it
into the bowl"). A number with no unit is a tilt only in a tilt clause ("tilt 90"); anywhere else it is refused,
never dropped. An unknown word where a verb would be, or in a clause that sets a limit, is refused; one after the
verb's arguments is kept for the resolver to ask about.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from bt_pour.semantic.lexicon import Token, vocabulary
from bt_pour.semantic.parse import Item, Mention

Problem = str  # why the instruction is not a task I can take (an unsupported reason)
NEAR_PHRASES = 8  # how far back "the other one" and a phrase said again look (a bounded look-back)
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
    lemma: str = ""  # the verb's lemma in the lexicon
    negated: bool = False  # "don't pour the beans"
    corrects: bool = False  # the clause came after "sorry, I meant"
    swap: bool = False  # "the other way round": the clause before it with its source and target traded
    # "- not the jug, the glass -": the clause's phrase after the contrast says which of the earlier clause's
    # objects is meant (it narrows that phrase; it is no second thing to pour)
    narrows: Mention | None = None
    narrows_past: Mention | None = None  # the excluded phrase ("the jug"): when it is like the earlier phrase, replace
    last_role: str = "source"  # the role of its last argument (an exclusion or a contrast after it takes it)
    verb_start: int = -1  # where the verb stands in the text
    links: list[str] = field(default_factory=list)  # the links between its phrases: "and" (or "then") or ","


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
    unsure: list[Token] = field(default_factory=list)  # unknown words after the verb's arguments: ask about them
    manner: list[str] = field(default_factory=list)  # "slowly", "gently": requests within the limits
    # every phrase said, in the order written, also ones excluded or corrected away: "the other X" is an X that is
    # none of the X said before it
    said: list[Mention] = field(default_factory=list)
    # (the correction, the source phrase, the target phrase): a correction that does not say which of the two it
    # replaces and is no more like one than the other ("tip the bottle into the bowl, er no, the blue jug"); read
    # here as the target (the phrase said last); the resolver asks when the other reading is another task
    open_correction: tuple[Mention, Mention, Mention] | None = None
    # what a hold after the pour names ("... and keep the jug tilted for 5 seconds"): it must be what is poured from
    held: list[tuple[Mention, str]] = field(default_factory=list)  # (the phrase, the verb)
    # what a wish before the request asks for ("I need water. pour the jug ..."): the request's sources must be it
    motives: list[Mention] = field(default_factory=list)


def interpret(clauses: list[list[Item]], replaces: str | None = None) -> Request | Problem:
    """The request, or why the clauses do not make one task. `replaces` says which slot a correction that does not
    say its slot replaces ("source" or "target", the person's answer); None: the phrase said last, noted as open."""
    commands: list[Command] = []
    excludes: dict[str, list[Mention]] = {"source": [], "target": []}
    unsure: list[Token] = []
    manner: list[str] = []
    last_role = "source"
    last_goal: Mention | None = None
    for items in [part for c in clauses for part in _split_tilt(c)]:
        got = _command(items, excludes, last_role, unsure, manner, last_goal)
        if isinstance(got, str):
            return got
        if got is not None:
            _with_it(got)
            _one_is_theme_kind(got)
            commands.append(got)
            last_role = got.last_role
            last_goal = got.goals[-1][1] if got.goals else last_goal
    commands = _unrepeated(commands)
    said = sorted(
        {id(m): m for c in commands for m in [*c.top, *c.themes, *(g for _, g in c.goals)]}.values(),
        key=lambda m: m.start,
    )
    seen = {id(m) for m in said}
    said = sorted([*said, *(m for ms in excludes.values() for m in ms if id(m) not in seen)], key=_at)
    _others_kind(said, commands)
    got_cmds = _negated(commands, excludes)
    if isinstance(got_cmds, str):
        return got_cmds
    open_slot: list[tuple[Mention, Mention, Mention]] = []
    commands = _corrected(got_cmds, replaces, open_slot)
    if any(c.swap for c in commands):
        return "I could not tell what to turn the other way round: say the whole task again, as you want it"
    if not commands:
        return NO_TASK
    _located_topics(commands)
    antecedents = _antecedents(commands)
    commands = [_ordered(c) for c in _juxtaposed(_topics(commands, antecedents))]
    req = _join(commands, excludes, antecedents)
    if isinstance(req, Request):
        req.unsure, req.manner, req.said = unsure, manner, said
        req.open_correction = open_slot[0] if open_slot and replaces is None else None
    return req


def _unrepeated(commands: list[Command]) -> list[Command]:
    """ "... Actually, red bowl. Red.": a clause of one phrase whose words were all just said, in a phrase of the clause
    before, says it again for emphasis; it is no second thing."""
    out: list[Command] = []
    for k, c in enumerate(commands):
        prev = out[-1] if out else None
        alone = c.intent is None and len(c.themes) == 1 and not (c.goals or c.sources or c.negated or c.corrects)
        if alone and prev is not None and _said_in(c.themes[0], prev.top[-NEAR_PHRASES:]):
            continue
        nxt = commands[k + 1] if k + 1 < len(commands) else None
        if alone and nxt is not None and not (nxt.corrects or nxt.negated or nxt.narrows):
            # "ah, right, sugar. the sugar into the blue bowl": a phrase said alone, then said again in full in the
            # request right after it, is the thing the request names (it was announced), not a second thing
            if _said_in(c.themes[0], nxt.top[:NEAR_PHRASES]):
                continue
        out.append(c)
    return out


SAID_AGAIN_IGNORED = frozenset({"the", "a", "an", "some"})


def _said_in(m: Mention, phrases: list[Mention]) -> bool:
    """Whether a phrase's words (articles aside) are all words of one of these phrases: it says that one again. A
    pronoun or a quantity ("all of them") says more than a phrase's words."""
    if m.pronoun or m.quant:
        return False
    words = _said_words(m)
    return bool(words) and any(words <= _said_words(x) for x in phrases)


def _said_words(m: Mention) -> set[str]:
    """A phrase's words, as `_said_in` compares them."""
    return {w for w in m.text.lower().replace(".", " ").split() if w not in SAID_AGAIN_IGNORED}


def _at(m: Mention) -> int:
    """Where a phrase starts (the order written)."""
    return m.start


def _others_kind(said: list[Mention], commands: list[Command]) -> None:
    """ "don't use the big bowl, put the lemon in the other one": "the other one" is of the kind of the latest thing of
    a kind said before it in another clause (the big bowl), not of its own clause's other phrases (the lemon)."""
    clause = {id(m): k for k, c in enumerate(commands) for m in [*c.top, *c.themes, *(g for _, g in c.goals)]}
    for m in said:
        generic = not m.heads or (m.heads[-1][0] == "generic" and m.heads[-1][2].lower() in ("one", "ones"))
        if not (m.other and generic) or m.pronoun or m.ids or m.materials:
            continue
        for old in reversed([x for x in said if x.end <= m.start][-NEAR_PHRASES:]):
            if old.heads and not old.pronoun and clause.get(id(old), -1) != clause.get(id(m), -2):
                _inherit_kind(m, old)
                break


def _negated(commands: list[Command], excludes: dict[str, list[Mention]]) -> list[Command] | Problem:
    """ "don't pour the beans, pour the water into the cup": what a negated clause names is excluded, when another
    clause says what to do; a request that is only negated asks for nothing."""
    positive = [c for c in commands if not c.negated]
    if len(positive) == len(commands):
        return commands
    if not any(c.intent is not None or c.themes or c.goals for c in positive):
        return "you asked me not to do it, so there is nothing to do"
    out = []
    for k, c in enumerate(commands):
        if not c.negated:
            out.append(c)
            continue
        after = commands[k + 1] if k + 1 < len(commands) else None
        if c.goals and c.themes and after is not None and not after.negated and _takes_up(after):
            # "don't pour the tea into the white cup, pour it into the mug": not there; the tea is still what moves
            excludes["target"].extend(m for _, m in c.goals if not m.pronoun)
            out.append(Command(None, "", themes=list(c.themes), top=list(c.themes)))
            continue
        excludes["source"].extend(m for m in c.themes if not m.pronoun)
        excludes["target"].extend(m for _, m in c.goals if not m.pronoun)
    return out


def _takes_up(c: Command) -> bool:
    """A clause whose only theme is "it" / "them" and that says where: it takes up what the clause before moved."""
    return bool(c.themes) and all(m.pronoun in ("it", "them") for m in c.themes) and bool(c.goals)


def _corrected(
    commands: list[Command],
    replaces: str | None = None,
    open_slot: list[tuple[Mention, Mention, Mention]] | None = None,
) -> list[Command]:
    """A clause after "sorry, I meant" replaces what it corrects: a clause with a verb replaces the clause before
    it; without one, each phrase replaces the phrase of the same kind (a goal the goal, contents the contents, a
    phrase naming the target's kind the target, otherwise the last phrase said). A phrase no more like the source
    than the target could replace either: `replaces` says which when the person has said; otherwise it replaces
    the target and is noted in `open_slot`."""
    out: list[Command] = []
    for c in commands:
        if (
            out
            and c.narrows is not None
            and c.themes == [c.narrows]
            and not c.goals
            and out[-1].themes
            and not (c.narrows_past is not None and _same_kind(c.narrows_past, out[-1].themes[-1]))
        ):
            prev = out[-1]
            old = prev.themes[-1]
            _narrow(c.narrows, old)
            prev.themes[-1] = c.narrows
            prev.top = [c.narrows if x is old else x for x in prev.top]
            continue
        if out and _topic_apposition(c, out[-1]):
            prev = out[-1]  # "the bottle — the green one — pour it ...": the green bottle
            _narrow(c.themes[0], prev.themes[0])
            prev.top = [c.themes[0] if x is prev.themes[0] else x for x in prev.top]
            prev.themes[0] = c.themes[0]
            continue
        if out and _apposition(c, out[-1]):
            said = out[-1].themes
            if len(said) == 1 and _material_only(said[0]) and (c.themes[0].colors or c.themes[0].sizes):
                c.themes[0].or_source = said[0]  # "coffee into the measuring cup, the red one": maybe the red mug
            _inherit(c.themes[0], out[-1].goals[-1][1])  # "into the white cup — the empty one": one of the cups
            out[-1].goals.append(("and", c.themes[0]))
            out[-1].top.append(c.themes[0])
            continue
        if c.swap and c.themes and c.goals:
            c.swap = False  # "no, other way round, the blue into the white": said again in full, the words say it
        if c.swap and out and _swapped(out[-1], c):
            continue
        if not c.corrects or not out:
            out.append(c)
            continue
        prev = out[-1]
        if c.intent is not None or (c.themes and c.goals):
            out[-1] = c  # said again in full ("sorry, the blue cup into the bowl")
            continue
        for _, g in c.goals:
            if prev.goals:
                _inherit(g, prev.goals[-1][1])
                prev.goals[-1] = (prev.goals[-1][0], g)
            else:
                prev.goals.append(("into", g))
        for t in c.themes:
            goal = prev.goals[-1][1] if prev.goals else None
            theme = prev.themes[-1] if prev.themes else None
            to_goal = (
                goal is not None
                and not _material_only(t)
                and (
                    theme is None
                    or _likeness(t, goal) > _likeness(t, theme)
                    or (_likeness(t, goal) == _likeness(t, theme) and goal.start > theme.start)
                )
            )
            if (
                goal is not None
                and theme is not None
                and not _material_only(t)
                and not _material_only(theme)  # contents said alone are replaced by contents ("the milk")
                and _likeness(t, goal) == _likeness(t, theme)
                and not (t.pronoun or theme.pronoun or goal.pronoun)
            ):
                if replaces is not None:
                    to_goal = replaces == "target"
                elif open_slot is not None and not open_slot:
                    open_slot.append((t, theme, goal))
            if to_goal and goal is not None:
                _inherit(t, goal)
                prev.goals[-1] = (prev.goals[-1][0], t)
            elif theme is not None:
                _inherit(t, theme)
                prev.themes[-1] = t
            else:
                prev.themes.append(t)
        prev.top = [*prev.themes, *(m for _, m in prev.goals)]
    return out


def _swapped(prev: Command, c: Command) -> bool:
    """ "pour the white cup into the blue cup, no, the other way round": the clause before trades its one source
    and its one target, when the swapping clause names nothing of its own (else it is not understood)."""
    if c.themes or c.goals or c.sources or c.intent is not None or len(prev.themes) != 1 or len(prev.goals) != 1:
        return False
    if prev.sources or any(m.pronoun for m in (prev.themes[0], prev.goals[0][1])):
        return False
    theme, (prep, goal) = prev.themes[0], prev.goals[0]
    prev.themes, prev.goals = [goal], [(prep, theme)]
    prev.top = [goal, theme]
    return True


def _said_again(m: Mention, groups: list[list[Mention]]) -> bool:
    """ "the cup on the left, the blue one": a "the ... one" after a comma, before any verb, says more about the one
    phrase before it (a list would say "and")."""
    old = groups[-1][-1]
    one = bool(m.heads) and m.heads[-1][0] == "generic" and m.heads[-1][2].lower() == "one"
    return (
        one
        and len(groups) == 1
        and len(groups[0]) == 1
        and not (m.pronoun or m.ids or m.quant or old.pronoun or old.quant or old.plural)
        and bool(old.heads)
    )


def _topic_apposition(c: Command, prev: Command) -> bool:
    """ "the bottle — the green one — ...": a "the ... one" said right after a topic (a clause that is one phrase and
    nothing else) says more about that phrase."""
    if c.corrects or c.negated or c.intent is not None or c.goals or c.sources or len(c.themes) != 1:
        return False
    if prev.intent is not None or prev.goals or prev.sources or prev.negated or len(prev.themes) != 1:
        return False
    m, old = c.themes[0], prev.themes[0]
    one = bool(m.heads) and m.heads[-1][0] == "generic" and m.heads[-1][2].lower() == "one"
    return one and not (m.pronoun or m.ids or m.quant or old.pronoun or old.quant) and bool(old.heads)


def _apposition(c: Command, prev: Command) -> bool:
    """ "pour the water into the white cup — the empty one": a clause that is only "the ... one" after a clause
    that ended on where to pour says more about that place (the target must be both)."""
    if c.corrects or c.negated or c.intent is not None or c.goals or c.sources or len(c.themes) != 1:
        return False
    m = c.themes[0]
    one = bool(m.heads) and m.heads[-1][0] == "generic" and m.heads[-1][2].lower() == "one"
    return one and not (m.pronoun or m.ids or m.quant) and bool(prev.goals) and prev.last_role == "target"


def _likeness(a: Mention, b: Mention) -> int:
    """How alike two phrases are in kind and in what they say ("the orange one" is like "the blue cup", not like
    "the bowl"): the same kind of thing, then the same sorts of description (colour, side, size, contents)."""
    if not _same_kind(a, b):
        return -1
    said = [
        bool(a.colors) and bool(b.colors),
        bool(a.sides or a.ordinal) and bool(b.sides or b.ordinal),
        bool(a.sizes) and bool(b.sizes),
        bool(a.materials or a.content) and bool(b.materials or b.content),
        bool(a.relations) and bool(b.relations),
        bool({n for _, n, _ in a.heads} & {n for _, n, _ in b.heads}),
    ]
    return sum(said)


def _vessel(m: Mention) -> bool:
    """Whether a phrase names a kind of vessel ("the shortest glass"), not a thing of its own ("the apple")."""
    return bool(m.heads) and m.heads[-1][0] != "generic" and _kind_key(m.heads[-1]) != "*thing*"


def _other_kind(a: Mention, b: Mention) -> bool:
    """Whether a phrase names a thing of another kind than a phrase that names its kind ("the black mug" and "the
    red bowl"; "the banana" and "the small bowl")."""
    named = any(h[0] != "generic" for h in a.heads) and any(h[0] != "generic" for h in b.heads)
    return named and not _material_only(a) and not _material_only(b) and not _same_kind(a, b)


def _same_kind(a: Mention, b: Mention) -> bool:
    """Whether two phrases could name the same kind of thing (contents with contents, a cup with a cup)."""
    if _material_only(a) or _material_only(b):
        return _material_only(a) and _material_only(b)
    ka = {_kind_key(h) for h in a.heads if h[0] != "generic"}
    kb = {_kind_key(h) for h in b.heads if h[0] != "generic"}
    return not ka or not kb or bool(ka & kb)


def _kind_key(head: tuple[str, str, str]) -> str:
    """What kind of thing a head noun names: its class ("cup"; "fruit bowl" is a bowl); a name that is no vessel
    word ("banana", "lemon") names a thing of one kind with every other such name."""
    kind, name, word = head
    if kind == "class":
        return name
    last = word.lower().split()[-1] if word.strip() else ""
    for cat, value in vocabulary().phrases.get((last,), []):
        if cat == "NOUN" and str(value).startswith("class "):
            return str(value).partition(" ")[2]
    for cls in CLASS_WORDS:  # "teacup", "eggcup", "sugarbowl": a word that ends in a class noun is of that class
        if len(last) > len(cls) + 2 and last.endswith(cls):
            return cls
    return "*thing*"


CLASS_WORDS = ("cup", "mug", "glass", "bowl", "jug", "bottle", "pitcher")


def _inherit(new: Mention, old: Mention) -> None:
    """ "the right one" in place of "the left cup" is a cup: "one" takes the noun of the phrase it stands for; "the
    glass one" says its own noun, and keeps it."""
    generic = _bare_one(new)
    if old.heads and generic and not (new.ids or new.materials or new.pronoun):
        new.heads, new.head_senses = list(old.heads), list(old.head_senses)


ABLE = ("you can", "you could", "you're able to", "you are able to", "you can safely", "you manage to")


def _able_relative(items: list[Item], verb: Item) -> list[Item]:
    """ "pour everything you can pick up into the bowl", "all the fruit you can lift": a relative clause of what the
    robot can take, after a phrase of all or many, says only those that it can take (the others are no reason to
    refuse); the clause's words are set aside, the phrase keeps the meaning."""
    k = items.index(verb)
    if k < 2 or _intent(verb.value) != "take" or items[k - 1].token is None:
        return items
    frame, phrase = items[k - 1], items[k - 2].mention
    if frame.kind != "polite" or frame.token is None or frame.token.text.lower() not in ABLE or phrase is None:
        return items
    plural = phrase.plural or (bool(phrase.heads) and phrase.heads[-1][2].lower().endswith("s"))
    if not (phrase.quant in ("all", "each", "every") or plural or (phrase.pronoun is None and phrase.quant)):
        return items
    phrase.able_only = True
    end = k + 1 + (k + 1 < len(items) and items[k + 1].kind == "particle")
    return items[: k - 1] + items[end:]


def _with_it(cmd: Command) -> None:
    """ "the juice: into the white bowl with it", "the eggs - into the big bowl with them": in a clause with no thing
    of its own to move, "with it" / "with them" after where it goes is what goes there (the idiom "away with it"),
    not what the place holds."""
    if cmd.themes or cmd.sources or len(cmd.goals) != 1 or cmd.intent not in (None, "pour", "place", "move"):
        return
    goal = cmd.goals[0][1]
    if len(goal.content) != 1 or goal.content[0].pronoun not in ("it", "them") or goal.relations or goal.without:
        return
    pron = goal.content.pop()
    cmd.themes.append(pron)
    cmd.top = [pron, *cmd.top]


def _one_is_theme_kind(cmd: Command) -> None:
    """ "pour the fullest mug into the empty one": a "one" where the pour goes, in the clause that names the vessel
    it pours from, is a vessel of that kind (a mug), as "one" stands for the noun said before it."""
    if len(cmd.themes) != 1 or not cmd.goals or not _vessel(cmd.themes[0]):
        return
    goal = cmd.goals[0][1]
    one = bool(goal.heads) and goal.heads[-1][0] == "generic" and goal.heads[-1][2].lower() == "one"
    if one and len(goal.heads) == 1 and not (goal.ids or goal.materials or goal.pronoun or goal.quant):
        _inherit_kind(goal, cmd.themes[0])


def _said_which(m: Mention) -> bool:
    """Whether a phrase says which one by more than its kind (a colour, a side, an id, a relation)."""
    return bool(m.colors or m.sides or m.ids or m.relations or m.ordinal or m.superlatives)


def _by_state(m: Mention) -> bool:
    """Whether a phrase picks by how full it is or what it holds ("the nearly empty one", "the one with juice")."""
    return bool(m.fills or m.content or m.materials) and not (m.colors or m.sides or m.ids or m.sizes)


def _bare_one(m: Mention) -> bool:
    """No noun of its own: none, or only "one" ("the right one"; not "the glass one")."""
    one = bool(m.heads) and m.heads[-1][0] == "generic" and m.heads[-1][2].lower() in ("one", "ones")
    return not m.heads or (one and len(m.heads) == 1)


def _inherit_kind(new: Mention, old: Mention) -> None:
    """ "not the mixing bowl, the blue one", "the fruit bowl ... the other one": "one" set against a phrase is
    another thing of its class (a bowl), not of its label (a mixing bowl)."""
    generic = _bare_one(new)
    kind = _kind_key(old.heads[-1]) if old.heads else "*thing*"
    if not generic or kind == "*thing*" or new.ids or new.materials or new.pronoun:
        _inherit(new, old)
        return
    new.heads, new.head_senses = [("class", kind, kind)], [("class", kind)]


def _narrow(new: Mention, old: Mention) -> None:
    """ "the water - not the jug, the glass": the glass is the one of "the water" that is meant, so it keeps what the
    earlier phrase said (its contents, colours, sides) and adds what it says itself; narrowed from contents said
    alone, it is still the contents that move (so: poured)."""
    if _material_only(old):
        new.moves_contents = True
    _inherit(new, old)
    new.materials = [*old.materials, *(x for x in new.materials if x not in old.materials)]
    new.colors = [*old.colors, *(x for x in new.colors if x not in old.colors)]
    new.sides = [*old.sides, *(x for x in new.sides if x not in old.sides)]
    new.content = [*old.content, *new.content]


def _located_topics(commands: list[Command]) -> None:
    """ "the water in the green bottle, pour it into the white cup": a clause with no verb of contents "in" a vessel,
    taken up by a later clause's pronoun, says where the contents are (the vessel that holds them is the topic), not
    where they go -- as "pour the water in the green bottle into the cup" does inside one clause."""
    for k, c in enumerate(commands):
        if c.intent is not None or c.sources or len(c.themes) != 1 or len(c.goals) != 1:
            continue
        (prep, holder), what = c.goals[0], c.themes[0]
        if prep not in ("in", "inside") or not _material_only(what) or not (holder.heads or holder.ids):
            continue
        later = commands[k + 1 : k + 3]
        if not any(m.pronoun for d in later if d.intent is not None for m in d.themes):
            continue  # "the milk in the bowl, pour the juice into it": the bowl is where both go
        holder.content.append(what)
        holder.moves_contents = True
        c.themes, c.goals, c.top = [holder], [], [holder]


def _topics(commands: list[Command], antecedents: dict[int, Mention]) -> list[Command]:
    """ "the rice — tip it into the bowl": a clause of phrases only, taken up by a later pronoun, is that pronoun's
    antecedent and not a second thing to pour."""
    for k, c in enumerate(commands):  # "the lemon and the banana, pop 'em in the bowl": "them" is the whole list
        if c.intent is None and not c.goals and not c.sources and len(c.themes) > 1:
            for later in commands[k + 1 :]:
                for j, m in enumerate(later.themes):
                    if m.pronoun == "them" and antecedents.get(id(m)) is c.themes[-1]:
                        later.themes[j : j + 1] = list(c.themes)
                        for t in c.themes:
                            antecedents.setdefault(id(t), t)
    taken = {id(m) for m in antecedents.values()}
    out = []
    for c in commands:
        topic = c.intent is None and not c.goals and not c.sources and c.themes
        # "the bottle — yeah, that one — pour it": a pronoun that only points back at a taken phrase is taken too
        if topic and all(id(m) in taken or id(antecedents.get(id(m))) in taken for m in c.themes):
            continue
        out.append(c)
    return out


def _ordered(c: Command) -> Command:
    """ "put the milk and the tea in the white mug, milk first": a phrase said again with "first" after the goal says
    which of the sources goes first; it is no second milk."""
    if len(c.themes) < 3 or not c.links or c.links[-1] not in ("first", "firstly", "to start") or not c.goals:
        return c
    last = c.themes[-1]
    if last.start < c.goals[-1][1].start or last.pronoun:
        return c
    same = [t for t in c.themes[:-1] if _names_same(t, last)]
    if len(same) != 1:
        return c
    c.themes = [same[0], *(t for t in c.themes[:-1] if t is not same[0])]
    c.top = [x for x in c.top if x is not last]
    return c


def _names_same(a: Mention, b: Mention) -> bool:
    """Whether two phrases say the same thing: the same contents, or the same nouns and colours."""
    if a.materials or b.materials:
        return {x for x, _ in a.materials} == {x for x, _ in b.materials} and a.colors == b.colors
    names = {n for k, n, _ in a.heads if k != "generic"}
    return bool(names) and names == {n for k, n, _ in b.heads if k != "generic"} and a.colors == b.colors


def _juxtaposed(commands: list[Command]) -> list[Command]:
    """ "tea: blue cup", "green bottle, red cup", "the onion... the red bowl": an instruction of two phrases and nothing
    else, the second naming a vessel, says what goes where (a list of things to pour would say "and")."""
    cue = commands[-1] if commands else None  # "..., go": a bare "go" at the end only says to start
    bare = cue is not None and not (cue.themes or cue.goals or cue.sources or cue.negated or cue.particles)
    if bare and cue is not None and cue.intent == "pour" and len(commands) > 1:
        # "the water, the red cup, pour": a pour verb with nothing after it at the end says to start, when the
        # phrases before it say what goes where; otherwise it stays the verb of what was said
        said = _juxtaposed(commands[:-1])
        return said if len(said) == 1 and said[0].goals else commands
    if cue is not None and cue.lemma == "go" and not (cue.goals or cue.sources or cue.negated or cue.particles):
        if not cue.themes:
            commands = commands[:-1]
        elif all(m.end <= cue.verb_start for m in cue.themes):  # "lentils, mixing bowl, go"
            cue.intent = None
    if any(c.intent is not None or c.goals or c.sources or c.quantities for c in commands):
        return commands
    if any(c.negated or c.corrects or c.swap or c.narrows for c in commands):
        return commands
    themes = [m for c in commands for m in c.themes]
    pair = len(commands) == 2 and all(len(c.themes) == 1 for c in commands)
    pair = pair or len(commands) == 1 and all(x == "," for x in commands[0].links)
    if not pair or len(themes) != 2:
        return commands
    what, where = themes
    plain = not (what.pronoun or where.pronoun or where.quant or where.plural or where.ids and not where.heads)
    if not plain or not _vessel(where) or _material_only(where):
        return commands
    first = commands[0]
    first.themes = [what]
    first.goals = [("into", where)]
    first.top = [what, where]
    first.last_role = "target"
    return [first]


def _causative(first: Item, second: Item) -> bool:
    """ "have / get / want X poured into Y": the wish's verb gives way to the participle that says what to do."""
    intents = vocabulary().verb_intent
    participle = second.token is not None and second.token.text.lower().split()[0].endswith(("ed", "put", "set"))
    return intents.get(str(first.value)) in ("have", "take") and participle


def _split_tilt(items: list[Item]) -> list[list[Item]]:
    """ "pour X into Y tilting to 90 degrees": the tilt is a clause of its own."""
    intents = vocabulary().verb_intent
    for i, it in enumerate(items):
        if i > 0 and it.kind == "verb" and intents.get(str(it.value)) == "tilt":
            return [items[:i], items[i:]]
    return [items]


def _command(
    items: list[Item],
    excludes: dict[str, list[Mention]],
    role_before: str = "source",
    unsure: list[Token] | None = None,
    manner: list[str] | None = None,
    goal_before: Mention | None = None,
) -> Command | Problem | None:
    corrects = bool(items) and items[0].kind == "correct"
    if corrects:
        items = items[1:]
    verbs = [it for it in items if it.kind == "verb"]
    if len(verbs) == 2:
        items = _able_relative(items, verbs[1])
        verbs = [it for it in items if it.kind == "verb"]
    participle = len(verbs) == 2 and _causative(verbs[0], verbs[1])
    causative = participle or (len(verbs) == 2 and _wish(verbs[0], verbs[1]))
    if causative:
        items = [it for it in items if it is not verbs[0]]  # "I'd like the water poured into the cup"
        verbs = verbs[1:]
    if len(verbs) > 1:
        return f"I could not follow the two verbs '{verbs[0].token.text}' and '{verbs[1].token.text}' in one clause"
    verb = verbs[0] if verbs else None
    lemma = str(verb.value) if verb else ""
    if verb is not None and verb.token is not None and any(it.kind == "bare" for it in items[: items.index(verb)]):
        # "the big jar gets all the rice": after a phrase of its own, a verb that may be "receive" is that
        lemma = next((str(v) for c, v in verb.token.senses if c == "VERB" and _intent(v) == "receive"), lemma)
    intent = vocabulary().verb_intent.get(lemma) if verb else None
    cmd = Command(intent, verb.token.text if verb else "", lemma=lemma, corrects=corrects)
    if verb is not None and verb.token is not None:
        cmd.verb_start = verb.token.start
    groups: list[list[Mention]] = []
    pre: list[Mention] = []
    linked = False
    last_role = "source" if verb is not None else role_before
    seen_verb = False
    negated = False
    seq = False  # the link since the last argument was a sequence word ("then") or "too"
    last_kind = ""
    contrast: str | None = None  # "not the red one, the green one": the role the excluded phrase had
    joined = False  # the last link was "and" (not a comma)
    excluded_role = last_role
    tilting = intent == "tilt"
    excluded_here: Mention | None = None
    # the kind of the last item before each position that is not courtesy or manner (one pass: round 8 found "very
    # very ... slowly" quadratic when each unknown word looked back through all of them)
    said_before: list[str | None] = [None] * (len(items) + 1)
    for n, it in enumerate(items):
        quiet = it.kind in ("polite", "adverb", "answer", "manner")
        said_before[n + 1] = said_before[n] if quiet else it.kind
    for n, it in enumerate(items):
        k = it.kind
        if k == "manner":
            if manner is not None and it.token is not None:
                manner.append(it.token.text)
            continue
        if k == "unknown":
            assert it.token is not None
            where_verb = said_before[n] is None or said_before[n] == "link"
            if where_verb or tilting or cmd.quantities:
                why = "it stands where a verb would" if where_verb else "it could change a limit I was given"
                return f"I do not know the word '{it.token.text}', and {why}; I will not guess at it"
            if unsure is not None:
                unsure.append(it.token)
            continue
        if k in ("bare", "goal") and it.mention is not None and _numeral_only(it.mention):
            num = it.mention.numeral
            assert num is not None
            if tilting:
                cmd.quantities.append((None, (num, "angle")))
                continue
            return (
                f"I could not use the number '{it.mention.text}' here: say what it is ('tilt 90' or 'tilt it to 90 "
                "degrees' for the pour's tilt)"
            )
        if k == "verb":
            seen_verb = True
            if groups:
                pre = [m for g in groups for m in g]
                groups = []
            continue
        if k == "neg":
            negated = True
            continue
        # "not into the bowl, into the red cup": a place set against the negated one right after it is the target
        instead = n + 2 < len(items) and items[n + 1].kind == "link" and items[n + 2].kind == "goal"
        if k == "goal" and n and items[n - 1].kind == "neg" and not instead:
            seen_verb = seen_verb or not (cmd.goals or goal_before)  # "not into the white cup" alone: negated
        if (
            k == "goal"
            and n
            and items[n - 1].kind == "neg"
            and it.mention is not None
            and (cmd.goals or goal_before or instead)
        ):
            # "pour the beans into the bowl, not into the red cup": a negated place is excluded as the target, once
            # a target has been said (or right before the one said instead); it does not negate the request
            m = it.mention
            said = items[n + 2].mention if instead else (cmd.goals[-1][1] if cmd.goals else goal_before)
            if said is not None:
                _inherit_kind(m, said)
            excludes["target"].append(m)
            negated = False
            excluded_role, excluded_here = "target", m
            linked = seq = False
            last_kind, contrast = "exclude", "target"
            continue
        if k == "swap":
            cmd.swap = True
            continue
        if k == "link":
            linked = True
            seq = seq or it.token is not None and it.token.has("SEQ")
            joined = it.token is not None and it.token.has("CONJ")
            cmd.links.append("and" if joined else it.token.text.lower() if seq and it.token is not None else ",")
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
        if k == "bare" and last_kind == "exclude" and linked and joined:
            excludes[excluded_role].append(m)  # "except the tea and the water": the list is excluded
            linked = joined = False
            continue
        if k != "exclude":
            cmd.top.append(m)
        if k == "bare" and contrast is not None and excludes[contrast]:
            _inherit_kind(m, excludes[contrast][-1])  # "not the front cup, the back one": a cup
        if k == "bare" and contrast == "target":  # "..., not the red one, the green one"
            cmd.goals.append(("into", m))
            linked, seq, last_kind, contrast = False, False, "goal", None
            continue
        if k == "bare" and (_summary(m) or _sums_up(m)) and sum(len(g) for g in groups) >= 2:
            continue  # "the coffee, then the milk, all into the mug": "all" sums up the list
        if (
            k == "bare"
            and (_summary(m) or _sums_up(m))
            and last_kind == "goal"
            and bool(cmd.goals)
            and not (cmd.goals[-1][1].plural or cmd.goals[-1][1].quant)
            and any(x.plural or x.quant in ("all", "each", "both") for g in groups for x in g)  # only here: linear
        ):
            # "pour the cups into the bowl, all of them": said after one place, "all of them" is the cups again;
            # an exception after it is of the cups
            cmd.top.remove(m)
            last_role, last_kind, linked = "source", "bare", False
            continue
        if (
            k == "bare"
            and linked
            and last_kind == "goal"
            and not seq
            and [len(g) for g in groups] == [1]
            and _material_only(groups[0][0])
            and not (m.materials or m.pronoun or m.quant or m.ids or _bare_one(m))
            and _other_kind(m, cmd.goals[-1][1])
        ):
            # "pour the water into the yellow mug, the glass not the jug": a thing of another kind than the target,
            # after contents said alone, says which holder of them is meant (it is no second target)
            old = groups[0][0]
            _narrow(m, old)
            groups[0][0] = m
            cmd.top = [x for x in cmd.top if x is not old]
            last_role = "source"
        elif (
            k == "bare"
            and linked
            and last_kind == "goal"
            and not seq
            and not _material_only(m)
            and not _goal_follows(items, it)
        ):
            said = [x for g in groups for x in g]
            if len(said) == 1 and _material_only(said[0]) and _bare_one(m) and (m.colors or m.sizes):
                m.or_source = said[0]  # "coffee into the measuring cup, the red one": maybe the red mug of coffee
            _inherit(m, cmd.goals[-1][1])  # "into the blue bowl, the small one": one of the bowls
            cmd.goals.append(("and", m))  # "into the cup and the bowl": a second goal
            last_role = "target"
        elif k == "bare" and contrast == "source" and last_kind == "exclude" and not groups and verb is None:
            cmd.narrows, cmd.narrows_past = m, excludes[contrast][-1]
            groups.append([m])
            last_role = "source"
        elif (
            k == "bare"
            and contrast == "source"
            and last_kind == "exclude"
            and groups
            and not _same_kind(excludes[contrast][-1], groups[-1][-1])
        ):
            # "the water - not the jug, the glass -": after a contrast the phrase says which of the earlier
            # phrase's objects is meant. It narrows that phrase; it is no second thing to pour.
            old = groups[-1][-1]
            _narrow(m, old)
            groups[-1][-1] = m
            cmd.top = [x for x in cmd.top if x is not old]
            last_role = "source"
        elif k == "bare" and verb is None and groups and linked and not joined and not seq and _said_again(m, groups):
            old = groups[-1][-1]  # "the cup on the left, the blue one, pour it ...": the same cup, said more
            _narrow(m, old)
            groups[-1][-1] = m
            cmd.top = [x for x in cmd.top if x is not old]
            last_role = "source"
        elif k == "bare":
            if groups and linked:
                groups[-1].append(m)
            else:
                groups.append([m])
            last_role = "source"
        elif k == "goal":
            said = [x for g in groups for x in g] or pre
            one = bool(m.heads) and m.heads[-1][0] == "generic" and m.heads[-1][2].lower() in ("one", "ones")
            if one and said and intent != "place" and m.sizes and not m.colors and _vessel(said[-1]):
                _inherit(m, said[-1])  # "pour the shortest glass into the tallest one": a glass
            cmd.goals.append((str(it.value), m))
            last_role = "target"
        elif k == "source":
            cmd.sources.append(m)
            last_role = "source"
        elif k == "with_arg":
            cmd.withs.append(m)
            last_role = "source"
        elif k == "exclude":
            role = "source" if _material_only(m) else last_role  # "not the milk": contents are poured from
            many = [x for g in groups for x in g if x.plural or x.quant in ("all", "each", "both")]
            if role == "target" and many and cmd.goals and not (cmd.goals[-1][1].plural or cmd.goals[-1][1].quant):
                role = "source"  # "pour the cups into the bowl, but not the white one": one of the cups
            goal = (cmd.goals[-1][1] if cmd.goals[-1][0] != "and" else None) if cmd.goals else goal_before
            if role == "target" and goal is not None and _other_kind(m, goal):
                role, m.soft = "source", True  # "into the red bowl - not the black mug": no bowl, so a source
            if role == "target" and goal is not None and _bare_one(m) and _said_which(goal) and _by_state(m):
                # "into the red bowl, not the nearly empty one": the red bowl is already said; a state set against it
                # may be of the bowls or of what is poured: each is excluded only where it narrows (never empties)
                twin = replace(m, soft=True)
                excludes["source"].append(twin)
                m.unless_source = twin
            if role == "target" and goal is not None and _bare_one(m):
                _inherit(m, goal)  # "into a mug, not the yellow one": a mug (and so is the one set against it)
            excludes[role].append(m)
            excluded_role = role
            excluded_here = m
        linked = False
        seq = False
        last_kind = k
        contrast = excluded_role if k == "exclude" else None
    cmd.last_role = last_role
    if (
        verb is None
        and excluded_here
        and not cmd.goals
        and [len(g) for g in groups] == [1]
        and not any(it.kind == "adverb" for it in items)  # "the juice too": a second thing to pour
    ):
        if cmd.narrows is None:  # "..., the glass, not the jug": which of them is meant
            cmd.narrows, cmd.narrows_past = groups[0][0], excluded_here
    for g in groups:  # "both the milk and the juice": "both" counts the list, not the milk
        first = g[0]
        if len(g) == 2 and first.quant == "both" and not first.plural and first.described_beyond_quantity:
            first.quant = None
    if negated and seen_verb:
        cmd.negated = True
    elif negated and not cmd.top:
        return "you asked me not to do it, so there is nothing to do"
    if verb is None and not cmd.top and cmd.swap:
        return cmd  # "..., no, the other way round": it changes the clause before it
    if verb is None and not cmd.top:
        return None if not cmd.particles and not cmd.quantities else _stray(items)
    if participle and pre:  # what the wish was about is what the participle acts on
        groups, pre = [pre + [m for g in groups for m in g]], []
    return _frame(cmd, pre, groups)


def _intent(lemma: object) -> str | None:
    """The intent of a verb's lemma."""
    return vocabulary().verb_intent.get(str(lemma))


def _wish(first: Item, second: Item) -> bool:
    """ "I want the tea to end up in the mug", "I'd like the bowl to have the rice": the wish gives way to the verb
    that says where things go."""
    voc = vocabulary()
    a, b = voc.verb_intent.get(str(first.value)), voc.verb_intent.get(str(second.value))
    return a in ("have", "take") and (b in ("go", "receive") or str(second.value) in voc.verb_passive)


def _numeral_only(m: Mention) -> bool:
    """A phrase that is only a number written in digits ("170"): not a count of objects."""
    return m.numeral is not None and not (m.heads or m.ids or m.materials or m.colors or m.quant or m.content)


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


SUMMING_PRONOUNS = frozenset(
    {"both of them", "all of them", "them both", "them all", "the two of them", "they both", "the pair of them"}
    | {"the three of them", "all three of them", "all two of them"}
)


def _sums_up(m: Mention) -> bool:
    """ "the tea and the juice, both of them into the bowl": a plural pronoun of "both" / "all" said right after a
    list, in its clause, is the list again (as a bare "all" is), not more things to pour."""
    return m.text.strip().lower() in SUMMING_PRONOUNS


def _stray(items: list[Item]) -> Problem:
    words = " ".join(it.token.text for it in items if it.token is not None)
    return f"I could not follow '{words}': there is no object or verb in it"


def _frame(cmd: Command, pre: list[Mention], groups: list[list[Mention]]) -> Command | Problem:
    """Give the arguments their roles by the verb's frame."""
    intent = cmd.intent
    if cmd.lemma in vocabulary().verb_passive:  # "the milk needs to be poured into the bowl": the subject moves
        groups, pre = ([pre + [m for g in groups for m in g]] if (pre or groups) else []), []
    if intent == "have" and pre and not groups and cmd.verb.lower().startswith(("is what", "'s what")):
        groups, pre = [pre], []  # "sweets in the cereal bowl is what I'm after": what is wanted came first
    if intent in ("have", "take") and not cmd.goals and len(groups) == 1 and len(groups[0]) == 1:
        wanted = groups[0][0]
        if wanted.filled and wanted.content:  # "I need the red cup filled with water"
            cmd.withs, wanted.content, wanted.filled = list(wanted.content), [], False
            cmd.intent = intent = "fill"
    if intent == "fill" and pre and not groups:  # "the bowl needs filling with rice"
        groups, pre = [pre], []
    if intent == "go" and pre and cmd.withs and not cmd.goals and not groups:
        # "the empty glass should be full of juice", "the tall glass ends up with the water in it": what it holds
        # then is what goes into it
        intent = cmd.intent = "receive"
    if intent == "receive":  # "the bowl needs the milk", "the cup should have the water in it"
        if not pre:
            return f"say which container should get it ('{cmd.verb}' what?)"
        themes = [m for g in groups for m in g] + list(cmd.withs)
        goals = [(p, g) for p, g in cmd.goals if not g.pronoun]
        if not themes and not cmd.sources:
            return f"say what to pour into {pre[-1].text}"
        cmd.goals = [("into", pre[-1])] + goals
        cmd.withs, groups, pre = [], ([themes] if themes else []), pre[:-1]
        cmd.intent = intent = "move"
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
        before = [g for p, g in cmd.goals if p in ("in", "inside") and g.end <= cmd.verb_start]
        if before and len(before) < len(cmd.goals) and len(cmd.themes) == 1 and not cmd.sources:
            # "the water in the blue cup goes in the bowl": "in" before the verb says where the theme is
            cmd.goals = [(p, g) for p, g in cmd.goals if not any(g is b for b in before)]
            cmd.sources = before
        if not cmd.sources or not cmd.themes:
            return cmd
        # "I'd like the water from the blue cup to end up in the bowl": the theme is what the source holds (below)
        groups, pre = [cmd.themes], []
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
        for src in cmd.sources:  # "put whatever's in the jar into the bowl": with nothing else moved, what it holds
            src.moves_contents = True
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
    holding = ""  # the verb of the last clause that only takes hold ("hold", "keep", "grab")
    motives: list[Mention] = []
    whole = [k for k, c in enumerate(commands) if c.themes and c.goals and c.intent in ("pour", "place", "move", None)]
    for k, cmd in enumerate(commands):
        if whole and k < whole[-1] and _a_motive(cmd):
            # "I need water. pour the jug into the yellow mug", "the milk has got to go, pour it into the bowl": a
            # wish with nowhere of its own, before a whole request, is why the request is made (round 9); the
            # request must be able to give it (checked against the scene)
            motives.extend(cmd.themes)
            continue
        got = _quantities(cmd)
        if isinstance(got, str):
            return got
        if got[0] is not None:
            tilt = got[0]
        if got[1] is not None:
            duration = got[1]
        if cmd.intent == "tilt" and cmd.themes and cmd.goals and not cmd.sources:
            # "tilt the blue cup to 80 degrees over the white cup": a pour at that tilt; "tilt the water bottle slowly
            # into the small glass" (round 9): a pour at the skill's own tilt
            cmd.intent = "pour"
        if cmd.intent == "tilt":
            if got[0] is None:
                return f"say how far to tilt ('{cmd.verb} 90', '{cmd.verb} it to 90 degrees'), or leave the tilt out"
            stray = [t for t in cmd.themes if t.pronoun not in ("it", "them")] + [g for _, g in cmd.goals]
            if stray:
                return f"I could not use '{stray[0].text}' with '{cmd.verb}': the tilt is of the container I pour from"
            continue
        # "pour it away into the grey bowl": "away" said with where it goes names no other place
        away = [p for p in cmd.particles if p in ("back", "away", "aside") and not (p == "away" and cmd.goals)]
        if away:
            return f"I can only pour into, or put things into, a container the instruction names ('{away[0]}')"
        if cmd.intent == "take" and not cmd.goals:
            if not cmd.themes and got[1] is not None and cmd.verb.lower() in ("hold", "keep") and not cmd.sources:
                continue  # "..., tilt 90 and hold 3 seconds": how long the pour holds (round 9)
            if not cmd.themes:
                return f"say what to {cmd.verb}"
            carried = list(cmd.themes)
            holding = (cmd.verb or "").lower()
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
    # a hold after the pour ("... and keep the jug tilted for 5 seconds"): of what is poured, or no part of this task
    held = [(m, holding) for m in carried if not m.pronoun]
    if not sources and not implicit and not targets:
        return NO_TASK
    # No verb at all ("juice into the bowl"): what is moved decides, as for "move", but a full container is poured.
    return Request(
        intent or "elliptic",
        sources,
        targets,
        excludes,
        antecedents,
        tilt,
        duration,
        implicit,
        held=held,
        motives=motives,
    )


def _a_motive(cmd: Command) -> bool:
    """Whether a clause only wishes for something or says it must go, with nowhere and nothing more ("I need water",
    "the milk has got to go")."""
    plain = not (cmd.goals or cmd.sources or cmd.withs or cmd.quantities or cmd.negated or cmd.corrects or cmd.swap)
    return plain and bool(cmd.themes) and cmd.lemma in ("have", "go") and cmd.recipient is None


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


ANTECEDENT_REACH = 16  # how many phrases back a pronoun looks for what it refers to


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
        # bounded: the phrases said just before (a pronoun after many arguments of its own verb, "pour it and it and
        # it ...", would otherwise look back over all of them, the square of the text's length)
        for j in range(i - 1, max(-1, i - 1 - ANTECEDENT_REACH), -1):
            prev, pci, ptop = flat[j]
            if prev.pronoun in ("you", "me") or prev is m:
                continue
            if ptop is top:
                continue  # its own phrase ("the cup next to it" cannot mean that cup)
            if direct and pci == ci and prev is ptop:
                continue  # another argument of the same verb ("pour the water into it")
            if direct and pci != ci and prev is not ptop:
                prev = ptop  # "that bottle of juice, pour it ...": a verb's "it" is the whole phrase, not the juice
            out[id(m)] = out.get(id(prev), prev) if prev.pronoun else prev
            break
    return out
