"""A line that only states a fact is answered, not asked about: a clause led by its
subject with a verb after it ("my cousin plays the cello") names no place to go, even
while a question waits (readers/talk/chat.states_a_fact). A short answer that ends in a
verb is no place's name (directions._ends_as_a_name). Sentences written for these tests,
none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.readers.shape.sentences import typed_clauses_of
from nlnav_cli.dialog.readers.talk.chat import is_remark, states_a_fact
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
W = default_words()


@pytest.mark.parametrize(
    "line",
    [
        "my cousin plays the cello",
        "Honestly the printer jammed this morning",
        "she was a sailor once",
    ],
)
def test_a_stated_fact_is_a_remark(line: str) -> None:
    assert is_remark(line, LEX, W.naming, W.chat)


@pytest.mark.parametrize(
    "line",
    [
        "Greenhouse. Now.",  # a place said alone: where to go
        "the scullery",
        "you go left",  # said to the robot, with a step
        "the hallway bends left",  # a fact with a step in it is a way
    ],
)
def test_a_name_or_a_way_is_no_stated_fact(line: str) -> None:
    assert not all(states_a_fact(c, LEX, W.chat, W.naming) for c in typed_clauses_of(line, LEX))


def test_a_fact_is_answered_and_drives_nothing(house_chat: Session) -> None:
    reply = house_chat.handle("my cousin plays the cello")
    assert reply.question is None and rcl_pairs(reply) == []


def test_a_fact_while_a_question_waits_leaves_it_open(house_chat: Session) -> None:
    house_chat.handle("go to the scullery")
    reply = house_chat.handle("honestly the kettle broke yesterday")
    assert reply.question is None
    assert "kettle" not in reply.reply  # not taken for the scullery's name or a new place
    house_chat.handle("it's the first door on the left")
    assert "scullery" in house_chat.kb.names()


def test_a_going_after_a_failed_way_to_a_person_does_not_place_them(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    house_chat.handle("this is the sewing room")
    house_chat.handle("bring the scissors to Bartholomew")
    failed = house_chat.handle("he's upstairs: go up the hall and take the ninth door on the left")
    assert failed.question == "Where should I go from here?"
    house_chat.handle("go back to the sewing room")
    assert "bartholomew" not in house_chat.kb.names()


def test_a_request_said_after_a_fact_is_no_remark() -> None:
    assert not is_remark(
        "I've got a parcel for the attic, can you take it there?", LEX, W.naming, W.chat
    )


def test_a_fact_beside_the_way_is_not_asked_about(house_chat: Session) -> None:
    house_chat.handle("take the glasses to Mrs Hale")
    reply = house_chat.handle(
        "She's in the back room: straight up the hall, turn right at the top, go round the"
        " corner and it's the door on your left. You know, she used to be a baker."
    )
    assert reply.question is None
    assert ("save_location", "hale") in rcl_pairs(reply)
