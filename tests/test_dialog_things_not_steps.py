"""Words that only look like steps: "one" said for a thing ("short one for the
newsletter", "the other one was ...") is no count of doors, and a call for attention
("listen up", "heads up") leads a line as "hang on" does (readers/shape/route_free.py,
the [naming] lead phrases). Sentences written for these tests, none from the eval
corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.readers.shape.route_free import is_route_free
from nlnav_cli.dialog.readers.shape.sentences import clauses_of
from nlnav_cli.dialog.words import default_words, meta_of
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


def _free(text: str) -> bool:
    return all(is_route_free(c, LEX, W.naming) for c in clauses_of(text, LEX))


@pytest.mark.parametrize("text", ["short one for the newsletter", "a big one, that"])
def test_one_said_for_a_thing(text: str) -> None:
    assert _free(text)


@pytest.mark.parametrize("text", ["pass one door", "take one left", "the next one on the left"])
def test_one_counted(text: str) -> None:
    assert not _free(text)


def test_where_asked_beside_an_aside_with_one() -> None:
    assert meta_of("Short one for the newsletter: where are you right now?", W) == "where"


def test_a_call_for_attention_leads_a_naming() -> None:
    naming = naming_of(
        "Heads up. This is the games room, crates marked GR go in here.", LEX, W.naming
    )
    assert naming is not None and naming.names == ("games room",)


def test_house_chat_answers_where_beside_an_aside(house_chat) -> None:
    reply = house_chat.handle("Short one for the newsletter: where are you right now?")
    assert rcl_pairs(reply) == [] and reply.question is None
