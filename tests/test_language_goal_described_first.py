"""Where the goal is, said before the way there, is no route of its own. Our own sentences."""

from __future__ import annotations

import pytest

from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    "text",
    [
        "The laundry is the narrow room at the very end of the hall, on its right side. Leave "
        "the room, turn left and take the last door on your right.",
        "The pantry you want sits right at the far end of the house. Go out, turn left, and "
        "take the last door on the right.",
        "Good morning! The den is just past the stairs, on the right-hand side. Go out, turn "
        "left and take the last door on your right.",
    ],
)
def test_the_goal_described_first_is_no_second_route(text: str) -> None:
    assert rcl_of(text) == [["exit_room"], ["turn_left"], ["last_right", 1]]


def test_a_hall_described_by_what_it_has_is_no_move() -> None:
    text = "This hallway has four doors on each side. Go up it and take the third door on the left."
    assert rcl_of(text) == [["count_doors_left", 3]]


def test_the_description_decides_when_the_way_after_it_chooses_nothing() -> None:
    text = "The study is the second door on the left. Go out and count the doors on the left."
    assert ["count_doors_left", 2] in rcl_of(text)


def test_an_opening_picked_by_side_and_count_is_the_decision() -> None:
    text = "Go up the hall. Last door on the left is the study. You pass the bathroom first."
    assert rcl_of(text)[-1] == ["last_left", 1]


def test_the_start_pose_said_first_is_kept() -> None:
    text = (
        "The door is behind you. Go through it, turn left, and take the second door on the right."
    )
    assert rcl_of(text)[0] == ["turn_around"]


def test_naming_the_room_one_is_in_is_kept() -> None:
    text = "This is the kitchen. Go out and take the second door on the left."
    assert rcl_of(text)[0] == ["save_location", "kitchen"]


@pytest.mark.parametrize(
    ("text", "side"),
    [
        (
            "Turn left, and the den is the door on the right about two thirds of the way to "
            "the end.",
            "right",
        ),
        ("Turn left; it's the door on the left halfway to the end of the corridor.", "left"),
        (
            "Turn left and take the door on the right about three quarters of the way along.",
            "right",
        ),
    ],
)
def test_a_part_of_the_way_places_the_door(text: str, side: str) -> None:
    assert rcl_of(text) == [["turn_left"], [f"count_doors_{side}", 1]]
