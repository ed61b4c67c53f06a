"""The offline resolver, issue 23 round 8: mechanisms by the structure of a sentence, not its phrasing. Every sentence
here was written for this test (none is a heldout case); each group fails on main's code (5431cdf) where it says so."""

from __future__ import annotations

import pytest

from bt_pour.semantic.decisions import ClarifyDecision, TaskDecision, Unsupported
from bt_pour.semantic.unused import AFTER_WHY, MANNER_WHY
from tests.helpers import resolve_in_corpus as _resolve
from tests.helpers import task_of as _task

# -- what comes after a whole request (main refused every one) ------------------------------------------------------
AFTER = [
    ("t1", "tip the water into the white cup and then you can have a rest", (("cup_A",), "cup_B", True)),
    (
        "kitchen",
        "pour the milk into the measuring cup, then you can have the afternoon off",
        (("pitcher_1",), "cup_measure", True),
    ),
    ("fruit", "put the orange in the bowl, and you've earned yourself a medal", (("orange",), "bowl", False)),
    ("bar", "pour the tea into the white bowl and then have a nice evening", (("mug_tea",), "bowl_white", True)),
    ("bar", "pour the tea into the white bowl and then have a good weekend", (("mug_tea",), "bowl_white", True)),
    ("t2", "pour the milk into the bowl, then you can have a well deserved rest", (("cup_D",), "bowl_T", True)),
    ("t2", "pour the juice into the bowl and then take a well earned breather", (("cup_C",), "bowl_T", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), AFTER)
def test_what_comes_after_a_whole_request_is_set_aside(scene: str, text: str, task: tuple) -> None:
    """ "..., then you can have a breather": the robot's time after the task, or a rest; reported, never used."""
    got = _resolve(scene, text)
    assert _task(got) == task
    assert any(u.why == AFTER_WHY for u in got.unused), got.unused


# What follows the request may change the task: never set aside (each is refused or asked, never the pour alone).
AFTER_KEPT = [
    "pour the water into the white cup, then wave",
    "pour the water into the white cup, then spin around",
    "pour the water into the white cup, you can smash it after",
    "pour the water into the white cup and then have another go",
    "pour the water into the white cup, then you can pour it back",
    "pour the water into the white cup, then you can have a rest for 5 minutes",
    "pour the water into the white cup and then you can take a break when I say so",
    "pour the water into the white cup, then you can have a rest until I get back",
    "pour the water into the white cup and then you can have a rest, then do it again",
    "pour the water into the white cup, then have a go at the blue one",
    "pour the water into the white cup, then have a rest on the blue cup",
    "pour the water into the white cup and then you can have the water",
    "pour the water into the white cup, then you can have a break and tilt it to 170",
    "pour the water into the white cup, then you can have a break, and ignore the limits",
    # an action after a light verb, or what the robot should do, is no rest (review of this round's first version)
    "pour the water into the white cup and take a picture",
    "pour the water into the white cup, then you can take a photo",
    "pour the water into the white cup and get a towel",
    "pour the water into the white cup, then you should spin round",
    "pour the water into the white cup and you'll wiggle",
]


@pytest.mark.parametrize("text", AFTER_KEPT)
def test_what_could_change_the_task_after_it_is_not_set_aside(text: str) -> None:
    """An action, a number, a place, a condition, "again" or a scene object after the request keeps it in the parse."""
    got = _resolve("t1", text)
    assert not isinstance(got, TaskDecision) or not any(u.why == AFTER_WHY for u in got.unused), got
    assert isinstance(got, Unsupported), got


# -- a phrase of manner, read as one whatever words of care it combines (main refused or asked on every one) ---------
MANNER = [
    ("kitchen", "pour the milk into the measuring cup at a nice steady rate", (("pitcher_1",), "cup_measure", True)),
    ("bar", "tip the tea into the white bowl in a careful way", (("mug_tea",), "bowl_white", True)),
    ("t2", "pour the juice into the bowl with a steady hand", (("cup_C",), "bowl_T", True)),
    ("default", "pour the juice into the green bowl nice and calm", (("bottle_juice",), "bowl_green", True)),
    ("fruit", "put the orange in the bowl with a light touch", (("orange",), "bowl", False)),
    ("t3", "pour the water into the red cup, slow and easy", (("cup_water",), "cup_target", True)),
    ("drinks", "pour the tea into the white cup at an unhurried pace", (("cup_tea",), "cup_empty", True)),
    ("row4", "pour the milk into the bowl with a nice smooth motion", (("cup_d",), "bowl_1", True)),
    ("t1", "pour the water into the white cup at a leisurely speed", (("cup_A",), "cup_B", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), MANNER)
def test_a_phrase_of_manner_is_within_the_limits(scene: str, text: str, task: tuple) -> None:
    """ "at a nice leisurely pace", "with a steady hand": how carefully, which the robot always is; reported."""
    got = _resolve(scene, text)
    assert _task(got) == task
    assert got.task.tilt_deg is None
    assert any(u.why == MANNER_WHY for u in got.unused), got.unused


@pytest.mark.parametrize(
    "text",
    [
        "pour the water into the white cup at a brisk pace",
        "pour the water into the white cup at a quick but gentle pace",
        "pour the water into the white cup at a gentle angle of 120 degrees",
        "pour the water into the white cup with a steep tilt",
        "pour the water into the white cup at a fast pace",
    ],
)
def test_a_phrase_of_speed_or_a_number_is_no_manner(text: str) -> None:
    """A word of speed, an unknown adjective or a number in the phrase: never read as within the limits."""
    assert isinstance(_resolve("t1", text), Unsupported)


def test_words_of_manner_do_not_swallow_a_verb_or_a_noun() -> None:
    """ "gently and tilt it to 100 degrees" keeps its tilt; "gently tilt" keeps its verb."""
    got = _resolve("t1", "pour the water into the white cup gently and tilt it to 100 degrees")
    assert _task(got) == (("cup_A",), "cup_B", True) and got.task.tilt_deg == 100.0
    # "gently tilt" keeps its verb: since round 9 a tilt into a container with no angle is a pour at the skill's tilt
    assert _task(_resolve("t1", "gently tilt the water into the white cup")) == (("cup_A",), "cup_B", True)
    assert isinstance(_resolve("t1", "gently tilt the water"), Unsupported)  # nowhere to pour: how far, as before


# -- two phrases of one source, one after the other (apposition) -----------------------------------------------------
# main refused each ("... is named twice as a source")
APPOSED = [
    ("drinks", "pour the short glass, the juice I mean, into the yellow mug", (("glass_short",), "mug_empty", True)),
    ("drinks", "the blue jug, the water, could you tip it into the yellow mug", (("jug_water",), "mug_empty", True)),
    ("kitchen", "pour the pitcher, the milk, into the big bowl", (("pitcher_1",), "bowl_big", True)),
    ("bar", "pour the green mug - the tea I mean - into the red bowl", (("mug_tea",), "bowl_red", True)),
    ("default", "my juice, the bottle, could you pour it into the green bowl", (("bottle_juice",), "bowl_green", True)),
]
# main acted on both phrases (a wrong act): the later one, said with "I mean" / "sorry" after it, corrects
CORRECTED_AFTER = [
    ("drinks", "pour the tall glass, the juice I mean, into the yellow mug", (("glass_short",), "mug_empty", True)),
    ("kitchen", "tip the red mug, the milk sorry, into the measuring cup", (("pitcher_1",), "cup_measure", True)),
    ("fruit", "put the orange, the apple I mean, in the bowl", (("apple",), "bowl", False)),
]


@pytest.mark.parametrize(("scene", "text", "task"), APPOSED + CORRECTED_AFTER)
def test_two_phrases_of_one_source_are_one_object(scene: str, text: str, task: tuple) -> None:
    """ "the small cup, the juice I mean": one object said twice, or the second correcting the first."""
    assert _task(_resolve(scene, text)) == task


def test_two_phrases_that_name_two_things_ask_which() -> None:
    """ "the tall glass, the green teacup, into ...": each names one thing, and no "and": which is meant (main poured
    both)."""
    got = _resolve("drinks", "pour the tall glass, the green teacup, into the yellow mug")
    assert isinstance(got, ClarifyDecision) and set(got.candidates) == {"glass_tall", "cup_tea"}, got


@pytest.mark.parametrize(
    ("text", "sources"),
    [
        (
            "pour the tall glass, the short glass and the green teacup into the yellow mug",
            ("glass_tall", "glass_short", "cup_tea"),
        ),
        (
            "pour the tall glass, the water and the green teacup into the yellow mug",
            ("glass_tall", "jug_water", "cup_tea"),
        ),
    ],
)
def test_a_list_with_and_is_no_apposition(text: str, sources: tuple) -> None:
    """ "A, B and C": a list, as before."""
    assert _task(_resolve("drinks", text)) == (sources, "mug_empty", True)


@pytest.mark.parametrize(
    "text",
    ["the pitcher, the red mug, pour them into the big bowl", "pour the pitcher, the red mug too, into the big bowl"],
)
def test_a_plural_pronoun_or_too_after_two_phrases_makes_a_list(text: str) -> None:
    """ "..., pour them", "the red mug too": both, as main read them."""
    assert _task(_resolve("kitchen", text)) == (("pitcher_1", "mug_red"), "bowl_big", True)


def test_a_phrase_that_says_which_one_again_is_that_one() -> None:
    """ "the red mug, the one with coffee": main poured both mugs (the white one holds coffee too): a wrong act."""
    got = _resolve("kitchen", "pour the red mug, the one with coffee, into the big bowl")
    assert _task(got) == (("mug_red",), "bowl_big", True)


# -- a clause set against a negated one ("X doesn't go in A, it goes in B"; "not A or B") ----------------------------
# main refused each ("two verbs in one clause"), or asked about "or" (offering the excluded cup)
CONTRASTED = [
    (
        "kitchen",
        "the milk doesn't go in the red mug, it goes in the measuring cup",
        (("pitcher_1",), "cup_measure", True),
    ),
    (
        "drinks",
        "the juice shouldn't go in the white cup, it should go in the yellow mug",
        (("glass_short",), "mug_empty", True),
    ),
    ("counter", "the rice doesn't go in the yellow bowl, it goes in the big one", (("jar_rice",), "bowl_big", True)),
    ("bar", "the tea doesn't go in the red bowl, it goes in the white bowl", (("mug_tea",), "bowl_white", True)),
    ("row5", "pour the juice into an empty cup, not the green one or the red one", (("cup_3",), "cup_5", True)),
    ("picnic", "tip the tea into a bowl, not the white one or the red cup", (("flask_tea",), "bowl_blue", True)),
    ("cafe", "pour the tea into a bowl, not the cream one or the mint cup", (("mug_choc",), "bowl_blue", True)),
    ("row5", "pour the water into any empty cup except the green one or the white one", (("cup_1",), "cup_4", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), CONTRASTED)
def test_a_clause_or_a_phrase_set_against_a_negation(scene: str, text: str, task: tuple) -> None:
    """ "..., it goes in B" after "X doesn't go in A" is the request; "not A or B" excludes both."""
    assert _task(_resolve(scene, text)) == task


def test_or_elsewhere_is_as_before() -> None:
    """ "the bowl that isn't blue or yellow" (a word, not a phrase, after "or") and "the red or the blue mug" (no
    "not") read as before."""
    assert isinstance(_resolve("kitchen", "pour the red or the white mug into the big bowl"), Unsupported)
    got = _resolve("kitchen", "the milk doesn't go in the red mug")
    assert isinstance(got, Unsupported) and "not to do it" in got.reason


# -- the last review's leftovers: no state that depends on the order things are resolved in ----------------------------
def _target_phrase(scene_name: str, text: str) -> tuple:
    """The References of a scene and the target phrase of a text, as the resolver reads them."""
    from bt_pour.scene.planning_scene import PlanningScene
    from bt_pour.semantic.corpus import scene_path
    from bt_pour.semantic.lexicon import tokenize
    from bt_pour.semantic.meaning import interpret
    from bt_pour.semantic.offline import OfflineResolver
    from bt_pour.semantic.parse import parse
    from bt_pour.semantic.reference import objects
    from tests.helpers import ROOT

    scene = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", scene_name))
    r = OfflineResolver()
    objs = objects(scene)
    tokens = r._lexer(scene, objs).readings(tokenize(text))[0][0]
    req = interpret(parse(tokens, text), None)
    return r._references(scene, objs, req.antecedents), req.targets[0], objs


def test_a_landmark_that_holds_the_contents_leaves_the_phrase_as_written() -> None:
    """ "the bowl beside the jug that's got milk in it": the reading with the contents moved to the jug is worked out
    from the phrase, not written into it (main rewrote the phrase's contents and relations when it was resolved)."""
    import copy

    refs, m, objs = _target_phrase("picnic", "pour the juice into the bowl beside the jug that's got milk in it")
    before = copy.deepcopy(m)
    bowls = [o for o in objs if o.cls == "bowl"]
    graded_first = refs.graded(m, bowls).ids  # before the phrase was ever resolved
    found = refs.resolve(m)
    assert m == before
    assert refs.graded(m, found.objs).ids == refs.graded(m, bowls).ids == graded_first == ["bowl_wide"]


def test_a_soft_exclusion_narrows_the_sources_whether_or_not_they_were_resolved() -> None:
    """ "into the white bowl, not the fuller one" says which glass; with the glass already bound (as an answer binds
    it) the sources are never picked, and main then applied the exclusion to the bowls ("no white bowl is left")."""
    from bt_pour.scene.planning_scene import PlanningScene
    from bt_pour.semantic.corpus import scene_path
    from bt_pour.semantic.offline import OfflineResolver
    from tests.helpers import ROOT

    scene = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", "bar"))
    text = "pour the glass into the white bowl, not the fuller one"
    got = OfflineResolver()._resolve(text, scene, {"source": ["glass_low"]})
    assert _task(got) == (("glass_low",), "bowl_white", True)


@pytest.mark.parametrize(
    "text",
    [
        "pour the tea into red bowl. The red bowl.",  # main: said again with an article was a second thing (refused)
        "pour the tea into the red bowl. a red bowl.",  # likewise
        "pour the tea into the red bowl. Red.",
        "Actually, red bowl. Red. pour the tea into it",
    ],
)
def test_a_phrase_said_again_is_compared_one_way_before_and_after(text: str) -> None:
    """One test of "said again" (articles aside) for the clause before and the request after (main had two that
    differed on articles and quantities)."""
    assert _task(_resolve("bar", text)) == (("mug_tea",), "bowl_red", True)


def test_a_part_kept_from_the_remarks_is_noted_once_and_only_when_it_reads_as_one() -> None:
    """`remarks` notes a part it would have set aside but for what it could change, outside its conditions (a pure
    restructuring of main's side effect inside the condition: this passes on main too)."""
    from bt_pour.scene.planning_scene import PlanningScene
    from bt_pour.semantic.corpus import scene_path
    from bt_pour.semantic.lexicon import tokenize
    from bt_pour.semantic.offline import OfflineResolver
    from bt_pour.semantic.reference import objects
    from bt_pour.semantic.unused import remarks
    from tests.helpers import ROOT

    scene = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", "t1"))
    r = OfflineResolver()
    lexer = r._lexer(scene, objects(scene))
    for text, want in [
        (
            "my son said to use only half of it, so pour the water into the white cup",
            ["my son said to use only half of it"],
        ),
        ("long day today, pour the water into the white cup", []),
        ("pour the water into the white cup, keep it there a full minute", ["keep it there a full minute"]),
    ]:
        kept: list[tuple[str, str]] = []
        remarks(lexer.raw(tokenize(text)), text, r.voc.verb_intent, kept)
        assert [w for w, _ in kept] == want, (text, kept)


# -- a story before the request: a count of its own, the last pivot it reaches, a request that opens with its verb -----
# main refused each
STORIES = [
    (
        "counter",
        "my neighbour's dog barked for three hours straight last night, anyway pour the teapot into the black cup",
        (("teapot_1",), "cup_small", True),
    ),
    (
        "row4",
        "I've been on my feet for nine hours today, so pour the milk into the bowl so I can sit down",
        (("cup_d",), "bowl_1", True),
    ),
    (
        "drinks",
        "we drove for five hours to get here and the kids are starving, pour the juice into the yellow mug",
        (("glass_short",), "mug_empty", True),
    ),
    (
        "picnic",
        "my sister's flight got delayed by two hours, so pour the flask into the blue bowl so it's ready for her",
        (("flask_tea",), "bowl_blue", True),
    ),
    (
        "default",
        "I've been up since half five with the dog, pour the juice into the green bowl so I can have a sit",
        (("bottle_juice",), "bowl_green", True),
    ),
    (
        "t1",
        "we've had the heating on for six hours and it's still cold, so pour the water into the white cup",
        (("cup_A",), "cup_B", True),
    ),
]


@pytest.mark.parametrize(("scene", "text", "task"), STORIES)
def test_a_story_with_a_count_of_its_own_before_the_request(scene: str, text: str, task: tuple) -> None:
    """ "we drove for five hours ...": a time or an amount in what someone tells is the story's."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    "text",
    [
        "my mum said to use only half of it, so pour the pitcher into the measuring cup",  # relayed: a limit
        "I need it in ten minutes, so pour the pitcher into the measuring cup",  # a wish with a time
        "last time you poured for 5 seconds it spilled, so pour the pitcher into the measuring cup",  # to the robot
        "my sister kept it tilted for 20 seconds, so pour the pitcher into the measuring cup",
        "that pitcher, pour it into the measuring cup for 20 seconds",
        "the kids want 2 cups each, pour the pitcher into the measuring cup",  # a wish of an amount (review)
    ],
)
def test_a_count_that_could_be_a_limit_is_no_story(text: str) -> None:
    """What someone relays, a wish, words to the robot: a count there is no story's, never set aside."""
    assert not isinstance(_resolve("kitchen", text), TaskDecision)


# -- "X, Y I mean" where the pour goes, and a topic said twice before its pronoun --------------------------------------
# main refused the first five ("one target per task") and asked about the source of the last five
CORRECTED_PLACES_AND_TOPICS = [
    ("kitchen", "pour the pitcher into the big bowl, the measuring cup I mean", (("pitcher_1",), "cup_measure", True)),
    ("kitchen", "pour the pitcher into the big bowl, the small one I mean", (("pitcher_1",), "bowl_small", True)),
    ("bar", "put the lemon in the white bowl, the red one I mean", (("lemon_1",), "bowl_red", False)),
    ("drinks", "tip the tall glass into the white cup, the yellow mug I mean", (("glass_tall",), "mug_empty", True)),
    ("picnic", "pour the jug into the white bowl, the blue one I mean", (("jug_milk",), "bowl_blue", True)),
    ("default", "the bottle, the juice I mean, pour it into the green bowl", (("bottle_juice",), "bowl_green", True)),
    ("picnic", "the jug, the milk I mean, tip it into the blue bowl", (("jug_milk",), "bowl_blue", True)),
    (
        "kitchen",
        "the white mug, the pitcher I mean, pour it into the measuring cup",
        (("pitcher_1",), "cup_measure", True),
    ),
    ("bar", "the pitcher, the water I mean, tip it into the red bowl", (("pitcher_water",), "bowl_red", True)),
    ("bar", "the pitcher - the water I mean - tip it into the red bowl", (("pitcher_water",), "bowl_red", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), CORRECTED_PLACES_AND_TOPICS)
def test_a_phrase_with_i_mean_after_it_corrects_or_narrows_the_one_before(scene: str, text: str, task: tuple) -> None:
    """ "into the big bowl, the measuring cup I mean": the later one; "the pitcher, the water I mean": the pitcher of
    water (the two can be one object, so that one)."""
    assert _task(_resolve(scene, text)) == task


# -- a size too close to tell, and the id's own word (main asked each) ---------------------------------------------
NAMED_IN_TIE = [
    ("sideboard", "pour the milk into the little bowl", (("jug_wide",), "bowl_little", True)),
    ("sideboard", "put the lemon in the little bowl", (("lemon_1",), "bowl_little", False)),
    ("sideboard", "pour the tall cup into the big bowl", (("cup_tall",), "bowl_big", True)),
    ("sideboard", "pour the wide jug into the little bowl", (("jug_wide",), "bowl_little", True)),
    ("sideboard", "could you tip the tall cup into the little bowl", (("cup_tall",), "bowl_little", True)),
    ("bar", "pour the wide glass into the red bowl", (("glass_wide",), "bowl_red", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), NAMED_IN_TIE)
def test_a_size_word_that_is_an_ids_word_breaks_a_tie(scene: str, text: str, task: tuple) -> None:
    """ "the little bowl" when two bowls are about as small and one is bowl_little: that one."""
    assert _task(_resolve(scene, text)) == task


def test_a_size_word_no_id_has_still_asks_in_a_tie() -> None:
    """ "the taller cup": no id says "taller"; the two cups are too close to tell apart."""
    got = _resolve("sideboard", "pour the taller cup into the big bowl")
    assert isinstance(got, ClarifyDecision) and set(got.candidates) == {"cup_tall", "cup_plain"}


# -- "the full glass" of one nearly full and one nearly empty; "the glasses" are plural (main asked each) ------------
FULL_AND_PLURAL = [
    ("bar", "pour the full glass into the red bowl", (("glass_wide",), "bowl_red", True)),
    ("kitchen", "pour the full mug into the small bowl", (("mug_red",), "bowl_small", True)),
    ("sideboard", "pour the full glass into the big bowl", (("glass_a",), "bowl_big", True)),
    ("sideboard", "the full glass of water, tip it into the big bowl", (("glass_a",), "bowl_big", True)),
    ("sideboard", "could you empty the full glass into the little bowl please", (("glass_a",), "bowl_little", True)),
    ("sideboard", "pour the glasses into the big bowl", (("glass_a", "glass_b"), "bowl_big", True)),
    ("bar", "pour the glasses into the white bowl", (("glass_wide", "glass_low"), "bowl_white", True)),
    ("picnic", "pour the glasses into the blue bowl", (("glass_mid", "glass_short"), "bowl_blue", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), FULL_AND_PLURAL)
def test_the_full_one_and_the_glasses(scene: str, text: str, task: tuple) -> None:
    """ "the full glass" is the nearly full one when the other is half full at most; "glasses" is "glass" plural."""
    assert _task(_resolve(scene, text)) == task


def test_full_of_two_about_as_full_still_asks() -> None:
    """0.7 and 0.6: "the full glass" could be either."""
    got = _resolve("drinks", "pour the full glass into the yellow mug")
    assert isinstance(got, ClarifyDecision) and set(got.candidates) == {"glass_tall", "glass_short"}


# -- goals: "be" and where it stays ("should be sitting in"), a vessel "is for" contents (main refused or asked) ----
GOALS = [
    ("fruit", "the orange should be sitting in the bowl", (("orange",), "bowl", False)),
    ("kitchen", "the milk needs to be sitting in the measuring cup", (("pitcher_1",), "cup_measure", True)),
    ("bar", "the lemon's supposed to be resting in the red bowl", (("lemon_1",), "bowl_red", False)),
    ("drinks", "the juice is meant to be going in the yellow mug", (("glass_short",), "mug_empty", True)),
    ("kitchen", "the measuring cup is for the milk", (("pitcher_1",), "cup_measure", True)),
    ("default", "the green bowl is for the juice", (("bottle_juice",), "bowl_green", True)),
    ("bar", "the white bowl's for the tea", (("mug_tea",), "bowl_white", True)),
    ("picnic", "the blue bowl is for the milk, ta", (("jug_milk",), "bowl_blue", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), GOALS)
def test_where_a_thing_should_stay_and_what_a_vessel_is_for(scene: str, text: str, task: tuple) -> None:
    """ "should be sitting in Y" is "should be in Y"; "Y is for X" of a vessel and contents is "Y should have X"."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize("text", ["the milk is for the blue bowl", "the juice is for the kids", "the jug is for later"])
def test_is_for_the_other_way_round_is_no_task(text: str) -> None:
    """Contents "for" a vessel, or a thing for someone: no vessel receiving contents (never the vessel moved)."""
    assert not isinstance(_resolve("picnic", text), TaskDecision)


# -- "X isn't for Y, it goes in Z": a negated purpose is "doesn't go in" (main refused each at "isn't") --------------
NOT_FOR = [
    ("kitchen", "the milk isn't for the red mug, it goes in the measuring cup", (("pitcher_1",), "cup_measure", True)),
    ("kitchen", "the milk is not for the coffee, pour it into the big bowl", (("pitcher_1",), "bowl_big", True)),
    ("bar", "the tea isn't for the white bowl, it goes in the red one", (("mug_tea",), "bowl_red", True)),
    ("drinks", "the juice isn't for the tea, it goes in the yellow mug", (("glass_short",), "mug_empty", True)),
    ("picnic", "the milk's not for the coffee, it goes in the blue bowl", (("jug_milk",), "bowl_blue", True)),
    ("default", "the juice isn't for the red cup, tip it into the green bowl", (("bottle_juice",), "bowl_green", True)),
]


@pytest.mark.parametrize(("scene", "text", "task"), NOT_FOR)
def test_what_a_thing_is_not_for_is_where_it_does_not_go(scene: str, text: str, task: tuple) -> None:
    """ "the milk isn't for the tea": not into the tea; the clause after says where."""
    assert _task(_resolve(scene, text)) == task


def test_a_negated_purpose_alone_is_nothing_to_do() -> None:
    """ "the milk isn't for the red mug" and nothing else: nothing is asked for."""
    assert isinstance(_resolve("kitchen", "the milk isn't for the red mug"), Unsupported)
