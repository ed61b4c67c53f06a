"""The offline resolver, issue 23 round 7: a correction that does not say which phrase it replaces asks when both
readings are tasks; and the general defects behind heldout27/28's misses. Every sentence here was written for this
test (none is a heldout case)."""

from __future__ import annotations

import pytest

from bt_pour.scene.planning_scene import PlanningScene
from bt_pour.semantic.corpus import scene_path
from bt_pour.semantic.decisions import ClarifyDecision, TaskDecision, Unsupported
from bt_pour.semantic.offline import OfflineResolver
from bt_pour.semantic.unused import STORY_WHY
from tests.helpers import ROOT
from tests.helpers import resolve_in_corpus as _resolve
from tests.helpers import task_of as _task

# (scene, text, the two tasks it could be): main's code acted on the second (the target replaced)
OPEN_CORRECTIONS = [
    (
        "drinks",
        "pour the bottle of milk into the yellow mug, no sorry, the blue jug",
        {"jug_water", "mug_empty", "bottle_milk"},
    ),
    ("bar", "pour the green mug into the white bowl, no, the pitcher", {"pitcher_water", "bowl_white", "mug_tea"}),
    ("kitchen", "pour the red mug into the big bowl, um no, the pitcher", {"pitcher_1", "bowl_big", "mug_red"}),
    ("picnic", "pour the red mug into the white bowl - wait, the flask", {"flask_tea", "bowl_wide", "mug_coffee"}),
    ("picnic", "tip the flask into the blue bowl, er, I meant the jug", {"jug_milk", "bowl_blue", "flask_tea"}),
]


@pytest.mark.parametrize(("scene", "text", "ids"), OPEN_CORRECTIONS)
def test_a_correction_that_could_replace_either_phrase_asks(scene: str, text: str, ids: set[str]) -> None:
    """ "er no, the blue jug" after "the bottle of milk into the yellow mug": either could be meant; never act."""
    got = _resolve(scene, text)
    assert isinstance(got, ClarifyDecision), got
    assert got.role == "correction" and set(got.candidates) == ids


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        # the other reading is no task: the white cup is empty, so it is no source
        (
            "drinks",
            "pour the bottle of milk into the yellow mug, no sorry, the white cup",
            (("bottle_milk",), "cup_empty", True),
        ),
        # "the red one" is like "the white bowl" (a colour, "one" of a bowl)
        ("bar", "pour the green mug into the white bowl, no, the red one", (("mug_tea",), "bowl_red", True)),
        # contents said alone are replaced by contents: a vessel replaces the target
        ("t2", "pour the water into the bowl, or rather, the white cup's fine", (("cup_A",), "cup_D", True)),
        # "into" says the slot
        ("bar", "pour the green mug into the white bowl, no, into the pitcher", (("mug_tea",), "pitcher_water", True)),
    ],
)
def test_a_correction_with_one_reading_does_not_ask(scene: str, text: str, task: tuple) -> None:
    """No question where only one reading is a task, or the words say the slot."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    ("answer", "task"),
    [
        ("the green mug", (("pitcher_water",), "bowl_white", True)),
        ("the one to pour from", (("pitcher_water",), "bowl_white", True)),
        ("the bowl", (("mug_tea",), "pitcher_water", True)),
        ("where it goes", (("mug_tea",), "pitcher_water", True)),
    ],
)
def test_the_answer_says_which_phrase_the_correction_replaces(answer: str, task: tuple) -> None:
    """The person's answer binds the reading; the task is resolved again with it."""
    resolver = OfflineResolver()
    scene = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", "bar"))
    asked = resolver.resolve("pour the green mug into the white bowl, no, the pitcher", scene)
    assert isinstance(asked, ClarifyDecision)
    assert _task(resolver.answer(asked, answer, scene)) == task


