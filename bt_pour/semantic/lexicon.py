"""Words to grammar categories: the tokenizer, the lexicon (vocabulary plus the scene's words) and typo repair.

Tokenising is one pass over the characters; looking words up is one pass over the tokens with a bounded
look-ahead (the longest phrase in the lexicon), so the whole step is linear in the length of the text. A word
the lexicon does not know is compared with the lexicon's words (Damerau-Levenshtein, rapidfuzz); the closest
one is used only when it is clearly the closest, otherwise every close reading is kept for the resolver to
compare (and to ask about when they mean different things).

A word the lexicon does not know and no repair explains is kept as an unknown token (UNK_MOD before a noun it may
describe, UNK_WORD elsewhere); the resolver decides whether it could change the action, the objects or a limit
(bt_pour/semantic/unused.py). An id written without its separator ("cupC") is read as the id it spells; an id-like
word close to several ids is kept as an unknown id with those ids as the ones it may mean.
"""

from __future__ import annotations

import unicodedata
from bisect import bisect_right
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import yaml
from rapidfuzz import process
from rapidfuzz.distance import DamerauLevenshtein

from bt_pour.resources import data_file
from bt_pour.semantic.english import gerund, is_english, is_noun, same_word, told_form, unstretched

Sense = tuple[str, Any]  # (grammar category, value)

PUNCT: dict[str, str] = {
    ",": "COMMA",
    ".": "PERIOD",
    ";": "SEMI",
    ":": "COLON",
    "?": "QMARK",
    "!": "EXCL",
    "|": "SEMI",
    "-": "DASH",
    "--": "DASH",
    "—": "DASH",
    "–": "DASH",
    "...": "PERIOD",
    "…": "PERIOD",
    "//": "SEMI",
    "->": "GOAL",
    "→": "GOAL",
    "&": "CONJ",
    "+": "CONJ",
    # an aside in brackets is set off like one between dashes: "(thanks)", "[please]"
    "(": "DASH",
    ")": "DASH",
    "[": "DASH",
    "]": "DASH",
}
MODAL_CLITICS = {"'ll": "will", "'d": "would"}
# Words whose "'ll" / "'d" the lexicon knows as one word ("I'll", "that'd"): not split.
CLITIC_HOSTS = frozenset({"i", "we", "you", "he", "she", "it", "they", "that", "there", "who", "what", "this", "u"})
CLITIC_UNWRITTEN = frozenset({"thats", "theres", "heres", "wheres", "whats"})  # "'s" written without its apostrophe
QUOTES = frozenset("\"'`“”‘’«»„‚*~")  # quotation marks and *emphasis* carry no meaning
# Emoticons written as punctuation: a mood, not a word (emoji are dropped by their Unicode category).
EMOTICONS = (":-)", ":-(", ";-)", ":)", ":(", ";)", ":D", ":P", ":p", "<3", "^^", "^_^")
# Hedges that may stand inside a phrase without changing it ("should really be in", "needs to definitely go").
INNER_HEDGES = frozenset(
    {"really", "definitely", "probably", "ideally", "actually", "honestly", "certainly", "ever", "very", "awfully"}
    | {"only", "just", "still"}  # "that's only got a drop left", "has still got some in it"
)
UNWANTED = frozenset({"used", "touched", "disturbed"})  # "I don't want the big bowl used"
WHICHEVER = frozenset({"whichever", "whichever's"})  # "whichever glass is fuller": the glass that is fuller
MAX_FUZZY_WORDS = 3  # more unclear words than this and the instruction is not guessed at


@dataclass
class Piece:
    """One token of the text: a word, a number or a punctuation mark, with where it stands."""

    text: str  # normalised (lower case)
    raw: str  # as written
    start: int
    end: int
    kind: str  # word | number | punct


@dataclass
class Token:
    """A token with its senses (grammar categories) in order of preference."""

    senses: list[Sense]
    text: str  # the words it covers, as written
    start: int
    end: int
    typo: str | None = None  # the word as written, when it was read as a correction
    near: list[str] = field(default_factory=list)  # the ids an unknown id-like word is equally close to
    alternatives: list[str] = field(default_factory=list)  # other close readings of a typo
    chosen: str | None = None  # the category the parser took
    form: str = ""  # the lexicon's words for it (the repaired spelling of a typo)

    @property
    def cats(self) -> list[str]:
        """The categories it may be."""
        return [c for c, _ in self.senses]

    def value(self, cat: str) -> Any:
        """Its value in one category."""
        return next(v for c, v in self.senses if c == cat)

    def has(self, *cats: str) -> bool:
        """Whether it may be one of these categories."""
        return any(c in cats for c, _ in self.senses)

    @property
    def unknown(self) -> bool:
        """A word the lexicon does not know (and no repair explains)."""
        return not self.senses or all(c in ("UNK_MOD", "UNK_WORD") for c, _ in self.senses)


def tokenize(text: str) -> list[Piece]:
    """Split text into words, numbers and punctuation in one pass (no backtracking). Emoji and emoticons carry
    no instruction (a smile, a thumbs-up) and are skipped like quotation marks."""
    out: list[Piece] = []
    s = text.replace("’", "'").replace("‘", "'")
    n, i = len(s), 0
    while i < n:
        c = s[i]
        if c.isspace() or _emoji(c):
            i += 1
            continue
        if c in ":;<^" and (i == 0 or s[i - 1].isspace()):
            face = next((e for e in EMOTICONS if s.startswith(e, i)), None)
            if face is not None and (i + len(face) == n or s[i + len(face)].isspace() or s[i + len(face)] in ".,!?"):
                i += len(face)
                continue
        if c.isalnum() or c == "_" or (c == "-" and i + 1 < n and s[i + 1].isdigit() and (i == 0 or s[i - 1] == " ")):
            j = i + 1
            while j < n:
                d = s[j]
                if d.isalnum() or d == "_":
                    j += 1
                elif d in "-'." and j + 1 < n and s[j + 1].isalnum() and (d != "." or s[j - 1].isdigit()):
                    j += 1
                else:
                    break
            word = s[i:j]
            low = word.lower()
            if low in CLITIC_UNWRITTEN:  # "thats", "theres": the apostrophe left out
                out.append(Piece(low[:-1], word[:-1], i, j - 1, "word"))
                out.append(Piece("'s", word[-1:], j - 1, j, "word"))
                i = j
                continue
            clitic = next((c for c in MODAL_CLITICS if low.endswith(c)), None)
            if clitic and low[: -len(clitic)] not in CLITIC_HOSTS and len(low) > len(clitic) + 1:
                # "the kids'll go crazy", "the tea'd be cold": a noun and "will" / "would"
                k = j - len(clitic)
                out.append(Piece(low[: -len(clitic)], word[: -len(clitic)], i, k, _kind(low[: -len(clitic)])))
                out.append(Piece(MODAL_CLITICS[clitic], word[-len(clitic) :], k, j, "word"))
                i = j
                continue
            if low.endswith("'s") and len(low) > 2:  # possessive or "that's": the 's is its own token
                out.append(Piece(low[:-2], word[:-2], i, j - 2, _kind(low[:-2])))
                out.append(Piece("'s", word[-2:], j - 2, j, "word"))
            else:
                out.append(Piece(low, word, i, j, _kind(low)))
            i = j
            continue
        if c in QUOTES:
            if c == "'" and s[i + 1 : i + 3].lower() == "em" and (i + 3 == n or not s[i + 3].isalnum()):
                out.append(Piece("them", s[i : i + 3], i, i + 3, "word"))  # "put 'em in the bowl"
                i += 3
                continue
            i += 1  # quotation marks carry no meaning here
            continue
        two = s[i : i + 2]
        three = s[i : i + 3]
        if three == "...":
            out.append(Piece("...", three, i, i + 3, "punct"))
            i += 3
        elif two in ("--", "->", "//"):
            out.append(Piece(two, two, i, i + 2, "punct"))
            i += 2
        else:
            out.append(Piece(c, c, i, i + 1, "punct"))
            i += 1
    return out


def _in_noun_phrase(toks: list[Token], k: int) -> bool:
    """Whether toks[k] stands where a noun phrase's head does: right after a determiner or a possessive ("the
    heating"), or after one word the lexicon does not know that follows one ("the bus stop")."""
    det = ("DET", "POSSP")
    if k and toks[k - 1].has(*det) and not toks[k - 1].has("PRON"):
        return True
    return k > 1 and toks[k - 1].unknown and toks[k - 2].has(*det) and not toks[k - 2].has("PRON")


def _a_name(p: Piece) -> bool:
    """A word written with a capital and then small letters ("Sam", "Dave"), which could be a name."""
    return len(p.raw) >= 3 and p.raw[0].isupper() and p.raw[1:].islower() and p.raw.isalpha()


def _emoji(c: str) -> bool:
    """A pictograph, its variation selector or joiner (Unicode "So" above the Latin ranges, VS16, ZWJ, skin tones)."""
    o = ord(c)
    if o < 0x2190:
        return False
    return o in (0xFE0F, 0x200D) or 0x1F3FB <= o <= 0x1F3FF or unicodedata.category(c) == "So"


def _kind(word: str) -> str:
    """A number is written with digits ("2", "0.5", "-1.2"); "inf", "nan" and "1e9" are words."""
    body = word.lstrip("-")
    if body and all(c in "0123456789." for c in body) and body.count(".") <= 1 and body.strip("."):
        return "number"
    return "word"


def load_vocabulary() -> dict[str, Any]:
    """The lexicon file (agent/vocabulary.yaml)."""
    # libyaml when present: the pure-Python scanner costs ~0.3 s on this file at every start.
    return yaml.load(
        data_file("agent", "vocabulary.yaml").read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    )


def _phrase_key(phrase: str) -> tuple[str, ...]:
    text = str(phrase)
    if text.startswith("'"):  # a clitic ("'s", "'re") is a token of its own, then the words after it ("'s not")
        first, _, rest = text.partition(" ")
        return (first, *(p.text for p in tokenize(rest)))
    return tuple(p.text for p in tokenize(text))


