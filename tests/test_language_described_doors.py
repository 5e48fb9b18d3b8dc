"""Doors described one by one and then picked by their number; a side corrected after a
hesitation. Sentences are our own."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # the wide opening comes first: the second door said is the third opening
        (
            "On the right you will see a wide open arch, then a door, then a sofa, then "
            "another door. Go into the second door.",
            [["count_doors_right", 3]],
        ),
        # doors only: the second door said is the second opening
        (
            "On the right you will see a door, then another door. Go into the second door.",
            [["count_doors_right", 2]],
        ),
    ],
)
def test_the_nth_door_described_is_counted_with_what_came_before(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize(
    "text",
    [
        "second door on your right.. erm no sorry, left",
        "the second door on the right, uh, I mean left",
    ],
)
def test_a_correction_after_a_hesitation_is_still_a_correction(text: str) -> None:
    assert rcl_of(text) == [["count_doors_left", 2]]


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        ("go up the hall, it's the third door on the tight.", [["count_doors_right", 3]]),
        ("the second door on the lest, go in", [["count_doors_left", 2]]),
    ],
)
def test_a_side_one_slip_off_after_on_the(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


@pytest.mark.parametrize("text", ["take this up to the loft", "this is the loft"])
def test_a_word_one_slip_off_a_side_after_the_alone_stays(text: str) -> None:
    assert "left" not in " ".join(str(c) for c in rcl_of(text))
