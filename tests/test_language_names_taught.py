"""A name the person taught is theirs: the typo corrector never reads its words as others.
Sentences are our own."""

from __future__ import annotations

import pytest

from nlnav_cli.language.parser import names_taught, parse
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.rcl import queue_to_json


@pytest.mark.parametrize(
    ("text", "known", "rcl"),
    [
        ("go to the groom room", "groom room", [["go_to_location", "groom room"]]),
        ("take me back to the kids den", "kids den", [["go_to_location", "kids den"]]),
    ],
)
def test_a_taught_name_is_read_as_typed(text: str, known: str, rcl: list) -> None:
    assert queue_to_json(parse(text, known_places=[known]).rcl) == rcl


def test_untaught_the_same_words_are_corrected_as_before() -> None:
    assert queue_to_json(parse("go to the groom room").rcl) != [["go_to_location", "groom room"]]


def test_only_words_the_lexicon_has_no_meaning_for_are_kept() -> None:
    words = names_taught(frozenset({"the left wing", "grandma's den"}), load_lexicon())
    assert words == frozenset({"wing", "grandma", "den"})