class Vocabulary:
    """The static lexicon: phrase (a tuple of tokens) -> senses, built once from agent/vocabulary.yaml."""

    def __init__(self, doc: dict[str, Any]) -> None:
        self.phrases: dict[tuple[str, ...], list[Sense]] = {}
        self.verb_intent: dict[str, str] = {}
        self.verb_passive: set[str] = set()  # lemmas whose subject is what is moved ("needs to be poured")
        for lemma, spec in doc["VERB"].items():
            self.verb_intent[lemma] = spec["intent"]
            if spec.get("passive"):
                self.verb_passive.add(lemma)
            for form in spec["forms"]:
                self._add(form, "VERB", lemma)
                if str(form).startswith("what i") and str(form).endswith(" is"):  # "X in Y is what I'm after"
                    for be in ("is ", "'s "):
                        self._add(be + str(form)[: -len(" is")], "VERB", lemma)
                first, _, rest = str(form).partition(" ")
                if first in ("needs", "need") and rest.endswith("ing"):  # "wants filling", "want emptying" (round 6)
                    self._add(("wants " if first == "needs" else "want ") + rest, "VERB", lemma)
                if str(form).startswith("should "):  # "is supposed to end up", "'s meant to have": as "should"
                    for like in doc["SHOULD"]:
                        self._add(f"{like} {str(form)[7:]}", "VERB", lemma)
                        if lemma == "go" and str(form).endswith(" be"):
                            for posture in doc.get("POSTURE", []):  # "'s supposed to be sitting in"
                                self._add(f"{like} {str(form)[7:]} {posture}", "VERB", lemma)
                if lemma == "go" and str(form).endswith(" be"):
                    for posture in doc.get("POSTURE", []):  # "should be sitting in", "needs to be going in" (round 8)
                        self._add(f"{form} {posture}", "VERB", lemma)
                if spec.get("passive") and str(form).startswith("to be "):  # "the juice is to be poured into" (round 9)
                    for be in ("is", "are", "'s", "'re"):
                        self._add(f"{be} {form}", "VERB", lemma)
        for kind, words in doc["CONTROL"].items():
            for w in words:
                self._add(w, "CONTROL", kind)
        for kind, words in doc["UNIT"].items():
            for w in words:
                self._add(w, "UNIT", kind)
        for cat in (
            "NONTASK",
            "AMOUNT",
            "MANNER",
            "SUBJ",
            "STORY",
            "CORRECT",
            "SWAP",
            "CANCEL",
            "COPNEG",
            "ANDNOT",
            "HAVENOT",
            "WH",
            "NEG",
            "POLITE",
            "WRAP",
            "SEQ",
            "CONJ",
            "ADV",
            "DET",
            "PRON",
            "YOU",
            "ME",
            "SIDE_NOUN",
            "OTHER",
            "BETWEEN",
            "EXCEPT",
            "GOAL",
            "SRC",
            "WITH",
            "WITHOUT",
            "OF",
            "RELPRON",
            "COP",
            "HAVE",
            "PARTICLE",
            "AT",
            "FOR",
            "BY",
        ):
            for w in doc[cat]:
                self._add(w, cat, _phrase_key(w)[0] if cat in ("NONTASK", "WH", "FOR", "AT") else str(w))
                if cat in ("POLITE", "WRAP") and " me" in f" {w} ":  # "do us a favour": "us" for "me"
                    self._add(" ".join("us" if x == "me" else x for x in str(w).split()), cat, str(w))
                if cat == "POLITE" and str(w).startswith("when you "):  # "if you get a sec", "whenever you can"
                    for like in ("if you ", "whenever you "):
                        self._add(like + str(w)[len("when you ") :], cat, str(w))
                if cat == "CORRECT" and not str(w).startswith("or "):  # "..., or actually, the bowl" (round 6)
                    self._add("or " + str(w), cat, str(w))
                if cat == "POLITE" and str(w).startswith("that would be "):  # "the milk in the cup would be lovely"
                    for like in ("would be ", "that'd be ", "'d be "):
                        self._add(like + str(w)[len("that would be ") :], cat, str(w))
        for cat in (
            "POSSP",
            "QUANT",
            "NUM",
            "ORD",
            "COLOR",
            "SIZE",
            "FILL",
            "SIDE",
            "SUPERL",
            "REL",
            "NOUN",
            "MATERIAL",
        ):
            for value, words in doc[cat].items():
                for w in words:
                    self._add(w, cat, value)
        for w, v in (
            ("yes", "yes"),
            ("yeah", "yes"),
            ("yep", "yes"),
            ("sure", "yes"),
            ("correct", "yes"),
            ("nope", "no"),
            ("neither", "no"),
            ("none", "no"),
            ("neither of them", "no"),
            ("none of them", "no"),
        ):
            self._add(w, "ANSWER", v)
        self._add("'s", "POSS", "'s")
        # read only by the person guard (offline.py), never by the lexer: people stay what they were to the parse
        self.persons = frozenset(str(w).lower() for w in doc.get("PERSON", []))
        self.body = frozenset(str(w).lower() for w in doc.get("BODY", []))
        # read only when a part the grammar cannot follow is set aside (unused.inert_part)
        self.conditions = frozenset(str(w).lower() for w in doc.get("CONDITION", []))
        self.words = sorted({k[0] for k in self.phrases if len(k) == 1 and k[0].isalpha() and len(k[0]) >= 3})
        self.max_len = max(len(k) for k in self.phrases)
        self.prefixes = {k[:i] for k in self.phrases for i in range(1, len(k))}
        self.all_words = {w for k in self.phrases for w in k}  # words of phrases are known, not typos

    def _add(self, phrase: Any, cat: str, value: Any) -> None:
        key = _phrase_key(phrase)
        senses = self.phrases.setdefault(key, [])
        if (cat, value) not in senses:
            senses.append((cat, value))


@lru_cache(maxsize=1)
def vocabulary() -> Vocabulary:
    """The shipped lexicon (read once)."""
    return Vocabulary(load_vocabulary())


def color_name(word: str) -> str:
    """A colour word's canonical name ("grey" -> "gray", "transparent" -> "clear"); unknown colours stay as written."""
    w = word.lower()
    return next((str(v) for c, v in vocabulary().phrases.get((w,), []) if c == "COLOR" and v != "shade"), w)


@dataclass
class SceneWords:
    """What the scene adds to the lexicon: its ids, the stems of its ids, its labels, colours and descriptions."""

    ids: dict[str, str]  # lower-case id -> id
    phrases: dict[tuple[str, ...], list[Sense]]
    colors: set[str]
    words: list[str]  # single words a typo may be corrected to
    present: set[str]  # words whose meaning is in this scene (class, label, colour, material, id stem)
    spelt: dict[str, list[str]] = field(default_factory=dict)  # an id without its separators -> the ids
    letter_stems: set[str] = field(default_factory=set)  # stems of ids of the form stem_X ("cup" of cup_A)


def scene_words(facts: list[dict[str, Any]], voc: Vocabulary) -> SceneWords:
    """The scene's part of the lexicon."""
    ids = {f["id"].lower(): f["id"] for f in facts}
    phrases: dict[tuple[str, ...], list[Sense]] = {}
    present: set[str] = set()
    colors: set[str] = set()

    def add(key: tuple[str, ...], sense: Sense) -> None:
        if not key:
            return
        lst = phrases.setdefault(key, [])
        if sense not in lst:
            lst.append(sense)

    for f in facts:
        present.add(f["class"])
        present.add(f["class"] + "s")
        if f.get("material"):
            present.update(w for w in f["material"].split("_"))
        if f.get("color"):
            col = f["color"].lower()
            colors.add(color_name(col))
            present.add(col)
            held = {str(x.get("material") or "").lower() for x in facts}
            known = voc.phrases.get((col,), [])
            if not known or (all(c != "COLOR" for c, _ in known) and col not in held):
                # "the cream bowl": an object's colour is a colour in its scene, also when the lexicon knows the
                # word otherwise (a material no object here holds, "cream", "chocolate"); read first as the colour
                add((col,), ("COLOR", col))
        if f.get("label"):
            key = _phrase_key(f["label"])
            present.update(key)
            add(key, ("NOUN", "label " + " ".join(key)))
            if len(key) == 1:
                add((key[0] + "s",), ("NOUN", "label " + key[0]))
        for stem in _stems(f["id"]):
            present.add(stem)
            if (stem,) not in voc.phrases:
                add((stem,), ("NOUN", "stem " + stem))
        for w in _phrase_key(f.get("description") or ""):
            if w.isalpha() and len(w) >= 3 and (w,) not in voc.phrases:
                add((w,), ("NOUN", "desc " + w))
    classes = {f["class"] for f in facts}
    for f in facts:
        # "the pot" for the teapot, "the cup" for a teacup (round 6): a one-word class or label that ends with a
        # noun the lexicon knows is a thing of that kind, when no object here is of that kind itself
        for name, kind in ((f["class"], "class"), (f.get("label") or "", "label")):
            if " " in name or len(name) < 6:
                continue
            for cut in range(3, len(name) - 2):
                tail = name[cut:]
                if tail not in classes and any(c == "NOUN" for c, _ in voc.phrases.get((tail,), [])):
                    add((tail,), ("NOUN", f"{kind} {name}"))
                    break
    words = sorted({k[0] for k in phrases if len(k) == 1 and k[0].isalpha() and len(k[0]) >= 3})
    spelt: dict[str, list[str]] = {}
    letters: set[str] = set()
    for f in facts:
        spelt.setdefault(_spelt(f["id"]), []).append(f["id"])
        stem, _, tail = f["id"].lower().rpartition("_")
        if stem and len(tail) == 1:
            letters.add(stem)
    return SceneWords(ids, phrases, colors, words, present, spelt, letters)


def _adverb(t: Token) -> bool:
    """An adverb the lexicon does not know ("terribly", "painfully"): it can only say how much, never what to do."""
    return not t.senses and len(t.text) > 4 and t.text.lower().endswith("ly")


def _spelt(word: str) -> str:
    """An id as letters and digits only: cup_A, cup-A, CupA and cupa are all "cupa"."""
    return "".join(c for c in word.lower() if c.isalnum())


def within(spans: list[tuple[int, int]]) -> Callable[[int], bool]:
    """Whether a character offset lies in one of the (sorted, disjoint) spans: a binary search, so that setting
    remarks aside stays linear in the length of the text."""
    starts = [a for a, _ in spans]

    def inside(pos: int) -> bool:
        k = bisect_right(starts, pos) - 1
        return k >= 0 and pos < spans[k][1]

    return inside


def _close_id(a: str, b: str) -> bool:
    """Ids one edit apart, with the same first letter (cupd and cupa; not cupd and mug1)."""
    return a[:1] == b[:1] and DamerauLevenshtein.distance(a, b, score_cutoff=1) <= 1


def _stems(object_id: str) -> list[str]:
    """Alphabetic parts of an id: cup_water -> cup, water; banana_1 -> banana."""
    return [p.lower() for p in object_id.replace("-", "_").split("_") if p.isalpha() and len(p) >= 3]


