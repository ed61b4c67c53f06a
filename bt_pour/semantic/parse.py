"""Tokens to phrase structure with the LALR grammar (grammar.lark), in time linear in the number of tokens.

The lexicon gives each token its possible categories; the parser feeds the first one the grammar accepts in
its current state (like a contextual lexer), so "empty" is a verb in "empty the cup" and a state in "the empty
cup". The first token no category of which fits is where the parse stops: nothing after a word the grammar
cannot place is guessed at. The tree becomes clauses of items whose noun phrases are `Mention`s.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any

from lark import Lark, Tree
from lark import Token as LarkToken
from lark.exceptions import UnexpectedInput

from bt_pour.resources import package_file
from bt_pour.semantic.lexicon import Token

logging.getLogger("lark").setLevel(logging.ERROR)  # the grammar's shift/reduce choices are deliberate (longest phrase)


@lru_cache(maxsize=1)
def grammar() -> Lark:
    """The LALR parser, built once per grammar text and kept in the user's cache folder (building it costs ~0.3 s)."""
    text = package_file(__package__, "grammar.lark").read_text()
    options = {"parser": "lalr", "lexer": "basic", "start": "start", "maybe_placeholders": False}
    cache = _cache_file(text)
    try:
        return Lark(text, cache=str(cache) if cache else False, **options)
    except OSError:  # an unwritable or damaged cache never stops the resolver
        return Lark(text, **options)


def _cache_file(text: str) -> Path | None:
    """Where the built parser is cached: $XDG_CACHE_HOME/bt_pour (default ~/.cache/bt_pour), keyed by the grammar."""
    import hashlib
    import os

    import lark

    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "bt_pour"
    try:
        base.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    key = hashlib.sha256(f"{lark.__version__}\n{text}".encode()).hexdigest()[:16]
    return base / f"grammar-{key}.lark.cache"


@dataclass
class Relation:
    """A relation to landmarks: next to, nearer to, farthest from, behind, left of, between."""

    kind: str  # near | far | behind | front | left | right | between
    degree: str  # pos | comp | sup
    landmarks: list[Mention]
    text: str


@dataclass
class Mention:
    """What one noun phrase says about the object(s) it means."""

    text: str
    start: int
    end: int
    pronoun: str | None = None  # it | them | you | me
    ids: list[tuple[str | None, str]] = field(default_factory=list)  # (scene id or None if unknown, as written)
    heads: list[tuple[str, str, str]] = field(default_factory=list)  # (kind, name, word): the head is the last word
    head_senses: list[tuple[str, str]] = field(default_factory=list)  # every (kind, name) the head word may have
    plural: bool = False
    colors: list[str] = field(default_factory=list)
    materials: list[tuple[str, str]] = field(default_factory=list)  # (material or "other"/"any", word)
    sizes: list[tuple[str, int, str]] = field(default_factory=list)  # (dimension, +1/-1/0 the middle, pos|comp|sup)
    fills: list[tuple[str, str]] = field(default_factory=list)  # (empty|full|half, pos|comp|sup)
    sides: list[tuple[str, str | None]] = field(default_factory=list)  # (side, frame: None|robot|user)
    superlatives: list[str] = field(default_factory=list)  # near | far, to the viewer
    ordinal: tuple[int, str | None, str | None] | None = None  # (n, counted from side, frame)
    other: bool = False
    quant: str | None = None  # all | both | each | any
    number: int | None = None
    numeral: float | None = None  # the number as written ("170", "0.5"), for a tilt said without a unit
    relations: list[Relation] = field(default_factory=list)
    content: list[Mention] = field(default_factory=list)
    without: list[Mention] = field(default_factory=list)
    possessor: Mention | None = None
    partitive: Mention | None = None  # "the smaller of the two cups"
    shade: bool = False
    moves_contents: bool = False  # "the water from the blue cup": the contents are what moves (so: pour)
    able_only: bool = False  # "everything you can pick up": only those the robot can take (the rest is no reason)
    nots: list[Mention] = field(default_factory=list)  # "that isn't empty", "that's not the small one"
    unseen: list[str] = field(default_factory=list)  # unknown words before the noun: properties I cannot see
    near: dict[str, list[str]] = field(default_factory=dict)  # an unknown id as written -> the ids it is close to
    filled: bool = False  # "the cup filled with water": what it should hold (a wish), or what it holds
    # an exclusion said after the target that is no thing of the target's kind ("into the bowl - not the black mug"):
    # it excludes from the sources only where it narrows them (it never leaves no source)
    soft: bool = False
    # "coffee into the measuring cup, the red one": said after the target, it may instead say which holder of the
    # contents said alone is meant (that phrase); tried only when the target it narrows is none
    or_source: Mention | None = None
    # "into the red bowl, not the nearly empty one": the same exclusion set against the sources (soft); when that one
    # narrows them, this one (of the targets) is not applied
    unless_source: Mention | None = None

    @property
    def described_beyond_quantity(self) -> bool:
        """Whether it says anything but "all" / "both"."""
        return bool(self.ids or self.heads or self.colors or self.materials or self.sides or self.relations)


