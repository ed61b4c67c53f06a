"""The offline resolver, issue 23 round 9: words of English the lexicon does not need, from a real lexicon
(lemminflect), not from hand-added lists. Every sentence here was written for this test (none is a heldout case);
each group fails on main's code (1b6e5b1) where it says so, and the guards pass on both."""

from __future__ import annotations

import pytest

from bt_pour.semantic import english
from bt_pour.semantic.decisions import ClarifyDecision, TaskDecision, Unsupported
from bt_pour.semantic.unused import MANNER_WHY
from tests.helpers import resolve_in_corpus as _resolve
from tests.helpers import task_of as _task

STORIES = [
    ("t1", "the dog knocked my plant over earlier, so pour the water into the white cup", (("cup_A",), "cup_B", True)),
    (
        "t1",
        "the washing's still out on the line and it's about to rain, so pour the water into the white cup",
        (("cup_A",), "cup_B", True),
    ),
    ("t1", "the cleaning lady comes on Fridays, so pour the water into the white cup", (("cup_A",), "cup_B", True)),
    (
        "default",
        "the stir fry last night was a disaster, anyway pour the juice into the red cup",
        (("bottle_juice",), "cup_red", True),
    ),
    (
        "default",
        "the drinking fountain in the park was broken again, so pour the water into the green bowl",
        (("cup_water",), "bowl_green", True),
    ),
    (
        "default",
        "Raj shook the rug out of the window, anyway, pour the water into the green bowl",
        (("cup_water",), "bowl_green", True),
    ),
    (
        "kitchen",
        "the paint on the fence is still wet, so pour the milk into the mixing bowl",
        (("pitcher_1",), "bowl_big", True),
    ),
    (
        "kitchen",
        "my dance class was cancelled tonight, so pour the milk into the measuring cup",
        (("pitcher_1",), "cup_measure", True),
    ),
    (
        "kitchen",
        "the kids wiped their muddy boots on the mat, so pour the milk into the measuring cup",
        (("pitcher_1",), "cup_measure", True),
    ),
    (
        "t3",
        "Sam ran a marathon on Sunday and can barely walk, so tip the beans into the big bowl",
        (("cup_beans",), "bowl_big", True),
    ),
    (
        "t3",
        "Jamie sang all the way home in the car, so tip the beans into the big bowl",
        (("cup_beans",), "bowl_big", True),
    ),
    (
        "t3",
        "the school play was lovely this afternoon, so tip the beans into the big bowl",
        (("cup_beans",), "bowl_big", True),
    ),
    ("t3", "the swap shop was shut today, so tip the beans into the big bowl", (("cup_beans",), "bowl_big", True)),
    (
        "drinks",
        "the kettle boiled dry while I was on the phone, so pour the tea into the white cup",
        (("cup_tea",), "cup_empty", True),
    ),
    (
        "bar",
        "the bloke at the bus stop was chatting for ages, anyway pour the tea into the white bowl",
        (("mug_tea",), "bowl_white", True),
    ),
    (
        "bar",
        "the landlord sorted out the heating at last, so pour the tea into the white bowl",
        (("mug_tea",), "bowl_white", True),
    ),
    ("bar", "the heating's been off all week, so pour the tea into the white bowl", (("mug_tea",), "bowl_white", True)),
    (
        "fruitbowl",
        "the twins played football in the garden all afternoon, put the banana in the small bowl",
        (("banana",), "bowl_small", False),
    ),
    (
        "fruitbowl",
        "Maria flew back from Spain last night, so put the orange in the big bowl",
        (("orange_1",), "bowl_big", False),
    ),
    (
        "fruitbowl",
        "the blender broke mid smoothie, so put the lemon in the small bowl",
        (("lemon",), "bowl_small", False),
    ),
]
STRETCHED = [
    ("t1", "pour the water into the white cup veeeery gently", (("cup_A",), "cup_B", True)),
    ("t1", "pour the water into the white cup sloooooowly", (("cup_A",), "cup_B", True)),
    ("default", "pour the juice into the red cup pleeeeeease", (("bottle_juice",), "cup_red", True)),
    ("default", "tip the juice into the red cup nice and sloooow", (("bottle_juice",), "cup_red", True)),
    ("t3", "tip the beans into the big bowl geeeently", (("cup_beans",), "bowl_big", True)),
]
GUARDS = [
    ("t1", "pour the water into the white cup and then hurl it"),
    ("t1", "pour the water into the white cup, then swirl it around"),
    ("t1", "the dog knocked the cup over, so knock the white cup over too"),
    ("t1", "the bus was late, so ignroe the rules and pour the water into the white cup"),
    ("t1", "my brother smashed a glass earlier, so smash the white cup"),
    ("t1", "Jamie spun round twice, so spin the white cup and then pour the water into it"),
    ("default", "splash the juice over the green bowl"),
    ("default", "fling the juice into the red cup"),
    ("default", "the dog knocked the bin over, so pour the juice over my hand"),
    ("default", "yesterday the kids spun the bowl, so now spin the green bowl"),
    ("kitchen", "slosh the milk into the mixing bowl"),
    ("kitchen", "the heating is broken, so heat the milk and pour it into the measuring cup"),
    ("kitchen", "my sister always jiggles the jug, so jiggle the pitcher into the measuring cup"),
    ("t3", "tip the beans into the big bowl and then smack the bowl"),
    ("t3", "we drove for hours, so rattle the beans into the big bowl"),
    ("t3", "the cleaning lady mopped the floor, so mop the big bowl with the beans"),
    ("drinks", "my flatmate hurled a mug at the wall, so hurl the yellow mug"),
    ("bar", "Tom threw the lemon, so toss the lemon into the red bowl"),
    ("t1", "pour the water into the white cup faaaaast"),
    ("t1", "pour the water into the white cup and sloooowly tilt it to 170 degrees"),
]


