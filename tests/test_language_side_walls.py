"""A wall said with its side, "right" before a place, "out to the corridor", "both sides",
going in at the end of the hall.
Sentences are our own."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # a wall with its side is a side wall: its door is counted, no turn at the end
        ("the second door in the right-hand wall, go in", [["count_doors_right", 2]]),
        ("the first door in the left wall", [["count_doors_left", 1]]),
        ("the door in the wall on your right, go in", [["count_doors_right", 1]]),
        # the wall that ends the hall is still its end
        ("go to the wall at the end and turn left", [["down_hall_turn", "left"]]),
    ],
)
def test_a_wall_said_with_its_side_is_beside_the_robot(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_right_this_way_is_no_side() -> None:
    text = "Right this way, madam: up the hall to the end and turn left."
    assert rcl_of(text) == [["down_hall_turn", "left"]]


def test_out_to_the_corridor_leaves_the_room() -> None:
    text = "Spin round, out to the corridor, left, then the third door on the right."
    assert rcl_of(text) == [
        ["turn_around"],
        ["exit_room"],
        ["turn_left"],
        ["count_doors_right", 3],
    ]


def test_a_side_to_watch_holds_over_the_doors_passed() -> None:
    text = "Up the passage. Eyes to the left. Go past two doors there, in at the third."
    assert rcl_of(text) == [["count_left", 3]]


def test_both_sides_is_no_count_of_doors_down() -> None:
    text = "Doors on both sides. You keep your eyes on the left. The fourth one on the left."
    assert rcl_of(text) == [["count_left", 4]]


@pytest.mark.parametrize(
    "text",
    ["the office is right yonder on your left", "the office is right over there on your left"],
)
def test_right_before_a_place_adverb_is_just_there(text: str) -> None:
    assert rcl_of(text) == [["count_left", 1]]


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        # at the end of the hall, going straight in is into the room ahead
        (
            "out the door, left, and the lounge is at the end of the hall, go straight in",
            [["exit_room"], ["turn_left"], ["cross_junction"]],
        ),
        # told not to go in, it stops at the end
        (
            "go to the end of the corridor without entering any room",
            [["go_down_hall"]],
        ),
    ],
)
def test_going_in_at_the_end_of_the_hall(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
