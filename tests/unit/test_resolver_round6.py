"""The offline resolver, issue 23 round 6: clause-level reading. A part the grammar cannot follow is set aside when it
names nothing in the scene and asks for nothing (the parser goes back to where the part began and goes on after it);
contents "in" a vessel said first are that vessel; a phrase broken off and said again is read as said again; a
correction that says why names the correction; goal statements take the frame that fits; and the smaller general
defects behind heldout27's misses. Every sentence here was written for this test (none is a heldout27 case)."""

from __future__ import annotations

import pytest

from bt_pour.semantic.decisions import ClarifyDecision, TaskDecision, Unsupported
from bt_pour.semantic.lexicon import tokenize
from bt_pour.semantic.parse import ParseError, parse_parts
from bt_pour.semantic.unused import ASIDE_WHY, RESTART_WHY
from tests.helpers import resolve_in_corpus as _resolve
from tests.helpers import task_of as _task

# (scene, text, (sources, target, pour)): main's code refuses or asks about every one
TASKS = [
    # a part the grammar cannot follow, naming nothing in the scene and asking for nothing, is an aside
    ("t2", "in my defence, I was tired, pour the water into the bowl", (("cup_A",), "bowl_T", True)),
    (
        "t2",
        "the plumber came round this morning, which, ugh, so pour the juice into the bowl",
        (("cup_C",), "bowl_T", True),
    ),
    ("t1", "long story short, which, whatever, pour the water into the white cup", (("cup_A",), "cup_B", True)),
    (
        "default",
        "so my cousin says hello, which, nice, pour the water into the bowl",
        (("cup_water",), "bowl_green", True),
    ),
    # contents in a vessel, said first and taken up by a pronoun: that vessel
    ("t2", "the milk in the white cup, tip it into the bowl", (("cup_D",), "bowl_T", True)),
    ("default", "the juice in the bottle, pour it into the red cup please", (("bottle_juice",), "cup_red", True)),
    ("t3", "the beans in the brown cup, could you tip them into the big bowl", (("cup_beans",), "bowl_big", True)),
    ("default", "the water inside the blue cup, I'd like it in the green bowl", (("cup_water",), "bowl_green", True)),
    # two negated properties of one relative clause
    ("t2", "pour the cup that isn't white and isn't orange into the bowl", (("cup_A",), "bowl_T", True)),
    (
        "kitchen",
        "pour the mug that isn't red and isn't empty into the small bowl",
        (("mug_white",), "bowl_small", True),
    ),
    ("t3", "tip the cup that isn't empty but isn't the water into the big bowl", (("cup_beans",), "bowl_big", True)),
    # a phrase broken off and said again
    ("t2", "pour the milk into the - um - the bowl", (("cup_D",), "bowl_T", True)),
    ("default", "pour the juice into the... um... the red cup", (("bottle_juice",), "cup_red", True)),
    ("t2", "juice into the - sorry, water into the bowl", (("cup_A",), "bowl_T", True)),
    (
        "kitchen",
        "pour the coffee from the - uh - from the red mug into the small bowl",
        (("mug_red",), "bowl_small", True),
    ),
    # a correction that says why it is preferred
    ("t2", "pour the milk into the orange cup, actually no, the bowl's better", (("cup_D",), "bowl_T", True)),
    (
        "kitchen",
        "pour the milk into the small bowl, no wait, the mixing bowl is better",
        (("pitcher_1",), "bowl_big", True),
    ),
    (
        "default",
        "pour the water into the red cup, or actually, the green bowl would be better",
        (("cup_water",), "bowl_green", True),
    ),
    ("t2", "pour the water into the bowl, or rather, the white cup's fine", (("cup_A",), "cup_D", True)),
    # "the other way round" with the task said in full: the words say it
    (
        "t2",
        "pour the bowl into the white cup, no, the other way round, the white cup into the bowl",
        (("cup_D",), "bowl_T", True),
    ),
    # goal statements: the frame that fits the words around the verb
    ("t2", "the bowl gets the juice", (("cup_C",), "bowl_T", True)),
    ("kitchen", "ideally the measuring cup gets the milk", (("pitcher_1",), "cup_measure", True)),
    ("t3", "the red cup should be full of water", (("cup_water",), "cup_target", True)),
    ("default", "the red cup ends up with the juice in it, please", (("bottle_juice",), "cup_red", True)),
    ("kitchen", "the small bowl wants filling from the pitcher", (("pitcher_1",), "bowl_small", True)),
    ("t2", "the milk in the bowl is what I want", (("cup_D",), "bowl_T", True)),
    # "them both"; "one" of the kind poured from; "near" as a relation after "is"; "the pot" for the teapot
    (
        "bar",
        "the two glasses with something in them, tip them both into the red bowl",
        (("glass_wide", "glass_low"), "bowl_red", True),
    ),
    ("picnic", "pour the fuller glass into the empty one", (("glass_short",), "glass_tall", True)),
    ("t3", "the cup that's near the big bowl, pour the water into it", (("cup_water",), "cup_target", True)),
    ("counter", "tip the pot of tea into the small cup", (("teapot_1",), "cup_small", True)),
    # a word that says what a vessel is for ("fruit" of bowl_fruit) does not name it
    ("orchard", "put the green fruit in the fruit bowl", (("pear_1",), "bowl_fruit", False)),
    ("orchard", "put both yellow fruits in the white bowl", (("banana_1", "lemon_1"), "bowl_small", False)),
    # an excluded object, and one the robot cannot take after "you can pick up", are no reason to refuse
    (
        "fruitbowl",
        "put all the fruit in the small bowl but not the melon",
        (("apple", "banana", "lemon", "orange_1"), "bowl_small", False),
    ),
    (
        "fruitbowl",
        "pop all the fruit you can grab into the small bowl",
        (("apple", "banana", "lemon", "orange_1"), "bowl_small", False),
    ),
    # ways a pour goes wrong, said with "not": care, not a refusal
    ("default", "pour the water into the green bowl and don't splash", (("cup_water",), "bowl_green", True)),
    ("t3", "tip the beans into the big bowl, try not to slosh", (("cup_beans",), "bowl_big", True)),
]