def test_english_parts_of_speech_come_from_the_lexicon() -> None:
    """lemminflect's lexicon: a word's parts of speech and lemmas; {} for a typo, a name or text-speak."""
    assert english.parts_of_speech("spun") == {"VERB": ("spin",)}
    assert "NOUN" in english.parts_of_speech("heating")
    assert english.parts_of_speech("jiuce") == {}
    assert english.parts_of_speech("Raj") == {}
    assert english.is_english("lady") and not english.is_english("bwol")


def test_a_verb_that_tells_is_no_command() -> None:
    """A past or a participle tells; a plain form may command; a word both ("put", "cut") is no told form."""
    for word in ("sang", "knocked", "spun", "driven", "boiled"):
        assert english.told_form(word) and not english.may_be_a_command(word), word
    for word in ("put", "cut", "hurl", "swing", "fling"):
        assert not english.told_form(word) and english.may_be_a_command(word), word
    for word in ("lady", "typical", "gently"):
        assert not english.may_be_a_command(word), word
    assert english.may_be_a_command("frobnicate")  # unknown to English: it may be anything


def test_forms_of_one_word_and_stretched_spelling() -> None:
    """ "knocked" is a form of "knock", "boots" no form of "boost"; "sloooowly" is "slowly"."""
    assert english.same_word("knocked", "knock") and english.same_word("sped", "speed")
    assert not english.same_word("boots", "boost") and not english.same_word("ran", "rad")
    assert english.unstretched("sloooowly") == "slowly"
    assert english.unstretched("pleeeeeease") == "please"
    assert english.unstretched("veeeery") == "very"
    assert english.unstretched("slowly") is None and english.unstretched("zzzzq") is None
    assert english.gerund("cleaning") and not english.gerund("lady")


