"""A going to a named place that the parser reads as a vague step ("would you kindly
proceed to the library", "now the box room"): it is a go-to, asked about when the place
is new; a step with a side, a count or an end stays a step. Sentences written for these
tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.pending import pending_place
from nlnav_cli.dialog.session import Session


@pytest.mark.parametrize(
    ("line", "place"),
    [
        ("It would be lovely if you could proceed to the library.", "library"),
        ("cheers. now the box room", "box room"),
        ("ok. now the front lounge", "front lounge"),
    ],
)
def test_a_going_read_as_a_vague_step_is_a_going(
    house_chat: Session, line: str, place: str
) -> None:
    r = house_chat.handle(line)
    assert rcl_pairs(r) == [("go_to_location", place)]
    assert r.question is not None
    assert house_chat.truth()["region"] == "entrance"


@pytest.mark.parametrize(
    "line",
    ["go down the hall to the end", "walk forward two metres to the wall"],
)
def test_a_step_with_an_end_or_a_distance_stays_a_step(house_chat: Session, line: str) -> None:
    r = house_chat.handle(line)
    assert not any(c[0] == "go_to_location" for c in rcl_pairs(r))


def test_a_statement_after_now_is_no_going(house_chat: Session) -> None:
    r = house_chat.handle("now the kitchen is dark")
    assert not any(c[0] == "go_to_location" for c in rcl_pairs(r))


def test_why_after_a_new_place_is_no_part_of_its_name(house_chat: Session) -> None:
    r = house_chat.handle("go to the laundry because dad needs his socks")
    assert rcl_pairs(r) == [("go_to_location", "laundry")]
    assert r.question is not None


def test_a_known_going_is_no_answer_to_the_question_waiting(house_chat: Session) -> None:
    house_chat.handle("take the second door on the left")
    house_chat.handle("this is the snug")
    house_chat.handle("turn around and go down the hall")
    assert house_chat.handle("go to the laundry").question is not None
    r = house_chat.handle("go back to the snug")
    assert rcl_pairs(r) == [("go_to_location", "snug")]
    assert house_chat.kb.lookup("laundry") is None  # not saved where the snug is
    assert pending_place(house_chat.pending) is None  # the person moved on