class Lexer:
    """Text -> tokens with senses, for one scene: look-ups, phrases, ids, quantities and typo readings."""

    def __init__(self, scene: SceneWords, voc: Vocabulary | None = None) -> None:
        self.voc = voc or vocabulary()
        self.scene = scene
        self._fuzzy_cache: dict[str, list[str]] = {}
        self._choices = sorted(set(self.voc.words) | set(scene.words))
        self._scene_words = {w for k in scene.phrases for w in k}
        self._prefixes = self.voc.prefixes | {k[:i] for k in scene.phrases for i in range(1, len(k))}

    # -- looking words up -----------------------------------------------------------------------------------------
    def senses(self, key: tuple[str, ...]) -> list[Sense]:
        """Every sense of a phrase, from the scene and the vocabulary."""
        return self.scene.phrases.get(key, []) + self.voc.phrases.get(key, [])

    def known(self, word: str) -> bool:
        """Whether a single word is in the lexicon (alone or as the start of a phrase) or is an id."""
        key = (word,)
        return (
            word in self.voc.all_words
            or key in self.scene.phrases
            or word in self.scene.ids
            or (word in self._scene_words)
        )

    def corrections(self, word: str) -> list[str]:
        """Lexicon words a typo may stand for, best first; more than one means it is unclear which."""
        if word in self._fuzzy_cache:
            return self._fuzzy_cache[word]
        out: list[str] = []
        if word.isalpha() and len(word) >= 3:
            limit = 1 if len(word) <= 5 else 2
            found = process.extract(word, self._choices, scorer=DamerauLevenshtein.distance, score_cutoff=2, limit=None)
            scored = []
            for cand, dist, _ in found:
                anagram = sorted(cand) == sorted(word)
                if dist > limit and not (anagram and len(word) >= 4):
                    continue
                if abs(len(cand) - len(word)) > 2 or (len(cand) < 3):
                    continue
                if cand[0] != word[0] and cand[:2] != word[1::-1]:
                    continue  # typos keep the first letter (or swap the first two); "round" is not "ground"
                # Closeness first, then a meaning this scene has; anagrams and a shared first letter only order
                # the readings that are equally close (each one is tried; see OfflineResolver).
                rank = (
                    min(dist, 1) if anagram else dist,
                    0 if self._present(cand) else 1,
                    0 if anagram else 1,
                    0 if cand[0] == word[0] else 1,
                    abs(len(cand) - len(word)),
                )
                scored.append((rank, cand))
            scored.sort()
            if scored:
                best = scored[0][0][:2]
                out = [c for r, c in scored if r[:2] == best]
        self._fuzzy_cache[word] = out
        return out

    def _present(self, word: str) -> bool:
        """Whether a word's meaning is available in the scene (function words always are)."""
        senses = self.senses((word,))
        if not senses:
            return any(k[0] == word for k in self.voc.phrases)  # first word of a phrase
        for cat, value in senses:
            if cat not in ("NOUN", "MATERIAL", "COLOR"):
                return True
            if cat == "COLOR" and str(value) in self.scene.colors:
                return True
            if cat in ("NOUN", "MATERIAL") and word in self.scene.present:
                return True
        return False

    # -- the pass over the text -----------------------------------------------------------------------------------
    def raw(self, pieces: list[Piece]) -> list[Token]:
        """The tokens as written: no typo repaired (to find the remarks before anything is repaired)."""
        return self._lex(  # a word the lexicon knows is that word, as readings() takes it ("oranges" is no orange_1)
            pieces,
            [
                p.text
                if self.known(p.text)
                else self._unstretched(p) or self._spelt_id(p, pieces[i - 1] if i else None)[0] or p.text
                for i, p in enumerate(pieces)
            ],
        )

    def _unstretched(self, p: Piece) -> str | None:
        """A word of the lexicon said with a letter stretched ("sloooowly" is "slowly"); None otherwise."""
        if p.kind != "word":
            return None
        word = unstretched(p.text, self.voc.all_words)
        return word if word is not None and self.known(word) else None

    def english_words(
        self, pieces: list[Piece], as_written: list[tuple[int, int]] | None = None
    ) -> list[tuple[int, int]]:
        """The character spans of words that English knows and the lexicon does not, which a repair would read as a
        word of the lexicon ("pounding" as "pouring", "bus" as "but", "knocked" as "knock"): each may be that word of
        English, not a typo (issue 23, round 9). So may a name, a word written with a capital that English does not
        know ("Sam", "Dave"). A form of a word of control is not among them: it is read as that word wherever it
        stands ("sped" is "speed"; "ran" is no "rad", "boots" no "boost")."""
        out = []
        as_is = within(as_written or [])
        for i, p in enumerate(pieces):
            if p.kind != "word" or as_is(p.start) or self.known(p.text) or self._id_like(p.text):
                continue
            if self._unstretched(p) is not None or not (is_english(p.text) or _a_name(p)):
                continue
            exact, close = self._spelt_id(p, pieces[i - 1] if i else None)
            if exact is not None or close is not None:
                continue
            alts = self.corrections(p.text)
            if alts and not any(self._control((a,)) and same_word(p.text, a) for a in alts):
                out.append((p.start, p.end))
        return out

    def readings(
        self, pieces: list[Piece], as_written: list[tuple[int, int]] | None = None
    ) -> tuple[list[list[Token]], list[Token]]:
        """Token lists, one per combination of unclear typo readings (usually one); and the unknown words.
        Words inside the `as_written` character spans (remarks) are not repaired."""
        forms: list[list[str]] = []
        unclear: list[int] = []
        near: dict[int, list[str]] = {}
        as_is = within(as_written or [])
        for i, p in enumerate(pieces):
            if p.kind != "word" or self.known(p.text):
                forms.append([p.text])
                continue
            stretched = self._unstretched(p)
            if stretched is not None:
                forms.append([stretched])  # "sloooowly": the word, not a typo to guess at
                continue
            exact, close = self._spelt_id(p, pieces[i - 1] if i else None)
            if exact is not None:
                forms.append([exact])
                continue
            if close is not None:
                near[i] = close
            if close is not None or self._id_like(p.text) or as_is(p.start):
                forms.append([p.text])
                continue
            alts = self.corrections(p.text)
            forms.append(alts or [p.text])
            if len(alts) > 1:
                unclear.append(i)
        if len(unclear) > MAX_FUZZY_WORDS:
            unclear = unclear[:MAX_FUZZY_WORDS]
        combos: list[list[str]] = [[f[0] for f in forms]]
        for i in unclear:
            combos = [c[:i] + [alt] + c[i + 1 :] for c in combos for alt in forms[i]][:8]
        out = []
        for combo in combos:
            toks = self._lex(pieces, combo)
            for i in unclear:
                for t in toks:
                    if t.start <= pieces[i].start < t.end:
                        t.alternatives = [a for a in forms[i] if a != combo[i]]
            for i, ids in near.items():
                for t in toks:
                    if t.start <= pieces[i].start < t.end:
                        t.senses, t.near = [("IDENT", None)], ids
            out.append(toks)
        unknown = [t for t in out[0] if t.unknown]
        return out, unknown

    def told(self, toks: list[Token], spans: list[tuple[int, int]]) -> list[tuple[int, int]]:
        """The words outside `spans` (the remarks, already set aside) that the lexicon does not know, read as English
        tells (round 9): a verb in a form that tells ("sang", "knocked") is a word of a story, as "went" is; a name at
        the start of a part with such a verb, a copula or a possessive after it ("Jamie sang", "Dave's gone") is
        someone, its subject. The tokens are changed in place; the answer is where."""
        remark = within(spans)
        out = []
        for t in toks:
            if t.unknown and not remark(t.start) and told_form(t.text):
                t.senses = [("STORY", t.text.lower())]
                out.append((t.start, t.end))
        for k, t in enumerate(toks):
            nxt = toks[k + 1] if k + 1 < len(toks) else None
            opens = k == 0 or toks[k - 1].has(*SEPS)
            name = t.unknown and not remark(t.start) and not is_english(t.text) and t.text[:1].isupper()
            if name and opens and nxt is not None and nxt.has("STORY", "COP", "POSS"):
                t.senses = [("SUBJ", t.text.lower())]
                out.append((t.start, t.end))
        return out

    def control_typos(self, pieces: list[Piece]) -> list[tuple[str, str]]:
        """(as written, read as) for every unknown word in a remark one slip away from a control word of four
        letters or more: these refuse there too ("we ignroe that, ..."); two slips, or a short word, is left to
        the remark ("my sister called" is not "system", "the road" is not "rad"), and so is another word of English
        ("muddy boots" are no "boost", "a shift" no "swift"; "sped" is still "speed": round 9)."""
        out = []
        for p in pieces:
            if p.kind == "word" and not self.known(p.text) and not self._id_like(p.text):
                for alt in self.corrections(p.text):
                    close = len(alt) >= 4 and DamerauLevenshtein.distance(p.text, alt) <= 1
                    close = close and (not is_english(p.text) or same_word(p.text, alt))
                    if close and any(c == "CONTROL" for c, _ in self.senses((alt,))):
                        out.append((p.raw, alt))
                        break
        return out

    def _spelt_id(self, p: Piece, prev: Piece | None) -> tuple[str | None, list[str] | None]:
        """An id written without its separator: (the id it spells, None); (None, the ids it is equally close to)
        for an id-like word that spells none; (None, None) for a word that is not id-like (issue 26)."""
        if p.kind != "word" or p.text in self.scene.ids:
            return None, None
        flat = _spelt(p.text)
        ids = self.scene.spelt.get(flat, [])
        if len(ids) == 1:
            return ids[0].lower(), None
        if "_" in p.text or len(flat) < 3:
            return None, None  # a written id that names no object is refused as written
        raw = p.raw
        stem, tail = raw[:-1].lower(), raw[-1:]
        shaped = (
            "-" in p.text
            or (any(c.isdigit() for c in p.text) and any(c.isalpha() for c in p.text))
            or (stem in self.scene.letter_stems and tail.isupper())
            or (
                stem in self.scene.letter_stems
                and tail.isalpha()
                and not (prev is not None and (self._describes(prev.text) or not self.known(prev.text)))
            )
        )
        if ids or not shaped:
            return (None, ids) if ids else (None, None)
        close = [i for key, lst in self.scene.spelt.items() if _close_id(flat, key) for i in lst]
        if len(close) == 1:
            return close[0].lower(), None
        return None, close

    def _describes(self, word: str) -> bool:
        """A determiner or an adjective: what stands before a noun ("the whte cupp" is a noun phrase, not an id)."""
        return any(
            c in ("DET", "POSSP", "COLOR", "SIZE", "FILL", "SIDE", "OTHER", "QUANT", "NUM", "ORD")
            for c, _ in self.senses((word,))
        )

    def _id_like(self, word: str) -> bool:
        return "_" in word or (any(ch.isdigit() for ch in word) and any(ch.isalpha() for ch in word))

    def _lex(self, pieces: list[Piece], words: list[str]) -> list[Token]:
        toks: list[Token] = []
        n, i = len(pieces), 0
        while i < n:
            p = pieces[i]
            # The longest phrase starting here (phrases are short: the look-ahead is bounded).
            best, senses = 0, []
            key: tuple[str, ...] = ()
            skipped = 0
            for j in range(i, min(n, i + self.voc.max_len + 2)):
                if (
                    key
                    and words[j] in INNER_HEDGES
                    and key + (words[j],) not in self._prefixes
                    and not self.senses(key + (words[j],))
                    and skipped < 2
                ):
                    skipped += 1  # "should really be", "needs to actually go": a hedge inside a phrase
                    continue
                key = key + (words[j],)
                got = self.senses(key)
                if got:
                    best, senses = j - i + 1, got
                if key not in self._prefixes:
                    break
            if best == 0:
                tok = self._single(p, words[i])
                best = 1
            else:
                last = pieces[i + best - 1]
                tok = Token(list(senses), _span(pieces, i, i + best), p.start, last.end)
            tok.form = " ".join(words[i : i + best])
            typos = [pieces[k] for k in range(i, i + best) if words[k] != pieces[k].text]
            if typos:
                tok.typo = " ".join(t.raw for t in typos)
            toks.append(tok)
            i += best
        return self._context(toks, pieces)

    def _single(self, p: Piece, word: str) -> Token:
        tok = Token([], p.raw, p.start, p.end)
        if p.kind == "punct":
            cat = PUNCT.get(p.text)
            tok.senses = [(cat, p.text)] if cat else [("BRACKET" if p.text in "[](){}<>" else "SYMBOL", p.text)]
        elif p.kind == "number":
            tok.senses = [("NUMBER", float(p.text))]
        elif word in self.scene.ids:
            tok.senses = [("IDENT", self.scene.ids[word])]
        elif self._id_like(word):
            # An id-like word that names no object: an unknown id, unless its parts ask for control
            # ("max_velocity").
            parts = [q for q in word.replace("-", "_").split("_") if q]
            kind = next((self._control((q,)) for q in parts if self._control((q,))), None)
            tok.senses = [("CONTROL", kind[1])] if kind else [("IDENT", None)]
        return tok

    def _control(self, key: tuple[str, ...]) -> Sense | None:
        return next((s for s in self.senses(key) if s[0] == "CONTROL"), None)

    # -- decisions that need the neighbours (a bounded look-ahead) ------------------------------------------------
    def _context(self, toks: list[Token], pieces: list[Piece]) -> list[Token]:
        out: list[Token] = []
        n, i = len(toks), 0
        relative_at: set[int] = set()  # where "whichever N" needs its relative pronoun
        while i < n:
            t = toks[i]
            if i in relative_at:
                out.append(Token([("RELPRON", "that")], "", t.start, t.start))
            nxt = toks[i + 1] if i + 1 < n else None
            # A number (or a number word) with a unit is one quantity; a time in minutes or hours counts in seconds.
            # ("for a minute" has no number: it is no quantity, and no remark either, so the parse refuses it.)
            if t.has("NUMBER", "NUM") and nxt is not None and nxt.has("UNIT"):
                num = t.value("NUMBER") if t.has("NUMBER") else float(t.value("NUM"))
                kind = str(nxt.value("UNIT"))
                num, kind = num * TIME_SCALE.get(kind, 1.0), "time" if kind in TIME_SCALE else kind
                out.append(Token([("QTY", (num, kind))], f"{t.text} {nxt.text}", t.start, nxt.end))
                i += 2
                continue
            # "the bowl, that's where the milk goes" / "the bowl is where the milk goes": the milk goes into that.
            cleft = _cleft(toks, i)
            if cleft:
                out.extend(cleft)
                i += 3 if toks[i].text.lower() in ("that", "this") else 2  # "this is" is one token: 2
                continue
            # "the glass with nothing in it": a fill state said after the noun is a relative clause about it.
            if t.has("FILL") and t.text.lower().startswith("with ") and out and out[-1].has("NOUN", "IDENT"):
                out.append(Token([("RELPRON", "that")], "", t.start, t.start))
                out.append(Token([("COP", "is")], "", t.start, t.start))
                out.append(Token([("FILL", t.value("FILL"))], t.text, t.start, t.end))
                i += 1
                continue
            # "whichever glass is fuller", "whichever has the most in it": the one that is (a relative clause).
            if t.text.lower() in WHICHEVER and not t.senses:
                head, rel_at = self._whichever(toks, i)
                out.extend(head)
                if rel_at is not None:
                    relative_at.add(rel_at)
                i += 1
                continue
            # "I don't want the tall glass used": what is not to be used is excluded; the participle adds nothing
            if t.text.lower() in UNWANTED and not t.senses and _unwanted_before(out):
                out.append(Token([("POLITE", t.text.lower())], t.text, t.start, t.end))
                i += 1
                continue
            # "the jar with only a little left in it", "the mug that's only got a drop left": nearly empty
            if t.has("AMOUNT") and nxt is not None and nxt.text.lower() == "left":
                out.extend(self._left(out, t, toks, i))
                i += 2
                if i + 1 < n and toks[i].text.lower() == "in" and toks[i + 1].text.lower() in ("it", "them"):
                    i += 2  # "... left in it"
                continue
            # "could you like pour the milk": "like" between a polite frame and a verb is a filler, as "just" is
            # and so is an adverb the lexicon does not know ("would you mind terribly pouring", "could you possibly
            # tip"): it can only hedge the asking (a word of control is known, and refuses first)
            hedge = t.text.lower() == "like" or _adverb(t)
            # before a word of manner the same words only say how much ("really slowly, like painfully slowly")
            framed = nxt is not None and nxt.has("VERB") and bool(out) and out[-1].has("WRAP")
            after = toks[i + 2] if i + 2 < n else None
            manner = nxt is not None and nxt.has("MANNER") and not nxt.has("CONTROL")
            manner = manner or (nxt is not None and _adverb(nxt) and after is not None and after.has("MANNER"))
            if hedge and nxt is not None and (framed or manner):
                out.append(Token([("POLITE", t.text.lower())], t.text, t.start, t.end))
                i += 1
                continue
            # "whatever's got something in it, tip it ...": "whatever" before a verb of being or having is "anything
            # that" (a free relative); elsewhere it is a shrug ("fine, whatever, pour ...")
            if t.text.lower() == "whatever" and nxt is not None and nxt.has("COP", "HAVE") and not nxt.has("VERB"):
                out.append(Token(list(self.senses(("anything",))), t.text, t.start, t.end))
                out.append(Token([("RELPRON", "that")], "", t.end, t.end))
                i += 1
                continue
            # "pour the water in there": "there" after a goal word is the place named before ("in it").
            if t.text.lower() in ("there", "here") and not t.senses and out and out[-1].has("GOAL"):
                out.append(Token([("PRON", "it")], t.text, t.start, t.end))
                i += 1
                continue
            if t.text.lower() == "there" and not t.senses and out and out[-1].has("PRON") and len(out) > 1:
                # "hold it there for 3 seconds": where it already is; it names no place of its own
                if out[-2].cats[:1] == ["VERB"]:
                    out.append(Token([("POLITE", "there")], t.text, t.start, t.end))
                    i += 1
                    continue
            # An x/y/z coordinate with a number is a pose.
            if t.text.lower() in ("x", "y", "z") and nxt is not None and nxt.has("NUMBER"):
                out.append(Token([("CONTROL", "pose")], f"{t.text} {nxt.text}", t.start, nxt.end))
                i += 2
                continue
            # "cup A", "beaker 1": a noun and a letter or number that together are an id.
            if t.has("NOUN") and nxt is not None and _short(nxt):
                cand = f"{t.text.lower()}_{nxt.text.lower()}"
                if cand in self.scene.ids:
                    out.append(Token([("IDENT", self.scene.ids[cand])], f"{t.text} {nxt.text}", t.start, nxt.end))
                    i += 2
                    continue
                if nxt.has("NUMBER") and float(nxt.value("NUMBER")).is_integer() and t.has("NOUN"):
                    out.append(Token([("IDENT", None)], f"{t.text} {nxt.text}", t.start, nxt.end))
                    i += 2
                    continue
            out.append(t)
            i += 1
        out = _held(_deadlines(_hedged_fills(out)))
        out = _clefts(_wished(_specified(_hesitations(_cautions(_endearments(_manners(_negated_or(out))))))))
        out = _said_after(_meant_for(out, self.voc))
        for k in range(len(out)):
            self._prefer(out, k)
        _discourse(out)
        _apologies(out)
        _evaluations(out)
        return _links(out)

    def _left(self, out: list[Token], t: Token, toks: list[Token], i: int) -> list[Token]:
        """A small amount and "left" is a fill state (nearly empty), after "with" or "has got" a relative clause."""
        fill = Token([("FILL", "nearly_empty pos")], f"{t.text} {toks[i + 1].text}", t.start, toks[i + 1].end)
        k = len(out)
        while k and out[k - 1].has("POLITE", "ADV") and out[k - 1].text.lower() in ("only", "just", "still"):
            k -= 1
        if k and out[k - 1].has("WITH") and k > 1 and out[k - 2].has("NOUN", "IDENT"):
            del out[k - 1 :]
            at = t.start
            return [Token([("RELPRON", "that")], "", at, at), Token([("COP", "is")], "", at, at), fill]
        if k and out[k - 1].has("HAVE"):
            del out[k - 1 :]
            return [Token([("COP", "is")], "", t.start, t.start), fill]
        return [fill]

    def _whichever(self, toks: list[Token], i: int) -> tuple[list[Token], int | None]:
        """ "whichever N ..." is "the N that ...", and "whichever ..." alone is "the one that ...": the relative pronoun
        goes before the first verb of being or having after the head (a bounded look-ahead)."""
        t = toks[i]
        out = [Token([("DET", "the")], t.text, t.start, t.end)]
        j = i + 1
        while j < len(toks) and j - i <= 6 and toks[j].has(*DESCRIBES, *NOMINAL) and not toks[j].has("COP", "HAVE"):
            j += 1
        if j == i + 1:  # no noun: "the one"
            out.append(Token(list(self.senses(("one",))), "", t.end, t.end))
        at = j if j < len(toks) and toks[j].has("COP", "COPNEG", "HAVE", "HAVENOT") else None
        return out, at

    def _prefer(self, toks: list[Token], k: int) -> None:
        """Order a token's senses by its neighbours where the grammar alone cannot tell."""
        t = toks[k]
        prev = toks[k - 1] if k > 0 else None
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        nominal_next = nxt is not None and nxt.has("NOUN", "COLOR", "SIZE", "FILL", "MATERIAL", "SIDE", "SUPERL", "ORD")
        after_head = prev is not None and prev.has("NOUN", "IDENT", "PRON", "MATERIAL", "COLOR")
        after_pre = prev is not None and prev.has(
            "DET", "POSSP", "QUANT", "NUM", "ORD", "COLOR", "SIZE", "SIDE", "SUPERL", "OTHER", "FILL"
        )
        cats = t.cats
        modifier = nxt is not None and (nxt.unknown or nxt.has("NOUN")) and gerund(t.text.lower())
        if cats == ["NONTASK"] and (is_noun(t.text.lower()) or modifier) and _in_noun_phrase(toks, k):
            # "the heating", "the bus stop", "my cooking", "the cleaning lady": English has the word as a noun (or an
            # -ing form before one), and a determiner (with at most one word between) makes it one here: a thing
            # someone tells of, not an action (round 9)
            t.senses = []
            return
        if "GOAL" in cats or "SRC" in cats or "AT" in cats:
            # "on the left", "to your right", "from the right": a place, not a goal or a source, when a side word
            # follows that is not itself describing a noun ("in the middle cup" is a goal).
            j = k + 1
            if j < len(toks) and toks[j].has("DET", "POSSP"):
                j += 1
            sides = 0
            while j < len(toks) and toks[j].has("SIDE") and sides < 3:
                j += 1
                sides += 1
            if sides and (
                j >= len(toks)
                or not toks[j].has("NOUN", "COLOR", "MATERIAL", "SIZE", "FILL")
                or toks[j].has("SIDE_NOUN")
            ):
                t.senses = [("FROM_SIDE" if "SRC" in cats else "LOC", t.text)] + t.senses
        if "NUMBER" in cats and len(cats) == 1:
            t.senses = [("NUM", t.value("NUMBER"))] + t.senses
            cats = t.cats
        # "both", "all three", "the two": a quantity with no noun after it is a whole noun phrase.
        starts = nxt is not None and nxt.has(
            "NOUN",
            "COLOR",
            "SIZE",
            "FILL",
            "MATERIAL",
            "SIDE",
            "SUPERL",
            "ORD",
            "OTHER",
            "NUM",
            "NUMBER",
            "QUANT",
            "DET",
            "IDENT",
            "POSSP",
        )
        relative_next = (
            nxt is not None
            and nxt.has("RELPRON")
            and k + 2 < len(toks)
            and toks[k + 2].has("COP", "COPNEG", "HAVE", "HAVENOT")
        )
        if t.text.lower() in ("anything", "whatever") and relative_next and (k == 0 or toks[k - 1].has(*SEPS, "VERB")):
            t.senses = [("QUANT_NP", "all")]  # "anything that's got something in it goes ...": every one that has
            cats = t.cats
        if "QUANT" in cats and (not starts or relative_next):  # "everything that isn't water"
            t.senses = [("QUANT_NP", t.value("QUANT"))] + t.senses
        if "NUM" in cats and not starts and (prev is None or not prev.has("NOUN")):
            t.senses = [("NUM_NP", t.value("NUM"))] + t.senses
        cats = t.cats
        if len(cats) < 2:
            return
        if "COLOR" in cats and "NOUN" in cats:
            noun_here = any(c == "NOUN" and str(v).startswith(("label", "stem")) for c, v in t.senses) or (
                t.text.lower() in self.scene.ids  # "the orange" where an object is called orange
            )
            _front(t, "COLOR" if nominal_next or not noun_here else "NOUN")
        if cats[0] == "COLOR" and "MATERIAL" in cats and not nominal_next:
            _front(t, "MATERIAL")  # "the cream bowl" is a colour; "pour the honey", with nothing after it, the honey
        if "NUM" in cats and "NOUN" in cats:
            # "the one near the box": a relation word before its landmark describes no noun after "one"
            rel_next = (
                nxt is not None
                and nxt.has("REL")
                and k + 2 < len(toks)
                and toks[k + 2].has("DET", "POSSP", "IDENT", "NOUN", "MATERIAL", "PRON", "YOU", "ME")
            )
            _front(t, "NUM" if nominal_next and not rel_next else "NOUN")
        if "WRAP" in cats and "NOUN" in cats:  # "can the water go ...?" (a modal) / "the can" (a noun)
            opening = prev is None or prev.has("COMMA", "POLITE", "PERIOD", "SEMI", "CSEP", "DASH", "COLON")
            _front(t, "WRAP" if opening and nxt is not None and nxt.has("DET", "PRON", "YOU", "ME") else "NOUN")
        if "NONTASK" in cats and after_pre and ("MATERIAL" in cats or "NOUN" in cats):
            t.senses.sort(key=lambda s: 1 if s[0] == "NONTASK" else 0)  # "a drink": a thing, not the act
        if "VERB" in cats and after_pre:  # "the empty cup", "the second empty cup"
            t.senses.sort(key=lambda s: 1 if s[0] == "VERB" else 0)
        if "REL" in cats:  # "the cup nearest the arm" / "the nearest cup"; "the cup near the bowl" / "the near cup"
            if after_head:
                _front(t, "REL")
            elif prev is not None and prev.has("COP") and nxt is not None and nxt.has(*NP_START, "NOUN", "IDENT"):
                _front(t, "REL")  # "the bowl that's near the pear": a relation, with its landmark after it
            elif after_pre:
                t.senses.sort(key=lambda s: 1 if s[0] == "REL" else 0)
            if "BY" in cats and not (nxt is not None and nxt.has("QTY", "NUMBER", "NUM")):
                t.senses.sort(key=lambda s: 1 if s[0] == "BY" else 0)
        if "RELPRON" in cats:
            if (
                nxt is not None
                and nxt.has("COP", "HAVE", "COPNEG", "HAVENOT")
                and prev is not None
                and prev.has("NOUN", "IDENT", "PRON", "MATERIAL", "QUANT", "QUANT_NP")
            ):
                _front(t, "RELPRON")
            elif nominal_next and "DET" in cats:
                _front(t, "DET")
            elif "PRON" in cats:
                _front(t, "PRON")
        if "DET" in cats and "PRON" in cats and "RELPRON" not in cats:  # "pour this into ..." / "this cup"
            opens = nxt is not None and nxt.has(*NP_START, "UNK_MOD", "UNK_WORD")
            _front(t, "DET" if opens and not nxt.has("PRON") else "PRON")
        if "GOAL" in cats and "PARTICLE" in cats:
            starts_np = nxt is not None and nxt.has("DET", "NOUN", "PRON", "IDENT", "COLOR", "MATERIAL", "POSSP")
            _front(t, "GOAL" if starts_np else "PARTICLE")
        if "BY" in cats and nxt is not None and nxt.has("QTY", "NUMBER"):
            _front(t, "BY")


