"""A bend the robot stops short of is no turn, a check is no step, and the door gone
through at the end is the one ahead. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    "text",
    [
        "Go up the hall almost to where it turns left, and take the door on the right there.",
        "Drive nearly to the end where the corridor bends to the left; the den is the door on "
        "your right.",
        "Head up the hall nearly up to the corner, the den is on your right.",
    ],
)
def test_short_of_the_bend_the_door_is_the_last_before_it(text: str) -> None:
    assert rcl_of(text) == [["last_right", 1]]


def test_just_before_it_bends_places_the_door() -> None:
    text = "Go up the hall, and just before it bends left, take the door on your right."
    assert rcl_of(text) == [["count_doors_right", 1]]


def test_a_bend_followed_is_still_a_turn() -> None:
    text = "Follow the hall until it turns right, then take the first door on the left."
    assert rcl_of(text) == [["down_hall_turn", "right"], ["count_doors_left", 1]]


@pytest.mark.parametrize(
    "text",
    [
        "Go up the hall and take the third door on the right. You're right if you've passed a "
        "bench on the left.",
        "Go up the hall. If you see a bench on your left, you're on track. Take the third door "
        "on the right.",
        "Go up the hall; when the bench is on your left you are going the right way, take the "
        "third door on the right.",
    ],
)
def test_a_check_and_its_condition_are_no_step(text: str) -> None:
    result = parse(text)
    assert rcl_of(text) == [["count_doors_right", 3]]
    assert result.understood


@pytest.mark.parametrize(
    "text",
    [
        "Drive to the end of the hall and go through the door.",
        "Go all the way to the end. There's a door across from you there; go straight through it.",
        "Keep going until you can't go any further, then in through the door.",
    ],
)
def test_through_the_door_at_the_end_is_the_door_ahead(text: str) -> None:
    assert rcl_of(text) == [["cross_junction"]]


def test_through_a_door_seen_on_a_side_is_that_door() -> None:
    text = "Go to the end of the hall; you'll see a door on your left, go through it."
    rcl = rcl_of(text)
    assert ["cross_junction"] not in rcl and rcl[-1][0].endswith("_left")


def test_a_corridor_after_a_place_is_a_branch_not_the_end() -> None:
    text = "Go down the hall and take the corridor on the right after the bathroom."
    assert rcl_of(text) == [["count_halls_right", 1]]


def test_a_corridor_said_after_the_hall_is_the_turn_at_its_end() -> None:
    assert rcl_of("Go down the hall and take the corridor on the right.") == [
        ["down_hall_turn", "right"]
    ]