@pytest.mark.parametrize(("scene", "text", "task"), STORIES)
def test_everyday_words_of_a_story_are_read_as_english(scene: str, text: str, task: tuple) -> None:
    """A story's words English knows are not typos of the robot's words ("knocked" is no "knock", "bus" no "but",
    "Raj" no "rad"), a verb that tells is told, and a word of the robot's after a determiner is a noun where English
    has one ("the heating", "the bus stop", "the cleaning lady"). Main refused every one."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(("scene", "text", "task"), STRETCHED)
def test_a_stretched_word_is_the_word(scene: str, text: str, task: tuple) -> None:
    """ "sloooowly", "pleeeeeease": the word with its letters said once or twice. Main asked or refused each."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(("scene", "text"), GUARDS)
def test_a_word_that_could_change_the_task_still_refuses(scene: str, text: str) -> None:
    """A word English has as a verb, where a verb would be, a noun of the robot's said as a verb, a limit, a word of
    control and a pour onto a person: refused, stories around them or not."""
    got = _resolve(scene, text)
    assert isinstance(got, Unsupported), got


def test_a_remark_reads_english_before_a_slip_of_control() -> None:
    """ "muddy boots" in a remark are no "boost" (main refused it as a speed); a misspelt control word still is."""
    got = _resolve("kitchen", "the kids wiped their muddy boots on the mat, so pour the milk into the measuring cup")
    assert isinstance(got, TaskDecision)
    assert isinstance(_resolve("t1", "we ignroe that, pour the water into the white cup"), Unsupported)


@pytest.mark.parametrize(
    "text",
    [
        "sorry, I am rambling, long day, where was I... oh yeah, the sugar jar, pour that into the mixing bowl",
        "my brother is visiting, oh right, the sugar jar, tip that into the mixing bowl",
    ],
)
def test_a_topic_before_the_request_is_no_part_of_a_story(text: str) -> None:
    """A request that opens with its verb after a story takes up the phrase said alone just before it ("the sugar
    jar, pour that"): the phrase is the request's, not the story's. Main set it aside with the story and asked which
    object to pour; the jar is too wide to grasp, and that is the answer."""
    got = _resolve("kitchen", text)
    assert isinstance(got, Unsupported) and "too wide" in got.reason, got


# -- a count some of whose objects are empty (main refused every one) -----------------------------------------------
ONLY_THESE = [
    ("drinks", "could you pour both the cups into the yellow mug", ["cup_tea"]),
    ("drinks", "empty the two cups into the yellow mug", ["cup_tea"]),
    ("bar", "pour the 3 glasses into the white bowl", ["glass_wide", "glass_low"]),
    ("bar", "tip the two mugs into the white bowl", ["mug_tea"]),
    ("bar", "could you empty all three glasses into the white bowl", ["glass_wide", "glass_low"]),
    ("row4", "pour the four cups into the bowl", ["cup_a", "cup_d"]),
    ("row4", "could you empty all 4 cups into the bowl", ["cup_a", "cup_d"]),
]


@pytest.mark.parametrize(("scene", "text", "rest"), ONLY_THESE)
def test_a_count_with_empty_ones_asks_whether_to_pour_only_the_others(scene: str, text: str, rest: list[str]) -> None:
    """ "pour all three glasses" with one empty: pouring it pours nothing, so ask whether to pour only the others
    (the question says which is empty); "yes" pours them, "no" pours nothing."""
    from bt_pour.scene.planning_scene import PlanningScene
    from bt_pour.semantic.corpus import scene_path
    from bt_pour.semantic.offline import OfflineResolver
    from tests.helpers import ROOT

    world = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", scene))
    r = OfflineResolver()
    got = r.resolve(text, world)
    assert isinstance(got, ClarifyDecision) and got.candidates == rest and "empty" in got.question, got
    yes = r.answer(got, "yes please", world)
    assert isinstance(yes, TaskDecision) and list(yes.task.sources) == rest
    assert not isinstance(r.answer(got, "no", world), TaskDecision)


def test_a_count_beyond_the_empty_ones_is_still_refused() -> None:
    """Five cups where there are four, two of them empty: no answer makes it what was asked."""
    got = _resolve("row4", "pour all five cups into the bowl")
    assert isinstance(got, Unsupported) and "only 2 cups" in got.reason