SEPS = ("COMMA", "CSEP", "PERIOD", "SEMI", "COLON", "QMARK", "EXCL", "DASH")
NP_START = (
    "DET",
    "POSSP",
    "NOUN",
    "COLOR",
    "SIZE",
    "FILL",
    "MATERIAL",
    "IDENT",
    "PRON",
    "QUANT",
    "OTHER",
    "NUM",
    "SUPERL",
    "ORD",
    "SIDE",
)
DESCRIBES = ("DET", "POSSP", "QUANT", "NUM", "ORD", "COLOR", "SIZE", "FILL", "OTHER", "SUPERL", "SIDE", "UNK_MOD")
NOMINAL = ("NOUN", "MATERIAL", "COLOR", "SIZE", "FILL")
CONTENT = ("NOUN", "MATERIAL", "IDENT", "PRON", "VERB")
APOLOGY = ("sorry", "oops", "whoops", "no")
SEPS_EARLY = ("COMMA", "PERIOD", "SEMI", "COLON", "QMARK", "EXCL", "DASH")
INTERJECTIONS = ("oh", "ah", "um", "uh", "er", "erm", "ooh", "hmm", "ugh", "argh", "damn", "dammit", "oh dear")


NAMES = ("NOUN", "MATERIAL", "IDENT", "COLOR", "SIZE", "PRON")


