"""Words stretched for emphasis and sides said in brackets. Our own sentences."""

from __future__ import annotations

import pytest

from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.normalizing.brackets import sides_in_brackets
from nlnav_cli.language.text.normalizing.stretched import unstretched

_KNOWN = frozenset({"all", "right", "left", "around", "so", "too", "door", "go"})


@pytest.mark.parametrize(
    ("typed", "word"),
    [
        ("riiiiight", "right"),
        ("allllll", "all"),
        ("arooooound", "around"),
        ("soooo", "so"),
        ("tooooo", "too"),  # the double letter is tried before the single one
        ("dooooor", "door"),
        ("leeeefffffttt", "left"),
    ],
)
def test_a_stretched_word_is_the_word_known(typed: str, word: str) -> None:
    assert unstretched(typed, _KNOWN.__contains__) == word


@pytest.mark.parametrize("typed", ["zzzzz", "go", "hmmmm"])
def test_no_known_word_leaves_it_as_typed(typed: str) -> None:
    assert unstretched(typed, _KNOWN.__contains__) == typed


@pytest.mark.parametrize(
    ("words", "read"),
    [
        ("pass door ( right ) , then the next", "pass door on the right , then the next"),
        ("the bathroom ( on your left ) is next", "the bathroom on the left is next"),
        ("the bench ( left side ) then", "the bench on the left then"),
    ],
)
def test_a_bracketed_side_places_the_word_before(words: str, read: str) -> None:
    assert " ".join(sides_in_brackets(words.split(), load_lexicon())) == read


@pytest.mark.parametrize(
    "words",
    [
        "turn left ( your left , not mine )",  # the brackets say more than a side
        "( right ) go in",  # nothing before it to place
        ". ( left ) then",  # after a full stop: a side said alone
        "turn right ( right )",  # a side after a side: the same turn again
    ],
)
def test_other_brackets_are_left(words: str) -> None:
    assert sides_in_brackets(words.split(), load_lexicon()) == words.split()
