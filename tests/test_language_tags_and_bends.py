"""A question tag is not a negation or a side, nor is "Right," that opens the directions;
turning with the hall is its bend; an opening said after another, with "after", places it.
The sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.nlp import stop_words
from nlnav_cli.language.text.normalize import normalize
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("leave the room, no? then left", "leave the room ? then left"),
        ("take the first left, right? good", "take the first left ? good"),
        ("go to the end, right?", "go to the end , right ?"),  # no side yet: may ask the way
        ("is it the door on the right?", "is it the door on the right ?"),  # not said apart
        # how things are, then a tag: "right?" asks to agree
        (
            "you are standing by the window, right? now turn",
            "you are standing by the window ? now turn",
        ),
        ("it is the big room, simple right?", "it is the big room , simple ?"),
        ("that is the lift. right? okay. go left", "that is the lift . ? okay . go left"),
        ("Right? ok. go left", "? okay . go left"),  # the text may open with it
        # both sides offered, then the answer: the question is no step
        ("out the door. left or right? right.", "out the door . right ."),
        ("left or right, whichever", "left , whichever"),  # no answer: either side will do
    ],
)
def test_question_tags(text: str, words: str) -> None:
    got = normalize(text, load_lexicon(), stop_words())
    assert " ".join(got.words) == words


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "back out of the room, no? and then go left",
            [["exit_room"], ["turn_left"]],
        ),
        (
            "head up and turn left with the corridor, then the first door on the right",
            [["down_hall_turn", "left"], ["count_doors_right", 1]],
        ),
        (
            "at the end go right, and then the door on the left, after the big gap on the right",
            [["down_hall_turn", "right"], ["count_doors_left", 1]],
        ),
    ],
)
def test_tags_bends_and_landmarks(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # driven to where the hall turns, the turn said next goes round it
        (
            "head along until the passage bends left, then take a left and the first door on "
            "the right",
            [["down_hall_turn", "left"], ["count_doors_right", 1]],
        ),
        (
            "walk till the hall turns right, then turn right, then the second door on the left",
            [["down_hall_turn", "right"], ["count_doors_left", 2]],
        ),
        # "there" is the bend just said, when the bend leads nowhere further
        (
            "drive up the passage; it will curve to your left, turn left there. the second "
            "door on the right",
            [["down_hall_turn", "left"], ["count_doors_right", 2]],
        ),
        (
            "head up to where the hall bends right. turn right there, then the first left",
            [["down_hall_turn", "right"], ["count_left", 1]],
        ),
        # driven round the bend to where the hall ends: the turn after is a new one
        (
            "follow the hall round to the right till it ends, then left",
            [["down_hall_turn", "right"], ["count_left", 1]],
        ),
        (
            "go round the bend to the left until you reach the main hall. turn left there",
            [["down_hall_turn", "left"], ["down_hall_turn", "left"]],
        ),
    ],
)
def test_the_turn_after_reaching_a_bend_goes_round_it(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # the door is what is counted; the crossing it comes after is where the count starts
        (
            "Go on. Over the junction. Left side door, the first after the junction, in.",
            [["cross_junction"], ["count_doors_left", 1]],
        ),
        (
            "straight over the crossroads, then the door on the right first past the crossroads",
            [["cross_junction"], ["count_doors_right", 1]],
        ),
    ],
)
def test_a_door_counted_after_a_crossing_is_a_door(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # the speaker getting started
        ("Right then, out of the room and take the second left",
         [["exit_room"], ["count_left", 2]]),
        ("Right, so: the third door on your right.", [["count_doors_right", 3]]),
        ("Okay, right, everybody ready? The first door on the left.", [["count_doors_left", 1]]),
        # a string of turns, and a turn before "then": still the first turn
        ("Right, left, then the second door on the left",
         [["count_right", 1], ["count_left", 1], ["count_doors_left", 2]]),
        ("Right, then the first left", [["count_right", 1], ["count_left", 1]]),
    ],
)  # fmt: skip
def test_right_that_opens_the_directions_is_no_side(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_the_corner_a_door_is_just_after_is_the_one_just_turned() -> None:
    text = (
        "Drive to the end and turn right. The first door on your right, just after the "
        "corner, go in."
    )
    assert rcl_of(text) == [["down_hall_turn", "right"], ["count_doors_right", 1]]


def test_the_doors_a_corridor_comes_after_place_it() -> None:
    text = (
        "Go straight and take the passage going off to the left, just after the third door on "
        "the left. Walk down it and enter the door on your right."
    )
    assert rcl_of(text) == [["count_halls_left", 1], ["count_doors_right", 1]]
