"""A name said apart from its naming: a name alone and a sentence that points back at it
("Boot room. That's what we call this."), a second name in a sentence of its own after
the naming ("This is the pantry. Larder, if you prefer."), and a name that ends in a
hedge or a cut-off preposition ("the loading bay like"). Sentences written for these
tests, none from the eval corpora (readers/namings/naming.py)."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


def _names(line: str) -> tuple[str, ...] | None:
    named = naming_of(line, LEX, W.naming)
    return None if named is None else named.names


@pytest.mark.parametrize(
    "line",
    ["Boot room. That's what we call this.", "Boot room. That is what this one is called."],
)
def test_a_name_alone_and_a_sentence_pointing_back(line: str) -> None:
    assert _names(line) == ("boot room",)


def test_a_second_name_in_a_sentence_of_its_own() -> None:
    assert _names("This is the pantry. Larder, if you prefer.") == ("pantry", "larder")


def test_a_name_then_a_step_is_no_second_name() -> None:
    assert _names("this is the pantry. Larder, then turn left") is None


@pytest.mark.parametrize(
    ("line", "name"),
    [("this is the loading bay like", "loading bay"), ("this is the snug for", "snug")],
)
def test_a_name_never_ends_in_a_hedge_or_a_preposition(line: str, name: str) -> None:
    assert _names(line) == (name,)


def test_the_second_name_is_found_later(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    house_chat.handle("This is the pantry. Larder, if you prefer.")
    house_chat.handle("go back to where you started")
    reply = house_chat.handle("Go to the larder.")
    assert rcl_pairs(reply) == [("go_to_location", "larder")]
    assert reply.question is None