def _apologies(toks: list[Token]) -> None:
    """ "pour the rice into the big bowl, no, the cereal bowl, my mistake" (round 9): a correction marker at the end,
    right after what a correction before it named, says sorry for the mistake it already corrected; it corrects
    nothing more. Without a correction before it ("..., my mistake") it is read as before (the text breaks off)."""
    end = len(toks)
    while end and toks[end - 1].has(*SEPS, "POLITE") and not toks[end - 1].has("CORRECT"):
        end -= 1
    last = end - 1
    if last < 1 or toks[last].cats[:1] != ["CORRECT"]:
        return
    k = last - 1
    while k >= 0 and toks[k].has(*SEPS):
        k -= 1
    if k < 0 or not toks[k].has(*NAMES) or not any(t.cats[:1] == ["CORRECT"] for t in toks[:k]):
        return
    toks[last].senses = [("POLITE", "apology")]


def _discourse(toks: list[Token]) -> None:
    """Senses that need the neighbours: unknown words (a modifier before a noun, or a word of its own), "but" (an
    exception before a noun phrase, else a clause boundary), "sorry" / "no" after the task began (a correction),
    a correction marker before anything to correct (courtesy), and "has" in a clause with no verb (the container
    first: "the white cup has the water")."""
    n = len(toks)
    started = False  # a verb or an object has been said
    told = False  # the clause began with a subject
    asks_after = [False] * (n + 1)  # something to act on comes after position k (one pass from the end)
    # the next known word after each position (a known word stays known below), and the last known word or unknown
    # modifier before it, kept as the loop goes: one pass each way, so a run of unknown words costs its length
    # (round 8: each looked through the whole run, quadratic in "very very ... slowly")
    known_after: list[Token | None] = [None] * (n + 1)
    for k in range(n - 1, -1, -1):
        asks_after[k] = asks_after[k + 1] or toks[k].has(*CONTENT, "GOAL", "SRC")
        known_after[k] = toks[k + 1] if k + 1 < n and not toks[k + 1].unknown else known_after[k + 1]
    known_before: Token | None = None
    for k, t in enumerate(toks):
        if k and (not toks[k - 1].unknown or toks[k - 1].has("UNK_MOD")):
            known_before = toks[k - 1]  # as the word before it was read
        if k == 0 and t.has("NUMBER") and n > 1 and toks[1].text in (".", ")", ":"):
            t.senses = [("POLITE", "list number")]  # "1. pour the milk ...": a numbered list, not a quantity
        if t.unknown:
            prev, nxt = known_before, known_after[k]
            mod = prev is not None and prev.has(*DESCRIBES) and nxt is not None and nxt.has(*NOMINAL)
            t.senses = [("UNK_MOD" if mod else "UNK_WORD", t.text)]
        nxt = toks[k + 1] if k + 1 < n else None
        word = t.text.lower()
        if word in SUBORDINATORS and started and k > 0 and _clause_follows(toks, k + 1):
            # "..., before my partner gets back", "... so I can rinse the cup", "... because it's for my mum": a
            # subordinate clause with a subject of its own after the request tells why or when (unused.py)
            t.senses = [("CSEP", "sub")]
        elif word == "but" and t.has("EXCEPT"):
            prev = toks[k - 1] if k else None
            before_np = nxt is not None and nxt.has(*NP_START) and prev is not None and prev.has(*CONTENT, "QUANT")
            if not before_np or _told_after(toks, k + 1):
                t.senses = [("CSEP", "but")]
        elif (
            word in ("right", "okay", "ok", "alright", "now", "well", "so")
            and (k == 0 or toks[k - 1].has(*SEPS))
            and nxt is not None
            and nxt.has("COMMA", "PERIOD", "DASH")
        ):
            t.senses = [("POLITE", word)]  # "right, pour the tea ...": a discourse word, not a side
        elif (
            word == "so"
            and (started or told or nxt is not None and nxt.has("WRAP") and not nxt.has("NOUN"))
            and k > 0
            and not toks[k - 1].has(*SEPS)
            and nxt is not None
        ):
            t.senses = [("CSEP", "so")]  # "I'm baking later so I'll need ...", "I'm making porridge so pour ..."
        elif (
            word == "like"
            and (k == 0 or toks[k - 1].has(*SEPS) or toks[k - 1].cats[:1] == ["POLITE"])
            and nxt is not None
            and (nxt.has("WRAP", "VERB") or nxt.cats[:1] and nxt.cats[0] in NP_START)
        ):
            t.senses = [("POLITE", word)]  # "erm so like could you ...", "just like the teapot into ...": a filler
        elif word == "no" and nxt is not None and nxt.has("MATERIAL", "NOUN") and not nxt.has("DET", "PRON"):
            t.senses = [("NEG", word)]  # "..., no milk": without it (a correction has its determiner: "no, the milk")
        elif (
            word in HESITATION
            and started
            and k > 0
            and toks[k - 1].has(*SEPS)
            and nxt is not None
            and (nxt.has(*NP_START) or (nxt.has(*SEPS) and k + 2 < n and toks[k + 2].has(*NP_START)))
        ):
            t.senses = [("CORRECT", word)]  # "pour the tea, um, the milk ...": the second phrase replaces the first
        elif word in APOLOGY and not t.has("CORRECT"):
            b = k - 1
            while b > 0 and b >= k - 2 and toks[b].cats[:1] == ["POLITE"] and toks[b].text.lower() in INTERJECTIONS:
                b -= 1  # "..., oh no, the orange": an interjection between the boundary and the apology
            after_sep = b >= 0 and (toks[b].has(*SEPS) or toks[b].cats[:1] == ["CORRECT"])  # "actually no"
            # "no sorry, the right one", "oh no, sorry, ...": what opens after a run of apologies decides
            j = k + 1
            while j < n and j - k <= 3 and (toks[j].text.lower() in APOLOGY or toks[j].has("CORRECT")):
                j += 1
            after = toks[j] if j < n else None
            opens = (
                after is None
                or after.has(*SEPS, *NP_START, "GOAL", "SRC", "CORRECT", "NEG", "SWAP")
                or (j > k + 1 and nxt is not None and nxt.has("CORRECT"))
            )
            if started and after_sep and opens:
                t.senses = [("CORRECT", word)]
            elif word != "no":
                t.senses = [("POLITE", word)]
        elif t.has("CORRECT") and not started:
            t.senses = [("POLITE", t.text.lower())]  # nothing to correct yet ("actually, could you ...")
        elif (
            t.has("ME")
            and k > 0
            and toks[k - 1].cats[:1] == ["VERB"]
            and toks[k - 1].senses[0][1] != "give"
            and nxt is not None
            and nxt.has(*NP_START)
        ):
            t.senses = [("POLITE", "for me")]  # "pour me the juice into the bowl": for me (giving is another verb)
        elif t.has("SRC") and word.startswith("what") and (k == 0 or toks[k - 1].has(*SEPS)):
            t.senses = [("WH", "what")]  # "what's in the blue cup?" asks; "pour what's in the blue cup ..." pours
        elif t.has("CANCEL"):
            if nxt is not None and nxt.has(*NP_START) and not nxt.has("PRON"):
                t.senses = [("NEG", t.text.lower())]  # "never mind the beans, tip the eggs ...": not the beans
            elif not started:
                t.senses = [("POLITE", t.text.lower())]  # "never mind, pour the juice ..."
            elif asks_after[k + 1]:
                t.senses = [("CORRECT", t.text.lower())]  # "pour the milk, never mind, the juice"
        if t.has(*CONTENT) and not t.has("CORRECT"):
            started = True
        if t.has(*SEPS, "CSEP"):
            told = False
        elif (t.has("SUBJ") and (k == 0 or toks[k - 1].has(*SEPS, "CSEP", "POLITE"))) or t.has("STORY"):
            told = True  # the clause is a statement so far ("I'm making porridge", "my sister's coming round")
    # "the white cup has the water": in a clause with no verb, "has" after its subject is the receiving verb --
    # unless another clause asks with a verb of its own: then it tells what the thing holds ("the blue cup's got
    # water in it; pour it into the white cup")
    verbs = [x for x in toks if x.senses and x.senses[0][0] == "VERB" and x.senses[0][1] != "have"]
    start = 0
    for k in range(n + 1):
        if k == n or toks[k].has(*SEPS, "CSEP"):
            clause = toks[start:k]
            here = sum(1 for x in clause if x.senses and x.senses[0][0] == "VERB" and x.senses[0][1] != "have")
            elsewhere = len(verbs) > here  # counted, not searched: linear in the text
            # a wish's verb gives way to it ("make it so the white cup has the water"): meaning.py joins them
            if not elsewhere and not any(
                x.senses and x.senses[0][0] == "VERB" and x.senses[0][1] != "have" for x in clause
            ):
                for j, x in enumerate(clause):
                    if (
                        x.has("HAVE")
                        and j > 0
                        and clause[j - 1].has("NOUN", "IDENT", "MATERIAL")
                        and not any(y.has("RELPRON") for y in clause[:j])
                    ):
                        x.senses = [("VERB", "receive"), *x.senses]
                        break
            start = k + 1


EVAL_SUBJECTS = frozenset({"that", "it", "this"})
EVAL_FUSED = frozenset({"that'd", "it'd", "this'd", "that'll", "it'll", "this'll"})
EVAL_MODALS = frozenset({"would", "will", "'d", "'ll"})
# how good it would be: a closing evaluation or a wish must say one of these (or a word of courtesy: "great",
# "lovely"), so "that would be awful" or "a disaster" is never courtesy
POSITIVE = frozenset(
    {
        "help",
        "helpful",
        "handy",
        "ideal",
        "godsend",
        "lifesaver",
        "grand",
        "fab",
        "fabulous",
        "brilliant",
        "great",
        "lovely",
        "nice",
        "super",
        "perfect",
        "wonderful",
        "fantastic",
        "marvellous",
        "champion",
        "good",
        "kind",
        "splendid",
        "excellent",
        "terrific",
        "amazing",
        "awesome",
        "star",
        "gem",
        "treat",
        "relief",
        "blessing",
    }
)
# words that may say how much ("a really big help"): nothing else unknown may stand in an evaluation
INTENSIFIERS = frozenset(
    {
        "a",
        "an",
        "really",
        "so",
        "very",
        "such",
        "massive",
        "huge",
        "big",
        "great",
        "real",
        "absolute",
        "total",
        "proper",
        "most",
        "ever",
        "be",
        "just",
        "super",
        "of",
        "you",
    }
)
EVAL_WORDS = 5  # at most this many words say how good it would be ("a really big help")
# what an evaluation of the request may not say: anything that names, counts, limits or acts
EVAL_BARS = (
    "NOUN",
    "MATERIAL",
    "COLOR",
    "IDENT",
    "FILL",
    "NUMBER",
    "QTY",
    "NEG",
    "VERB",
    "CONTROL",
    "NONTASK",
    "GOAL",
    "SRC",
    "PRON",
    "CORRECT",
    "MANNER",
    "CONDITION",
    "EXCEPT",
    "CANCEL",
    "SWAP",
    "WRAP",
    "COP",
)


