"""Words of English the robot's own lexicon does not need: parts of speech from a real lexicon (issue 23, round 9).

The vocabulary (agent/vocabulary.yaml) knows the words a task is made of; people also say everyday words no task
needs ("the dinner lady", "my head is pounding", "the dog knocked the bin over"). Those words are looked up in
lemminflect's English lexicon (lemmas and universal parts of speech, data inside the wheel, offline, a dict look-up
per word), so the resolver can tell a word of English it does not use from a typo of a word it does: "pounding" is
not "pouring" misspelt, "spun" is the past of "spin", not the imperative. Only where a word is set aside (a story, a
remark, an aside) does this reading count; anything that could change an action, an object or a limit is still read
by the vocabulary alone.

Spelling that stretches a word ("sloooowly") is the word with its letters said once or twice.
"""

from __future__ import annotations

import re
from functools import lru_cache

from lemminflect import getAllInflections, getAllLemmas

# A letter said three times or more ("sloooowly", "pleeease"): the word with that letter once or twice.
_STRETCHED = re.compile(r"([a-z])\1{2,}")
VERB_TAGS = ("VERB", "AUX")


@lru_cache(maxsize=8192)
def parts_of_speech(word: str) -> dict[str, tuple[str, ...]]:
    """The word's universal parts of speech, each with its lemmas ("spun" -> {VERB: (spin,)}); {} when English does
    not know it (a typo, a name, text-speak)."""
    if not word.isalpha() or not word.isascii():
        return {}
    return dict(getAllLemmas(word.lower()))


def is_english(word: str) -> bool:
    """Whether the English lexicon knows the word."""
    return bool(parts_of_speech(word))


@lru_cache(maxsize=8192)
def _inflections(lemma: str, upos: str) -> dict[str, tuple[str, ...]]:
    """A lemma's inflections by Penn tag, looked up once (the forms below ask for the same lemmas again)."""
    return dict(getAllInflections(lemma, upos=upos))


@lru_cache(maxsize=8192)
def told_form(word: str) -> bool:
    """Whether the word is a verb in a form that tells what happened ("sang", "knocked", "spun", "driven"): a past or
    a participle of a verb English knows, and never its plain form ("put", "cut", "hit" are both, so not these)."""
    w = word.lower()
    for lemma in parts_of_speech(w).get("VERB", ()):
        forms = _inflections(lemma, "VERB")
        told = set(forms.get("VBD", ())) | set(forms.get("VBN", ()))
        plain = set(forms.get("VB", ())) | set(forms.get("VBP", ()))
        if w in told and w not in plain:
            return True
    return False


@lru_cache(maxsize=8192)
def past_tense(word: str) -> bool:
    """Whether the word is a verb's simple past ("worked", "was", "drove"), and not also its plain form."""
    w = word.lower()
    for lemma in parts_of_speech(w).get("VERB", ()) + parts_of_speech(w).get("AUX", ()):
        forms = _inflections(lemma, "VERB") or _inflections(lemma, "AUX")
        if w in forms.get("VBD", ()) and w not in forms.get("VB", ()) + forms.get("VBP", ()):
            return True
    return False


@lru_cache(maxsize=8192)
def gerund(word: str) -> bool:
    """Whether the word is a verb's -ing form ("cleaning", "drinking"), which may describe a noun after it ("the
    cleaning lady", "the drinking fountain")."""
    w = word.lower()
    return any(w in _inflections(lemma, "VERB").get("VBG", ()) for lemma in parts_of_speech(w).get("VERB", ()))


def is_noun(word: str) -> bool:
    """Whether English knows the word as a noun ("heating", "stop", "drink")."""
    return "NOUN" in parts_of_speech(word)


def same_word(word: str, other: str) -> bool:
    """Whether two spellings are forms of one word ("knocked" and "knock", "shakes" and "shake"): one is a lemma of
    the other, or they share one."""
    a, b = parts_of_speech(word), parts_of_speech(other)
    lemmas_a = {lem for ls in a.values() for lem in ls} | ({word} if a else set())
    lemmas_b = {lem for ls in b.values() for lem in ls} | ({other} if b else set())
    return bool(lemmas_a & lemmas_b)


def may_be_a_command(word: str) -> bool:
    """Whether the word may be a verb in its plain form, as a request gives it ("hurl", "fling", "mind"): English
    knows it as a verb whose lemma is the word itself. A noun, an adjective, an adverb or a verb in a form that tells
    ("spun", "knocked", "mopping", "rolls") cannot be; a word English does not know may be anything."""
    pos = parts_of_speech(word)
    if not pos:
        return True
    w = word.lower()
    return any(w in pos.get(tag, ()) for tag in VERB_TAGS)


def unstretched(word: str, known: frozenset[str] | set[str] | None = None) -> str | None:
    """A stretched spelling's word ("sloooowly" -> "slowly", "soooo" -> "so"): each run of a letter said three times
    or more is said twice, then once, until English or `known` has the word; None when the word is not stretched or
    no such word is found."""
    w = word.lower()
    if not _STRETCHED.search(w):
        return None
    runs = [m.span() for m in _STRETCHED.finditer(w)]
    if len(runs) > 3:
        return None  # "aaaaaaaargh": no word is stretched in four places
    options = [""]
    last = 0
    for a, b in runs:
        letter = w[a]
        options = [o + w[last:a] + letter * n for o in options for n in (2, 1)]
        last = b
    options = [o + w[last:] for o in options]
    for o in options:
        if (known is not None and o in known) or is_english(o):
            return o
    return None
