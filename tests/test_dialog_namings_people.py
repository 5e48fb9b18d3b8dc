"""The dialog hears a place named in other shapes, a person said where they are, and thanks
it cannot fully read (dialog10). Sentences are our own; the route-graph rig keeps these
fast."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from graph_sessions import graph_session

from nlnav_cli.dialog.session import Session


@pytest.fixture
def house() -> Iterator[Session]:
    s = graph_session()
    yield s
    assert s.internal_errors == []
    s.close()


@pytest.mark.parametrize(
    ("said", "name"),
    [
        ("This cabin is the galley.", "galley"),  # any noun may be the kind pointed at
        ("Right. This cubicle's the print corner.", "print corner"),
        ("Mark this cubicle as the quiet zone, please.", "quiet zone"),
        ("this room is known as the snug", "snug"),  # "known as" says a name comes
        ("This hall is to be called the gallery.", "gallery"),
        ("This corner near the window is the reading nook.", "reading nook"),
        ("I'd like it noted that this room is the library.", "library"),
        ("For the avoidance of doubt, I declare that this is the map room.", "map room"),
    ],
)
def test_a_place_named_in_other_shapes(house: Session, said: str, name: str) -> None:
    r = house.handle(said)
    assert r.rcl == (("save_location", name),), r.reply
    assert r.question is None


@pytest.mark.parametrize("said", ["this food is the best", "this way is quicker"])
def test_what_is_not_a_kind_of_place_pointed_at(house: Session, said: str) -> None:
    r = house.handle(said)
    assert r.rcl == (), r.reply


def test_a_noun_with_no_name_after_it_is_the_name(house: Session) -> None:
    r = house.handle("call this kitchen")  # not "this kitchen" pointed at and no name
    assert r.rcl == (("save_location", "kitchen"),)


def test_a_framing_with_a_step_in_it_is_not_a_naming(house: Session) -> None:
    r = house.handle("turn left so that this is the room behind you")
    assert not any(name == "save_location" for name, *_ in r.rcl), r.rcl


@pytest.mark.parametrize(
    ("errand", "person"),
    [
        ("take this parcel to Amara Singh", "amara singh"),  # a first and last name
        ("could you bring this to Jonas Berg?", "jonas berg"),
        ("Take this mug to my flatmate Ines.", "ines"),  # who they are, then the name
        ("Please carry this box to the porter, Mr. Lund.", "lund"),
        ("bring the lead to Pepper's walker, Saoirse", "saoirse"),
        ("take this pop to my cousin Ravi", "ravi"),  # "pop" is the thing, no step
    ],
)
def test_an_errand_to_a_named_person_asks_where_they_are(
    house: Session, errand: str, person: str
) -> None:
    r = house.handle(errand)
    assert r.rcl == (("go_to_location", person),), r.reply
    assert r.question is not None and r.question.startswith("Where is"), r.reply
    assert person in house.persons


@pytest.mark.parametrize(
    "errand",
    ["take this to Conference Room B", "take this to the kitchen, Tom", "bring this to Room Five"],
)
def test_a_place_written_with_capitals_is_no_person(house: Session, errand: str) -> None:
    r = house.handle(errand)
    assert not house.persons, r.reply
    assert r.question is not None and "Where is" not in r.question


def _known_lab(s: Session) -> None:
    s.handle("enter the first door on the left")
    s.handle("this is the lab")
    s.handle("go back to the start")


@pytest.mark.parametrize(
    "where",
    [
        "She is reading in the lab.",  # what she is doing there
        "Ines is busy working in the lab",
        "he's over in the lab",  # a word of where before "in"
        "My flatmate is in the lab.",  # who she is, not her name
        "The lab. She's in the lab 😀",
    ],
)
def test_where_a_person_is_said_another_way(house: Session, where: str) -> None:
    _known_lab(house)
    house.handle("Take this mug to my flatmate Ines.")
    r = house.handle(where)
    assert r.rcl == (("go_to_location", "lab"), ("save_location", "ines")), r.reply
    assert "Ines" in r.reply


def test_a_person_at_an_unknown_place_asks_the_way_and_a_state_is_no_place(
    house: Session,
) -> None:
    house.handle("take this to Jonas Berg")
    r = house.handle("Jonas is sitting in the boiler room.")
    assert r.question is not None and "boiler room" in r.reply
    house.handle("no")
    house.handle("take this to Ravi")
    r = house.handle("he's in a bad mood")
    assert "bad mood" not in house.kb.names()
    assert r.rcl == ()


def test_a_route_after_who_is_where_is_still_a_route(house: Session) -> None:
    house.handle("take this to Ravi")
    r = house.handle("he's sitting in the first room on the left")
    assert r.rcl[0] == ("count_doors_left", 1), r.rcl
