"""A sentence beside a naming is an aside when it is one as the person typed it: the typo
corrector may make a unit or a step of a word there ("otters" -> "meters"), and the
naming must not be lost to it (readers/namings/naming.py, shape/sentences.typed_symbols_of).
The name itself is still read as corrected. Sentences written for these tests, none from
the eval corpora."""

from __future__ import annotations

from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.readers.shape.sentences import symbols_of, typed_symbols_of
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()
LINE = "Cheers. Tell her the otters are asleep. And this room's the otter kitchen, remember it."


def test_typed_symbols_match_one_for_one() -> None:
    corrected, typed = symbols_of(LINE, LEX), typed_symbols_of(LINE, LEX)
    assert len(corrected) == len(typed)
    assert "meters" in [s.text for s in corrected]  # what the corrector made of it
    assert "otters" in [s.text for s in typed] and "meters" not in [s.text for s in typed]


def test_a_naming_beside_a_corrected_aside() -> None:
    naming = naming_of(LINE, LEX, W.naming)
    assert naming is not None and naming.names == ("otter kitchen",)


def test_a_step_typed_beside_a_naming_is_still_a_step() -> None:
    assert naming_of("this is the den. then turn left", LEX, W.naming) is None


def test_house_chat_names_the_place(house_chat) -> None:
    reply = house_chat.handle(LINE)
    assert rcl_pairs(reply) == [("save_location", "otter kitchen")]
    assert reply.question is None
