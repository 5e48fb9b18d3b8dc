"""Words said short, as many Englishes say them: a final cluster without its last
consonant ("lef", "roun", "las", "ben"), "an" for "and" before a consonant, pidgin
"tun" and "fos"; "out the kitchen" with its "of" left out; and a sentence that opens
with where ("At the end turn right") placing its own order."""

from __future__ import annotations

import pytest
from parsed_text import rcl_of as _rcl
from parsed_text import words_of as _words


@pytest.mark.parametrize(
    ("text", "words"),
    [("di las door pon yuh lef", "the last door pon yuh left"),
     ("go roun di ben", "go round the bend"),
     ("tun roun an go out", "turn around and exit"),
     ("an opening on your left", "an opening on your left"),
     ("an hour", "an hour")],
)  # fmt: skip
def test_words_said_short_are_read_whole(text: str, words: str) -> None:
    assert _words(text) == words


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("tun roun an go out di lab door. Den tun lef.",
      [["turn_around"], ["exit_room"], ["turn_left"]]),
     ("di las door pon yuh lef han", [["last_left", 1]]),
     ("go roun di ben an tek di fos door pon yuh right",
      [["round_bend"], ["count_doors_right", 1]])],
)  # fmt: skip
def test_a_pidgin_route(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("turn around, out the office, right, then the first door on your left",
      [["turn_around"], ["exit_room"], ["turn_right"], ["count_doors_left", 1]]),
     ("turn back. out lounge. left.", [["turn_around"], ["exit_room"], ["turn_left"]]),
     ("Walk down the hall past the office on your left and the den on your right. "
      "At the end turn right.", [["down_hall_turn", "right"]])],
)  # fmt: skip
def test_out_of_a_room_and_a_sentence_placing_its_order(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("use the door behind you and go left", [["turn_around"], ["exit_room"], ["turn_left"]]),
     ("take the door behind you, then the second door on the right",
      [["turn_around"], ["exit_room"], ["count_doors_right", 2]]),
     ("the door behind you is the closet", [["turn_around"]]),
     ("walk out of the room and take the first left", [["exit_room"], ["count_left", 1]]),
     ("the second left - hold on, I mean the second right", [["count_right", 2]]),
     ("go into the first door on the left - no, hang on, not that one, the next one",
      [["count_doors_left", 2]]),  # "the next one": the next door
     ("take the first right. No, not that one, the next one.", [["count_right", 2]])],
)  # fmt: skip
def test_out_by_the_door_behind_and_a_turn_out_of_the_door(text: str, rcl: list) -> None:
    """The door behind taken from inside the room is left by; "hang on" is a pause, not
    "hang a left"; the door
    a correction rejects ("no, not that one") is passed, and "the next one" is after it."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("the third door on the left. This one is the office.",
      [["count_doors_left", 3], ["save_location", "office"]]),
     ("walk on, the second door on the right. that one is lab",
      [["count_doors_right", 2], ["save_location", "lab"]]),
     ("the first door on your right, right next to you, go in", [["count_doors_right", 1]])],
)  # fmt: skip
def test_that_one_names_and_next_to_you_places(text: str, rcl: list) -> None:
    """ "That one is the office" names the door just chosen; "next to you" is where it
    is, not "the next one"."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("walk right down the corridor to the far end and take the last door on the right",
      [["last_right", 1]]),
     ("the last door on the left, right 'fore the end", [["last_left", 1]]),
     ("go right down the hall", [["count_halls_right", 1]])],
)  # fmt: skip
def test_right_down_to_the_end_is_all_the_way(text: str, rcl: list) -> None:
    """ "right down the hall to the very end" goes all the way; without the end said,
    "go right down the hall" still turns right into it."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("walk to the end of the hall and turn left. Just after the corner, the second door on "
      "your right.", [["down_hall_turn", "left"], ["count_doors_right", 2]]),
     ("leave the room, go left, and then it bends; follow it to the end",
      [["exit_room"], ["turn_left"], ["round_bend"], ["go_down_hall"]])],
)  # fmt: skip
def test_after_the_corner_turned_at_the_end(text: str, rcl: list) -> None:
    """A bare "after the corner" right after the turn at the hall's end is that corner;
    after a turn out of a door, a bend said next is still ahead."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("Turn around, out the door, left, and it is the door at the very end.",
      [["turn_around"], ["exit_room"], ["turn_left"], ["cross_junction"]]),
     ("go out the door on the right, door at the end",
      [["turn_right"], ["exit_room"], ["cross_junction"]])],
)  # fmt: skip
def test_the_door_left_by_places_no_side(text: str, rcl: list) -> None:
    """ "out the door, left": the door is the one left by, so the side is a turn in the
    hall, and "the door at the end" said next is the one ahead there."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("turn left into the side corridor. walk all the way down and it's the door on the left "
      "at the end", [["count_halls_left", 1], ["last_left", 1]]),
     ("take the third door on the right. It is the one before the last.",
      [["count_doors_right", 3]])],
)  # fmt: skip
def test_a_door_said_after_driving_on_is_a_new_step(text: str, rcl: list) -> None:
    """Told to drive on after a turn, the door said next is a new step; said straight
    after a door, it restates that door."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("turn right at the end. go straight to the last door, in front of you",
      [["down_hall_turn", "right"], ["cross_junction"]]),
     ("the last door on the left, ahead of you at the end", [["last_left", 1]])],
)  # fmt: skip
def test_the_last_door_in_front_is_the_one_ahead(text: str, rcl: list) -> None:
    """ "the last door, in front" with no side said is the door ahead at the end; with a
    side said it is the last on that side."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("Not the first door on the left - the second one, opposite the lockers on the right.",
      [["count_left", 2]]),
     ("Not the first door on the right, the second one, facing the stairs on the left.",
      [["count_right", 2]]),
     ("the second one, on the right", [["count_right", 2]])],
)  # fmt: skip
def test_the_side_of_what_a_door_faces_is_not_its_own(text: str, rcl: list) -> None:
    """ "opposite X on the right", "facing X on the left" said after a door places it; the
    side is the landmark's, neither the door's nor a turn."""
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("take the last door on the left before the hall turns right", [["last_left", 1]]),
     ("the second door on the right before the corridor bends left", [["count_doors_right", 2]]),
     ("right. left, right", [["count_right", 1], ["count_left", 1], ["count_right", 1]])],
)  # fmt: skip
def test_the_side_of_a_bend_said_as_a_landmark(text: str, rcl: list) -> None:
    """ "before the hall turns right" says where the door is, by the hall's shape; the
    side is the bend's, not a turn to make."""
    assert _rcl(text) == rcl