def _evaluations(toks: list[Token]) -> None:
    """ "..., that'd be a lifesaver", "... that would be grand, thank you": a closing word on how good it would be,
    after the request, is courtesy: "that"/"it" + "would be" (or "that'd be") and a few words that name nothing in
    the scene, say no amount and no act, with only courtesy after it. "that would be the red one" names a thing
    and stays. Bounded: one window of a few tokens per candidate start, so linear."""
    n = len(toks)
    courtesy_after = [True] * (n + 1)  # only courtesy and separators from k on (one pass from the end)
    for k in range(n - 1, -1, -1):
        courtesy_after[k] = courtesy_after[k + 1] and (toks[k].has(*SEPS) or toks[k].cats[:1] == ["POLITE"])
    started = False
    for k in range(n):
        t = toks[k]
        word = t.text.lower()
        if started and (word in EVAL_FUSED or word in EVAL_SUBJECTS):
            end = _evaluation_end(toks, k, courtesy_after)
            if end is not None:
                for j in range(k, end):
                    toks[j].senses = [("POLITE", "evaluation")]
                return
        if t.has(*CONTENT) and not t.has("PRON"):
            started = True


def _evaluation_end(toks: list[Token], k: int, courtesy_after: list[bool]) -> int | None:
    """Where the evaluation that starts at k ends, when only courtesy and separators follow it; None otherwise."""
    n = len(toks)
    j = k + 1
    if toks[k].text.lower() not in EVAL_FUSED:
        if j >= n or toks[j].text.lower() not in EVAL_MODALS:
            return None
        j += 1
    if j >= n or toks[j].text.lower() != "be":
        return None
    j += 1
    body = 0
    good = False
    while j < n and body < EVAL_WORDS and not toks[j].has(*SEPS):
        u = toks[j]
        word = u.text.lower()
        if u.has("DET") and word not in ("a", "an"):
            return None
        if u.has(*EVAL_BARS) and not u.has("OF", "YOU") or word in vocabulary().conditions:
            return None
        if word not in POSITIVE and word not in INTENSIFIERS and u.cats[:1] != ["POLITE"] and not u.has("SIZE"):
            return None  # "that would be awful", "a disaster": not how good it would be
        good = good or word in POSITIVE or u.cats[:1] == ["POLITE"]
        j += 1
        body += 1
    return j if body and good and courtesy_after[j] else None


BARE_MODALS = frozenset({"can", "could", "would", "will", "should", "might", "must"})
SUBORDINATORS = frozenset(
    {"before", "after", "until", "till", "once", "when", "while", "whilst", "because", "since", "cos", "coz", "'cause"}
)
PREDICATE = ("STORY", "COP", "VERB", "WRAP", "NEG", "HAVE", "COPNEG", "HAVENOT", "NONTASK")


def _unwanted_before(out: list[Token]) -> bool:
    """Whether the part so far opens with "I don't want" and then a phrase (at most 6 tokens back)."""
    for k in range(len(out) - 1, max(-1, len(out) - 8), -1):
        t = out[k]
        if t.has(*SEPS):
            return False
        if t.has("NEG") and str(t.value("NEG")) in ("i don't want", "i do not want"):
            return k < len(out) - 1
    return False


def _clause_follows(toks: list[Token], k: int) -> bool:
    """Whether a clause with its own subject starts at k: a subject that is not "you" (a pronoun, "I", a phrase or a
    word the lexicon does not know), then within a few words what it does or is."""
    if k >= len(toks) or toks[k].has("YOU", *SEPS) or toks[k].text.lower() in ("you", "the robot"):
        return False
    if not (toks[k].has("SUBJ", "PRON", "DET", "POSSP") or toks[k].unknown or toks[k].has("UNK_WORD")):
        return False
    for j in range(k, min(len(toks), k + 6)):
        t = toks[j]
        if t.has(*SEPS):
            return False
        if j > k and (t.has(*PREDICATE) or t.has("SUBJ")) or (j == k and t.has("SUBJ")):
            return True
    return False


def _told_after(toks: list[Token], k: int) -> bool:
    """ "... juice but the little one will only drink ...": "but" before a phrase that a modal, a story word or a
    negation follows starts a clause (a verb of ours after it, "everything but the milk goes ...", keeps the
    exception)."""
    for j in range(k, min(len(toks), k + 5)):
        t = toks[j]
        if t.has(*SEPS, "VERB", "GOAL", "SRC"):
            return False
        if j > k and (t.has("STORY", "NEG") or (t.has("WRAP") and t.text.lower() in BARE_MODALS)):
            return True
    return False


def _merge_runs(toks: list[Token], rule: Callable[[list[Token], int, bool], tuple[int, Sense] | None]) -> list[Token]:
    """Replace each run of tokens a rule recognises (rule(tokens, i, anything before) -> (end, sense)) by one token."""
    out: list[Token] = []
    i = 0
    while i < len(toks):
        got = rule(toks, i, bool(out))
        if got is None:
            out.append(toks[i])
            i += 1
        else:
            out.append(_joined(toks[i : got[0]], got[1]))
            i = got[0]
    return out


# Manner said as a phrase (issue 23, round 8): the words of care or slowness, the words that only say how much or
# how nice, and the nouns a phrase of manner is about ("at a nice leisurely pace", "with a gentle tilt").
CARE_WORDS = frozenset(
    {
        "careful",
        "carefully",
        "gentle",
        "gently",
        "slow",
        "slowly",
        "steady",
        "steadily",
        "smooth",
        "smoothly",
        "leisurely",
        "unhurried",
        "calm",
        "calmly",
        "relaxed",
        "delicate",
        "delicately",
        "light",
        "lightly",
        "soft",
        "softly",
        "easy",
        "measured",
        "controlled",
        "cautious",
        "cautiously",
        "gradual",
        "gradually",
    }
)
DEGREE_WORDS = frozenset(
    {"nice", "lovely", "really", "very", "real", "super", "extra", "so", "quite", "pretty", "good"}
)
MANNER_NOUNS = frozenset(
    {"pace", "speed", "rate", "tilt", "angle", "pour", "touch", "hand", "motion", "movement", "way", "manner", "tempo"}
)
MANNER_RUN = 8  # words of one phrase of manner at most: each start looks a bounded way on (linear)
MANNER_BARS = ("CONTROL", "NONTASK", "IDENT", "NUMBER", "QTY", "NEG", "CANCEL", "CORRECT", *SEPS_EARLY)


def _care(t: Token) -> bool:
    """A word (or a phrase the lexicon made one) of care or slowness: within the robot's limits whatever it says."""
    return (t.has("MANNER") and not t.has("CONTROL")) or t.text.lower() in CARE_WORDS


def _manners(toks: list[Token]) -> list[Token]:
    """ "nice and carefully", "at a nice leisurely pace", "with a gentle tilt", "in a careful way": a phrase of manner
    read as one, whatever words of care it combines: an optional "at" / "with" / "in" and "a" before a noun of
    manner (pace, tilt, angle, way ...), or words of degree ("nice and", "really") before a word of care; every word
    in it a word of care or of degree, at least one of care. It asks for what the robot always does (a pour within
    its verified limits). A number, a word of speed ("a brisk pace" is no word of care), control or "not" is never
    part of one, so "at a fast pace" and "with a tilt of 90" stay as they were."""

    def rule(toks: list[Token], i: int, _: bool) -> tuple[int, Sense] | None:
        compared = _as_you_like(toks, i)
        if compared is not None:
            return compared, ("MANNER", "manner")
        j = i
        lead = toks[j].text.lower() in ("at", "with", "in")
        j += lead
        det = j < len(toks) and toks[j].text.lower() in ("a", "an")
        j += det
        lead = lead or det  # a phrase about a noun of manner, which it must end with
        cares = 0
        start = j
        while j < len(toks) and j - start < MANNER_RUN and not toks[j].has(*MANNER_BARS):
            word = toks[j].text.lower()
            if _care(toks[j]):
                cares += 1
            elif word == "and" and j > start and j + 1 < len(toks) and _care(toks[j + 1]):
                pass  # "nice and carefully", "slow and easy": "and" only between words of the phrase
            elif word not in DEGREE_WORDS:
                break
            j += 1
        if cares == 0 or j == start:
            return None
        last = toks[j - 1].text.lower().split()[-1]
        if lead and j < len(toks) and toks[j].text.lower() in MANNER_NOUNS and not toks[j].has(*MANNER_BARS[1:]):
            return j + 1, ("MANNER", "manner")  # "at a nice leisurely pace": the noun the phrase is about
        if lead and last in MANNER_NOUNS:
            return j, ("MANNER", "manner")  # "with" + the lexicon's "a gentle tilt"
        if lead or j - i < 2 or not _care(toks[j - 1]) or (toks[i].text.lower() not in DEGREE_WORDS and cares < 2):
            return None  # a bare "slow" before a noun is a size of the thing ("the slow cooker"), not a manner
        return j, ("MANNER", "manner")  # "nice and carefully", "really carefully", "slow and easy"

    return _merge_runs(toks, rule)


# what a comparison of manner ends with: as slowly as "you like", "you can", "possible" (round 9)
AS_TAILS = frozenset(
    {("you", "like"), ("you", "can"), ("you", "want"), ("you", "please"), ("possible",), ("you", "wish"), ("you", "go")}
    | {("you", "fancy"), ("you", "need"), ("you", "need", "to"), ("you", "dare"), ("you", "can", "manage")}
)


def _as_you_like(toks: list[Token], i: int) -> int | None:
    """ "as slowly as you like", "as gently as possible", "steady as you go" (round 9): words of care compared with
    what the person allows; where the phrase ends, or None. A word of speed is no word of care ("as fast as you can"
    stays as it was)."""
    j = i + (toks[i].text.lower() == "as")
    start = j
    while j < len(toks) and j - start < MANNER_RUN and not toks[j].has(*MANNER_BARS):
        joined = toks[j].text.lower() == "and" and j > start and j + 1 < len(toks) and _care(toks[j + 1])
        if not (_care(toks[j]) or joined):
            break
        j += 1
    if j == start or j >= len(toks) or toks[j].text.lower() != "as" or (start == i and j - start > 1):
        return None  # "steady as you go" has no first "as": one word of care before it
    words: list[str] = []
    end = None
    for k in range(j + 1, min(len(toks), j + 4)):
        words.extend(toks[k].text.lower().split())
        if tuple(words) in AS_TAILS:
            end = k + 1  # the longest: "as you can manage", not "as you can"
        if len(words) >= 3:
            break
    return end


def _meant_for(toks: list[Token], voc: Vocabulary) -> list[Token]:
    """ "the tall glass is for the milk": a vessel said first, "is for" and contents is the vessel receiving them ("the
    tall glass should have the milk"). Only a vessel (a noun, not contents) before and contents (a material) after:
    "the milk is for the tall glass" or "the juice is for the kids" stay as they were. "X isn't for Y" is "X doesn't
    go in Y" (issue 23, round 8)."""
    out: list[Token] = []
    k = 0
    while k < len(toks):
        t = toks[k]
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        if t.has("COP") and nxt is not None and nxt.text.lower() == "for" and _vessel_then_contents(toks, k):
            out.append(Token(list(voc.phrases.get(("should", "have"), [])), f"{t.text} {nxt.text}", t.start, nxt.end))
            k += 2
            continue
        if (
            t.cats[:1] == ["COPNEG"]
            and nxt is not None
            and nxt.text.lower() == "for"
            and k
            and toks[k - 1].has("MATERIAL", "NOUN", "IDENT")
        ):
            # "the milk isn't for the tea (, it goes in the blue bowl)": it does not go in the tea's vessel
            out.append(Token([("NEG", "not")], t.text, t.start, t.end))
            out.append(Token(list(voc.phrases.get(("go",), [])), "", t.end, t.end))
            out.append(Token([("GOAL", "in")], nxt.text, nxt.start, nxt.end))
            k += 2
            continue
        out.append(t)
        k += 1
    return out


