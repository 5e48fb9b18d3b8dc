"""How a phrase is said, not which phrase: a lexicon phrase led by a verb is found in its -ing
and past forms; "right" after a door just placed says where that door is; a side restated in
another word is one turn; a side spelt by ear is read in a side's slot. The sentences are our
own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.inflect import verb_forms
from nlnav_cli.rcl import queue_to_json


@pytest.mark.parametrize(
    ("verb", "forms"),
    [("go", {"going", "went", "gone"}), ("step", {"stepping", "stepped"}),
     ("move", {"moving", "moved"}), ("carry", {"carrying", "carried"}),
     ("head", {"heading", "headed"}), ("pass", {"passing", "passed"})],
)  # fmt: skip
def test_verb_forms(verb: str, forms: set[str]) -> None:
    assert verb_forms(verb, {"go": ("went", "gone")}) == forms


def test_the_third_person_is_no_form_of_a_command() -> None:
    assert "turns" not in verb_forms("turn", {})  # "the hall turns round": the hall's


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("After turning round and going out of the study, take the second left.",
      [["turn_around"], ["exit_room"], ["count_left", 2]]),
     ("it's the third door on the right, right at the end of the corridor",
      [["count_doors_right", 3]]),
     ("go along the corridor, right at the end, then the first door on the left",
      [["down_hall_turn", "right"], ["count_doors_left", 1]]),  # no door placed: a turn
     ("go right down to the far end and stop", [["go_down_hall"], ["stop"]]),
     # the same side in another word restates it: one turn
     ("leave the room, then sharp right, starboard, and the second door on the left",
      [["exit_room"], ["turn_right"], ["count_doors_left", 2]]),
     ("take the first left, port side, and go to the end", [["count_left", 1], ["go_down_hall"]]),
     # a side spelt by ear, where only a side can stand
     ("go out and turn write, it's the third door on your write",
      [["exit_room"], ["turn_right"], ["count_doors_right", 3]]),
     # round with a side is round a corner, not a U-turn
     ("go to the end and round to the right, then the second door on your left",
      [["down_hall_turn", "right"], ["count_doors_left", 2]]),
     # a message that opens with "Right," and a way to go says "okay", not a side
     ("Right, lad, along the passage and into the second door on your right",
      [["count_doors_right", 2]]),
     ("Right, everybody, we go to the end and turn left", [["down_hall_turn", "left"]]),
     ("Right, then the first door on the left", [["count_right", 1], ["count_doors_left", 1]]),
     # round to the door and out of it, said after turning round, is that same turn
     ("turn round and head back out through the door behind you, then go left",
      [["turn_around"], ["exit_room"], ["turn_left"]]),
     ("spin around, go back out the door and take the second right",
      [["turn_around"], ["exit_room"], ["count_right", 2]]),
     # a turn right after leaving a room is made in the hallway
     ("leave the room and go right, then the third door on the left",
      [["exit_room"], ["turn_right"], ["count_doors_left", 3]]),
     # a drive to a place with its length said after: the place decides; along a hall, the
     # length says how far
     ("head up to the junction, roughly 12 metres, and go left", [["count_halls_left", 1]]),
     ("walk down the corridor, about 4 m, and turn right", [["move_forward", 4.0], ["turn_right"]]),
     # where the door just chosen is, by a corner, is no step round it
     ("at the end go left; the bathroom is the second door on your right, just after the bend",
      [["down_hall_turn", "left"], ["count_doors_right", 2]]),
     # the doors a side hallway comes after place it; they are no count of their own
     ("take the passage on your left, the one after the third door on the left",
      [["count_halls_left", 1]]),
     ("go over the junction; the library is the first door on the right, just after you cross",
      [["cross_junction"], ["count_doors_right", 1]]),
     # doors passed on each side: so many on each; a hallway counts hallways only
     ("walk on past three doors on each side, then the next door on the right",
      [["count_doors_right", 4]]),
     ("drive past all the doors on both sides to the end, then go right",
      [["down_hall_turn", "right"]]),
     ("go past two doors on the left and take the first hallway on the left",
      [["count_halls_left", 1]]),
     # "not that one" after an opening is said: it is passed, and "turn right" after the
     # door chosen on the right is the turn into it
     ("a door on your left... that's not it. the next door on the left, in you go",
      [["count_doors_left", 2]]),
     ("door on the right, nope, not that one. next door on the right! turn right!",
      [["count_doors_right", 2]]),
     ("it's the fourth door on the right, the one that comes just after the third on the left",
      [["count_doors_right", 4]]),
     ("take the second right, after enter in the first door of the left",
      [["count_right", 2], ["count_doors_left", 1]]),  # a learner's "afterwards": a step
     # a hallway "that crosses" is a crossing
     ("keep going till you meet a hallway that crosses this one, then turn right",
      [["count_halls_right", 1]]),
     # out of a place, with no verb, leaves it
     ("turn round, out of the bedroom, and left",
      [["turn_around"], ["exit_room"], ["turn_left"]]),
     ("out into the corridor and take the first right", [["exit_room"], ["count_right", 1]]),
     ("spin round and out of the study, go right down to the bend",
      [["turn_around"], ["exit_room"], ["down_hall_turn", "right"]]),  # out of a door: a side
     # where along the hall the door just chosen is: no step of its own
     ("take the third door on the right, at the top before the wall.", [["count_doors_right", 3]]),
     ("the first door on your left, right at the start of the corridor",
      [["count_doors_left", 1]]),
     ("take the first door on the left. at the end, turn right",
      [["count_doors_left", 1], ["down_hall_turn", "right"]]),  # where the next step is
     # the hall's own way, said with a pronoun for it, is a bend
     ("follow the corridor, it goes to the right, then the first door on your left",
      [["down_hall_turn", "right"], ["count_doors_left", 1]]),
     ("go along the hall, he turns to the left, and go until the end",
      [["down_hall_turn", "left"], ["go_down_hall"]]),
     ("in the hall go left, first door on the right",
      [["turn_left"], ["count_doors_right", 1]]),  # an order, not the hall's way
     # "one of the doors" is any one of them, no count
     ("turn round and go out through one of the doors, then turn left",
      [["turn_around"], ["exit_room"], ["turn_left"]]),
     ("go two doors down and it's on the right", [["count_doors_right", 2]]),
     # a distance said of the door just chosen places it; it is no drive past it
     ("the library is the second door on your right, about eight metres along",
      [["count_doors_right", 2]]),
     ("take the first right, then go forward 3 metres",
      [["count_right", 1], ["move_forward", 3.0]]),
     ("drive to the end of the corridor, roughly 12 m. turn left",
      [["down_hall_turn", "left"]]),  # how far the end is
     ("the big open bit on your left", [["count_wide_left", 1]]),
     # the opening on the other wall, said with "across from" or "facing", places the door
     ("the lab is the second door on your left, across from a door on the right",
      [["count_doors_left", 2]]),
     ("go into the door on the right, the one facing the corridor on the left",
      [["count_doors_right", 1]]),
     ("take the first door on the left, then the door opposite on the right",
      [["count_doors_left", 1], ["count_doors_right", 1]]),  # "then": the next step
     # a learner's "leave" of a counted door leaves it behind
     ("leave the first door on your right, enter the second door on the right",
      [["count_doors_right", 2]]),
     ("leave the room and turn left", [["exit_room"], ["turn_left"]]),
     # British ordinals
     ("it's the next but one door on the left", [["count_doors_left", 2]]),
     ("the last but one room on the right", [["last_right", 2]])],
)  # fmt: skip
def test_how_it_is_said(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl


@pytest.mark.parametrize(
    ("text", "rcl", "persons"),
    [("Would you be so kind as to bring this letter to Frau Weber?",
      [["go_to_location", "weber"]], ("weber",)),
     ("your job is to deliver this box to the boss", [["go_to_location", "boss"]], ("boss",)),
     ("bring this to Jin", [["go_to_location", "jin"]], ("jin",)),  # "jin" tagged a verb
     ("Take the other letter to Mrs. Ito too.", [["go_to_location", "ito"]], ("ito",)),
     ("go to Mrs. Ito", [["go_to_location", "ito"]], ("ito",)),  # as the errand named her
     ("Now take it back to Grandpa's bedroom.", [["go_to_location", "grandpa bedroom"]], ()),
     ("Go to Dr. Ruiz's office please", [["go_to_location", "doctor ruiz office"]], ())],
)  # fmt: skip
def test_errands_and_people(text: str, rcl: list, persons: tuple) -> None:
    got = parse(text)
    assert queue_to_json(got.rcl) == rcl and got.persons == persons


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("This corridor is the east wing.", [["save_location", "east wing"]]),
     ("yes, this is the pantry", [["save_location", "pantry"]]),
     ("This spot right here is the charging corner.", [["save_location", "charging corner"]]),
     ("The name of this room is the archive.", [["save_location", "archive"]]),
     ("Thanks, that's everything.", [])],
)  # fmt: skip
def test_naming(text: str, rcl: list) -> None:
    assert queue_to_json(parse(text).rcl) == rcl


def test_only_saying_it_got_there_is_an_acknowledgement() -> None:
    for text in ("Great, that's the one.", "perfect, that is exactly the room", "yes that's it!"):
        got = parse(text)
        assert got.courtesy and not got.rcl and not got.unknown, text
    assert parse("that is the kitchen").rcl  # a naming, not an acknowledgement