@pytest.mark.parametrize("answer", ["yes", "the mug and the bowl", "whatever"])
def test_an_answer_that_picks_neither_or_both_asks_again(answer: str) -> None:
    """Naming both phrases, or neither, says nothing: the same question again, nothing done."""
    resolver = OfflineResolver()
    scene = PlanningScene.load(scene_path(ROOT / "agent" / "corpus", "bar"))
    asked = resolver.resolve("pour the green mug into the white bowl, no, the pitcher", scene)
    again = resolver.answer(asked, answer, scene)
    assert isinstance(again, ClarifyDecision) and again.role == "correction"


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "if you could pour the milk into the bowl that would be a big help", (("cup_D",), "bowl_T", True)),
        (
            "default",
            "if you could tip the water into the green bowl that'd be a godsend",
            (("cup_water",), "bowl_green", True),
        ),
        (
            "t3",
            "if you'd put the eggs in the big bowl, that would be a huge help, thanks",
            (("mug_eggs",), "bowl_big", True),
        ),
        ("t2", "I wonder if you'd be so kind as to pour the water into the bowl", (("cup_A",), "bowl_T", True)),
        (
            "default",
            "if you can pour the juice into the green bowl that'd be fab",
            (("bottle_juice",), "bowl_green", True),
        ),
    ],
)
def test_a_closing_word_on_how_good_it_would_be_is_courtesy(scene: str, text: str, task: tuple) -> None:
    """ "..., that'd be a godsend": no object, amount or act in it, and only courtesy after it."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    "text",
    [
        "if you could pour the milk into the bowl that would be 2 cups",  # an amount
        "if you could pour the milk into the bowl that would be a third of it",  # a part: refused
        "if you could pour the milk into the bowl that would be a big help until it is full",  # a condition
        "if you could pour the milk into the bowl that would be a big help, then smash it",  # more after it
    ],
)
def test_an_evaluation_that_acts_or_is_followed_by_more_is_no_courtesy(text: str) -> None:
    """The closing word is set aside only when it says nothing that could change the task."""
    got = _resolve("t2", text)
    assert not isinstance(got, TaskDecision), got


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "what I need right now is the water in the bowl", (("cup_A",), "bowl_T", True)),
        ("t2", "my plan is the milk into the bowl", (("cup_D",), "bowl_T", True)),
        ("t2", "step one is the water into the bowl", (("cup_A",), "bowl_T", True)),
        (
            "default",
            "first thing is the juice into the green bowl, can you do that",
            (("bottle_juice",), "bowl_green", True),
        ),
        ("t3", "my main goal here is the eggs in the big bowl", (("mug_eggs",), "bowl_big", True)),
        ("t2", "what I honestly want today is the juice in the bowl", (("cup_C",), "bowl_T", True)),
    ],
)
def test_what_is_wanted_then_is_says_the_request(scene: str, text: str, task: tuple) -> None:
    """ "my plan is X into Y": the opening that says what is wanted is the wish verb."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    "text",
    ["my plan is 2 cups into the bowl", "my plan is not the milk into the bowl", "my plan is the milk"],
)
def test_a_plan_with_a_number_a_not_or_no_place_is_no_task(text: str) -> None:
    """No noun phrase after "is" (a number, a "not"): the frame is not read; with no place, it asks or refuses."""
    assert not isinstance(_resolve("t2", text), TaskDecision)


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        (
            "t2",
            "my nan never let anyone near her teapot, bless her, but pour the juice into the bowl",
            (("cup_C",), "bowl_T", True),
        ),
        (
            "default",
            "I let my son do it last time and he spilt the water everywhere, so pour the juice into the green bowl",
            (("bottle_juice",), "bowl_green", True),
        ),
        (
            "t3",
            "my grandad would never let me pour the beans, the old grump, but anyway the eggs into the big bowl",
            (("mug_eggs",), "bowl_big", True),
        ),
        (
            "t2",
            "my auntie never lets anyone use her cups, which is fair, so tip the milk into the bowl",
            (("cup_D",), "bowl_T", True),
        ),
        (
            "t3",
            "last time I let my brother do this he dropped the eggs, so you do it: the eggs into the big bowl",
            (("mug_eggs",), "bowl_big", True),
        ),
    ],
)
def test_a_story_before_so_and_the_request_is_set_aside(scene: str, text: str, task: tuple) -> None:
    """Every part of the story tells of someone; the request after "so" / "but" is read alone, the story reported."""
    got = _resolve(scene, text)
    assert _task(got) == task
    assert any(u.why == STORY_WHY for u in got.unused)


