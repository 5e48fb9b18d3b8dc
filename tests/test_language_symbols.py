"""Arrows and pictures typed for words. The sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.symbols import symbols_to_words
from tests.parsed_text import rcl_of, words_of

WORDS = load_lexicon().symbol_words


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("the 2nd \U0001f6aa on ur \u2b05\ufe0f", "the 2nd door on your left"),
        ("turn right \u27a1\ufe0f now", "turn right now"),  # beside its own word: once
        ("\u2b06\ufe0f\u2b06\ufe0f up the hall", "forward up the hall"),  # repeated: once
        ("\u21bb turn around, out", "turn around , out"),
        ("the door on the \u2192", "the door on the right"),  # a side where one goes
        ("out \u2192 left \u2192 in", "out then left then in"),  # elsewhere it is "then"
    ],
)
def test_symbols_become_their_words_once(text: str, words: str) -> None:
    assert words_of(text) == words


def test_text_without_symbols_is_unchanged() -> None:
    assert symbols_to_words("go up the hall", WORDS) == "go up the hall"


def test_a_route_in_arrows_drives() -> None:
    text = "\U0001f504 out the \U0001f6aa, \u27a1\ufe0f, then 2nd \U0001f6aa on ur \u2b05\ufe0f"
    assert rcl_of(text) == [
        ["turn_around"],
        ["exit_room"],
        ["turn_right"],
        ["count_doors_left", 2],
    ]


RIGHT, LEFT, ROUND = "\u27a1\ufe0f", "\u2b05\ufe0f", "\U0001f504"


@pytest.mark.parametrize(
    ("text", "rcl"),
    [
        (f"up the hall a bit {LEFT} 2nd door on the left", [["count_doors_left", 2]]),
        (f"{RIGHT} the third door on your right, go in", [["count_doors_right", 3]]),
        (
            f"{ROUND} turn around {RIGHT} out the door {RIGHT} turn right {LEFT} 2nd door on "
            "the left",
            [["turn_around"], ["exit_room"], ["turn_right"], ["count_doors_left", 2]],
        ),
    ],
)
def test_an_arrow_before_a_step_that_says_its_side_is_a_picture(text: str, rcl: list) -> None:
    assert rcl_of(text) == rcl


def test_an_arrow_before_a_step_of_its_own_is_still_a_turn() -> None:
    rcl = rcl_of(f"up the hall {RIGHT} then the second door on the left")
    assert any(c[0].endswith("right") for c in rcl) and rcl[-1] == ["count_doors_left", 2]