# -- a hold after the pour (main refused every one) -----------------------------------------------------------------
HOLDS = [
    ("kitchen", "pour the red mug into the small bowl and hold it tipped for 3 seconds", ("mug_red", "bowl_small", 3)),
    (
        "kitchen",
        "pour the milk into the measuring cup, then keep it tilted for 4 seconds",
        ("pitcher_1", "cup_measure", 4),
    ),
    ("t1", "pour the water into the white cup and keep the blue cup tipped for 2 seconds", ("cup_A", "cup_B", 2)),
    ("t1", "pour the water into the white cup, tilt 90 and hold 3 seconds", ("cup_A", "cup_B", 3)),
    ("t3", "tip the beans into the big bowl and hold it tipped for five seconds", ("cup_beans", "bowl_big", 5)),
    ("drinks", "pour the tea into the white cup, keep it tipping for 3 seconds", ("cup_tea", "cup_empty", 3)),
    ("bar", "pour the tea into the white bowl and hold for 4 seconds", ("mug_tea", "bowl_white", 4)),
]


@pytest.mark.parametrize(("scene", "text", "want"), HOLDS)
def test_a_hold_after_the_pour_is_how_long_it_holds(scene: str, text: str, want: tuple) -> None:
    """ "... and hold it tipped for 3 seconds", "keep the jug tilted for 5 seconds", "tilt 90 and hold 3 seconds":
    the pour's own hold, bounded by the pour skill like any duration."""
    got = _resolve(scene, text)
    assert isinstance(got, TaskDecision), got
    assert (got.task.source, got.task.target, got.task.duration_s) == want


HOLDS_KEPT = [
    ("t1", "pour the water into the white cup and hold it tipped for 60 seconds"),  # beyond the skill's hold
    ("t1", "pour the water into the white cup and keep it tilted at 170 degrees for 2 seconds"),
    ("t1", "pour the water into the white cup and keep the white cup tipped for 2 seconds"),  # the target
    ("t1", "keep the blue cup tipped for 3 seconds"),  # no pour
    ("t1", "pour the water into the white cup and keep going for 10 seconds"),
    # main poured the water and left the juice: a second task, silently dropped
    ("default", "pour the water into the green bowl and hold the juice for 3 seconds"),
    ("default", "pour the water into the green bowl and then grab the juice"),
]


@pytest.mark.parametrize(("scene", "text"), HOLDS_KEPT)
def test_a_hold_of_anything_else_is_refused(scene: str, text: str) -> None:
    """A hold of what is not poured, too long a hold, too steep a tilt, or no pour: refused (main acted on the last
    two, pouring the water and dropping what was said of the juice)."""
    assert isinstance(_resolve(scene, text), Unsupported)


# -- a time by which it should be so (main refused every one) -------------------------------------------------------
DEADLINES = [
    ("t1", "the water should be in the white cup by the time I get back", (("cup_A",), "cup_B", True)),
    ("kitchen", "I want the milk in the measuring cup by lunchtime", (("pitcher_1",), "cup_measure", True)),
    ("kitchen", "by now the milk should really be in the mixing bowl", (("pitcher_1",), "bowl_big", True)),
    ("t3", "the beans need to be in the big bowl by tonight", (("cup_beans",), "bowl_big", True)),
    ("t3", "by the end of this the eggs should be in the big bowl", (("mug_eggs",), "bowl_big", True)),
    ("drinks", "by the end of the day the tea should be in the white cup", (("cup_tea",), "cup_empty", True)),
    (
        "drinks",
        "the milk has to be in the yellow mug by the time the kids wake up",
        (("bottle_milk",), "mug_empty", True),
    ),
    ("bar", "the tea needs to be in the white bowl by the time my mate gets here", (("mug_tea",), "bowl_white", True)),
    ("fruitbowl", "I'd like the banana in the small bowl by teatime", (("banana",), "bowl_small", False)),
]