@pytest.mark.parametrize(
    "text",
    [
        "when my mum gets here, so pour the milk into the bowl",  # when to act
        "don't use the blue cup, so pour the water into the bowl",  # a "not" of no one else's
        "the milk into the white cup, but the water into the bowl",  # a request of its own
        "I said tilt it 90 degrees, so pour the milk into the bowl",  # a number
    ],
)
def test_a_story_that_could_change_the_task_is_not_set_aside(text: str) -> None:
    """Not a told story: the whole text is read, and refused as before."""
    assert not isinstance(_resolve("t2", text), TaskDecision)


@pytest.mark.parametrize(
    "text",
    [
        "my daughter is sitting in the bowl, but pour the milk into the bowl",
        "my son has his hand in the bowl, so pour the milk into the bowl",  # acted on main
    ],
)
def test_a_person_in_the_target_told_in_a_story_refuses(text: str) -> None:
    """A person, a body part or an animal in or on a thing of the scene is a reason not to pour at all."""
    got = _resolve("t2", text)
    assert isinstance(got, Unsupported) and "person" in got.reason


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "the milk: into the bowl with it", (("cup_D",), "bowl_T", True)),
        ("t3", "right, the beans - into the big bowl with them", (("cup_beans",), "bowl_big", True)),
        ("default", "the juice - gently - into the green bowl with it", (("bottle_juice",), "bowl_green", True)),
        ("t3", "the eggs; into the big bowl with them, thanks", (("mug_eggs",), "bowl_big", True)),
    ],
)
def test_into_the_place_with_it_moves_it(scene: str, text: str, task: tuple) -> None:
    """ "into the bowl with it": what goes there, not what the bowl holds."""
    assert _task(_resolve(scene, text)) == task


def test_into_the_place_with_it_and_nothing_before_asks() -> None:
    """No antecedent for "it": a question about what to move, never a guess."""
    assert isinstance(_resolve("t2", "into the bowl with it"), ClarifyDecision)


@pytest.mark.parametrize(
    ("scene", "text", "sources", "target"),
    [
        ("t2", "the milk and the juice, both of them into the bowl", {"cup_D", "cup_C"}, "bowl_T"),
        ("t3", "the beans and the eggs, both of them in the big bowl please", {"cup_beans", "mug_eggs"}, "bowl_big"),
        (
            "default",
            "the water and the juice, the two of them into the green bowl",
            {"cup_water", "bottle_juice"},
            "bowl_green",
        ),
        ("t2", "the water and the juice, them both into the bowl", {"cup_A", "cup_C"}, "bowl_T"),
    ],
)
def test_both_of_them_after_a_list_is_the_list(scene: str, text: str, sources: set[str], target: str) -> None:
    """ "..., both of them into the bowl": the two things of the list, not a third."""
    got = _task(_resolve(scene, text))
    assert set(got[0]) == sources and len(got[0]) == 2 and got[1] == target


