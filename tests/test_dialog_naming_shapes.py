"""Naming the place here in more shapes: "you are in" with an adverb or a phrase of when,
"ur" for "you're", the room "you're in" said before its link, "this spot's called", an
ordinal inside a name, the name before "that's this one", a naming verb before a colon,
and "make a note of it" / "note it down" as requests to remember. Sentences written for
these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "name"),
    [
        ("You are currently in the laundry.", "laundry"),
        ("Good evening. You're presently in the games room.", "games room"),
        ("You're in the pantry at the moment.", "pantry"),
        ("you are in the library right now", "library"),
        ("ur in the music room atm", "music room"),
        ("The chamber you are sitting in is the vestry.", "vestry"),
        ("The room you're in is the snug.", "snug"),
        ("This corner's called the nook.", "nook"),
        ("This is the third bedroom.", "third bedroom"),
        ("The laundry, that's this one.", "laundry"),
        ("That is it, the boot room.", "boot room"),
        ("Label this spot: workshop 2.", "workshop 2"),
        ("Call this one: the parlour.", "parlour"),
        ("This is the scullery. Please make a note of it.", "scullery"),
        ("Okay, this is the sewing room. Write it down, note it down.", "sewing room"),
    ],
)
def test_a_naming_shape_names_the_place(line: str, name: str) -> None:
    named = naming_of(line, LEX, WORDS.naming)
    assert named is not None and named.names[0] == name, named


@pytest.mark.parametrize(
    "line",
    [
        "This is the second door.",  # a door counted, not a name
        "This is the first room on the left.",
        "You are in the second door on the right.",
        "Go left, that's the one.",  # a route beside "that's the one"
        "Make a left at the end.",  # "make a" before a step is no note
    ],
)
def test_a_route_or_a_description_is_no_naming(line: str) -> None:
    assert naming_of(line, LEX, WORDS.naming) is None


def test_a_place_said_with_a_phrase_of_when_is_known_by_its_name(house_chat: Session) -> None:
    reply = house_chat.handle("Hey. You're in the boot room at the moment, okay?")
    assert reply.question is None, reply.reply
    assert "boot room" in house_chat.kb.names()
    house_chat.handle("Go up the hall and into the first door on the left.")
    back = house_chat.handle("Lovely, now back to the boot room.")
    assert back.question is None, back.reply
    assert back.truth["region"] == "entrance"


def test_a_room_with_an_ordinal_in_its_name_is_remembered(house_chat: Session) -> None:
    house_chat.handle("Go up the hall and into the first door on the left.")
    reply = house_chat.handle("Lovely and bright. This is the third bedroom.")
    assert reply.question is None, reply.reply
    assert "third bedroom" in house_chat.kb.names()