@dataclass
class Item:
    """One item of a clause: a verb, an argument (a mention with its preposition) or a word that changes nothing."""

    kind: str  # verb neg bare goal goal_same source with_arg exclude amount quantity particle adverb polite answer link
    # manner unknown, and correct (the clause corrects the one before it)
    token: Token | None = None
    mention: Mention | None = None
    value: Any = None


@dataclass
class ParseError:
    """Where the grammar could not go on."""

    index: int  # token index (len(tokens) when the text ended too soon)
    expected: list[str]


def parse(
    tokens: list[Token], text: str, aside: Callable[[list[Token], int, int], bool] | None = None
) -> list[list[Item]] | ParseError:
    """Clauses of items, or where the parse stopped; feeding is one step per token. With `aside`, a part between
    commas or separators that the grammar cannot follow, tokens[a:b], is set aside when `aside(tokens, a, b)` says
    it may be (`parse_parts` says where): the parser goes back to its state where the part began and goes on
    after it, so no token is fed twice and the cost stays linear."""
    parsed = parse_parts(tokens, text, aside)
    return parsed if isinstance(parsed, ParseError) else parsed[0]


# The categories a part of the instruction ends at: the grammar's separators, and a comma between items.
PART_ENDS = ("CSEP", "PERIOD", "SEMI", "COLON", "QMARK", "EXCL", "DASH", "CORRECT", "COMMA")
MAX_ASIDES = 8  # parts set aside in one instruction; more and the instruction is not one request with asides


# The tokens a clause after a complete request may open with: "..., then you can have a breather", "... and have a
# good one" (issue 23, round 8).
CLAUSE_OPENS = (*PART_ENDS, "CONJ", "SEQ")
TAIL_TOKENS = 24  # what comes after a request is short: looking at it stays a constant per opening (linear)


def parse_parts(
    tokens: list[Token],
    text: str,
    aside: Callable[[list[Token], int, int], bool] | None = None,
    tail: Callable[[list[Token], int], bool] | None = None,
) -> tuple[list[list[Item]], list[tuple[int, int]]] | ParseError:
    """`parse`, with the token ranges [a, b) of the parts set aside. With `tail`: at a clause opening (a separator,
    "and", "then") where the words before it are a whole request, tokens[a:] from the opening on (at most
    TAIL_TOKENS) are set aside when `tail(tokens, a)` says they may be (what comes after the request: "..., then you
    can have a breather"), and the parse ends there."""
    ip = grammar().parse_interactive()
    # the parser's state where the current part began (values not copied: the parser never changes a tree it made)
    mark, mark_at = ip.copy(deepcopy_values=False), 0
    asides: list[tuple[int, int]] = []
    n, k = len(tokens), 0
    while k <= n:
        if k == n:
            try:
                tree = ip.feed_eof()
                break
            except UnexpectedInput:
                error = ParseError(n, [])
        else:
            tok = tokens[k]
            choices = ip.choices()
            if tail is not None and n - k <= TAIL_TOKENS and tok.has(*CLAUSE_OPENS) and "$END" in choices:
                if tail(tokens, k):  # the request is whole, and what follows it may be set aside: end here
                    try:
                        # on a copy: an end the parser offers may still not reduce ("but & c'mon"), and then
                        # the words are parsed on as if no tail were there
                        tree = ip.copy(deepcopy_values=False).feed_eof()
                    except UnexpectedInput:
                        pass
                    else:
                        asides.append((k, n))
                        break
            cat = next((c for c in tok.cats if c in choices), None)
            error = ParseError(k, sorted(c for c in choices if c.isupper())) if cat is None else None
            if cat is not None:
                try:
                    ip.feed_token(LarkToken(cat, str(k)))
                except UnexpectedInput:
                    error = ParseError(k, [])
            if error is None:
                tok.chosen = cat
                k += 1
                if cat in PART_ENDS:
                    mark, mark_at = ip.copy(deepcopy_values=False), k
                continue
        end = next((j for j in range(error.index, n) if tokens[j].has(*PART_ENDS)), n)
        if aside is None or len(asides) >= MAX_ASIDES or end <= mark_at or not aside(tokens, mark_at, end):
            return error
        asides.append((mark_at, end))
        ip, k = mark.copy(deepcopy_values=False), end  # the part never happened; go on from where it ends
    return Builder(tokens, text).clauses(tree), asides


