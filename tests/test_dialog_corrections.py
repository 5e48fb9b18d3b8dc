"""The dialog hears what a person means by the start, a closing, a name taken back, an
errand said without a verb, a person linked to a room, and a description of where a
person is (dialog9). Sentences are our own; the route-graph rig keeps these fast."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from nlnav_cli.dialog.session import Session
from nlnav_cli.eval.graph_rig import GraphRig


def _session(world: str = "house", kb_path: Path | None = None) -> Session:
    return Session(
        world,
        "start",
        kb_path=kb_path,
        memory_only=kb_path is None,
        rig=GraphRig(world, "start", "waffle_pi"),
    )


@pytest.fixture
def house() -> Iterator[Session]:
    s = _session()
    yield s
    assert s.internal_errors == []
    s.close()


@pytest.mark.parametrize(
    "said",
    [
        "Now kindly return to your point of departure",
        "head back to your initial position please",
        "return to base",
        "take me back to the original spot",
        "ok, back to square one",
    ],
)
def test_other_ways_of_saying_the_start(house: Session, said: str) -> None:
    house.handle("enter the first door on the left")
    r = house.handle(said)
    assert r.rcl == (("go_to_location", "start"),), r.reply
    assert house.pending is None


def test_a_place_named_with_a_start_word_is_not_the_start_when_it_is_known(
    house: Session,
) -> None:
    house.handle("enter the first door on the left")
    house.handle("this is the departure lounge")
    house.handle("go back to the start")
    r = house.handle("go to the departure lounge")
    assert r.rcl == (("go_to_location", "departure lounge"),)


@pytest.mark.parametrize(
    "said",
    [
        "That's plenty for today.",
        "Thanks. That's me sorted for the morning.",
        "ok that is enough for now",
        "Great, that's us done with the tour!",
    ],
)
def test_a_closing_is_not_saved_as_a_place(house: Session, said: str) -> None:
    house.handle("enter the first door on the left")
    r = house.handle(said)
    assert r.rcl == (), r.reply
    assert house.kb.names() == ["start"]


@pytest.mark.parametrize(
    ("said", "saved"),
    [
        ("this is the office for my team", "office for my team"),
        ("that's the kitchen", "kitchen"),
        ("it's reception", "reception"),
    ],
)
def test_a_name_after_that_is_still_a_name(house: Session, said: str, saved: str) -> None:
    house.handle("enter the first door on the left")
    r = house.handle(said)
    assert r.rcl == (("save_location", saved),)


@pytest.mark.parametrize(
    ("correction", "left"),
    [
        ("sorry, that's not the kitchen, it's the pantry", ["start", "hall", "pantry"]),
        ("this is the pantry, not the kitchen", ["start", "hall", "pantry"]),
        ("no wait, this room isn't the kitchen", ["start", "hall"]),
        ("oops. it is not the kitchen.", ["start", "hall"]),
    ],
)
def test_a_name_taken_back_is_forgotten_and_nothing_else(
    tmp_path: Path, correction: str, left: list[str]
) -> None:
    kb = tmp_path / "places.json"
    s = _session(kb_path=kb)
    try:
        s.handle("go down the hall")
        s.handle("this is the hall")
        s.handle("go back to the start")
        s.handle("enter the first door on the left")
        s.handle("this room is the kitchen")
        r = s.handle(correction)
        assert sorted(s.kb.names()) == sorted(left), r.reply
        assert "forgotten the kitchen" in r.reply
    finally:
        s.close()
    again = _session(kb_path=kb)  # the file forgot it too
    try:
        assert sorted(again.kb.names()) == sorted(left)
    finally:
        again.close()


def test_a_name_taken_back_elsewhere_keeps_the_place(house: Session) -> None:
    house.handle("enter the first door on the left")
    house.handle("this is the kitchen")
    house.handle("go back to the start")
    r = house.handle("this is not the kitchen")
    assert "kitchen" in house.kb.names()  # saved elsewhere: this place just is not it
    assert r.rcl == ()
    r = house.handle("go to the start, not the kitchen")
    assert "kitchen" in house.kb.names()
