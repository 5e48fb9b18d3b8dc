"""Beside thanks, a clause led by what it is about says how it went ("the tour went well",
"smooth ride"), not an order, though the parser hears a verb in it (readers/talk/chat.py);
a name said with "this one" beside it names the place here, and "next time" says when,
not the next door (readers/namings/naming.py, readers/shape/route_free.py). Sentences
written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.readers.talk.chat import is_thanks
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


@pytest.mark.parametrize(
    "line",
    ["Thanks, smooth ride.", "All the lights worked. Thanks.", "cheers, the tour went well"],
)
def test_how_it_went_beside_thanks(line: str) -> None:
    assert is_thanks(line, LEX, W.chat, W.naming)


@pytest.mark.parametrize(
    "line",
    ["thanks, now go left", "Thanks. Turn around.", "thanks, you go ahead", "Thanks, drive on"],
)
def test_an_order_beside_thanks(line: str) -> None:
    assert not is_thanks(line, LEX, W.chat, W.naming)


def test_a_name_with_this_one_beside_it() -> None:
    naming = naming_of("Box room, this one. Lamps.", LEX, W.naming)
    assert naming is not None and naming.names == ("box room",)


def test_next_time_is_when() -> None:
    naming = naming_of("this is the snug btw. shut the door next time", LEX, W.naming)
    assert naming is not None and naming.names == ("snug",)
    assert naming_of("this is the snug. next door on the left", LEX, W.naming) is None


def test_house_chat_answers_how_it_went(house_chat) -> None:
    reply = house_chat.handle("Thanks, smooth ride.")
    assert rcl_pairs(reply) == [] and reply.question is None
    reply = house_chat.handle("Box room, this one. Lamps.")
    assert rcl_pairs(reply) == [("save_location", "box room")] and reply.question is None