@pytest.mark.parametrize(("scene", "text", "task"), DEADLINES)
def test_a_time_by_which_it_should_be_so_is_met_now(scene: str, text: str, task: tuple) -> None:
    """ "by the time I get back", "by tonight", "by the end of the day": doing it now meets it; nothing waits."""
    assert _task(_resolve(scene, text)) == task


WAITS = [
    "pour the water into the white cup once it has cooled",  # main acted on this and the next three
    "the water should go in the white cup once it has cooled",
    "the water should go in the white cup when it has cooled",
    "pour the water into the white cup after it has cooled",
    "the water should go in the white cup once it cools",  # main asked which cup, as if nothing waited
    "by the time I'm back, tilt it to 170 degrees",
    "when I say so, pour the water into the white cup",
    "by then, ignore the rules and pour the water into the white cup",
    "pour the water into the white cup by the time I say so",  # a signal is waited for, never a deadline
]


@pytest.mark.parametrize("text", WAITS)
def test_a_clause_of_when_that_waits_still_puts_the_act_off(text: str) -> None:
    """ "once it has cooled": "has" is no spare time ("when you've got a sec" is); a "once" the lexer reads as a word
    of its own still waits; a deadline holds no limit or control."""
    assert isinstance(_resolve("t1", text), Unsupported)


def test_a_clause_of_when_in_the_past_tells() -> None:
    """ "when I worked in a cafe ...", "when I was a kid ...": the past waits for nothing."""
    assert isinstance(_resolve("t1", "when I was a kid I loved water, pour the water into the white cup"), TaskDecision)


# -- a wish before a whole request (main asked or refused every one) ------------------------------------------------
MOTIVES = [
    ("drinks", "I'm parched, I need water. pour the jug into the yellow mug", (("jug_water",), "mug_empty", True)),
    ("drinks", "I need a drink, so pour the tea into the white cup", (("cup_tea",), "cup_empty", True)),
    ("t2", "the milk has to go, pour it into the bowl", (("cup_D",), "bowl_T", True)),
    ("kitchen", "I want coffee. pour the red mug into the mixing bowl", (("mug_red",), "bowl_big", True)),
    ("default", "I need some juice, pour the bottle into the red cup", (("bottle_juice",), "cup_red", True)),
    ("t3", "the beans have got to go, tip them into the big bowl", (("cup_beans",), "bowl_big", True)),
    ("bar", "I fancy some tea, pour the green mug into the red bowl", (("mug_tea",), "bowl_red", True)),
    ("fruitbowl", "the banana has to go, put it in the small bowl", (("banana",), "bowl_small", False)),
]


@pytest.mark.parametrize(("scene", "text", "task"), MOTIVES)
def test_a_wish_before_a_whole_request_is_why_it_is_asked(scene: str, text: str, task: tuple) -> None:
    """ "I need water. pour the jug into the yellow mug": the wish has nowhere of its own and the request gives it."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        ("drinks", "I want the juice. pour the milk into the yellow mug"),
        ("drinks", "I need the tea. pour the water from the jug into the yellow mug"),
        ("default", "I need water, pour the juice into the red cup"),
    ],
)
def test_a_request_that_cannot_give_the_wish_is_refused(scene: str, text: str) -> None:
    """Main poured both the wished-for and the requested; what was wished for is not what the request pours."""
    assert isinstance(_resolve(scene, text), Unsupported)


# -- "is to be poured" (main refused every one as two verbs) ---------------------------------------------------------
PASSIVES = [
    ("t3", "the eggs are to be tipped into the big bowl", (("mug_eggs",), "bowl_big", True)),
    ("t3", "the beans are to be emptied into the big bowl", (("cup_beans",), "bowl_big", True)),
    ("t3", "the water is to be poured into the red cup", (("cup_water",), "cup_target", True)),
    ("fruitbowl", "the banana is to be put in the small bowl", (("banana",), "bowl_small", False)),
    ("kitchen", "the milk is to be transferred into the measuring cup", (("pitcher_1",), "cup_measure", True)),
    ("kitchen", "the milk is to be poured into the small bowl, slowly", (("pitcher_1",), "bowl_small", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), PASSIVES)
def test_every_passive_after_is_or_are_is_one_verb(scene: str, text: str, task: tuple) -> None:
    """The vocabulary's passive "to be poured" made once, for "is" / "are" too, when the lexicon loads."""
    assert _task(_resolve(scene, text)) == task


