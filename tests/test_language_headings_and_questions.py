"""Headings before a colon and an explainer's own questions are no steps. Our own sentences."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "Getting out: turn around and leave the room. Corridor: go left. "
            "Goal: the second door on the right.",
            [["turn_around"], ["exit_room"], ["turn_left"], ["count_doors_right", 2]],
        ),
        (
            "Leaving: out the door ahead. Arrival: door on your left.",
            [["exit_room"], ["count_doors_left", 1]],
        ),
    ],
)
def test_a_heading_names_the_part_that_follows(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_a_side_before_a_colon_is_content() -> None:
    assert rcl_of("Left: the second door, in you go.") == [["count_doors_left", 2]]


def test_a_place_along_the_hall_before_a_colon_is_content() -> None:
    text = "Out the door, left. First corner: turn right."
    assert rcl_of(text) == [["exit_room"], ["turn_left"], ["down_hall_turn", "right"]]


def test_end_alone_before_a_counted_door_labels_the_last_part() -> None:
    text = "Start: in the hall. Then: go up it. End: the third door on your left."
    assert rcl_of(text) == [["count_doors_left", 3]]
    assert rcl_of("Up the hall. End: turn left.") == [["down_hall_turn", "left"]]  # its end


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "Out of the room. Which way then? Right. Which door? The third on the left.",
            [["exit_room"], ["turn_right"], ["count_left", 3]],
        ),
        ("What next? The first door on your right.", [["count_doors_right", 1]]),
    ],
)
def test_a_question_the_explainer_answers_is_no_step(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
