"""A place the robot does not know, sent to together with the way there: it drives the
way and remembers the place, without asking. Sentences written for these tests, none
from the eval corpora."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from graph_sessions import open_session

from nlnav_cli.dialog.session import Session


@pytest.fixture
def house() -> Iterator[Session]:
    with open_session("house") as s:
        yield s


def _rcl(reply: object) -> list[tuple[str, object]]:
    return [tuple(c) for c in reply.rcl]  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    "line",
    [
        "Could you carry this tray to the pantry? It's the second door on your left.",
        "Please bring the parcel to the pantry, it's the second door on the left.",
        "Head over to the pantry. Go up the hall and it is the second door on your left.",
    ],
)
def test_the_way_said_with_the_going_is_driven_and_the_place_kept(
    house: Session, line: str
) -> None:
    r = house.handle(line)
    assert r.question is None
    assert _rcl(r)[-1] == ("save_location", "pantry")
    assert house.truth()["region"] == "B"
    assert house.kb.lookup("pantry") is not None
    assert house.handle("go to the pantry").question is None


def test_a_going_with_no_way_after_it_is_asked_about(house: Session) -> None:
    r = house.handle("Head over to the pantry. Wait for me there.")
    assert r.question is not None
    assert house.truth()["region"] == "entrance"


def test_a_step_alone_beside_the_errand_is_no_way(house: Session) -> None:
    r = house.handle("Take the basket to the pantry, we're going on a picnic.")
    assert r.question is not None
    assert house.truth()["region"] == "entrance"


def test_a_lead_word_is_no_turn_on_the_way_back(house: Session) -> None:
    house.handle("take the second door on the left")
    r = house.handle("Right. Off you go back where you began.")
    assert _rcl(r) == [("go_to_location", "start")]


def test_words_beside_a_known_going_that_say_no_route_do_not_stop_it(house: Session) -> None:
    house.handle("take the second door on the left")
    house.handle("you are in the pantry")
    house.handle("turn around and go down the hall")
    for line in (
        "Back to the pantry, please, and mind the step.",
        "Could you go back to the pantry and water the fern?",
    ):
        r = house.handle(line)
        assert _rcl(r) == [("go_to_location", "pantry")]
        assert r.question is None


def test_a_turn_beside_a_known_going_is_kept(house: Session) -> None:
    house.handle("you are in the den")
    r = house.handle("go back to the den and turn left")
    assert _rcl(r)[0] == ("go_to_location", "den")
    assert len(_rcl(r)) == 2  # the turn after it stays


def test_a_pause_inside_a_sentence_joins_it(house: Session) -> None:
    r = house.handle("so... could you... go to the... pantry")
    assert _rcl(r) == [("go_to_location", "pantry")]
    assert r.question is not None  # a place it does not know: asked


def test_a_pause_that_breaks_a_route_is_kept(house: Session) -> None:
    r = house.handle("take the first door on the left... no wait, the second one")
    assert house.truth()["region"] in ("A", "B")
    assert r.rcl


def test_a_lead_before_a_later_going_is_no_turn_and_the_name_is_kept(house: Session) -> None:
    house.handle("you are in the porch")
    house.handle("take the second door on the left")
    r = house.handle("This one is the snug. Right, back to the porch now.")
    assert _rcl(r) == [("save_location", "snug"), ("go_to_location", "porch")]
    assert house.kb.lookup("snug") is not None


def test_a_name_beside_a_known_going_with_other_words_is_kept(house: Session) -> None:
    house.handle("you are in the porch")
    house.handle("take the second door on the left")
    r = house.handle("This is the snug. Back to the porch, mind the cat.")
    assert ("save_location", "snug") in _rcl(r)
    assert house.kb.lookup("snug") is not None


def test_a_question_asked_aloud_beside_a_naming(house: Session) -> None:
    r = house.handle("Which one was the third room again? Never mind, call this the larder.")
    assert _rcl(r) == [("save_location", "larder")]
