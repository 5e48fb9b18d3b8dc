"""Doors passed or denied, and a crossing passed on the way to the end. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse
from nlnav_cli.rcl import queue_to_json
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # a door described, then denied across a relative clause: that door is passed
        (
            "The second door on the left is the one. The door on the right that you pass "
            "first is not to be used.",
            [["count_doors_left", 2]],
        ),
        (
            "the door on the left that comes up first isn't it, take the next one",
            [["count_doors_left", 2]],
        ),
        # a door with its own noun said not to be it: that door, then the next
        ("the door on the right is not it, take the next one", [["count_right", 2]]),
        # a learner's "leave" of a counted one leaves it behind
        ("leave the first one, take the second door on the right", [["count_doors_right", 2]]),
    ],
)
def test_a_door_denied_is_passed(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # the relative clause says more, no verdict: the door stays the one chosen
        ("the door on the right that has a plant beside it", [["count_doors_right", 1]]),
        # "leave the room" still leaves it
        ("leave the room and turn left", [["exit_room"], ["turn_left"]]),
    ],
)
def test_no_denial_keeps_the_door(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "head up to the very end, past the junction, then hang a left",
            [["cross_junction"], ["down_hall_turn", "left"]],
        ),
        (
            "all the way to the end past the crossroads. turn right. 1st door on your left",
            [["cross_junction"], ["down_hall_turn", "right"], ["count_doors_left", 1]],
        ),
    ],
)
def test_a_crossing_passed_on_the_way_to_the_end(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_a_door_after_the_crossing_is_still_counted_from_it() -> None:
    text = "go all the way down, past the crossing, and it's the first door on the left"
    assert rcl_of(text) == [["cross_junction"], ["count_doors_left", 1]]


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "Keep an eye on the right side as you drive. First door on the right, go in.",
            [["count_doors_right", 1]],
        ),
        ("look at the left as you go; the second door on the left", [["count_doors_left", 2]]),
    ],
)
def test_a_side_watched_is_no_turn(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    "text",
    [
        "Take the third door on the left. The first door on the right, you pass it.",
        "Take the third door on the left. Door one on the right, you can ignore it.",
    ],
)
def test_a_door_let_go_by_after_the_goal_is_no_step(text: str) -> None:
    assert rcl_of(text) == [["count_doors_left", 3]]


def test_a_list_of_passes_ends_with_its_sentence() -> None:
    text = (
        "Go into the second door on the right. You will pass a door on the left first."
        "\n\nKind regards,\nAnna"
    )
    result = parse(text)
    assert queue_to_json(result.rcl) == [["count_doors_right", 2]]
    assert result.unknown == ()


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        ("Go into the first door on the left and hold.", [["count_doors_left", 1], ["stop"]]),
        ("Go to the end of the hall and hold position.", [["go_down_hall"], ["stop"]]),
        ("Hold left at the fork.", [["count_halls_left", 1]]),
        ("Hold your course past the crossing.", [["cross_junction"]]),
    ],
)
def test_hold_stops_unless_it_keeps_a_side_or_a_course(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
