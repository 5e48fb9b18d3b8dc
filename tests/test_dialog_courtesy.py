"""Courtesy and remarks are answered, never asked about and never driven (issue 14, class 1:
"questions are asked only where a careful person would ask"). On the route-graph rig;
sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest

from nlnav_cli.dialog.readers.shape.sentences import typed_clauses_of
from nlnav_cli.dialog.readers.talk.chat import is_remark, is_thanks
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


def _still(session: Session, line: str) -> str:
    """The reply to ``line``, checking it neither moved the robot nor asked anything."""
    before = session.truth()
    reply = session.handle(line)
    after = session.truth()
    assert reply.question is None, (line, reply.reply)
    assert (before["x"], before["y"], before["yaw"]) == (after["x"], after["y"], after["yaw"])
    assert not reply.rcl, (line, reply.rcl)
    return reply.reply


@pytest.mark.parametrize(
    "line",
    [
        "Thanks a lot, old fellow.",  # "fellow" corrected to "follow": no step
        "Tak! Many thanks.",  # "tak" corrected to "take"
        "cheers, good night again",  # "again" beside thanks repeats the thanks
        "thanks, sorry again for the bother",
        "Thank you. Adore you, robot.",  # an unknown verb said to the robot: a remark
        "Kiitos!",  # thanks in another language
        "Mahalo nui!",
        "Ta, love, must run now, loads of errands.",  # the speaker has to leave
        "Thanks! I have to head off, the bus is due.",
    ],
)
def test_thanks_is_answered_as_thanks(house_chat: Session, line: str) -> None:
    assert _still(house_chat, line) == "You're welcome."


def test_a_typo_made_step_is_the_typed_word_in_the_courtesy_reading() -> None:
    said = [s.text for c in typed_clauses_of("Thanks, fine fellow.", LEX) for s in c]
    assert "fellow" in said and "follow" not in said


@pytest.mark.parametrize(
    "line",
    [
        "Thanks. Now cartwheel.",  # an order it cannot follow: asked
        "cheers, go left",  # a step: driven
        "thanks, gotta go left now",  # leaving said with a side: a step
        "cheers, now I have to go to the kitchen",  # leaving to a place: a going
    ],
)
def test_thanks_beside_a_step_or_a_place_is_not_only_thanks(line: str) -> None:
    assert not is_thanks(line, LEX, WORDS.chat, WORDS.naming)


def test_thanks_beside_a_step_still_drives(house_chat: Session) -> None:
    reply = house_chat.handle("cheers, now turn left")
    assert [c[0] for c in reply.rcl] == ["turn_left"]


@pytest.mark.parametrize(
    "line",
    [
        "Are you there? Oh well, I guess you cannot hear me. Whatever.",
        "Did it work? I hope so.",
    ],
)
def test_a_remark_with_no_step_and_no_name_is_answered(house_chat: Session, line: str) -> None:
    assert is_remark(line, LEX, WORDS.naming)
    _still(house_chat, line)


@pytest.mark.parametrize(
    "line",
    [
        "Pantry.",  # may be where to go: asked
        "the snug",  # an article and a word: the shape of a name
        "now cartwheel",  # an order the robot does not know
        "Lounge. Quickly.",
    ],
)
def test_what_may_be_a_place_or_an_order_is_no_remark(line: str) -> None:
    assert not is_remark(line, LEX, WORDS.naming)


def test_a_remark_while_a_question_waits_takes_nothing_back(house_chat: Session) -> None:
    house_chat.handle("go to the pantry")
    reply = house_chat.handle("Are you there? Oh well, I guess you cannot hear me. Whatever.")
    assert "not the" not in reply.reply


def test_a_short_answer_of_punctuation_names_no_place(house_chat: Session) -> None:
    house_chat.handle("take this cup to Rosalind")
    reply = house_chat.handle("Ready? Good.")
    assert "'?'" not in reply.reply and " ? " not in reply.reply
    assert "rosalind" not in {str(n).lower() for n in house_chat.kb.names()}


def test_a_place_said_twice_over_is_one_name(house_chat: Session) -> None:
    house_chat.handle("take this scarf to Odile. To Odile.")
    reply = house_chat.handle("She's in the laundry. The laundry.")
    assert "the laundry is" in reply.reply and "laundry the laundry" not in reply.reply
