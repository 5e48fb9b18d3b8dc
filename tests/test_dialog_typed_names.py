"""A name the person gives is kept as typed, and found again however the parser hears it
(places/typed_names.py, readers/shape/sentences.name_symbols_of): a hyphen, an owner's
"'s", a particle such as "de", a word the corrector reads as another. Sentences written
for these tests, none from the eval corpora."""

from __future__ import annotations

from graph_sessions import rcl_pairs

from nlnav_cli.dialog.places.typed_names import as_typed, heard, same_heard
from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.readers.shape.sentences import name_symbols_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


def test_the_typed_span_of_a_name_is_found() -> None:
    assert as_typed("sala the juegos", "Take it to the sala de juegos, please") == (
        "sala de juegos"
    )
    assert as_typed("drop off bay", "park in the drop-off bay") == "drop-off bay"
    assert as_typed("pantry", "this is the pantry") == "pantry"  # nothing to restore


def test_names_are_compared_as_heard() -> None:
    assert heard("drop-off bay") == heard("the drop off bay")
    assert same_heard("drop off bay", ["start", "drop-off bay"]) == "drop-off bay"
    assert same_heard("bay", ["drop-off bay"]) is None  # one word alone: never


def test_a_piece_of_a_hyphenated_word_is_no_step() -> None:
    syms = name_symbols_of("this is the lift-up hatch", LEX)
    up = next(s for s in syms if s.text == "up")
    assert up.cls == "OTHER"


def test_a_contraction_is_not_a_misread_name() -> None:
    syms = name_symbols_of("this room isn't the pantry", LEX)
    assert "isn't" not in [s.text for s in syms]


def test_naming_with_a_hyphen_and_an_owner() -> None:
    assert naming_of("Lovely, this is the drop-off bay.", LEX, W.naming).names == ("drop off bay",)
    named = naming_of("this is Tess's den", LEX, W.naming)
    assert named is not None and named.names == ("tess den",)  # not "tess" and a "then"


def test_a_hyphenated_name_is_kept_and_found_again(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    reply = house_chat.handle("this is the drop-off bay, don't forget")
    assert rcl_pairs(reply) == [("save_location", "drop-off bay")]
    house_chat.handle("go back to where you started")
    back = house_chat.handle("head back to the drop off bay")
    assert rcl_pairs(back) == [("go_to_location", "drop-off bay")]
    assert back.question is None


def test_an_owner_and_a_dialect_word_in_a_name(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    reply = house_chat.handle("this is Tess's den")
    assert rcl_pairs(reply) == [("save_location", "tess's den")]
    house_chat.handle("go back to where you started")
    again = house_chat.handle("take the box to Tess's den")
    assert rcl_pairs(again) == [("go_to_location", "tess's den")]


def test_a_particle_in_a_new_place_is_kept(house_chat: Session) -> None:
    ask = house_chat.handle("go to the sala de juegos")
    assert rcl_pairs(ask) == [("go_to_location", "sala de juegos")]
    assert "sala de juegos" in ask.reply
    house_chat.handle("turn around")
    assert "sala de juegos" in house_chat.kb.names()


def test_a_person_asked_after_keeps_the_apostrophe(house_chat: Session) -> None:
    reply = house_chat.handle("take this to Mrs O'Neill")
    assert reply.question == "Where is O'Neill?"


def test_an_owner_named_in_a_room_still_answers_where_they_are(house_chat: Session) -> None:
    house_chat.handle("take the parcel to the captain")
    reply = house_chat.handle("Delivered. This room is the captain's cabin.")
    assert ("save_location", "captain") in rcl_pairs(reply)