class Builder:
    """The parse tree as clauses and mentions (the tree's depth is bounded by the grammar, so no deep recursion)."""

    def __init__(self, tokens: list[Token], text: str) -> None:
        self.tokens = tokens
        self.text = text

    def tok(self, leaf: LarkToken) -> Token:
        """The lexicon token behind a parse leaf."""
        return self.tokens[int(leaf.value)]

    def clauses(self, tree: Tree) -> list[list[Item]]:
        """Each clause's items, in order; a clause after a correction marker starts with a `correct` item."""
        out: list[list[Item]] = []
        correcting = False
        for c in tree.children:
            if not isinstance(c, Tree):
                continue
            if c.data == "sep":
                leaf = c.children[0]
                correcting = correcting or (isinstance(leaf, LarkToken) and leaf.type == "CORRECT")
            elif c.data == "clause":
                items = [self.item(ch) for ch in c.children]
                if correcting and out:
                    items.insert(0, Item("correct", None))
                out.append(items)
                correcting = False
        return out

    def item(self, node: Tree | LarkToken) -> Item:
        """One clause item."""
        data = node.data
        kids = node.children
        if data in ("verb", "neg", "particle", "adverb", "polite", "answer", "link", "manner", "unknown", "swap"):
            t = self.tok(kids[0])
            return Item(data, t, value=t.value(t.chosen))
        if data == "bare":
            return Item("bare", mention=self.np(kids[0]))
        if data == "goal_same":  # "pour the water in as well": into the target already named
            t = self.tok(kids[0])
            return Item("goal_same", t, value=t.text.lower())
        if data == "quantity":
            qty = self.tok(kids[-1])
            prep = self.tok(kids[0]).text.lower().split()[0] if len(kids) == 2 else None  # "for about": "for"
            return Item("quantity", qty, value=(prep, qty.value("QTY")))
        head = self.tok(kids[0])
        body = kids[1]
        mention = self.content(body) if data == "with_arg" else self.np(body)
        return Item(data, head, mention, value=head.text.lower())

    # -- noun phrases -------------------------------------------------------------------------------------------
    def np(self, node: Tree) -> Mention:
        """A noun phrase's mention."""
        kids = node.children
        if node.data in ("you", "me"):
            t = self.tok(kids[0])
            return Mention(t.text, t.start, t.end, pronoun=node.data)
        if node.data == "pronoun":
            t = self.tok(kids[0])
            m = Mention(t.text, t.start, t.end, pronoun=_pronoun(t))
            if str(t.value("PRON") if t.has("PRON") else t.text).lower() in WHOLE:
                m.quant = "all"  # "the lot" with nothing before it to be the lot of is everything
            posts = kids[1:]
        else:
            m = self.main(kids[0])
            posts = kids[1:]
        for post in posts:
            self.post(m, post)
        self.span(m, node)
        return m

    def span(self, m: Mention, node: Tree) -> None:
        """Stretch a mention over every word of its phrase."""
        ends = [self.tok(v).end for v in node.scan_values(lambda v: isinstance(v, LarkToken))]
        m.end = max(ends + [m.end])
        m.text = self.text[m.start : m.end]

    def content(self, node: Tree) -> Mention:
        """What a container holds, as a mention ("with water", "of beans")."""
        if node.data == "pronoun":
            t = self.tok(node.children[0])
            return Mention(t.text, t.start, t.end, pronoun=_pronoun(t))
        return self.main(node.children[0] if node.data == "content" else node)

    def main(self, node: Tree) -> Mention:
        """The determiners, modifiers and head nouns of a noun phrase."""
        leaves = [leaf for leaf in node.scan_values(lambda v: isinstance(v, LarkToken))]
        toks = [self.tok(leaf) for leaf in leaves]
        m = Mention(self.text[toks[0].start : toks[-1].end], toks[0].start, toks[-1].end)
        for ch in node.children:
            if isinstance(ch, Tree) and ch.data == "possessor":
                m.possessor = self.possessor(ch)
            elif isinstance(ch, Tree) and ch.data == "pre":
                self.pre(m, self.tok(ch.children[0]))
            elif isinstance(ch, Tree) and ch.data == "nominal":
                self.nominal(m, ch)
            elif isinstance(ch, LarkToken):  # "both", "all three", "the two"
                self.pre(m, self.tok(ch))
        return m

    def possessor(self, node: Tree) -> Mention:
        """ "the blue cup's": a mention of its own."""
        toks = [self.tok(v) for v in node.scan_values(lambda v: isinstance(v, LarkToken))][:-1]
        m = Mention(self.text[toks[0].start : toks[-1].end], toks[0].start, toks[-1].end)
        for ch in node.children:
            if isinstance(ch, Tree) and ch.data == "pre":
                self.pre(m, self.tok(ch.children[0]))
            elif isinstance(ch, Tree) and ch.data == "nominal":
                self.nominal(m, ch)
            elif isinstance(ch, LarkToken) and ch.type == "IDENT":
                t = self.tok(ch)
                m.ids.append((t.value("IDENT"), t.text))
        return m

    def pre(self, m: Mention, t: Token) -> None:
        """A determiner, a quantifier or a number."""
        cat = t.chosen
        if cat in ("QUANT", "QUANT_NP"):
            m.quant = t.value(cat)
        elif cat in ("NUM", "NUM_NP"):
            v = float(t.value(cat))
            m.numeral = v if t.has("NUMBER") else None
            m.number = int(v) if v.is_integer() and v > 0 else None

    def nominal(self, m: Mention, node: Tree) -> None:
        """Modifiers and head nouns."""
        for ch in node.children:
            if isinstance(ch, Tree) and ch.data == "mod":
                self.mod(m, self.tok(ch.children[0]))
            elif isinstance(ch, Tree) and ch.data == "head":
                t = self.tok(ch.children[0])
                if t.chosen == "IDENT":
                    m.ids.append((t.value("IDENT"), t.text))
                    if t.near:
                        m.near[t.text] = list(t.near)
                else:
                    kind, _, name = str(t.value("NOUN")).partition(" ")
                    m.heads.append((kind, name, t.form or t.text))
                    m.head_senses = [tuple(str(v).partition(" ")[::2]) for c, v in t.senses if c == "NOUN"]
        if m.heads:
            kind, name, word = m.heads[-1]
            m.plural = _plural(word, name)
        elif (
            m.materials
            and m.materials[-1][1].lower().endswith("s")
            and m.materials[-1][0]
            not in (
                "coffee_beans",
                "lentils",
                "eggs",
                "candy",
            )
        ):
            m.plural = m.materials[-1][1].lower() not in ("contents",)

    def mod(self, m: Mention, t: Token) -> None:
        """One modifier."""
        cat = t.chosen
        v = t.value(cat)
        if cat == "COLOR":
            if v == "shade":
                m.shade = True
            else:
                m.colors.append(str(v))
        elif cat == "SIZE":
            dim, sign, degree = str(v).split()
            m.sizes.append((dim, {"+": 1, "-": -1}.get(sign, 0), degree))  # 0: the middle one ("medium-sized")
        elif cat == "FILL":
            state, degree = str(v).split()
            m.fills.append((state, degree))
        elif cat == "MATERIAL":
            m.materials.append((str(v), t.form or t.text))
        elif cat == "SIDE":
            m.sides.append((str(v), None))
        elif cat == "SUPERL":
            m.superlatives.append(str(v))
        elif cat == "ORD":
            m.ordinal = (int(v), None, None)
        elif cat == "OTHER":
            m.other = True
        elif cat == "UNK_MOD":
            m.unseen.append(t.text)

    def post(self, m: Mention, node: Tree) -> None:
        """A phrase after the head noun."""
        data, kids = node.data, node.children
        if data == "located":
            frame, sides = self.side_phrase(kids[1])
            m.sides.extend((s, frame) for s in sides)
        elif data == "counted_from":
            frame, sides = self.side_phrase(kids[1])
            n = m.ordinal[0] if m.ordinal else 1
            m.ordinal = (n, sides[-1] if sides else None, frame)
        elif data == "ordinal_from":
            n = int(self.tok(kids[0]).value("ORD"))
            frame, sides = self.side_phrase(kids[2])
            m.ordinal = (n, sides[-1] if sides else None, frame)
        elif data == "related":
            t = self.tok(kids[0])
            kind, degree = str(t.value("REL")).split()
            m.relations.append(Relation(kind, degree, [self.landmark(kids[1])], t.text))
        elif data == "between":
            t = self.tok(kids[0])
            lms = [self.landmark(k) for k in kids[1:] if isinstance(k, Tree)]
            m.relations.append(Relation("between", "pos", lms, t.text))
        elif data == "holding":
            inner = self.content(kids[1])
            m.fills.extend(inner.fills)  # "the mug with more coffee": the comparison is about the mug
            inner.fills = []
            m.content.append(inner)
            m.filled = m.filled or self.tok(kids[0]).text.lower().startswith(("filled", "full"))
        elif data == "inside":  # "the coffee that is in the red mug": the red mug's coffee
            m.possessor = self.landmark(kids[1])
        elif data == "relative_not":  # "that isn't blue", and a second one: "and isn't brown"
            neg = self.negated(kids[-1])
            if len(neg.colors) > 1 and " or " in f" {neg.text.lower()} ":
                # "that isn't blue or yellow": neither colour (an "or" between modifiers is a list, not a property)
                m.nots.extend(replace(neg, colors=[c]) for c in neg.colors)
            else:
                m.nots.append(neg)
        elif data == "lacking":
            m.without.append(self.content(kids[2]))
        elif data == "lacking_all":
            m.fills.append(("empty", "pos"))
        elif data == "not_holding":
            m.without.append(self.content(kids[1]))
        elif data == "of":
            inner = self.content(kids[1])
            if inner.heads or inner.quant or inner.number or inner.pronoun or inner.ids:
                m.partitive = inner  # "the smaller of the two", "one of the cups"
            else:
                m.content.append(inner)  # "a cup of water"
        elif data == "relative":
            for k in kids[1:]:
                if isinstance(k, Tree):
                    self.relative(m, k)

    def negated(self, node: Tree) -> Mention:
        """What a negated relative clause says an object is not, as a mention of its own."""
        toks = [self.tok(v) for v in node.scan_values(lambda v: isinstance(v, LarkToken))]
        if node.data == "rel_np":
            neg = self.main(node.children[0])
        else:
            neg = Mention(self.text[toks[0].start : toks[-1].end], toks[0].start, toks[-1].end)
            self.relative(neg, node)
        return neg

    def relative(self, m: Mention, node: Tree) -> None:
        """ "that is empty", "which has water in it", "that is farthest from the bowl"."""
        if node.data == "rel_mods":
            for ch in node.children:
                self.mod(m, self.tok(ch.children[0]))
        else:
            self.post(m, node)

    def side_phrase(self, node: Tree) -> tuple[str | None, list[str]]:
        """(frame, sides): "your left" is the robot's frame, "my left" the user's; otherwise the viewpoint's."""
        frame: str | None = None
        sides: list[str] = []
        for leaf in node.children:
            t = self.tok(leaf)
            if t.chosen == "POSSP":
                frame = "robot" if t.value("POSSP") == "you" else "user"
            elif t.chosen == "SIDE":
                sides.append(str(t.value("SIDE")))
        return frame, sides

    def landmark(self, node: Tree) -> Mention:
        """What a relation is relative to."""
        if node.data in ("pronoun", "you", "me"):
            t = self.tok(node.children[0])
            return Mention(t.text, t.start, t.end, pronoun=node.data if node.data != "pronoun" else _pronoun(t))
        m = self.main(node.children[0])
        for loc in node.children[1:]:
            self.post(m, loc)
        self.span(m, node)
        return m


