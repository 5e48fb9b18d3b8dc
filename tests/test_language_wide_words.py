"""A wide opening said in the shapes people use ("big open on your left, no door"; a
doorway said wide or open), wide openings passed before a count of doors, a heading said
digit by digit, and a landmark passed on the way to a crossing or the hall's end."""

from __future__ import annotations

import pytest
from parsed_text import rcl_of as _rcl

from nlnav_cli.language.parser import parse
from nlnav_cli.rcl import queue_to_json


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("wide open on the right, no door, head in", [["count_wide_right", 1]]),
     ("on your left a big open, go through", [["count_wide_left", 1]]),
     ("left side large open, go in", [["count_wide_left", 1]]),
     ("the door is wide open on your left", [["count_doors_left", 1]]),
     ("the big open one on your left", [["count_left", 1]])],
)  # fmt: skip
def test_open_with_no_noun_after_a_width_is_the_opening(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("head into the large open doorway on the right", [["count_wide_right", 1]]),
     ("go through the wide archway on your left", [["count_wide_left", 1]]),
     ("the open room on your left is the lounge", [["count_wide_left", 1]]),
     ("the big room on your left", [["count_doors_left", 1]]),
     ("the open door on your right", [["count_doors_right", 1]]),
     ("go through the wide double doorway on your right", [["count_doors_right", 1]])],
)  # fmt: skip
def test_a_doorway_said_wide_is_found_by_its_width(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("a wide opening on your right, no door, go in there", [["count_wide_right", 1]]),
     ("walk past the big open lounge and then go in the door on the right",
      [["count_doors_right", 1]]),
     ("go past the big opening on the right, then the next door on the right",
      [["count_doors_right", 2]]),
     ("go past the side hallway on the left, then the next door on the left",
      [["cross_junction"], ["count_doors_left", 1]]),
     ("go past the two doors on the right, then the next door on the right",
      [["count_doors_right", 3]])],
)  # fmt: skip
def test_no_door_and_wide_openings_passed(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("come about one-eight-zero and leave the room", [["turn_around"], ["exit_room"]]),
     ("count the doors on the right, one two three, take the third",
      [["count_doors_right", 3]]),  # the third of the doors counted
     ("go two or three doors down on the left", [["count_doors_left", 3]])],
)  # fmt: skip
def test_a_heading_said_digit_by_digit(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl", "marks"),
    [("walk past the bakery to the crossing. Turn left.", [["count_halls_left", 1]],
      ("the bakery",)),
     ("go on past the gym, right to the top where it meets the other hall, and turn right",
      [["down_hall_turn", "right"]], ("the gym",)),
     ("go past the crossing and take the first left", [["cross_junction"], ["count_left", 1]],
      ())],
)  # fmt: skip
def test_a_landmark_passed_on_the_way_to_a_crossing_or_the_end(
    text: str, rcl: list, marks: tuple
) -> None:
    """The crossing is where the drive goes, not what it passes; what follows is counted
    from there, so the landmark is only said back, never asked about."""
    parsed = parse(text)
    assert queue_to_json(parsed.rcl) == rcl
    assert parsed.unknown == () and parsed.landmarks == marks
