"""Directions laid out as written lists: checkboxes, clause numbers, letter labels,
table cells and footnotes; and "its" said of the robot. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.normalizing.layout import laid_out_text, list_marks
from nlnav_cli.rcl import queue_to_json

_UNITS = frozenset({"m", "meters", "feet"})


@pytest.mark.parametrize(
    ("words", "read"),
    [
        ("[ ] go out [ ] left", ". go out . left"),
        ("[ x ] go out [ ] left", ". go out . left"),
        ("1.1 go out . 1.2 turn left", ". go out . . turn left"),
        ("a ) go out b ) turn left", ". go out . turn left"),
        ("( a ) go out ( b ) turn left", ". go out . turn left"),
        ("go out b ) turn left c ) in", "go out . turn left . in"),
        ("turn left ( 1 ) and go in . ( 1 ) your left", "turn left and go in ."),
    ],
)
def test_list_marks_are_item_breaks(words: str, read: str) -> None:
    assert " ".join(list_marks(words.split(), _UNITS)) == read


@pytest.mark.parametrize(
    "words",
    [
        "drive approx . 2.5 m then left",  # a distance after an abbreviation's stop
        "go about 1.5 . then 2.5 meters",  # no sibling clause and a unit
        "take a left",  # an article, not a label
        "the second door ( 1 ) on the left",  # a reference with no note after it stays
        "[ right ] then",  # a side in square brackets is no box
    ],
)
def test_other_words_are_left(words: str) -> None:
    assert list_marks(words.split(), _UNITS) == words.split()


def test_one_plain_word_in_brackets_is_no_call() -> None:
    assert laid_out_text("pass the bench(left)") == "pass the bench(left)"
    assert laid_out_text("enter(door_ahead)") == " enter door_ahead "


def test_checkbox_characters_and_table_rules_part_the_items() -> None:
    assert laid_out_text("\u2610 left \u2611 in") == " .  left  .  in"
    assert laid_out_text("1 | turn | left") == "1  .  turn  .  left"


def test_a_tables_header_row_goes_when_its_rows_are_numbered() -> None:
    table = "Step | Do\n1 | out\n2. | left"
    assert laid_out_text(table) == "1  .  out\n2.  .  left"
    assert laid_out_text("a | b\nc | d\ne | f") == "a  .  b\nc  .  d\ne  .  f"


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "[ ] up the hall to the crossing  [ ] turn left  [ ] door on the left  [ ] in",
            [["count_halls_left", 1], ["count_doors_left", 1]],
        ),
        (
            "1.1 The robot shall travel up the hall. 1.2 The robot shall enter the third "
            "door on its left-hand side.",
            [["count_doors_left", 3]],
        ),
        (
            "A) turn around B) leave the room C) take the second door on the right",
            [["turn_around"], ["exit_room"], ["count_doors_right", 2]],
        ),
        (
            "Step | Action\n1 | turn around\n2 | leave the room\n3 | left",
            [["turn_around"], ["exit_room"], ["turn_left"]],
        ),
        (
            "Leave the room (1) and go left (2).\n(1) the door is behind you.\n"
            "(2) the right side is a dead end, don't go there.",
            [["exit_room"], ["turn_left"]],
        ),
        ("Go up the hall to its end and turn right.", [["down_hall_turn", "right"]]),
        ("Its the second door on your left.", [["count_doors_left", 2]]),
    ],
)
def test_laid_out_directions_read_as_their_steps(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl


def test_how_many_doors_a_room_has_is_no_question() -> None:
    result = parse("Take the first door on the right. Either of its two doors would do.")
    assert queue_to_json(result.rcl) == [["count_doors_right", 1]]
    assert result.unknown == ()


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "Step 1 (leaving): turn around and go out. Step 2 (hall): left. "
            "Step 3 (goal): the second door on the right.",
            [["turn_around"], ["exit_room"], ["turn_left"], ["count_doors_right", 2]],
        ),
        (
            "Phase 1 - out the door. Phase 2 - first door on the left.",
            [["exit_room"], ["count_doors_left", 1]],
        ),  # fmt: skip
    ],
)
def test_a_labelled_item_number_counts_no_door(text: str, rcl: list) -> None:
    result = parse(text)
    assert queue_to_json(result.rcl) == rcl
    assert result.notes == ()


def test_a_turn_without_a_side_takes_the_side_said_next() -> None:
    result = parse("Go up to the end and turn into it, left or right, either is fine.")
    assert queue_to_json(result.rcl) == [["down_hall_turn", "left"]]
    assert result.notes == ()


@pytest.mark.parametrize(
    ("words", "read"),
    [
        ("step 2 ( the hall ) : left", "step 2 : left"),
        ("left ( your left ) then", "left ( your left ) then"),  # no colon: no heading
        ("if door on ( left ) : n += 1", "if door on ( left ) : n += 1"),  # no label before
    ],
)
def test_a_bracketed_gloss_before_a_headings_colon_goes(words: str, read: str) -> None:
    assert " ".join(list_marks(words.split(), _UNITS)) == read


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "turn_around(); leave(); turn(right); door(3, left); enter();",
            [["turn_around"], ["exit_room"], ["turn_right"], ["count_doors_left", 3]],
        ),
        ("go(); take_door(side=right, n=2)", [["count_doors_right", 2]]),
        (
            "00:00 out of the room\n00:08 right\n00:20 second door on the left",
            [["exit_room"], ["turn_right"], ["count_doors_left", 2]],
        ),
        ("[0:05] leave the room. [0:15] turn left.", [["exit_room"], ["turn_left"]]),
    ],
)
def test_steps_written_as_calls_or_on_a_timeline(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl
