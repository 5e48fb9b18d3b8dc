"""A wide opening left out of the count, or the door at the corner: one door more than said.
Sentences are our own."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "the den is the third door on the right, not counting the wide open arch",
            [["count_doors_right", 4]],
        ),
        ("first real door on your left, after the big gap, go in", [["count_doors_left", 2]]),
        ("second door on the right. don't count the big open bit.", [["count_doors_right", 3]]),
    ],
)
def test_a_wide_opening_not_counted_is_one_door_more(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # what is left out is not a wide opening
        (
            "take the second door on the left, not counting the one you came out of",
            [["count_doors_left", 2]],
        ),
        # a wide opening said, nothing left out of the count
        ("the second door on the left, just past the big opening", [["count_doors_left", 2]]),
    ],
)
def test_other_exclusions_leave_the_count(text: str, rcl: list) -> None:
    assert rcl_of(text)[:1] == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # turned where the way ends, the door beside the corner is the first one counted
        (
            "Go to the end of the corridor and turn right. It's the door on your left a few "
            "metres on, not the one right at the corner.",
            [["down_hall_turn", "right"], ["count_doors_left", 2]],
        ),
        (
            "round the bend, then the door on the right, NOT the door at the top. thanks",
            [["round_bend"], ["count_doors_right", 2]],
        ),
        # a number said is the number meant
        (
            "turn right at the end, the third door on your left, not the one at the corner",
            [["down_hall_turn", "right"], ["count_doors_left", 3]],
        ),
        # turned on the spot at the end, the robot counts from past the corner
        (
            "Follow the hall to the end, turn right, and it is the door on your left, not the "
            "one right at the corner, the one after that.",
            [["go_down_hall"], ["turn_right"], ["count_doors_left", 1]],
        ),
    ],
)
def test_not_the_one_at_the_corner(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