def test_both_of_them_after_one_thing_is_no_list() -> None:
    """After one phrase, "both of them" sums up nothing: no task is guessed."""
    assert not isinstance(_resolve("t2", "the milk, both of them into the bowl"), TaskDecision)


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "it'd be great if the milk ended up in the bowl", (("cup_D",), "bowl_T", True)),
        ("t2", "it would be nice if the juice went into the bowl", (("cup_C",), "bowl_T", True)),
        ("t2", "it would really help if the water was in the bowl", (("cup_A",), "bowl_T", True)),
        ("t2", "I'd love it if the milk ended up in the bowl", (("cup_D",), "bowl_T", True)),
        ("t3", "it'd be brilliant if the eggs were in the big bowl, thanks", (("mug_eggs",), "bowl_big", True)),
    ],
)
def test_it_would_be_good_if_the_thing_were_there_is_a_wish(scene: str, text: str, task: tuple) -> None:
    """ "it'd be great if X ended up in Y": the wish that X be in Y."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize(
    "text",
    [
        "it'd be awful if the milk ended up in the bowl",  # not good: no wish
        "it'd be great if the milk went cold",  # no place
        "it'd be great if the milk ended up in the bowl when I say so",  # a condition
        "if you could pour the milk into the bowl that would be a disaster",  # not how good it would be
    ],
)
def test_no_wish_or_courtesy_without_something_good_and_a_place(text: str) -> None:
    """Only how good it would be, and a thing with a place, make the wish (or the courtesy)."""
    assert not isinstance(_resolve("t2", text), TaskDecision)


def test_almost_gone_is_nearly_empty() -> None:
    """ "the glass that's almost gone": the one with little left; where none is, an honest refusal."""
    assert _task(_resolve("bar", "pour the glass that's almost gone into the red bowl")) == (
        ("glass_low",),
        "bowl_red",
        True,
    )
    assert isinstance(_resolve("kitchen", "pour the coffee that's nearly gone into the small bowl"), Unsupported)


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "erm so like could you maybe pour the milk into the bowl? thanks", (("cup_D",), "bowl_T", True)),
        ("t2", "so like the juice into the bowl please", (("cup_C",), "bowl_T", True)),
        ("default", "um like can you tip the water into the green bowl", (("cup_water",), "bowl_green", True)),
        ("t3", "yeah just like put the eggs in the big bowl", (("mug_eggs",), "bowl_big", True)),
    ],
)
def test_like_after_a_filler_is_a_filler(scene: str, text: str, task: tuple) -> None:
    """ "so like could you ...": a filler before the request, not a comparison."""
    assert _task(_resolve(scene, text)) == task


def test_like_after_the_request_is_no_filler() -> None:
    """ "... like the juice": a comparison said after the request is not dropped."""
    assert not isinstance(_resolve("t2", "pour the milk into the bowl like the juice"), TaskDecision)


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "ah, right, milk. the milk into the bowl please", (("cup_D",), "bowl_T", True)),
        ("t2", "juice. the juice into the bowl", (("cup_C",), "bowl_T", True)),
        ("t3", "right, eggs. the eggs in the big bowl, thanks", (("mug_eggs",), "bowl_big", True)),
        ("t2", "oh yes, the milk. pour the milk into the bowl", (("cup_D",), "bowl_T", True)),
    ],
)
def test_a_phrase_announced_then_said_in_full_is_one_thing(scene: str, text: str, task: tuple) -> None:
    """ "sugar. the sugar into the bowl": announced, then said in the request; no second source."""
    assert _task(_resolve(scene, text)) == task


def test_a_phrase_alone_then_another_in_the_request_is_not_dropped() -> None:
    """ "the milk. the juice into the bowl": other words, so both are poured (as before), neither dropped."""
    assert set(_task(_resolve("t2", "the milk. the juice into the bowl"))[0]) == {"cup_D", "cup_C"}


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("bar", "pour the glass into the red bowl, not the nearly empty one", (("glass_wide",), "bowl_red", True)),
        ("bar", "pour the glass into the white bowl, not the fuller one", (("glass_low",), "bowl_white", True)),
        ("bar", "tip a glass into the red bowl, but not the one with juice", (("glass_wide",), "bowl_red", True)),
        ("picnic", "pour a glass into the white bowl, not the one with water", (("glass_mid",), "bowl_wide", True)),
    ],
)
def test_a_state_set_against_a_named_target_narrows_the_sources(scene: str, text: str, task: tuple) -> None:
    """The red bowl is already said: "not the nearly empty one" says which glass."""
    assert _task(_resolve(scene, text)) == task


def test_a_state_that_narrows_no_source_still_excludes_targets() -> None:
    """ "into the white cup, not the empty one" (both white cups empty, no water holder empty): refused as before."""
    assert isinstance(_resolve("t4", "pour the water into the white cup, not the empty one"), Unsupported)


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("default", "pour the water not into the bowl, into the red cup", (("cup_water",), "cup_red", True)),
        ("t2", "pour the water not into the bowl, into the white cup", (("cup_A",), "cup_D", True)),
        ("t3", "the eggs, not into the red cup, into the big bowl", (("mug_eggs",), "bowl_big", True)),
        ("t2", "not into the white cup, into the bowl, the juice please", (("cup_C",), "bowl_T", True)),
    ],
)
def test_not_into_x_into_y_pours_into_y(scene: str, text: str, task: tuple) -> None:
    """The "not" is of the first place only; the place said instead is the target (main: "nothing to do")."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize("text", ["not into the bowl", "don't pour the milk into the bowl"])
