"""Sentences beside a route that say no step are not asked about (issue 14, class 1): their
unknown words could not change the route. On the route-graph rig; sentences written for
these tests, none from the eval corpora."""

from __future__ import annotations

from dataclasses import replace

import pytest

from nlnav_cli.dialog.readers.talk.asides import without_asides
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "door"),
    [
        ("Beginning of inspection. Drive up the corridor, enter the third door on the left.", "L3"),
        ("Well now, sprightly robot. Go up the corridor into the second door on your right.", "R2"),
    ],
)
def test_a_framing_sentence_with_unknown_words_is_not_asked_about(
    office_chat: Session, line: str, door: str
) -> None:
    reply = office_chat.handle(line)
    assert reply.question is None, reply.reply
    assert office_chat.truth()["region"] == door


def test_an_unknown_word_in_a_sentence_with_a_step_is_never_set_aside() -> None:
    line = "Morning, team. Zigzag up the corridor, then the third door on the left."
    parsed = replace(parse(line), unknown=("zigzag",))  # as if the parser had not known it
    assert without_asides(line, parsed, LEX, WORDS.naming, parse) is None


def test_the_set_aside_reading_is_used_only_when_it_understands_everything() -> None:
    line = "Beginning of inspection. Go up the corridor and then the wobbly one."
    parsed = replace(parse(line), unknown=("inspection", "wobbly"))
    trimmed = without_asides(line, parsed, LEX, WORDS.naming, parse)
    assert trimmed is None or not trimmed[0].unknown


def test_a_place_said_beside_the_route_is_never_dropped() -> None:
    line = "Grab the wodget from the pantry. Go up the corridor, second door on the right."
    parsed = parse(line)
    trimmed = without_asides(line, parsed, LEX, WORDS.naming, parse)
    if trimmed is not None:
        places = [(c.name, c.arg) for c in parsed.rcl if c.name == "go_to_location"]
        assert places == [(c.name, c.arg) for c in trimmed[0].rcl if c.name == "go_to_location"]
