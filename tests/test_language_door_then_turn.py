"""A door named and then taken: "first opening on your left, turn left and enter" is one
door, not two; where the door at the end is said ("the door facing you", "in front of
yer"); a new sentence's "At the end," places the order after it; and vowels spelt as said
("aht", "roond"). The sentences are our own."""

from __future__ import annotations

import pytest
from parsed_text import rcl_of as _rcl
from parsed_text import words_of as _words


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("Second opening on the right, a few metres on. Turn right and go in.",
      [["count_right", 2]]),
     ("the third door on your right is your office. Turn right and go through.",
      [["count_doors_right", 3]]),
     ("Up the hall. The first door on the left is your stop; turn left, in.",
      [["count_doors_left", 1]])],
)  # fmt: skip
def test_a_door_named_then_turned_into_is_one_door(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("take the first left, then turn left", [["count_left", 1], ["count_left", 1]]),
     ("right at the first opening. then right again.", [["count_right", 1], ["count_right", 1]]),
     ("go into the first left and go on through to the end",
      [["count_left", 1], ["go_down_hall"]])],
)  # fmt: skip
def test_a_turn_said_with_its_own_verb_or_again_is_another_turn(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("turn left at the end and keep going to the door facing you at the end. In you go.",
      [["down_hall_turn", "left"], ["cross_junction"]]),
     ("Left at the end, all the way. Door right in front of yer at the end, that's it.",
      [["down_hall_turn", "left"], ["cross_junction"]]),
     ],
)  # fmt: skip
def test_the_door_at_the_end(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


def test_doors_facing_each_other_are_not_a_door_ahead() -> None:
    text = "a few metres on there are two doors facing each other; take the one on your left"
    assert "cross_junction" not in [c[0] for c in _rcl(text)]


def test_a_new_sentence_opening_with_where_places_the_order_after_it() -> None:
    text = "Go past the door on your right and the door on your left. At the end, turn right."
    assert _rcl(text) == [["down_hall_turn", "right"]]


@pytest.mark.parametrize(
    ("text", "words"),
    [("go aht the door", "exit the door"),
     ("turn arahnd", "turn around"),
     ("go doon the hall", "go down the hall"),
     ("comot the room", "exit the room")],
)  # fmt: skip
def test_vowels_spelt_as_said(text: str, words: str) -> None:
    assert _words(text) == words


@pytest.mark.parametrize("word", ["book", "shah", "noon"])
def test_a_vowel_spelling_is_only_tried_on_a_word_nobody_knows(word: str) -> None:
    assert _words(f"go {word}") == f"go {word}"


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("The first door on your right, leave it. The second door on the right, go in.",
      [["count_doors_right", 2]]),
     ("down the hall, a door on the left, skip that one, the next door on the left is it",
      [["count_doors_left", 2]]),
     ("the first door on the left, take it", [["count_doors_left", 1]])],
)  # fmt: skip
def test_a_door_said_and_then_let_go_by_is_passed(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("go on through the crossing to the end of the hall and turn left",
      [["cross_junction"], ["down_hall_turn", "left"]]),
     ("up the hall past the first door on the left and go in the second one, right at the top",
      [["count_left", 2]]),
     ("tek the second left", [["count_left", 2]]),
     ("third door on the right, na dat one", [["count_doors_right", 3]])],
)  # fmt: skip
def test_crossings_ends_and_where_a_door_is(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl


@pytest.mark.parametrize(
    ("text", "rcl"),
    [("up the hall, the kitchen is the room on your right at the end", [["last_right", 1]]),
     ("go past the first door on the left and turn left into the second left door at the end",
      [["count_doors_left", 2]]),
     ("go to the end and turn left at the end", [["down_hall_turn", "left"]]),
     ("turn left into the wide doors, the only door on your left", [["count_doors_left", 1]]),
     ("take right, and the office is the door on your right hand side only",
      [["count_right", 1], ["count_doors_right", 1]]),
     ("head down the hall. lounge is the big opening on ya right near the end",
      [["count_wide_right", 1]])],
)  # fmt: skip
def test_a_door_placed_at_the_end_or_said_again(text: str, rcl: list) -> None:
    assert _rcl(text) == rcl
