"""English as it is spoken and spelt: regional spellings read as the standard word, and a
door's number said after it ("door three") as its count. The sentences are our own."""

from __future__ import annotations

import pytest
from parsed_text import words_of as _words

from nlnav_cli.language.parser import parse
from nlnav_cli.rcl import queue_to_json


@pytest.mark.parametrize(
    ("text", "words"),
    [("go to t'end", "go to the end"),  # an elided article
     ("past th'kitchen", "past the kitchen"),
     ("the doah on your left", "the door on your left"),  # r-less spellings
     ("go aftah the cornah", "go after the corner"),
     ("go in deah", "go in there"),  # r-less and th-stopped at once
     ("den de door on thi right", "then the door on your right"),
     ("out of the den, den left", "out of the den , then left")],  # "the den" is a room
)  # fmt: skip
def test_spelt_as_said(text: str, words: str) -> None:
    assert _words(text) == words


@pytest.mark.parametrize("word", ["yeah", "sarah", "lah"])
def test_an_ah_ending_is_only_tried_on_a_word_nobody_knows(word: str) -> None:
    assert _words(f"go {word}") == f"go {word}"


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("down the corridor, right side door three, go in", [["count_doors_right", 3]]),
     ("left door, two, enter", [["count_doors_left", 2]]),
     ("go on. left side door number five. in.", [["count_doors_left", 5]]),
     ("take the first doah on ya right, right theah", [["count_doors_right", 1]]),
     ("up t'corridor, second door on t'right", [["count_doors_right", 2]]),
     # a room's number still names it; a step's number still numbers it
     ("1. leave the room 2. take the first left", [["exit_room"], ["count_left", 1]]),
     ("go out of the room, left, two metres to the corner",
      [["exit_room"], ["turn_left"], ["round_bend"]])],  # no "4th on the left"
)  # fmt: skip
def test_numbers_and_spellings_in_directions(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # "that one", "is the one" with a particle or its subject before it: the door said
     ("the second door on your left, across from the stairs, that one lah",
      [["count_doors_left", 2]]),
     ("the third door on the right, facing the big double doors on your left, is the one",
      [["count_doors_right", 3]]),
     # "no" before a verb is "do not"; "no, go left" answers
     ("take the door on your right. no take the left one.", [["count_doors_right", 1]]),
     ("no, go left", [["turn_left"]]),
     # a door on the other side, refused with a bare "don't take": no step
     ("go a bit, door on left side, go inside. right side door is also there, don't take.",
      [["count_doors_left", 1]]),
     ("there's a door on your left, don't take it, take the next one", [["count_left", 2]])],
)  # fmt: skip
def test_what_is_pointed_at_or_refused(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # the building's second hallway, gone into: no count of hallways on a side
     ("walk up to the top and turn left into the second corridor, then round the bend",
      [["down_hall_turn", "left"], ["round_bend"]]),
     ("turn into the second passage on the right", [["count_halls_right", 2]]),
     # a telegram's STOP is its full stop; one STOP is a stop
     ("FORWARD STOP THIRD DOOR RIGHT STOP ENTER STOP", [["count_doors_right", 3]]),
     ("go down the hall and STOP", [["go_down_hall"], ["stop"]]),
     ("STOP! STOP!", [["stop"], ["stop"]]),  # a shout, not a telegram
     # either side will do: the first one said
     ("at the end turn right or left, it's all the same", [["down_hall_turn", "right"]]),
     # "right" after a verb of going is "all the way"; after leaving a room it is a side
     ("roll right up to the top an' go left", [["down_hall_turn", "left"]]),
     ("leave the room, drive right up the corridor",
      [["exit_room"], ["count_halls_right", 1]])],
)  # fmt: skip
def test_names_telegrams_and_either_side(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # an engineer's angles: clockwise is right, counterclockwise left
     ("rotate 90 degrees counterclockwise and drive to the end", [["turn_left"], ["go_down_hall"]]),
     ("drive to the end, rotate 90 degrees clockwise", [["down_hall_turn", "right"]]),
     # the turn into an opening just placed on that side is no second count
     ("the big opening is on your right. rotate 90 degrees clockwise and enter.",
      [["count_wide_right", 1]]),
     # where the door is: at the corner; a verb of resting ends the route
     ("turn left at the end, then the first door on the right, immediately at the corner",
      [["down_hall_turn", "left"], ["count_doors_right", 1]]),
     ("the second door on the left. go in and rest.", [["count_doors_left", 2], ["stop"]]),
     ("go down the hall, not towards the rest of the house", [["go_down_hall"]]),
     # a thing passed with the doors is seen, not asked about: the next door is after it
     ("pass the first door on the left and the bench, then the next door on the left",
      [["pass_things_left", 1], ["count_doors_left", 1]])],
)  # fmt: skip
def test_angles_resting_and_things_passed(text: str, rcl: list) -> None:
    r = parse(text)
    assert queue_to_json(r.rcl) == rcl
    assert not r.unknown


@pytest.mark.parametrize(
    ("text", "rcl"),
    [  # how far the door is, said after going in: no drive on
     ("go ahead, third door on the right, go in. about seven metres.", [["count_doors_right", 3]]),
     ("the second door on the left is yours. it's halfway up, roughly six metres.",
      [["count_doors_left", 2]]),
     # a door said with no number, then with one: the number says which
     ("a bit further, the door on your right there, the fourth door on the right",
      [["count_doors_right", 4]]),
     ("take the next door on the left, the second one", [["count_doors_left", 1]]),
     ("take a right, follow the hall round the corner, the office is the first door on the right",
      [["count_right", 1], ["round_bend"], ["count_doors_right", 1]])],
)  # fmt: skip
def test_a_door_said_again(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl
