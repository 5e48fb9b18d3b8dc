"""A question tag is not a negation or a side; turning with the hall is its bend; an opening
said after another, with "after", places it. The sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.nlp import stop_words
from nlnav_cli.language.text.normalize import normalize
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("leave the room, no? then left", "leave the room ? then left"),
        ("take the first left, right? good", "take the first left ? good"),
        ("go to the end, right?", "go to the end , right ?"),  # no side yet: may ask the way
        ("is it the door on the right?", "is it the door on the right ?"),  # not said apart
    ],
)
def test_question_tags(text: str, words: str) -> None:
    got = normalize(text, load_lexicon(), stop_words())
    assert " ".join(got.words) == words


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (
            "back out of the room, no? and then go left",
            [["exit_room"], ["turn_left"]],
        ),
        (
            "head up and turn left with the corridor, then the first door on the right",
            [["down_hall_turn", "left"], ["count_doors_right", 1]],
        ),
        (
            "at the end go right, and then the door on the left, after the big gap on the right",
            [["down_hall_turn", "right"], ["count_doors_left", 1]],
        ),
    ],
)
def test_tags_bends_and_landmarks(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl
