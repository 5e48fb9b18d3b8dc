"""A verb that handles a thing drives nowhere: "keep it tidy", "keep the noise down",
"switch the radio off". Its object is a thing (a pronoun, or an article or owner and a
noun no door or hallway is) and one word of how the thing is left follows it; beside a
naming it is an aside (readers/shape/route_free.py). "follow it down" and "keep the
wall on your left" stay ways. Sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.shape.route_free import is_route_free
from nlnav_cli.dialog.readers.shape.sentences import clauses_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


def _free(text: str) -> bool:
    return all(is_route_free(c, LEX, W.naming) for c in clauses_of(text, LEX))


@pytest.mark.parametrize(
    "text",
    ["Keep it tidy!", "keep the noise down", "switch the radio off", "keep my plants warm"],
)
def test_a_thing_handled_is_no_step(text: str) -> None:
    assert _free(text)


@pytest.mark.parametrize(
    "text",
    [
        "follow it down",  # "it" is the hallway: a way
        "keep the wall on your left",
        "leave the room",
        "keep going down",
        "take it to the den",
    ],
)
def test_a_way_stays_a_step(text: str) -> None:
    assert not _free(text)


def test_a_naming_with_a_thing_kept_only_names(house_chat: Session) -> None:
    house_chat.handle("go up the hall")
    reply = house_chat.handle("This is my wine cellar. Keep it dark!")
    assert rcl_pairs(reply) == [("save_location", "wine cellar")]
    assert reply.question is None