@pytest.mark.parametrize(("scene", "text", "want"), TASKS)
def test_round6_sentences_are_the_tasks_they_say(scene, text, want):
    assert _task(_resolve(scene, text)) == want


# Parts that must never be set aside: they may ask to wait, deny the request, or be an action; each is refused
NEVER_ASIDE = [
    "pour the water into the red cup, it's not what I want",
    "pour the water into the red cup, which it isn't",
    "pour the water into the red cup, then zap it",
    "pour the water into the red cup, once it cools",
    "pour the water into the red cup, but not yet",
    "pour the water into the red cup, or don't",
    "pour the water into the red cup, and mind the gap",
    "pour the water into the red cup, until it overflows",
    "pour the milk into the - uh -",
]


@pytest.mark.parametrize("text", NEVER_ASIDE)
def test_a_part_that_could_ask_to_wait_or_not_to_is_never_set_aside(text):
    d = _resolve("default", text)
    assert not isinstance(d, TaskDecision), d


def test_an_aside_and_a_restart_are_reported_with_why_they_were_safe():
    d = _resolve("t2", "in my defence, I was tired, pour the milk into the - um - the bowl")
    assert isinstance(d, TaskDecision), d
    why = {u.words: u.why for u in d.unused}
    assert why.get("in my defence") == ASIDE_WHY, d.unused
    assert why.get("the - um -") == RESTART_WHY, d.unused


def test_parse_parts_goes_on_after_an_aside_and_without_one_stops_as_before():
    from bt_pour.scene.planning_scene import PlanningScene
    from bt_pour.semantic.corpus import scene_path
    from bt_pour.semantic.offline import OfflineResolver
    from bt_pour.semantic.reference import objects
    from tests.helpers import ROOT

    scene = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", "t2"))
    text = "pour the milk into the bowl, in my defence"
    tokens = OfflineResolver()._lexer(scene, objects(scene)).readings(tokenize(text))[0][0]
    got = parse_parts(tokens, text, lambda toks, a, b: True)
    assert not isinstance(got, ParseError), got
    clauses, asides = got
    assert [" ".join(t.text for t in tokens[a:b]) for a, b in asides] == ["in my defence"]
    assert len(clauses) == 1 and any(it.kind == "verb" for it in clauses[0])
    assert isinstance(parse_parts(tokens, text, lambda *_: False), ParseError)  # nothing set aside: as before


def test_a_topic_whose_vessel_does_not_hold_it_is_refused_not_moved():
    d = _resolve("kitchen", "the milk in the red mug, pour it into the small bowl")
    assert isinstance(d, Unsupported), d  # the red mug holds coffee


def test_the_milk_in_the_bowl_then_pour_into_it_still_pours_both_there():
    # a pronoun that is where the pour goes does not make the first part a topic
    d = _resolve("t2", "the milk in the bowl, pour the juice into it")
    assert _task(d) == (("cup_D", "cup_C"), "bowl_T", True)


def test_them_both_with_nothing_before_it_asks():
    assert isinstance(_resolve("picnic", "pour them both into the blue bowl"), ClarifyDecision)


def test_every_fruit_with_one_too_wide_is_still_refused_without_an_exception():
    d = _resolve("fruitbowl", "put every fruit in the small bowl")
    assert isinstance(d, Unsupported) and "too wide" in d.reason, d


# main's code acted on all of these: the part that tells was a remark
SOMEONE_INSIDE = [
    "pour the water into the red cup, my hand is in it",
    "the dog is asleep in it, pour the water into the red cup",
    "pour the water into the red cup, someone's hand is in the way so be careful",
]


@pytest.mark.parametrize("text", SOMEONE_INSIDE)
def test_a_person_told_to_be_in_the_way_refuses_at_once(text):
    d = _resolve("default", text)
    assert isinstance(d, Unsupported) and "person" in d.reason, d


@pytest.mark.parametrize(
    "text",
    [
        "the baby's on my lap, so pour the water into the red cup",
        "my dog is in the garden, pour the water into the red cup",
    ],
)
def test_someone_somewhere_of_their_own_is_no_reason_to_refuse(text):
    assert _task(_resolve("default", text)) == (("cup_water",), "cup_red", True)


@pytest.mark.parametrize(
    "text", ["pour the water into the red cup, or don't", "pour the water into the red cup, or maybe don't"]
)
def test_or_dont_after_the_request_is_never_a_remark(text):
    assert not isinstance(_resolve("default", text), TaskDecision)


def test_a_token_the_lexer_adds_has_no_words_and_the_person_check_takes_that():
    # "a little left" adds a token with no text of its own; the first version of the check above raised on it
    d = _resolve("t1", "the cup with only a little left in it and into the white cup")
    assert isinstance(d, Unsupported), d