PRONOUNS = {
    "it all": "it",
    "all of it": "it",
    "the lot": "it",
    "the whole lot": "it",
    "the whole lot of them": "them",
    "the lot of them": "them",
    "what's left": "it",
    "whatever's left": "it",
    "what is left": "it",
    "the same": "it",
    "this one": "this",
    "that one": "that",
    "them all": "them",
    "all of them": "them",
    "them both": "them",  # a floating quantifier says how many it refers to, nothing more
    "both of them": "them",
    "the two of them": "them",  # round 9: a count of them says how many, as "both" does
    "the pair of them": "them",
    "the three of them": "them",
    "all three of them": "them",
    "all two of them": "them",
    "they both": "them",
    "those two": "those",
    "these two": "these",
    "these ones": "these",
    "those ones": "those",
    "they": "them",
}


# Pronouns of a whole: with an antecedent they are all of it; with none, everything there is to pour.
WHOLE = frozenset(
    {"it all", "all of it", "the lot", "the whole lot", "the whole lot of them", "the lot of them", "them all"}
    | {"all of them"}
)


def _pronoun(t: Token) -> str:
    """A pronoun's plain form ("it all" is "it")."""
    word = str(t.value("PRON")) if t.has("PRON") else t.text.lower()
    return PRONOUNS.get(word, word)


def _plural(word: str, name: str) -> bool:
    """Whether a head word is its noun's plural: "cups", and "glasses" of "glass" (round 8: main read "the glasses" as
    one glass); not "glass" itself."""
    w = word.lower()
    if name.endswith("s"):
        return w != name and w.endswith("ses") and w.startswith(name[:-1])
    return w.endswith("s") and not w.endswith("ss")
