"""A naming verb late in a run-on clause typed without a stop: "this is sort of a den so
call it the den", "honestly we could call it the snug". The words before "call it" say
nothing of a route, so they are an aside and the name is the naming verb's
(readers/namings/naming.py). Sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


@pytest.mark.parametrize(
    ("line", "name"),
    [
        ("this is sort of a den so call it the den", "den"),
        ("honestly we could call it the snug", "snug"),
        ("this looks like a workshop haha name it the workshop", "workshop"),
        ("so cosy in here let us call this the nook", "nook"),
    ],
)
def test_the_late_naming_verb_gives_the_name(line: str, name: str) -> None:
    named = naming_of(line, LEX, W.naming)
    assert named is not None and named.names == (name,), named


@pytest.mark.parametrize(
    "line",
    [
        "turn left and call it the den",  # a step before it: the parser's line
        "go in the second door and name it the study",
    ],
)
def test_a_step_before_the_naming_verb_is_no_aside(line: str) -> None:
    assert naming_of(line, LEX, W.naming) is None


def test_the_name_is_kept_and_gone_back_to(house_chat: Session) -> None:
    house_chat.handle("go up the hall")
    reply = house_chat.handle("wow this is basically a racetrack lol call it the racetrack")
    assert rcl_pairs(reply) == [("save_location", "racetrack")]
    assert reply.question is None
    house_chat.handle("go back to where you started")
    again = house_chat.handle("now go to the racetrack")
    assert rcl_pairs(again) == [("go_to_location", "racetrack")]
    assert again.question is None