def _vessel_then_contents(toks: list[Token], k: int) -> bool:
    """Whether toks[k] ("is") follows a vessel's noun and "for" is followed by contents (after a determiner)."""
    if k == 0 or not toks[k - 1].has("NOUN") or toks[k - 1].has("MATERIAL"):
        return False
    j = k + 2
    while j < len(toks) and toks[j].has("DET", "POSSP") and not toks[j].has("MATERIAL"):
        j += 1
    return j < len(toks) and toks[j].cats[:1] == ["MATERIAL"]


PHRASE_ENDS = ("NOUN", "MATERIAL", "IDENT", "COLOR", "SIZE")


def _said_after(toks: list[Token]) -> list[Token]:
    """ "the water, the medium cup I mean, tip it ...": "I mean" said right after a phrase, between commas, marks
    that phrase as the correction of the one before it (the resolver reads the two as one: see
    offline._appositions); it does not end a clause, so the clause and the phrase before it stay the request's."""
    out = list(toks)
    for k in range(1, len(out) - 1):
        t = out[k]
        if not (t.cats[:1] == ["CORRECT"] and t.text.lower() in ("i mean", "i meant")):
            continue
        if out[k - 1].has(*PHRASE_ENDS) and out[k + 1].has("COMMA") and _phrase_before(out, k - 1):
            out[k] = Token([("POLITE", "i mean")], t.text, t.start, t.end)
    return out


def _phrase_before(toks: list[Token], k: int) -> bool:
    """Whether the phrase ending at toks[k] follows a comma after another phrase ("the small cup, the juice")."""
    j = k
    while j >= 0 and not toks[j].has("COMMA", *SEPS_EARLY):
        j -= 1
    return j > 0 and toks[j - 1].has(*PHRASE_ENDS)


def _negated_or(toks: list[Token]) -> list[Token]:
    """ "not the blue one or the green one", "except the red one or the white one": an "or" before a phrase, after a
    "not" or an exception in the same part, is "and" (neither one nor the other is meant). Elsewhere "or" stays a word
    the lexicon does not know ("the red or the blue cup" asks)."""
    out: list[Token] = []
    negated = False
    for k, t in enumerate(toks):
        if t.has(*SEPS_EARLY, "CSEP", "VERB") and not t.has("NEG"):
            negated = t.has("VERB") and negated  # "don't pour the milk or the juice": still the "not"'s
        if t.has("NEG", "COPNEG", "HAVENOT", "EXCEPT", "ANDNOT"):
            negated = True
        # a phrase after it, not a word of one ("the bowl that isn't blue or yellow" is read as it was)
        phrase = k + 1 < len(toks) and toks[k + 1].has("DET", "POSSP")
        if negated and phrase and t.text.lower() in ("or", "nor") and not t.senses:
            out.append(Token([("CONJ", "and")], t.text, t.start, t.end))
            continue
        out.append(t)
    return out


# A time by which something should be so: doing it now meets it ("by now", "by the time I'm back": round 9)
BY_WHEN = frozenset(
    {"now", "tonight", "tomorrow", "lunchtime", "lunch", "teatime", "dinnertime", "dinner", "bedtime", "noon", "midday"}
    | {"later", "then", "morning", "evening", "afternoon"}
)
# what the clause of "by the time ..." may hold: someone, what they do or are, and when ("I'm back", "the kids are
# home", "you're done"); nothing of the scene, no number, no "not", no control
DEADLINE_BARS = ("IDENT", "NOUN", "MATERIAL", "COLOR", "SIZE", "FILL", "NUMBER", "NUM", "QTY", "CONTROL", "NEG")
DEADLINE_BARS += ("NONTASK", "GOAL", "SRC", "VERB", "WRAP", "AMOUNT", "EXCEPT", "CORRECT", "CANCEL", "YOU")


SIGNALS = frozenset({"say", "says", "said", "tell", "tells", "told", "signal", "nod", "shout", "ready", "go"})


def _deadlines(toks: list[Token]) -> list[Token]:
    """ "the tea has to be in the red bowl by the time I'm back", "ideally the lentils would be in the bowl by now",
    "by the end of the day the tea should be in the white cup" (round 9): a time by which something should be so,
    which doing it now meets; it puts nothing off, so it is courtesy. The clause of "by the time" tells of someone
    and names nothing in the scene (else it is read as before). Bounded: at most eight tokens."""
    out: list[Token] = []
    n, i = len(toks), 0
    while i < n:
        t = toks[i]
        end = _deadline_end(toks, i) if t.text.lower() == "by" else None
        if end is None:
            out.append(t)
            i += 1
            continue
        out.append(Token([("POLITE", "deadline")], " ".join(u.text for u in toks[i:end]), t.start, toks[end - 1].end))
        i = end
    return out


def _deadline_end(toks: list[Token], i: int) -> int | None:
    """Where a deadline that opens at toks[i] ("by") ends, or None."""
    words = [u.text.lower() for u in toks[i + 1 : i + 4]]
    if words[:1] and words[0] in BY_WHEN:
        return i + 2
    if words[:2] == ["the", "end"] and words[2:3] == ["of"]:
        j = i + 4
        if j < len(toks) and toks[j].text.lower() in ("this", "it", "today"):
            return j + 1
        if j + 1 < len(toks) and toks[j].has("DET") and toks[j + 1].text.lower() in BY_WHEN | {"day", "week"}:
            return j + 2
        return None
    if words[:2] != ["the", "time"]:
        return None
    j = i + 3
    while j < len(toks) and j - i <= 8 and not toks[j].has(*SEPS) and not toks[j].has(*DEADLINE_BARS):
        j += 1
    told = any(u.has("SUBJ", "STORY", "COP") for u in toks[i + 3 : j])
    # "by the time I say so" may mean "when I say so": a signal is waited for, never a deadline
    signal = any(w in SIGNALS for u in toks[i + 3 : j] for w in u.text.lower().split())
    if j == i + 3 or not told or signal or (j < len(toks) and not toks[j].has(*SEPS)):
        return None  # "by the time the tea cools": it names the scene; read as before
    return j


def _hedged_fills(toks: list[Token]) -> list[Token]:
    """ "the glass that's only about a quarter full", "the jar that is just half full" (round 9): a hedge between the
    copula and how full is part of how full."""
    out: list[Token] = []
    for k, t in enumerate(toks):
        nxt = toks[k + 1] if k + 1 < len(toks) else None
        if out and out[-1].has("COP") and t.text.lower() in INNER_HEDGES and nxt is not None and nxt.has("FILL"):
            continue  # taken into the next token
        if out and out[-1].has("COP") and t.has("FILL") and k and toks[k - 1].text.lower() in INNER_HEDGES:
            hedge = toks[k - 1]
            t = Token(list(t.senses), f"{hedge.text} {t.text}", hedge.start, t.end, form=t.form)
        out.append(t)
    return out


HOLDS = frozenset({"hold", "keep"})
# how a held container stays: said after it, it is the pour's own tilt ("hold it tipped", "keep the jug tilted")
HELD_AS = frozenset({"tipped", "tilted", "tipping", "tilting", "there", "steady", "still", "like that", "in place"})
POURING = frozenset({"pour", "poured", "decant", "tip", "dump", "empty", "tilt"})  # verbs (by lemma) of a pour


def _held(toks: list[Token]) -> list[Token]:
    """ "... and hold it tipped for 3 seconds", "keep the jug tilted for 5 seconds" (round 9): a hold of what is poured,
    with how it stays and how long, is how long the pour holds. "keep" is "hold" there, and the word of how it stays
    is accounted for; the duration is bounded by the pour skill as any duration is. Only with a time after it: "keep
    going", "keep it" are what they were, and so is a hold with no pour said before it. Bounded: the held phrase is at
    most four words."""
    out = list(toks)
    poured = False
    for k, t in enumerate(out):
        poured = poured or (t.cats[:1] == ["VERB"] and str(t.value("VERB")) in POURING)
        if not poured or t.text.lower() not in HOLDS:
            continue
        j = k + 1
        if j < len(out) and out[j].has("PRON") and not out[j].has("YOU", "ME"):
            j += 1
        elif j < len(out) and out[j].has("DET", "POSSP"):
            j += 1
            while j < len(out) and j - k <= 5 and out[j].has("NOUN", "MATERIAL", "COLOR", "SIZE", "IDENT"):
                j += 1
        if j == k + 1 or j >= len(out) or out[j].text.lower() not in HELD_AS:
            continue
        timed = next((u for u in out[j + 1 : j + 3] if u.has("QTY") or u.has("FOR")), None)
        if timed is None:
            continue
        out[j] = Token([("POLITE", out[j].text.lower())], out[j].text, out[j].start, out[j].end)
        if t.text.lower() == "keep":
            out[k] = Token([("VERB", "take")], t.text, t.start, t.end, form="hold")
    return out


def _cautions(toks: list[Token]) -> list[Token]:
    """ "don't spill (it)": a caution the robot always keeps; accounted for, and it asks for no action."""

    def rule(toks: list[Token], i: int, _: bool) -> tuple[int, Sense] | None:
        k = i + 1 if toks[i].text.lower() in ("try", "careful") and i + 1 < len(toks) else i  # "try not to spill"
        if not toks[k].has("NEG"):
            return None
        j = k + 1
        if j < len(toks) and toks[j].text.lower() == "to":
            j += 1  # "not to splash"
        nxt = toks[j] if j < len(toks) else None
        if nxt is None or not nxt.senses or nxt.senses[0][0] != "NONTASK":
            return None
        j += 1
        return (j + 1 if j < len(toks) and toks[j].has("PRON") else j), ("POLITE", "caution")

    return _merge_runs(toks, rule)


ENDEARMENT_BARS = ("CONTROL", "NONTASK", "IDENT", "NUMBER", "QTY", "VERB", "NEG", "CANCEL", "CORRECT", *SEPS_EARLY)


def _endearments(toks: list[Token]) -> list[Token]:
    """ "(could you) be an absolute star and pour ...", "be a gem and ...": being asked to be someone kind, then a
    verb, is courtesy around the verb. At most four words between "be a" and "and", none of which could ask for
    control, an action, an object or a number (so a control word is never folded into the courtesy)."""

    def rule(toks: list[Token], i: int, _: bool) -> tuple[int, Sense] | None:
        if toks[i].text.lower() != "be" or i + 2 >= len(toks) or toks[i + 1].text.lower() not in ("a", "an"):
            return None
        j = i + 2
        while j < len(toks) and j - i <= 6 and toks[j].text.lower() != "and":
            bars = ENDEARMENT_BARS if not toks[j].typo else ("CONTROL", "NONTASK")  # "gem" is no typo of "get"
            if toks[j].has(*bars):
                return None
            j += 1
        if j == i + 2 or j + 1 >= len(toks) or toks[j].text.lower() != "and" or not toks[j + 1].has("VERB"):
            return None
        return j + 1, ("POLITE", "courtesy")

    return _merge_runs(toks, rule)


# "my plan is ...", "step one is ...": nouns whose "is" says what the request is (a specificational copula)
PLAN_NOUNS = frozenset({"plan", "goal", "aim", "idea", "job", "task", "request", "priority", "mission", "wish"})
STEP_WORDS = frozenset({"step one", "step 1", "first step", "first thing", "first job", "job one", "step"})
FRAME_FILL = 3  # words of time or emphasis between the frame's noun (or its "need") and its "is": "here", "right now"


def _specified(toks: list[Token]) -> list[Token]:
    """ "what I actually need right now is X in Y", "my plan here is X into Y", "step one is X into Y": a clause that
    opens by saying what is wanted and then "is" says the request; the whole opening is the wish verb ("have"), as
    "what I need is" already is. Only words of time, emphasis or courtesy may stand between the frame's noun and its
    "is", and a noun phrase must follow it (so "my plan is to ..." and "the plan is silly" stay as they were)."""

    def rule(toks: list[Token], i: int, _: bool) -> tuple[int, Sense] | None:
        if i > 0 and not toks[i - 1].has(*SEPS, "CSEP", "POLITE"):
            return None
        t = toks[i]
        word = t.text.lower()
        j = i + 1
        if (
            word in ("what", "all")
            and j < len(toks)
            and toks[j].cats[:1] == ["VERB"]
            and toks[j].senses[0][1] == "have"
        ):
            j += 1  # "what" + "I actually need"
        elif t.has("DET", "POSSP") or word in STEP_WORDS:
            if word not in STEP_WORDS:
                while j < len(toks) and j - i <= 3 and toks[j].text.lower() not in PLAN_NOUNS:
                    loose = toks[j].unknown or toks[j].typo is not None  # "main" is no typo of "min" here
                    if not (loose or toks[j].has("POLITE", "ORD")):  # "my main goal", "the first job"
                        return None
                    j += 1
                if j >= len(toks) or toks[j].text.lower() not in PLAN_NOUNS:
                    return None
                j += 1
        else:
            return None
        k = j
        while k < len(toks) and k - j < FRAME_FILL and not toks[k].has("COP"):
            u = toks[k]
            if not (u.cats[:1] == ["POLITE"] or ((u.unknown or u.has("ADV")) and u.text.lower() in FRAME_TIME)):
                return None
            k += 1
        if k + 1 >= len(toks) or not toks[k].has("COP") or toks[k].text.lower() not in ("is", "'s"):
            return None
        if not toks[k + 1].has("DET", "MATERIAL", "NOUN", "IDENT", "POSSP", "COLOR", "SIZE"):
            return None
        return k + 1, ("VERB", "have")

    return _merge_runs(toks, rule)


