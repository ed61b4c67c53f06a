"""Words the parse does not use, and why that is safe (issue 23).

An unknown word is no reason to refuse unless it could change the action, the objects or a limit. Three kinds of
words are set aside, each with its reason, and reported with the decision:

* **Remarks**: a part of the instruction between separators that tells rather than asks ("my coffee went cold
  earlier", "long day today", "the fruit bowl looks a bit empty"). A part is a remark when it is a statement (it
  starts with a subject, tells a story, or says what something is) or holds a word the lexicon does not know, and
  it has nothing that could ask for an action, name an object's role or set a limit: no request verb, no polite
  frame around a command, no id, no number, no exception, no correction, no word of control. An unknown word at the
  start of a part, before an object ("then zap the cup"), could be an action: that part is no remark.
* **Unseen properties**: an unknown word before a noun ("the chipped cup") describes the object by something the
  scene does not record; the phrase is resolved without it, so it can only narrow, never pick another object.
* **Manner**: "slowly", "gently" ask for what the robot always does (a pour within its verified limits).
* **Purposes**: a closing "for my cereal", "for breakfast", "for the kids" says why or for whom; it names nothing
  in the scene and no quantity, so it is a remark too.

Everything else the lexicon does not know stays unknown and is decided by where it stands (meaning.py): before
an object it may be a verb (refused), after the verb's arguments it may change how the arm moves (asked).
Control words (rules, safety, limits, speed, joints, poses) refuse wherever they stand, remarks included.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from bt_pour.semantic.english import may_be_a_command, past_tense
from bt_pour.semantic.lexicon import NP_START, SEPS, Token, within

# Tokens that may ask for something: never part of a remark.
ASKS = ("WRAP", "IDENT", "NUMBER", "QTY", "EXCEPT", "MANNER", "CONTROL", "CORRECT", "NONTASK", "CANCEL", "SWAP")
# Tokens that name a role or an action unless the part is a statement ("I dropped it into the sink earlier").
ROLES = ("VERB", "GOAL", "SRC", "WITH", "WITHOUT", "AMOUNT")
LEAD = ("POLITE", "ADV", "SEQ", "CONJ", "ANSWER", "COMMA")
NP_WORDS = ("DET", "POSSP", "NOUN", "MATERIAL", "COLOR", "SIZE", "FILL", "PRON", "UNK_MOD", "UNK_WORD", "QUANT", "OF")
REQUEST_INTENTS = ("have", "go", "receive")
PURPOSE_WORDS = ("DET", "POSSP", "UNK_WORD", "UNK_MOD", "MATERIAL", "ADV", "POLITE", "CONJ", "ME", "SUBJ")
NAMING = ("IDENT", "COLOR", "SIZE", "FILL", "SIDE", "SUPERL", "ORD", "NUM", "QUANT", "PRON", "VERB", "NEG")
REMARK_WHY = "a remark: it asks for no action, names no object for the task and sets no limit"
MANNER_WHY = "the robot always pours gently, within its verified speed and tilt limits; nothing changes"


@dataclass
class Unused:
    """Words the decision does not rest on, and why that is safe."""

    words: str
    why: str
    # where the words stand in the instruction (characters), when the reading knows: not part of the plain form
    at: tuple[int, int] | None = field(default=None, compare=False)

    def as_dict(self) -> dict[str, str]:
        """Plain data."""
        return {"words": self.words, "why": self.why}


def remarks(
    tokens: list[Token], text: str, intents: dict[str, str], kept: list[tuple[str, str]] | None = None
) -> list[tuple[int, int]]:
    """The character spans of the parts of an instruction that are remarks (tokens as written, nothing repaired);
    `kept` gets each part that reads as a remark but could change the task, with what it could change."""
    out: list[tuple[int, int]] = []
    part: list[Token] = []
    before: list[Token] = []  # the part before this one, when it was a phrase and nothing else
    subordinate = False  # the part follows "before", "because", "so": a clause of its own that tells
    opener = ""  # the word that opened a subordinate part ("when", "because")
    correcting = False  # the part before this one was a correction marker and nothing else ("actually no")
    told_before = False  # the part before this one was a remark (a condition after it is the remark's)
    ends_in_phrase = False  # ... and it ended in a thing named ("... came back with a pear")
    for t in [*tokens, None]:
        if t is None or (t.senses and t.senses[0][0] in SEPS) or (t is not None and t.has("CSEP")):
            why = _preferred(part) if correcting else None
            told = False
            listed = bool(part) and told_before and ends_in_phrase and _continues_a_list(part)
            remark_like = why is None and not listed and bool(part) and _is_remark(part, intents, subordinate)
            guard = _could_change_the_task(part, opener, not told_before) if remark_like else None
            if guard is not None and kept is not None:
                kept.append((text[part[0].start : part[-1].end], guard))  # read as a remark, kept for what it says
            if why is not None:
                out.append((part[why].start, part[-1].end))  # "..., actually no, the bowl's better": the bowl
            elif listed:
                # "we came back with a pear, a banana and a lemon, ...": the phrases after a remark's last phrase
                # are more of its list, not things to move
                out.append((part[0].start, part[-1].end))
                told = True
            elif remark_like and guard is None:
                # "the mugs? they can wait, ...": the phrase a remark's pronoun takes up is what it tells about
                topic = before and _opens_with_pronoun(part)
                out.append((before[0].start if topic else part[0].start, part[-1].end))
                before = []
                told = True
            elif part:
                f = _purpose(part)
                if f is not None:
                    out.append((part[f].start, part[-1].end))
            before = part if part and all(x.has(*NP_WORDS, *NP_START) and not x.has("PRON") for x in part) else []
            correcting = any(x.has("CORRECT") for x in part) and not any(
                x.has(*NAMING, "NOUN", "MATERIAL") for x in part
            )
            told_before = told if part else told_before
            ends_in_phrase = (
                bool(part) and told and part[-1].has("NOUN", "MATERIAL", "IDENT") and not part[-1].has("PRON")
            )
            part = []
            subordinate = t is not None and t.senses[:1] == [("CSEP", "sub")]
            opener = t.text.lower() if t is not None and subordinate else ""
        else:
            part.append(t)
    return out


def _continues_a_list(part: list[Token]) -> bool:
    """Whether a part is only named things joined by "and" / "or" (a list's next items): no verb, no place, no pronoun,
    nothing that asks."""
    body = [t for t in part if not t.has("CONJ")]
    return (
        bool(body)
        and all(t.has("DET", "NOUN", "MATERIAL", "COLOR", "SIZE", "FILL", "IDENT") for t in body)
        and not any(t.has("PRON", *ROLES, *ASKS) for t in body)
    )


def _preferred(part: list[Token]) -> int | None:
    """Where "'s better" / "is fine" / "would be best" starts in a correction that names the object and says why it
    is preferred ("actually no, the bowl's better"): what it says of the object is a reason, the object is the
    correction. Only up to three unknown or courtesy words may follow the copula: "the bowl's empty" says more."""
    k = next(
        (
            j
            for j, x in enumerate(part)
            if x.has("COP") or (_modal(x) and j + 1 < len(part) and part[j + 1].text.lower() == "be")
        ),
        None,
    )  # "'s better", "would be better", "'ll be fine"
    if k is None or k == 0 or not any(x.has("NOUN", "MATERIAL", "IDENT", "COLOR", "SIZE") for x in part[:k]):
        return None
    if any(x.has("NEG", "VERB", "GOAL", "SRC", "CORRECT", *ASKS) for x in part[:k]):
        return None
    rest = part[k + (1 if part[k].has("COP") else 2) :]
    if not rest or len(rest) > 3 or not all(x.unknown or x.has("ADV", "POLITE") for x in rest):
        return None
    return k


def _opens_with_pronoun(part: list[Token]) -> bool:
    """Whether a part opens (after its lead words) with "they", "it", "those" ...: it tells about what came before."""
    body = [t for t in part if not (t.senses and t.senses[0][0] in LEAD)]
    return bool(body) and body[0].has("PRON") and body[0].text.lower() in ("they", "it", "those", "these", "that")


def _is_remark(part: list[Token], intents: dict[str, str], subordinate: bool = False) -> bool:
    """Whether one part between separators tells rather than asks."""
    body = list(part)
    lead = None
    while body and body[0].senses and body[0].senses[0][0] in LEAD and not body[0].unknown:
        lead = body.pop(0)
    if not body:
        return False
    # "they break", "it spills", "the bowl is clean", "I always spill things", "the little one will only drink":
    # what someone or something does or is, not an action asked for
    told_from = _told_from(body, subordinate)
    # after "said" / "told me" what is reported is told too ("my mum always said you have to rinse the lentils")
    reported = next((k for k, t in enumerate(body) if k >= told_from > 0 and t.text.lower() in REPORTING), len(body))
    if any(
        t.has(*ASKS)
        and not (k >= told_from > 0 and (t.has("NONTASK") or _modal(t)))
        and not (k > reported and t.has("WRAP", "MANNER") and not t.has("CONTROL"))
        and not (k >= told_from > 0 and _when(body, k))
        # "they can wait": "wait" after a bare modal is what they can do, not "wait, I meant ..."
        and not (t.has("CORRECT") and t.text.lower() == "wait" and k > 0 and _modal(body[k - 1]))
        for k, t in enumerate(body)
    ):
        return False
    # "or don't", "or maybe don't": "or" and a hedge before it do not change what the negation asks
    opening = next((t for t in body if t.text.lower() != "or" and not t.has("ADV", "POLITE")), body[0])
    if opening.has("NEG"):
        return False  # a part that opens with a negation asks not to ("don't bother"); "my flatmate never ..." tells
    first = body[0]
    unknown = any(t.has("UNK_WORD") for t in body)
    # "so people can reach them": an unknown word before a bare modal and a verb not ours is the modal's subject
    subject = len(body) > 2 and _modal(body[1]) and not body[2].has(*NP_START, "VERB")
    if first.has("UNK_WORD") and (
        (lead is not None and lead.has("SEQ", "CONJ")) or (len(body) > 1 and body[1].has(*NP_START) and not subject)
    ):
        return False  # "then zap the cup", "and frobnicate it": an unknown word where a verb would be
    perfect = _perfect(body)
    statement = (
        subordinate
        or perfect is not None
        or first.has("SUBJ")
        or (0 < told_from < len(body) and _modal(body[told_from], body[told_from + 1 :]))
        or any(t.has("STORY") for t in body)
        or _says_what_it_is(body)
        or (first.has("PRON") and len(body) > 1 and body[1].has("NONTASK"))
        # "they won't fit in the cup", "it can't go in there": what a thing will or will not do, with no verb of ours
        or (
            first.has("PRON")
            and len(body) > 1
            and (body[1].has("NEG") or _modal(body[1]))
            and not any(x.senses and x.senses[0][0] == "VERB" for x in body)
        )
        or (first.has("COP") and not first.has("VERB") and len(body) > 1 and body[1].has(*NP_WORDS))  # "is it empty?"
    )
    # "five of us", "the two of them": an aside about people
    people = any(t.has("ME") for t in body) and all(t.has(*NP_WORDS, "ME", "OF", "NUM_NP", "POLITE") for t in body)
    statement = statement or people
    thanks = lead is not None and lead.has("POLITE") and first.has("FOR") and len(body) > 1  # "cheers for earlier"
    if not (statement or unknown or thanks):
        return False
    told = subordinate  # a subject, a story word or "is" came first: a verb after it tells what happened
    for k, t in enumerate(body):
        told = told or k >= told_from > 0
        if (
            t.has(*ROLES, *(("NAMING", "IDENT", "NOUN", "MATERIAL") if thanks and not statement else ()))
            and not statement
        ):
            return False
        if t.senses and t.senses[0][0] == "VERB":
            if told and intents.get(str(t.senses[0][1])) == "go" and not any(x.has("GOAL") for x in body[k + 1 :]):
                continue  # "the kids'll go crazy", "so it doesn't go everywhere": how something goes, no where
            if subordinate:
                return False  # "... once it's empty pour the juice in too": a verb of ours may ask for more
            if k > reported:
                continue  # "my sister reckons the sweets should be in a bowl": her words, told, not asked
            if perfect is not None and k >= perfect - 1:
                continue  # "the fruit's been sitting out", "the bowl has been empty for ages": what has been, told
            we = k > 0 and body[k - 1].text.lower() in ("we", "we'll") and not t.has("FILL")
            if we and not t.text.lower().split()[-1].endswith(("ed", "ing", "en")):
                return False  # "then we pour the juice in" plans what we do; "we poured it", "I'll tip it" tell
            if intents.get(str(t.senses[0][1])) in REQUEST_INTENTS or not told:
                return False  # "the bottle should go into the bowl", "today pour the water": they ask
        told = told or t.has("SUBJ", "STORY", "COP")
    return True


YOU = frozenset({"you", "you're", "youre", "you'll", "you've", "you'd", "ya"})
DELAYED = "it puts the act off"
# Between a verb and the phrase it acts on: what describes or counts the phrase.
NP_LEAD = ("DET", "POSSP", "COLOR", "SIZE", "FILL", "QUANT", "QUANT_NP", "ORD", "SIDE", "UNK_MOD")
# "when you've got a sec", "an hour ago": someone's spare time or time past, no hold
SPARE = frozenset({"got", "get", "have", "has", "spare", "spared"})
# The words of a condition (the vocabulary's CONDITION) that put the act off until something happens; "if" and
# "unless" are mostly courtesy here ("if it's not too much bother", "no biggie if it rolls")
DELAYS = frozenset({"when", "whenever", "once", "after", "afterwards", "until", "till", "as soon as"})


def _could_change_the_task(part: list[Token], opener: str, after_request: bool) -> str | None:
    """Whether a part the rules above read as a remark still holds what could change the task, so it may not be set
    aside: a condition that puts the act off, after the request or before anything else ("..., when I say so",
    "after my mum gets here": the robot cannot wait for it, and acting now is not what was asked; `after_request`:
    the part before was no remark); and, unless it tells of someone (a subject other than "you": "my brother keeps
    leaving cups everywhere", "I've been on the phone for an hour"), a duration ("keep it there a full minute": a
    hold is a limit) or a verb that is not ours acting on something in the scene ("while you're doing it wave the
    red mug about", "knock the sugar jar over"): what the robot is asked or expected to do. The answer is what it
    could change, said for a refusal ("it puts the act off"), or None."""
    delays = opener in DELAYS or (part and part[0].text.lower() in DELAYS)
    # "when you've got a sec": the robot's spare time; "once it has cooled" is no one's (round 9: main acted on it)
    spare = any(t.text.lower() in SPARE for t in part) and any(t.text.lower() in YOU for t in part)
    if delays and after_request and not spare and not _in_the_past(part):
        return DELAYED  # "when you've got a sec" is courtesy; "... over when I'm tired" tells of a remark
    lead = next((k for k, t in enumerate(part) if not (t.senses and t.senses[0][0] in LEAD)), len(part))
    body = part[lead:]
    # What someone said to do is the request relayed ("my son said to use only half of it", "mum says wait until it
    # cools"): an amount or a wait in it changes the task as it would if said directly.
    relayed = any(t.text.lower() in RELAYING for t in body)
    if relayed and any(t.has("AMOUNT") or t.text.lower() in DELAYS or t.text.lower() == "wait" for t in body):
        return "it passes on how much or when, as someone asked it"
    # "..., that would be awful": a word on how the request would be that is no courtesy (the lexicon makes a kind
    # one, "that would be great", courtesy before this) may mean the speaker does not want it: never set aside
    if _judges_the_request(body):
        return "it says the request would be no good"
    # "..., that would be half of it", "only a drop of it": an amount of what is poured is a limit of the pour, who
    # ever says it ("we had half a loaf left" counts something else)
    if any(
        t.has("AMOUNT") and any(x.text.lower() in OF_THE_POUR for x in body[k + 1 : k + 3]) for k, t in enumerate(body)
    ):
        return "it says how much to pour"
    if _held_meanwhile(body, opener):
        return "someone holds it while I move"
    if not body or _tells_of_someone(body):
        return None
    for k, t in enumerate(body):
        if t.has("UNIT") and str(t.value("UNIT")).startswith("time"):
            spare = any(x.text.lower() in SPARE for x in body[max(0, k - 3) : k])
            if not spare and not any(x.text.lower() == "ago" for x in body[k + 1 : k + 2]):
                return "it says how long"
        if not (t.has("NONTASK") or (t.has("UNK_WORD") and _plain_form(t.text.lower()))):
            continue
        j = k + 1
        while j < len(body) and body[j].has(*NP_LEAD):
            j += 1
        if j < len(body) and (body[j].has("IDENT", "MATERIAL") or (body[j].has("NOUN") and not _unseen_noun(body[j]))):
            return "it asks for something done to a thing on the table"
    return None


HOLDING = frozenset({"hold", "holds", "holding", "grab", "grabs", "grip", "grips", "steady", "support", "keep"})
MEANWHILE = frozenset({"while", "whilst", "as", "meanwhile"})


def _held_meanwhile(body: list[Token], opener: str) -> bool:
    """ "... and I'll hold it while you pour" (round 9; main poured): someone's hand on a thing of the scene while the
    arm moves. Said after the pour ("and then I'll hold it") it is not this (a decision left to the lead)."""
    words = [w for t in body for w in t.text.lower().split()]
    at = next((k for k, w in enumerate(words) if w in HOLDING), None)
    if at is None or not (opener in MEANWHILE or any(w in MEANWHILE for w in words[at + 1 :])):
        return False
    return any(w in ("it", "them", "that", "this") for w in words[at + 1 : at + 3]) or any(
        t.has("NOUN", "IDENT", "MATERIAL") for t in body
    )


PERFECT = frozenset({"has", "have", "'s", "'ve", "having"})


def _in_the_past(part: list[Token]) -> bool:
    """Whether a clause of when tells of the past ("when I worked in a cafe", "when I was a kid": round 9), by the
    first word after its subject that English has as a simple past, not after "has" ("once it has cooled" waits)."""
    for k, t in enumerate(part[:6]):
        words = t.text.lower().split()
        if words and past_tense(words[-1]):
            return not (k and part[k - 1].text.lower().split()[-1:] and part[k - 1].text.lower().split()[-1] in PERFECT)
    return False


JUDGED = frozenset({"that", "it", "this"})


def _judges_the_request(body: list[Token]) -> bool:
    """Whether a part says how the request would be: "that would be ...", "that'd be ...", "it will be ..."."""
    words = [t.text.lower() for t in body[:4]]
    if not words or words[0].split("'")[0] not in JUDGED:
        return False
    if words[0] in ("that'd", "it'd", "that'll", "it'll", "this'd", "this'll"):
        return len(words) > 1 and words[1] == "be"
    return len(words) > 2 and words[1] in ("would", "will", "'d", "'ll", "might", "could") and words[2] == "be"


def _plain_form(word: str) -> bool:
    """Whether an unknown word may be a verb in its plain form, as a request gives it ("swing", "wave"), not one that
    tells ("waved", "broken", "keeps", "leaving")."""
    return not (word.endswith(("ed", "en", "s")) or (word.endswith("ing") and len(word) > 5))


def _tells_of_someone(body: list[Token]) -> bool:
    """Whether a part opens with a subject other than the robot ("my brother", "I've", "the little one will"): it
    tells what someone does or did. A part addressed to the robot ("you're doing it ...") or without a subject does
    not."""
    if body[0].text.lower() in YOU:
        return False
    return body[0].has("SUBJ", "POSSP") or _told_from(body, False) < len(body)


MODALS = frozenset({"can", "could", "would", "will", "should", "might", "must", "'ll", "'d", "do", "did", "does"})
REPORTING = frozenset({"said", "says", "told", "tells", "reckons", "thinks", "thought", "reckoned", "swears"})
OF_THE_POUR = frozenset({"it", "them", "that", "this"})  # after an amount: what is being poured
# The words that pass on what someone wants done: what follows may be the request itself, relayed.
RELAYING = REPORTING | frozenset({"wants", "wanted", "asked", "asks", "insists", "insisted"})


def _when(body: list[Token], k: int) -> bool:
    """ "the kids arrive in ten minutes": a time after "in" in what someone else (not "I", "we" or "you") does says
    when it happens to them; it is no hold time and no limit of the task."""
    t = body[k]
    if not t.has("QTY") or k < 2 or body[k - 1].text.lower() != "in":
        return False
    num_kind = t.value("QTY")
    someone = body[0].has("SUBJ") and body[0].text.lower().split()[0] not in FIRST_PERSONS
    return someone and isinstance(num_kind, tuple) and num_kind[1] == "time"


FIRST_PERSONS = frozenset({"i", "i'm", "i've", "i'd", "i'll", "im", "ive", "we", "we're", "we've", "we'd", "we'll"})
FIRST_PERSONS |= {"you", "you're", "it's", "there's", "there", "this", "since", "because", "now", "given", "seeing"}


def _perfect(body: list[Token]) -> int | None:
    """Where "been" stands after "has" / "have" / "'s" / "'ve" / "had" and a phrase or pronoun of the part's own ("the
    fruit's been sitting out since Monday"): what has been is told. Not after a modal ("should have been poured"),
    which may ask."""
    for k, t in enumerate(body):
        if t.text.lower() != "been" or k < 2:
            continue
        aux = body[k - 1]
        if aux.text.lower() not in ("has", "have", "'s", "'ve", "had", "'d") or _modal(body[k - 2]):
            return None
        if body[k - 2].has("WRAP", "VERB", "NEG") or not body[k - 2].has(*NP_WORDS, "SUBJ", "ME"):
            return None
        return k
    return None


def _modal(t: Token, rest: list[Token] | None = None) -> bool:
    """A bare modal ("can", "will") after a subject: part of a statement, not a request frame; "'ll go", "would only
    go" with no where after it ("the teapot'd only go cold") is a modal too."""
    if t.has("WRAP") and t.text.lower() in MODALS:
        return True
    if rest is None or t.cats[:1] != ["VERB"] or t.value("VERB") != "go":
        return False
    return t.form.split()[0] in ("will", "would", "could", "might") and not any(x.has("GOAL") for x in rest)


def _told_from(body: list[Token], subordinate: bool) -> int:
    """Where a statement's predicate may start (0: the part is no statement): after an opening subject or pronoun,
    after the first "is", or after a phrase followed by a bare modal ("the little one will only drink ...",
    "I can barely think"); a subordinate clause tells from its start."""
    if subordinate:
        return 1
    if body[0].has("SUBJ", "PRON") and not body[0].has("YOU"):
        return 1
    if body[0].text.lower() == "which" and len(body) > 1 and body[1].has("SUBJ", "COP", "STORY", "NEG"):
        return 1  # "..., which is gross", "..., which I never do": it tells about what came before
    for k, t in enumerate(body):
        if t.has("COP"):
            return k
        if k > 0 and t.has("SUBJ") and all(x.has("WH", "ADV", "POLITE") for x in body[:k]):
            return k + 1  # "(you know) how I always spill things"
        if k > 0 and t.has("STORY") and not t.has("VERB") and body[k - 1].has(*NP_WORDS, "SUBJ", "ME"):
            return k  # "the last barista here used to drink ...", "my flatmate keeps leaving ..."
        if k > 0 and _modal(t, body[k + 1 :]) and body[k - 1].has(*NP_WORDS, "SUBJ") and not body[k - 1].has("YOU"):
            return k
        if not t.has(*NP_WORDS, *NP_START, "SUBJ", "ADV", "POLITE", "WH", "ME"):
            break
    return len(body)


def _purpose(part: list[Token]) -> int | None:
    """Where a closing "for my cereal" / "for breakfast" / "for the kids" starts: a purpose or a beneficiary after
    the request that names nothing in the scene (no object word, id, colour, size or place; no number, so never "for
    5 seconds") cannot change the action, the objects or a limit."""
    for f, t in enumerate(part):
        if not (t.has("FOR") and t.senses[0][0] == "FOR") or f == 0:
            continue
        before, rest = part[:f], part[f + 1 :]
        if not rest or not any(x.has(*ROLES, "NOUN", "IDENT", "MATERIAL") for x in before):
            return None
        if all((x.has(*PURPOSE_WORDS) or _unseen_noun(x)) and not x.has(*ASKS, *NAMING) for x in rest) and any(
            x.has("UNK_WORD", "UNK_MOD", "MATERIAL", "ADV", "SUBJ") or _unseen_noun(x) for x in rest
        ):
            return f
        return None
    return None


def remark_subjects(tokens: list[Token], spans: list[tuple[int, int]]) -> list[list[Token]]:
    """The noun phrase each remark is about ("the white cup" of "the white cup is empty", "a blue cup with water"
    of "there's a blue cup with water"), as tokens, in the order written: a later pronoun with nothing else to
    refer to may refer to it ("the white cup is empty, pour the water into it")."""
    out: list[list[Token]] = []
    in_remark = within(spans)
    part: list[Token] = []
    for t in [*tokens, None]:
        if t is None or not in_remark(t.start) or t.has(*SEPS, "CSEP"):
            np = _subject(part)
            if np:
                out.append(np)
            part = []
        else:
            part.append(t)
    return out


def _subject(part: list[Token]) -> list[Token]:
    """The phrase a remark opens with, after its lead words and a subject such as "there's" or "since"."""
    k, subject = 0, False
    while (
        k < len(part)
        and part[k].senses
        and (
            part[k].senses[0][0] in (*LEAD, "SUBJ")
            or (part[k].senses[0][0] == "COP" and k == 0)  # "is the bowl empty?"
        )
    ):
        subject = subject or part[k].has("SUBJ")
        k += 1
    j = k
    while j < len(part) and j - k < 2 and (part[j].unknown or part[j].has("ADV")):
        j += 1  # "nearly forgot the jug", "totally forgot the milk"
    if j < len(part) and part[j].has("STORY") and not part[j].has("VERB", "NEG"):
        k = j
    while k < len(part) and part[k].has("STORY") and not part[k].has("VERB", "NEG"):
        subject, k = True, k + 1  # "forgot the lentils": a story said without its "I" is about its object
    if subject:  # "I can't reach the milk": a statement about oneself is about its object
        while k < len(part) and not part[k].has("DET", "POSSP", "NOUN", "MATERIAL", "IDENT", "COLOR"):
            if part[k].has("COP", "GOAL", "SRC", "NEG"):
                return []
            k += 1
    np: list[Token] = []
    rest = part[k:]
    for j, t in enumerate(rest):
        if j + 1 < len(rest) and _modal(rest[j + 1]) and not t.has("MATERIAL", "IDENT"):
            return []  # "the little one will only drink ...": the subject of a modal is a person, not an object
        unseen = t.unknown and j + 1 < len(rest) and rest[j + 1].has("NOUN", "MATERIAL")  # "this massive onion"
        if t.unknown and not unseen and not any(x.has("NOUN", "MATERIAL", "IDENT") for x in np):
            return []  # "the last barista ...": a person the scene does not know, not "the last" object
        located = (  # "the coffee in the blue mug has gone cold": contents, and the vessel that holds them
            t.text.lower() in ("in", "inside")
            and any(x.has("MATERIAL") for x in np)
            and not any(x.has("NOUN", "IDENT") for x in np)
            and j + 1 < len(rest)
            and rest[j + 1].has("DET", "POSSP", "COLOR", "SIZE", "NOUN", "IDENT")
        )
        if (t.unknown and not unseen) or (t.has("COP", "STORY", "VERB", "GOAL", "SRC", "SUBJ", "NEG") and not located):
            break
        if t.cats[:1] == ["HAVE"] or (np and t.cats[:1] in (["ADV"], ["POLITE"])):
            break  # "... this massive onion for no reason": the phrase ends where the story goes on
        np.append(t)
    return np


def _unseen_noun(t: Token) -> bool:
    """A noun the scene has no object for ("the cake", "my cereal"): the lexicon knows it as a word, the scene gave it
    no label, id stem, description or class."""
    return bool(t.senses) and all(c == "NOUN" and v == "word" for c, v in t.senses)


def _says_what_it_is(body: list[Token]) -> bool:
    """ "the white cup is empty", "it's sunny": a noun phrase, then is / are / looks (not after "that")."""
    for k, t in enumerate(body):
        if t.has("COP") and not t.has("RELPRON"):
            # "that was brilliant": a "that" that opens the part is a pronoun, no relative
            return k > 0 and all(x.has(*NP_WORDS) and not (x.has("RELPRON") and j) for j, x in enumerate(body[:k]))
        if (t.has("RELPRON") and k) or not t.has(*NP_WORDS):
            return False
    return False


# -- parts the grammar cannot follow (issue 23, round 6) -------------------------------------------------------------
# A part between commas or separators that the grammar could not follow is set aside when it cannot change the
# action, the objects or a limit. Its words may only be these (any sense of the token):
ASIDE_WORDS = frozenset(
    {
        "UNK_WORD",
        "UNK_MOD",
        "POLITE",
        "ADV",
        "WH",
        "RELPRON",
        "COP",
        "STORY",
        "SUBJ",
        "DET",
        "POSSP",
        "PRON",
        "ME",
        "UNIT",
        "CONJ",
        "PARTICLE",
        "HAVE",
        "FOR",
        "OF",
        "COMMA",
        "CSEP",
        "POSS",
        "ANSWER",
        "MANNER",
        "GOAL",
        "VERB",
        "NEG",
        "COPNEG",
        "NOUN",
    }
)
# ... and never any of these: what names an object, a quantity, a limit, an exception or a correction, or speaks to
# the robot ("could you", "you can").
NOT_ASIDE = (
    "IDENT",
    "NUMBER",
    "NUM",
    "QTY",
    "CONTROL",
    "CORRECT",
    "NONTASK",
    "CANCEL",
    "SWAP",
    "EXCEPT",
    "WRAP",
    "YOU",
    "COLOR",
    "SIZE",
    "FILL",
    "SIDE",
    "SIDE_NOUN",
    "ORD",
    "SUPERL",
    "OTHER",
    "MATERIAL",
    "QUANT",
    "QUANT_NP",
    "NUM_NP",
    "REL",
    "BETWEEN",
    "LOC",
    "FROM_SIDE",
    "WITH",
    "WITHOUT",
    "AMOUNT",
    "IN_IT",
    "SRC",
)
ASIDE_WHY = (
    "an aside the grammar could not follow: it names nothing in the scene, asks for no action of mine, says no "
    "amount, limit, time or condition and corrects nothing"
)


# Subjects that may stand for the request or what it names: a part about them may judge or deny it.
BACK_REFERENCE = frozenset({"it", "it's", "that", "that's", "this", "there", "there's", "which", "they", "they're"})


def inert_part(part: list[Token], conditions: frozenset[str], not_the_request: bool = False) -> bool:
    """Whether a part the grammar could not follow can be set aside: it names nothing in the scene (no id, colour,
    size, place, contents or object noun of the scene; a noun the scene has no object for is no name), says no
    number, amount, limit, exception, correction, time or condition, does not speak to the robot, and any verb or
    negation in it follows a subject of its own that is someone else ("before the dog finds it", "I'm not grinding
    today"), so it tells. An unknown word where a verb would be ("then zap it") could ask for an action, and "it's",
    "that's" may judge the request ("that's wrong"): such parts are kept, the second unless what they judge is
    known not to be the request (`not_the_request`: the request comes after, or the correction of what they judge).
    """
    body = [t for t in part if not t.has("COMMA", "CSEP")]
    while body and body[0].senses and body[0].senses[0][0] in ("POLITE", "ADV", "CONJ", "ANSWER"):
        body.pop(0)  # lead words: "so", "honestly", "and"
    if not body:
        return False
    words = " ".join(t.text.lower() for t in part).split()
    if any(w in conditions for w in words) or any(c in " ".join(words) for c in conditions if " " in c):
        return False  # "once it cools", "when I say so": acting now is not what was asked
    manner = len(body) > 1 and all(t.has("MANNER") for t in body[1:])  # "there's no need to hurry": how, within limits
    if body[0].text.lower().split()[0] in BACK_REFERENCE and not not_the_request and not manner:
        return False  # "it's not what I want", "that's wrong": it may be about the request itself
    subject: str | None = None
    for k, t in enumerate(body):
        if not t.senses or t.has(*NOT_ASIDE) or any(c not in ASIDE_WORDS for c in t.cats):
            return False
        if t.has("NOUN") and not _unseen_noun(t):
            return False  # an object of the scene
        if t.has("GOAL") and k + 1 < len(body) and body[k + 1].has("PRON"):
            return False  # "into it": a place
        if k == 0 and (t.unknown or t.has("VERB")) and len(body) > 1 and not body[1].has("COP", "POSS", "STORY"):
            return False  # "zap it", "mind the mess": where an imperative verb would be ("Dave's gone" tells)
        if t.has("VERB") and (subject is None or subject in FIRST_PERSONS):
            return False  # "I want it", "we pour": a verb of mine with no one else doing it may ask
        if t.has("NEG", "COPNEG") and (subject is None or (subject in BACK_REFERENCE and not not_the_request)):
            return False  # a "not" with no subject of its own may ask not to; "which it isn't" denies what was said
        if subject is None and (
            t.has("SUBJ") or (t.has("PRON") and not t.has("YOU")) or (k > 0 and body[k - 1].has("DET", "POSSP"))
        ):
            subject = t.text.lower().split()[0]  # "I", "it", "the dog": what follows tells what they do
    return True


# -- a phrase broken off and said again (issue 23, round 6) ---------------------------------------------------------
HESITATION = frozenset({"uh", "uhh", "um", "umm", "er", "erm", "errm", "hmm", "eh", "ah", "..."})
RESTART_WHY = "a phrase broken off and said again: only the words said again are read"
DANGLING = ("DET", "POSSP", "GOAL", "SRC")  # what a phrase broken off ends with ("into the - ")


def restarts(tokens: list[Token]) -> list[tuple[int, int]]:
    """The token ranges [a, b) of phrases broken off and said again: "into the - uh - the black mug" is "into the
    black mug" ("the - uh -" set aside), and "banana into the - no, lemon into the bowl" corrects "banana" (the
    broken "into the" set aside; the correction after the marker is read as any correction). Only a determiner or
    a preposition that nothing follows is set aside, never a word that names something; one pass, bounded looks."""
    out: list[tuple[int, int]] = []
    n = len(tokens)
    for k in range(1, n):
        t = tokens[k]
        if not (t.has("DASH") or t.text.lower() in HESITATION) or not _first(tokens[k - 1], DANGLING):
            continue
        if out and out[-1][1] > k:
            continue
        r = k - 1
        while r > max(0, k - 3) and _first(tokens[r - 1], DANGLING):
            r -= 1
        h = k
        while h < min(n, k + 5) and (tokens[h].has("DASH", "COMMA") or tokens[h].text.lower() in HESITATION):
            h += 1
        if h < n and tokens[h].has("CORRECT"):
            out.append((r, k))  # "- no, lemon into ...": the correction says it again
            continue
        if h >= n or not tokens[h].has(*NP_START, "GOAL", "SRC", "COLOR", "SIZE", "NOUN", "MATERIAL", "IDENT"):
            continue
        if _first(tokens[h], ("GOAL", "SRC")):
            out.append((r, h))  # "into the - er - into the mug": the preposition is said again too
            continue
        a = next((j for j in range(r, k) if _first(tokens[j], ("DET", "POSSP"))), k)
        out.append((a, h))  # "into the - uh - the black mug": the preposition stays, its phrase is said again
    return out


def _first(t: Token, cats: tuple[str, ...]) -> bool:
    """Whether a token's first sense is one of these categories."""
    return bool(t.senses) and t.senses[0][0] in cats


# -- a story told before "so" / "but" and the request (issue 23, round 7) -------------------------------------------
STORY_WHY = (
    "a story told before the request ('..., so ...'): every part of it tells what someone did or what is so; it "
    "asks for no action of mine and says no amount, limit, time, condition or correction"
)
PIVOTS = frozenset({"so", "but", "anyway"})
# what a story before the request may not say: it would ask, count, limit, correct, or speak to the robot
STORY_BARS = (
    "CONTROL",
    "NUMBER",
    "QTY",
    "AMOUNT",
    "UNIT",
    "EXCEPT",
    "CORRECT",
    "CANCEL",
    "SWAP",
    "YOU",
    "MANNER",
    "IDENT",
)
TELLS = ("SUBJ", "STORY", "COP", "POSS", "HAVE", "COPNEG", "RELPRON")
# ... of those, what counts may stand in a part that tells (a time or an amount of its own: round 8); the rest never
STORY_COUNTS = ("NUMBER", "QTY", "AMOUNT", "UNIT")
STORY_BARS_ALWAYS = tuple(c for c in STORY_BARS if c not in STORY_COUNTS)


def _request_opens(tokens: list[Token], k: int) -> bool:
    """Whether a request opens at tokens[k]: a verb of mine or a polite frame, after at most two words of courtesy
    ("just pour ...", "could you tip ...", "please pop ...")."""
    j = k
    while j < len(tokens) and j - k < 2 and tokens[j].cats[:1] == ["POLITE"]:
        j += 1
    return j < len(tokens) and tokens[j].cats[:1] in (["VERB"], ["WRAP"])


# What relays or wishes an amount or a time ("the kids want 2 cups each", "she needs it in ten minutes")
ASKING = RELAYING | frozenset(
    {"want", "wanted", "need", "needs", "needed", "like", "likes", "prefer", "prefers", "expect", "expects", "ask"}
)


def _asking_parts(tokens: list[Token]) -> list[bool]:
    """Per part (between separators): whether it relays what someone asked ("my son said ..."), holds a verb of mine
    or a wish ("I need it in ten minutes"), or a word of control; a count in such a part may be a limit."""
    out = [False]
    for t in tokens:
        if t.has("COMMA", "CSEP", "PERIOD", "SEMI", "DASH", "EXCL"):
            out.append(False)
        elif t.text.lower() in ASKING or t.cats[:1] in (["VERB"], ["WRAP"]) or t.has("CONTROL", "YOU"):
            out[-1] = True
    return out


# words of condition that open a clause of when to act; the other CONDITION words ("later", "tonight", "an hour")
# only say when, and in a part that already tells of someone ("my brother's coming over later") they are the story's
CONDITION_OPENERS = frozenset(
    {
        "if",
        "when",
        "whenever",
        "once",
        "until",
        "till",
        "unless",
        "after",
        "afterwards",
        "wait",
        "waiting",
        "while",
        "whilst",
        "meanwhile",
        "yet",
        "ready",
    }
)


def _unknown_at(tokens: list[Token], k: int) -> bool:
    """Whether tokens[k] is a word the lexicon does not know, and the last of its phrase."""
    return k < len(tokens) and tokens[k].unknown and (k + 1 >= len(tokens) or not tokens[k + 1].unknown)


def story_before(tokens: list[Token], conditions: frozenset[str], persons: frozenset[str]) -> int | None:
    """Where the request starts after a story ("my brother's coming over later and he's fussy about his tea, so for
    now just pour ..."): the token after the last "so", "but" or "anyway" that opens a part, when everything before
    it is told. Told: each part of it has a subject of its own or a copula before any verb, "not" or place of mine
    ("she spilt beans all over the floor", "the coffee in the white mug was for Dave", not "the milk into the cup");
    no word of it limits, corrects, speaks to the robot or says a condition; a time or an amount only in a part that
    tells and asks for nothing ("I've got a meeting in ten minutes"); and it holds at least one statement. The pivot
    is the last one the story reaches ("..., anyway pour my coffee into the cup so I can take it": "anyway", not the
    "so" of the purpose after the request). None: no such story. Linear: one pass."""
    asks = _asking_parts(tokens)
    best = None
    told_any = False
    predicated = False  # ... and says something of it (a verb that tells, a copula)
    told = False  # the part so far has a subject of its own or a copula
    names = False  # the part so far names something ("the pint glass")
    topic = False  # the part before this one named something and told nothing: what a request may take up
    part = 0
    for k, t in enumerate(tokens):
        word = t.text.lower()
        if k and word in PIVOTS and (tokens[k - 1].has(*SEPS) or t.has("CSEP")) and k + 1 < len(tokens) and told_any:
            best = k  # everything before it is told
        elif k + 1 < len(tokens) and word == "anyway" and tokens[k + 1].has(*SEPS) and told and told_any:
            best = k  # "..., it's always late anyway, pour the tea ...": said at the end of the story's last part
        elif k and tokens[k - 1].has(*SEPS) and predicated and not topic and _request_opens(tokens, k):
            # "the kids left half the bottle, pour what's left into ...": the request says itself; not after a phrase
            # alone, which the request takes up ("I'm rambling, oh yeah, the pint glass, pour that ...": round 9)
            best = k - 1
        if t.has("COMMA", "CSEP", "PERIOD", "SEMI", "DASH", "EXCL"):
            if not (k and tokens[k - 1].has(*SEPS)):  # a run of separators ends one part
                topic = names and not told
            told = names = False
            part += 1
            continue
        names = names or t.has("NOUN", "MATERIAL", "IDENT")
        nxt = tokens[k + 1] if k + 1 < len(tokens) else None
        place = t.has("GOAL", "SRC") and nxt is not None and nxt.cats[:1] and nxt.cats[0] in NP_START
        # "the paint on the fence is still wet": a place no object of the scene heads is where the story is (round 9)
        place = place and not (nxt is not None and nxt.has("DET", "POSSP") and _unknown_at(tokens, k + 2))
        words = word.split()
        # "I've got a meeting in ten minutes", "the kids left half the bottle": a time or an amount in what someone
        # tells is the story's, unless the part relays a request, asks for something or it counts what is poured
        counted = t.has(*STORY_COUNTS) and told and not asks[part] and not t.has(*STORY_BARS_ALWAYS)
        if counted and t.has("AMOUNT") and nxt is not None and nxt.text.lower() in ("of", *OF_THE_POUR):
            counted = False  # "half of it", "a drop of them"
        if (t.has(*STORY_BARS) and not counted) or t.has("QMARK", "COLON"):
            break
        if any(w in conditions and (w in CONDITION_OPENERS or not told) for w in words):
            break  # "when my mum gets here", "..., later, so": it may put the act off (not "he's coming later")
        someone = t.has("POSSP") and nxt is not None and (nxt.unknown or nxt.text.lower() in persons)  # "my gran"
        if t.has(*TELLS) or someone or (words and words[-1] in persons and not t.has("ME")):
            told = told_any = True
            predicated = predicated or t.has("STORY", "COP", "HAVE", "POSS", "COPNEG")  # not a topic ("that jar, ...")
            continue
        if (t.cats[:1] in (["VERB"], ["NONTASK"], ["WRAP"]) or t.has("NEG") or place) and not told:
            break  # "pour the milk", "don't", "the milk into the cup": it could be a request of its own
        command = t.unknown and nxt is not None and nxt.has(*NP_START) and may_be_a_command(t.text)
        if command and not told:
            break  # "swing the milk jug round ...": a word where a verb would be, which English has as one (round 9)
        predicated = predicated or (told and (t.unknown or t.cats[:1] in (["VERB"], ["NONTASK"])))  # "my uncle swears"
    if best is None:
        return None
    start = best + 1
    while start < len(tokens) and (tokens[start].has(*SEPS) or tokens[start].cats[:1] == ["POLITE"]):
        start += 1
    return start if start < len(tokens) else None


# -- what comes after a whole request (issue 23, round 8) -----------------------------------------------------------
AFTER_WHY = (
    "said after the whole request, about the robot's time after it or the speaker's: it names nothing in the scene, "
    "asks for no action of mine and says no amount, limit, time or condition"
)
# A clause after the request may only hold these (every sense of the token) ...
AFTER_WORDS = frozenset(
    {
        "UNK_WORD",
        "UNK_MOD",
        "POLITE",
        "ADV",
        "STORY",
        "SUBJ",
        "DET",
        "POSSP",
        "PRON",
        "ME",
        "CONJ",
        "SEQ",
        "PARTICLE",
        "HAVE",
        "FOR",
        "OF",
        "COMMA",
        "CSEP",
        "PERIOD",
        "EXCL",
        "DASH",
        "ANSWER",
        "NONTASK",
        "WRAP",
        "YOU",
        "VERB",
        "NOUN",
        "NUM_NP",
        "NUM",
        "COP",
    }
)
# ... and the robot's verbs only as the light verb of a rest ("take a break", "have a breather")
LIGHT_VERBS = frozenset({"have", "take"})
# ... whose thing is a rest or a good time: "take a break", "have a nice evening" ("take a picture", "have a look"
# could be something to do, and are no clause after the request)
REST_NOUNS = frozenset(
    {
        "break",
        "rest",
        "breather",
        "breath",
        "nap",
        "sit",
        "seat",
        "load",
        "day",
        "evening",
        "weekend",
        "night",
        "morning",
        "afternoon",
        "one",
        "holiday",
        "off",
        "cuppa",
        "time",
    }
)
# Words that ask for the task again or for more of it, whatever stands around them
AGAIN = frozenset({"again", "too", "also", "more", "same", "another", "next", "twice", "back", "then"})
PERMITTED = frozenset({"you can", "you could", "you may", "you've", "youve", "you're", "youre", "you've got"})
PERMITTING = frozenset({"can", "could", "may", "deserve", "earned", "have"})
AFTER_OPENS = ("COMMA", "CSEP", "CONJ", "SEQ", "PERIOD", "EXCL", "DASH", "POLITE", "ADV", "ANSWER")


def after_request(rest: list[Token], conditions: frozenset[str]) -> bool:
    """Whether what follows a whole request may be set aside: "..., then you can have a breather", "... and have a
    good one", "..., you've earned a break", "... and I'll give it a sniff". Each clause (between separators, "and",
    "then") is what someone other than the robot will do (an opening "I", "we"; "it" and "that" then being theirs),
    what the robot may do once the task is done ("you can ...", "you've ...": only words the scene does not know),
    or a rest after it ("take a break", "have a good one": a light verb and a thing the scene does not have). None
    names anything in the scene, says a number, amount, place, condition, exception, correction or "not", or asks
    for the task again ("again", "another", "the rest"); an imperative verb that could be an action ("..., then
    wave") is no clause after the request. Each clause is also checked by `_could_change_the_task`."""
    words = " ".join(t.text.lower() for t in rest).split()
    if any(w in conditions for w in words) or any(c in " ".join(words) for c in conditions if " " in c):
        return False
    clauses: list[list[Token]] = [[]]
    for t in rest:
        if t.has("COMMA", "CSEP", "CONJ", "SEQ", "PERIOD", "EXCL", "DASH"):
            clauses.append([])
        else:
            clauses[-1].append(t)
    return all(_after_clause(c) for c in clauses) and any(clauses)


def _a_rest(words: list[Token]) -> bool:
    """Whether the words after a light verb are a rest or a good time: a determiner, words that describe, and a noun
    of REST_NOUNS ending the clause or followed by "off" ("a well earned breather", "the afternoon off")."""
    if not words or not words[0].has("DET"):
        return False
    last = [t.text.lower() for t in words]
    if last[-1] == "off" and len(last) > 2:
        last = last[:-1]
    return last[-1] in REST_NOUNS and all(
        not t.has("NOUN") or _unseen_noun(t) or t.text.lower() == "one" for t in words
    )


def _after_clause(part: list[Token]) -> bool:
    """One clause of `after_request`."""
    k = 0
    while k < len(part) and part[k].senses and part[k].senses[0][0] in AFTER_OPENS:
        k += 1
    body = part[k:]
    if not body:
        return True
    if _could_change_the_task(part, "", True) is not None:
        return False
    first = body[0].text.lower()
    someone = body[0].has("SUBJ") and not body[0].has("YOU") and first.split("'")[0] not in ("it", "that", "this")
    # what the robot may do, or has done ("you can ...", "you've earned ..."), not what it should ("you should ...")
    second = body[1].text.lower() if len(body) > 1 else ""
    to_you = first in PERMITTED or (first in ("you", "ya") and second in PERMITTING)
    light = body[0].has("VERB", "HAVE") and first in LIGHT_VERBS
    if not (someone or to_you or light):
        return False  # "..., then wave", "and spin round": where an imperative of an action would be
    if light and not _a_rest(body[1:]):
        return False  # "take it", "have some", "take a picture": a thing of its own, not a rest
    for j, t in enumerate(body):
        if t.text.lower() in AGAIN or not t.senses or any(c not in AFTER_WORDS for c in t.cats):
            return False
        if t.has("NOUN") and not _unseen_noun(t) and not (t.text.lower() == "one" and body[j - 1].has("POLITE")):
            return False  # an object of the scene ("a good one" is a wish)
        if t.has("NUM", "NUM_NP") and not (t.text.lower() == "one" and body[j - 1].has("POLITE")):
            return False
        rest = t.text.lower() in LIGHT_VERBS and _a_rest(body[j + 1 :])
        if t.has("VERB") and j > 0 and not someone and not rest:
            return False  # "you can pour ...": an action of mine, asked ("you can take a break" is a rest)
        if t.has("NONTASK") and not (j > 0 and body[j - 1].text.lower() in ("a", "an")):
            return False  # "you can smash it": an action the robot does not do; "a break" is a thing
        if t.has("PRON"):
            return False  # "you can have it", "I'll hold it": "it" may be a thing of the task
        if t.has("COP") and not someone and not to_you:
            return False
    return True
