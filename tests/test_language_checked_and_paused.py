"""A side said again to be sure, an ellipsis typed inside a phrase, and a slip fixed with a
star. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.normalizing.checked import pauses_in_phrases, sides_checked
from nlnav_cli.language.text.normalizing.starred import starred_fixes
from tests.parsed_text import rcl_of


@pytest.mark.parametrize(
    ("words", "read"),
    [
        ("turn right - yes , right - then", "turn right then"),
        ("turn right , yeah right , then", "turn right , then"),
        ("the door on the left ( the left , not right )", "the door on the left"),
    ],
)
def test_a_side_checked_is_said_once(words: str, read: str) -> None:
    assert " ".join(sides_checked(words.split(), load_lexicon())) == read


@pytest.mark.parametrize(
    "words",
    [
        "turn right , right again",  # a second turn
        "turn right - yes , left",  # another side: a correction, not a check
        "on the left ( the right , not left )",  # the brackets say the other side
    ],
)
def test_other_sides_are_kept(words: str) -> None:
    assert sides_checked(words.split(), load_lexicon()) == words.split()


@pytest.mark.parametrize(
    ("words", "read"),
    [
        ("the second . . . door", "the second door"),
        ("door . . . on the right", "door on the right"),
        ("go to the . . . end", "go to the end"),
        ("turn around first . . . go out", "turn around first . . . go out"),
        ("go to the . . . no , right", "go to the . . . no , right"),
        ("that is one . . . keep going", "that is one . . . keep going"),
    ],
)
def test_an_ellipsis_inside_a_phrase_is_a_pause(words: str, read: str) -> None:
    assert " ".join(pauses_in_phrases(words.split(), load_lexicon())) == read


def test_a_trailing_typist_is_read_whole() -> None:
    text = "out the door... then right... and the third... door... on the left"
    assert rcl_of(text) == [["exit_room"], ["turn_right"], ["count_doors_left", 3]]


@pytest.mark.parametrize(
    ("text", "read"),
    [
        ("turn rigth *right and go", "turn right and go"),
        ("then lefy. *left.", "then left."),
        ("the thrid door *third on the left", "the third door on the left"),
        ("turn right *right", "turn right"),
        ("* out * left", "* out * left"),  # bullets: a star and a space
        ("Out, left. *Up to the end, left* again.", "Out, left. Up to the end, left* again."),
    ],
)
def test_a_starred_word_fixes_the_slip_before_it(text: str, read: str) -> None:
    assert starred_fixes(text) == read


def test_a_starred_fix_is_no_second_step() -> None:
    assert rcl_of("Leave the room and turn rihgt. *right. Then the first door on the left.") == [
        ["exit_room"],
        ["turn_right"],
        ["count_doors_left", 1],
    ]