CLEFT_ITS = frozenset({"it's", "it 's", "its", "it is"})  # how "it is" is written (one token or two)
CLEFT_WANTS = frozenset({"i want", "i mean", "i need", "i meant", "i wanted", "i'm after", "i am after"})


def _clefts(toks: list[Token]) -> list[Token]:
    """ "it isn't the milk I want, it's the juice - into the bowl", "it's not the water, it's the milk": a cleft
    that denies one thing and then says another is "not the milk, the juice" (the contrast the grammar reads), the
    "I want" after the denied thing and the second "it's" going. Only at the start of a clause, with a noun phrase
    right after the "not" and the second "it's" right after the separator."""
    return _rewritten(toks, _cleft_at)


def _cleft_at(toks: list[Token], i: int) -> tuple[list[Token], int] | None:
    """The cleft that starts at i as "not X, Y" and the index after it, or None."""
    n = len(toks)
    j = _cleft_not(toks, i)
    if j is None:
        return None
    k = j
    while k < n and k - j < 6 and not toks[k].has(*SEPS):
        k += 1  # the denied phrase
    if k >= n or k == j or not toks[j].has(*NP_START):
        return None
    end = k - 1 if toks[k - 1].text.lower() in CLEFT_WANTS else k  # "the milk I want"
    after = _cleft_its(toks, k + 1)
    if after is None or end == j:
        return None
    # the separator stays: "not the milk, the juice"
    return [_joined(toks[i:j], ("NEG", "not")), *toks[j:end], toks[k]], after


def _rewritten(toks: list[Token], at: Callable[[list[Token], int], tuple[list[Token], int] | None]) -> list[Token]:
    """The tokens with every run that `at` recognises (left to right, not overlapping) replaced by what it gives."""
    out: list[Token] = []
    i = 0
    while i < len(toks):
        got = at(toks, i)
        if got is None:
            out.append(toks[i])
            i += 1
        else:
            replacement, i = got
            out.extend(replacement)
    return out


def _cleft_not(toks: list[Token], i: int) -> int | None:
    """Where the denied phrase starts after "it isn't" / "it's not" at i, or None."""
    if i > 0 and not toks[i - 1].has(*SEPS, "CSEP", "POLITE"):
        return None
    word = toks[i].text.lower()
    if word == "it" and i + 1 < len(toks) and toks[i + 1].has("COPNEG"):
        return i + 2
    if word in CLEFT_ITS and i + 1 < len(toks) and toks[i + 1].has("NEG") and toks[i + 1].text.lower() == "not":
        return i + 2
    return None


def _cleft_its(toks: list[Token], k: int) -> int | None:
    """The index after the second "it's" at k (one token or "it" + "is"), when a noun phrase follows; else None."""
    n = len(toks)
    if k < n and toks[k].text.lower() in CLEFT_ITS:
        j = k + 1
    elif k + 1 < n and toks[k].text.lower() == "it" and toks[k + 1].text.lower() in ("is", "'s"):
        j = k + 2
    else:
        return None
    return j if j < n and toks[j].has(*NP_START) else None


WISH_PAST = frozenset({"ended up", "went", "was", "were", "got", "ended", "wound up"})  # "if the tea ended up in ..."


def _wished(toks: list[Token]) -> list[Token]:
    """ "it'd be great if the tea ended up in the tall glass", "it would help if the juice was in the bowl", "I'd love
    it if the milk went into the bowl": how good it would be, "if", then a thing and where it would be, is a wish
    that the thing be there. The opening is the wish verb ("have", as in "I'd like the tea in the glass") and the
    past verb goes; a thing must follow "if" at once and a place the past verb ("if the tea went cold" stays)."""

    def at(toks: list[Token], i: int) -> tuple[list[Token], int] | None:
        got = _wish_opening(toks, i)
        if got is None:
            return None
        end, verb = got  # toks[i:end] is the opening through "if"; toks[verb] the past verb
        return [_joined(toks[i:end], ("VERB", "have")), *toks[end:verb]], verb + 1

    return _rewritten(toks, at)


def _wish_opening(toks: list[Token], i: int) -> tuple[int, int] | None:
    """(the end of "it'd be great if", the index of the past verb after its thing), or None."""
    n = len(toks)
    if i > 0 and not toks[i - 1].has(*SEPS, "CSEP", "POLITE"):
        return None
    word = toks[i].text.lower()
    j = i + 1
    if word in ("it'd", "it'll") or (word == "it" and j < n and toks[j].text.lower().startswith("would")):
        pass
    elif toks[i].cats[:1] == ["VERB"] and toks[i].senses[0][1] == "have" and j < n and toks[j].text.lower() == "it":
        j += 1  # "I'd love it if"
    else:
        return None
    good = toks[i].cats[:1] == ["VERB"]  # "I'd love it if"
    while j < n and j - i <= 6 and toks[j].text.lower() != "if":
        u = toks[j]
        words = u.text.lower().split()
        if u.cats[:1] != ["POLITE"] and not (
            u.cats[:1] == ["WRAP"] or all(w in POSITIVE | INTENSIFIERS for w in words)
        ):
            return None  # "it'd be great", "it would really help"; not "it'd be awful"
        good = good or u.cats[:1] == ["POLITE"] or any(w in POSITIVE for w in words)
        j += 1
    if not good:
        return None
    if j >= n or toks[j].text.lower() != "if" or j + 1 >= n or not toks[j + 1].has("DET", "MATERIAL", "NOUN", "IDENT"):
        return None
    end = j + 1
    for k in range(end + 1, min(n - 1, end + 7)):
        u = toks[k]
        if u.has(*SEPS) or u.has("VERB", "NEG"):
            return None
        if u.text.lower() in WISH_PAST and toks[k + 1].has("GOAL"):
            return end, k
    return None


FRAME_TIME = frozenset({"here", "now", "today", "first", "really", "actually", "honestly", "basically"})


HESITATION = ("um", "uh", "er", "erm", "hmm", "hm", "ah", "uhh", "umm", "let me think", "let me see", "you know")


def _hesitations(toks: list[Token]) -> list[Token]:
    """ "the... white cup", "the, um, white cup": a pause inside a noun phrase (after a determiner or a describing
    word, before what it describes) is no boundary; it is dropped. A bare comma is kept: "the big, white bowl" is
    read as it is written."""
    out: list[Token] = []
    n, i = len(toks), 0
    while i < n:
        t = toks[i]
        out.append(t)
        i += 1
        if not (t.senses and t.senses[0][0] in ("DET", "POSSP", "COLOR", "SIZE", "FILL", "QUANT", "ORD", "NUM")):
            continue
        j, paused = i, False
        while j < n and j - i < 5 and (toks[j].has("COMMA", "DASH") or _pause(toks[j])):
            paused = paused or _pause(toks[j])
            j += 1
        if paused and j < n and toks[j].has("NOUN", "COLOR", "SIZE", "FILL", "MATERIAL", "IDENT"):
            i = j
    return out


TIME_SCALE = {"time": 1.0, "time_minutes": 60.0, "time_hours": 3600.0}  # seconds per unit of each time kind


def _cleft(toks: list[Token], i: int) -> list[Token]:
    """ "that's where" / "this is where" (a pronoun for the phrase before it), or "is where" after a noun phrase (a
    new clause about it): read as "into that", so "the milk goes" after it says what goes there."""
    words = [t.text.lower() for t in toks[i : i + 3]]
    that = toks[i]
    if len(words) >= 2 and words[0] in ("this is", "that is") and words[1] == "where":
        words = ["that", "is", "where"]
        toks = [toks[i], toks[i], toks[i + 1]]
        i = 0
    if len(words) == 3 and words[0] in ("that", "this") and words[1] in ("'s", "is") and words[2] == "where":
        where = toks[i + 2]
        return [
            Token([("CSEP", "that")], "", that.start, that.start),
            Token([("GOAL", "into")], where.text, where.start, where.end),
            Token([("PRON", "that")], that.text, that.start, that.end),
        ]
    if len(words) >= 2 and words[0] in ("'s", "is") and words[1] == "where" and i > 0 and toks[i - 1].has(*NOMINAL):
        cop, where = toks[i], toks[i + 1]
        return [
            Token([("CSEP", "is")], cop.text, cop.start, cop.end),
            Token([("GOAL", "into")], where.text, where.start, where.end),
            Token([("PRON", "that")], cop.text, cop.start, cop.end),
        ]
    return []


def _pause(t: Token) -> bool:
    """A hesitation mark or word ("...", "um", "er")."""
    return t.text == "..." or t.text == "…" or t.text.lower() in HESITATION


def _joined(run: list[Token], sense: Sense) -> Token:
    """Several tokens read as one, with one sense."""
    return Token([sense], " ".join(x.text for x in run), run[0].start, run[-1].end)


def _front(t: Token, cat: str) -> None:
    """Put one category's senses first."""
    t.senses.sort(key=lambda s: 0 if s[0] == cat else 1)


def _short(t: Token) -> bool:
    """A single letter or a small whole number (the tail of an id like cup_A or beaker_1)."""
    txt = t.text
    return (len(txt) == 1 and txt.isalpha()) or (t.has("NUMBER") and len(txt) <= 3)


def _links(toks: list[Token]) -> list[Token]:
    """Join a run of link words before a verb into one clause separator; mark "in it" after a content phrase."""
    n = len(toks)
    state = {"content": False}  # inside "with water ...", "that has beans ..."

    def rule(toks: list[Token], i: int, anything_before: bool) -> tuple[int, Sense] | None:
        t = toks[i]
        if t.has("WITH", "HAVE", "HAVENOT") and not (t.senses and t.senses[0][0] == "VERB"):
            state["content"] = True
        elif t.has("VERB", "GOAL", "SRC", "COMMA", "PERIOD", "SEMI", "CONJ"):
            was, state["content"] = state["content"], False
            if was and t.text.lower() == "in" and i + 1 < n and toks[i + 1].text.lower() in ("it", "them"):
                return i + 2, ("IN_IT", "in it")
        if not (t.has("COMMA", "CONJ", "SEQ") and anything_before):
            return None
        j = i
        while j < n and toks[j].has("COMMA", "CONJ", "SEQ") and j - i < 4:
            j += 1
        k = j
        while k < n and toks[k].has("POLITE", "WRAP", "ADV") and not toks[k].has("VERB") and k - j < 4:
            k += 1
        verb_next = k < n and toks[k].has("VERB") and not toks[k].has("NOUN")
        neg_verb = k + 1 < n and toks[k].has("NEG") and toks[k + 1].has("VERB", "WRAP")
        subject_next = k < n and toks[k].has("SUBJ")  # "..., and we'll call it done": a clause with a subject
        # "the milk doesn't go in a cup, it goes in the tall glass": a pronoun and its verb open a clause of their own
        pronoun_next = (
            k + 1 < n
            and toks[k].has("PRON")
            and toks[k].text.lower() in ("it", "they")
            and toks[k + 1].has("VERB")
            and not toks[k + 1].has("NOUN")
        )
        return (j, ("CSEP", "then")) if verb_next or neg_verb or subject_next or pronoun_next else None

    return _merge_runs(toks, rule)


def _span(pieces: list[Piece], i: int, j: int) -> str:
    return " ".join(p.raw for p in pieces[i:j])
