"""The dialog hears a place named in other shapes, a person said where they are, and thanks
it cannot fully read (dialog10). Sentences are our own; the route-graph rig keeps these
fast."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from nlnav_cli.dialog.session import Session
from nlnav_cli.eval.graph_rig import GraphRig


def _session(world: str = "house") -> Session:
    return Session(world, "start", memory_only=True, rig=GraphRig(world, "start", "waffle_pi"))


@pytest.fixture
def house() -> Iterator[Session]:
    s = _session()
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