def test_a_negated_place_with_nothing_instead_asks_for_nothing(text: str) -> None:
    """Only negated: nothing to do."""
    assert isinstance(_resolve("t2", text), Unsupported)


@pytest.mark.parametrize(
    ("scene", "text", "sources", "target"),
    [
        ("t2", "pour the cups into the bowl, all of them", {"cup_A", "cup_C", "cup_D"}, "bowl_T"),
        ("kitchen", "pour the mugs into the small bowl, all of them please", {"mug_red", "mug_white"}, "bowl_small"),
        ("t2", "pour the cups into the bowl, all of them except the white one", {"cup_A", "cup_C"}, "bowl_T"),
    ],
)
def test_all_of_them_after_one_place_is_the_plural_source(
    scene: str, text: str, sources: set[str], target: str
) -> None:
    """ "..., all of them": the cups again, not more places (main: asks where, or "one target per task")."""
    got = _task(_resolve(scene, text))
    assert set(got[0]) == sources and len(got[0]) == len(sources) and got[1] == target


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        ("t2", "it's not the milk I want, it's the juice - into the bowl", (("cup_C",), "bowl_T", True)),
        ("t2", "it isn't the water, it's the milk, into the bowl please", (("cup_D",), "bowl_T", True)),
        ("t3", "it's not the beans I mean, it's the eggs, into the big bowl", (("mug_eggs",), "bowl_big", True)),
        ("default", "it isn't the bowl, it's the red cup, pour the water into it", (("cup_water",), "cup_red", True)),
    ],
)
def test_it_isnt_x_its_y_is_not_x_but_y(scene: str, text: str, task: tuple) -> None:
    """A cleft that denies one thing and says another: the other one."""
    assert _task(_resolve(scene, text)) == task


@pytest.mark.parametrize("text", ["it's not the milk I want", "it's not the milk, is it"])
def test_a_denial_with_nothing_said_instead_is_no_task(text: str) -> None:
    """Only denied: nothing to do."""
    assert not isinstance(_resolve("t2", text), TaskDecision)


@pytest.mark.parametrize(
    ("scene", "text", "task"),
    [
        (
            "picnic",
            "pour the juice into the bowl beside the jug that's got milk in it",
            (("glass_mid",), "bowl_wide", True),
        ),
        (
            "picnic",
            "put the apple in the bowl next to the mug that has coffee in it",
            (("apple_1",), "bowl_blue", False),
        ),
        ("t2", "pour the water into the bowl beside the cup that's got milk in it", (("cup_A",), "bowl_T", True)),
    ],
)
def test_contents_after_a_landmark_may_be_the_landmarks(scene: str, text: str, task: tuple) -> None:
    """No bowl holds milk; the jug does: the relative clause is of the nearest noun (main refused)."""
    assert _task(_resolve(scene, text)) == task


def test_contents_that_no_landmark_holds_are_still_refused() -> None:
    """The jug holds milk, not water: no reading, the refusal as before."""
    got = _resolve("picnic", "pour the juice into the bowl beside the jug that has water in it")
    assert isinstance(got, Unsupported)