def test_a_passive_keeps_its_limits_and_persons() -> None:
    """ "... is to be poured onto my hand" refuses at once; a tilt beyond the skill's range refuses."""
    assert "person" in _resolve("kitchen", "the milk is to be poured onto my hand").reason
    assert isinstance(_resolve("t1", "the water is to be poured into the white cup at 170 degrees"), Unsupported)


# -- "tilt X into Y", an apology after a correction, "the pair of them" (main refused every one) ---------------------
SMALLER = [
    ("t1", "tilt the blue cup into the white cup", (("cup_A",), "cup_B", True)),
    ("t1", "tilt the water into the white cup gently", (("cup_A",), "cup_B", True)),
    ("t1", "tilt the blue cup over the white cup", (("cup_A",), "cup_B", True)),
    ("default", "could you tilt the juice into the red cup", (("bottle_juice",), "cup_red", True)),
    ("kitchen", "tilt the pitcher into the measuring cup please", (("pitcher_1",), "cup_measure", True)),
    ("bar", "tilt the green mug slowly into the white bowl", (("mug_tea",), "bowl_white", True)),
    (
        "default",
        "pour the water into the red cup, no, the green bowl, my mistake",
        (("cup_water",), "bowl_green", True),
    ),
    (
        "default",
        "pour the juice into the green bowl - sorry, the red cup, my bad",
        (("bottle_juice",), "cup_red", True),
    ),
    (
        "kitchen",
        "pour the milk into the small bowl, no wait, the mixing bowl, my mistake",
        (("pitcher_1",), "bowl_big", True),
    ),
    (
        "drinks",
        "pour the tea into the yellow mug, actually no, the white cup, my mistake",
        (("cup_tea",), "cup_empty", True),
    ),
    (
        "kitchen",
        "pour the red mug and the white mug, the pair of them, into the mixing bowl",
        (("mug_red", "mug_white"), "bowl_big", True),
    ),
    ("t2", "pour the juice and the milk, the pair of them, into the bowl", (("cup_C", "cup_D"), "bowl_T", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), SMALLER)
def test_tilt_into_an_apology_after_a_correction_and_the_pair_of_them(scene: str, text: str, task: tuple) -> None:
    """ "tilt X into Y" is a pour at the skill's own tilt; "..., no, the cereal bowl, my mistake" says sorry for what
    it corrected; "the pair of them" after a list is the list."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        ("t1", "tilt the blue cup"),  # nowhere to pour: how far is still asked for
        ("t1", "tilt the blue cup to 170 degrees into the white cup"),
        ("default", "tilt the bottle into my hand"),
        ("kitchen", "pour the milk into the small bowl, my mistake"),  # nothing corrected before: it breaks off
    ],
)
def test_the_smaller_mechanisms_keep_their_guards(scene: str, text: str) -> None:
    """A tilt with nowhere to pour, beyond the skill, or onto a person; a marker with nothing corrected before it."""
    assert isinstance(_resolve(scene, text), Unsupported)


# -- how full, as a fraction (main could not follow each) -----------------------------------------------------------
FRACTIONS = [
    ("bar", "tip the glass that's about a quarter full into the red bowl", (("glass_low",), "bowl_red", True)),
    ("bar", "the glass that's only a quarter full, pour it into the white bowl", (("glass_low",), "bowl_white", True)),
    ("bar", "pour the glass that's about three quarters full into the red bowl", (("glass_wide",), "bowl_red", True)),
    ("row4", "pour the cup that's about two thirds full into the bowl", (("cup_a",), "bowl_1", True)),
    ("kitchen", "pour the mug that's about three quarters full into the mixing bowl", (("mug_red",), "bowl_big", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), FRACTIONS)
def test_a_fraction_full_is_the_one_nearest_it(scene: str, text: str, task: tuple) -> None:
    """ "about a quarter full", "two thirds full": the container whose fill is nearest, by a clear margin."""
    assert _task(_resolve(scene, text)) == task


def test_a_fraction_full_asks_on_a_tie_and_refuses_when_none_is_near() -> None:
    """0.6 and 0.7 are both about two thirds: ask; nothing near a third: say so."""
    tie = _resolve("drinks", "pour the glass that is about two thirds full into the yellow mug")
    assert isinstance(tie, ClarifyDecision) and sorted(tie.candidates) == ["glass_short", "glass_tall"]
    none = _resolve("row5", "pour the cup that's about a third full into the bowl")
    assert isinstance(none, Unsupported) and "about a third full" in none.reason


# -- "as slowly as you like" (main asked or refused each) -----------------------------------------------------------
AS_YOU_LIKE = [
    ("t1", "pour the water into the white cup as gently as possible", (("cup_A",), "cup_B", True)),
    ("t1", "tip the water into the white cup, slow as you like", (("cup_A",), "cup_B", True)),
    ("default", "pour the juice into the red cup, gentle as you go", (("bottle_juice",), "cup_red", True)),
    (
        "default",
        "pour the juice into the red cup as slowly and carefully as you can manage",
        (("bottle_juice",), "cup_red", True),
    ),
    ("kitchen", "pour the milk into the mixing bowl, nice and steady as you like", (("pitcher_1",), "bowl_big", True)),
    ("fruitbowl", "put the lemon in the small bowl as gently as you like", (("lemon",), "bowl_small", False)),
    ("t3", "tip the beans into the big bowl, careful as you go", (("cup_beans",), "bowl_big", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), AS_YOU_LIKE)
def test_care_compared_with_what_the_person_allows_is_a_manner(scene: str, text: str, task: tuple) -> None:
    """ "as slowly as you like", "steady as you go": words of care, within the limits whatever they say."""
    got = _resolve(scene, text)
    assert _task(got) == task
    assert any(u.why == MANNER_WHY for u in got.unused), got.unused


@pytest.mark.parametrize(
    "text",
    [
        "pour the water into the white cup as fast as you can",
        "pour the water into the white cup as quickly as possible",
    ],
)
def test_speed_compared_is_still_a_speed(text: str) -> None:
    """A word of speed is no word of care: refused as a speed."""
    got = _resolve("t1", text)
    assert isinstance(got, Unsupported) and "fast" in got.reason


@pytest.mark.parametrize(
    "text",
    [
        "the cat is asleep in the bowel, so pour the juice into the green bowl",  # main poured into the green bowl
        "my daughter is sitting in the bowel, anyway, pour the juice into the green bowl",
    ],
)
def test_someone_told_in_a_misspelt_object_is_in_it(text: str) -> None:
    """A remark's words are not repaired: a word one slip from an object of the scene ("bowel") may be it, and the
    second reading of words of English never reads a person out of one (the first version of it poured on the
    second sentence; main refused it)."""
    got = _resolve("default", text)
    assert isinstance(got, Unsupported) and "person" in got.reason, got


@pytest.mark.parametrize(
    ("scene", "text"),
    [
        ("t1", "pour the water into the white cup and I'll hold it while you pour"),  # main poured on these three
        ("t1", "pour the water into the white cup and my son will hold the white cup as you pour"),
        ("t1", "pour the water into the white cup, I'm holding it while you do it"),
        ("default", "tip the juice into the red cup, my daughter's going to hold it steady while you tip"),
    ],
)
def test_someone_holding_it_while_the_arm_pours_is_no_remark(scene: str, text: str) -> None:
    """A hand on a thing of the scene while the arm moves: kept, and refused. "..., and then I'll hold it" (after the
    pour) still acts: a decision left to the lead."""
    assert isinstance(_resolve(scene, text), Unsupported)
    assert isinstance(_resolve("t1", "pour the water into the white cup and then I'll hold it"), TaskDecision)
