"""A wide opening left out of the count: one door more than said. Sentences are our own."""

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
