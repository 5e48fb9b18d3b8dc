"""Words typed without their spaces are cut into the fewest, most familiar words; a typo
of one word, a rare word and a word of the lexicon stay whole."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.run_together import split_run_together
from nlnav_cli.rcl import queue_to_json

_ROUTE = frozenset({"go", "up", "hall", "left", "door", "turn"})
_KNOWN = _ROUTE | {"the", "in", "on", "your", "no", "here"}  # with function words
_REAL = _KNOWN | {"hallway", "goup", "study", "th", "ed"}
_NO_SHORT_FORMS: frozenset[str] = frozenset()


def _split(token: str) -> list[str] | None:
    known, short, route = _KNOWN.__contains__, _NO_SHORT_FORMS.__contains__, _ROUTE.__contains__
    return split_run_together(token, known, _REAL, short, route, _KNOWN)


@pytest.mark.parametrize(
    ("token", "words"),
    [("goupthehall", ["go", "up", "the", "hall"]),  # "goup" is a word too: fewer known wins
     ("turnleft", ["turn", "left"]),
     ("thestudyonyourleft", ["the", "study", "on", "your", "left"]),
     ("the2nddooronyourleft", ["the", "2nd", "door", "on", "your", "left"]),
     ("nodoorhere", ["no", "door", "here"])],
)  # fmt: skip
def test_a_run_of_words_is_cut_into_them(token: str, words: list[str]) -> None:
    assert _split(token) == words


@pytest.mark.parametrize(
    "token",
    ["hallway",  # a word of its own
     "hallwy",  # a typo: "hall" and a fragment
     "gouphtehall",  # letters no word covers
     "studystudy",  # no known word in the cut
     "thed",  # too short to be a run of words
     "doorno",  # two words, not both of the route
     "okafor"],  # a name: "ok", "a", "for" has no word of the route
)  # fmt: skip
def test_a_word_or_a_typo_stays_whole(token: str) -> None:
    assert _split(token) is None


def test_a_short_form_costs_more_than_two_plain_words() -> None:
    known = frozenset({"do", "not", "go", "past", "it", "and"})
    short = {"dont"}.__contains__
    words = known | {"nt"}  # "do nt" allowed, so only the costs choose
    split = split_run_together("dontgopastit", known.__contains__, words, short, None, words)
    assert split == ["dont", "go", "past", "it"]


@pytest.mark.parametrize(
    ("text", "standard"),
    [("goupthehallandtakethe2nddooronyourleft", "go up the hall and take the 2nd door on the left"),
     ("turnaroundandgooutthedoor,thenturnright", "turn around and go out the door, then right"),
     ("attheendturnleft,firstdooronyourright", "at the end turn left, first door on your right")],
)  # fmt: skip
def test_directions_typed_without_spaces_mean_the_same(text: str, standard: str) -> None:
    assert queue_to_json(parse(text).rcl) == queue_to_json(parse(standard).rcl)
    assert parse(text).rcl
