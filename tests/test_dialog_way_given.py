"""A place the robot does not know, sent to together with the way there: it drives the
way and remembers the place, without asking. Sentences written for these tests, none
from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import rcl_pairs

from nlnav_cli.dialog.session import Session


@pytest.mark.parametrize(
    "line",
    [
        "Could you carry this tray to the pantry? It's the second door on your left.",
        "Please bring the parcel to the pantry, it's the second door on the left.",
        "Head over to the pantry. Go up the hall and it is the second door on your left.",
    ],
)
def test_the_way_said_with_the_going_is_driven_and_the_place_kept(
    house_chat: Session, line: str
) -> None:
    r = house_chat.handle(line)
    assert r.question is None
    assert rcl_pairs(r)[-1] == ("save_location", "pantry")
    assert house_chat.truth()["region"] == "B"
    assert house_chat.kb.lookup("pantry") is not None
    assert house_chat.handle("go to the pantry").question is None


def test_a_going_with_no_way_after_it_is_asked_about(house_chat: Session) -> None:
    r = house_chat.handle("Head over to the pantry. Wait for me there.")
    assert r.question is not None
    assert house_chat.truth()["region"] == "entrance"


def test_a_step_alone_beside_the_errand_is_no_way(house_chat: Session) -> None:
    r = house_chat.handle("Take the basket to the pantry, we're going on a picnic.")
    assert r.question is not None
    assert house_chat.truth()["region"] == "entrance"


def test_a_lead_word_is_no_turn_on_the_way_back(house_chat: Session) -> None:
    house_chat.handle("take the second door on the left")
    r = house_chat.handle("Right. Off you go back where you began.")
    assert rcl_pairs(r) == [("go_to_location", "start")]


def test_words_beside_a_known_going_that_say_no_route_do_not_stop_it(house_chat: Session) -> None:
    house_chat.handle("take the second door on the left")
    house_chat.handle("you are in the pantry")
    house_chat.handle("turn around and go down the hall")
    for line in (
        "Back to the pantry, please, and mind the step.",
        "Could you go back to the pantry and water the fern?",
    ):
        r = house_chat.handle(line)
        assert rcl_pairs(r) == [("go_to_location", "pantry")]
        assert r.question is None


def test_a_turn_beside_a_known_going_is_kept(house_chat: Session) -> None:
    house_chat.handle("you are in the den")
    r = house_chat.handle("go back to the den and turn left")
    assert rcl_pairs(r)[0] == ("go_to_location", "den")
    assert len(rcl_pairs(r)) == 2  # the turn after it stays


def test_a_pause_inside_a_sentence_joins_it(house_chat: Session) -> None:
    r = house_chat.handle("so... could you... go to the... pantry")
    assert rcl_pairs(r) == [("go_to_location", "pantry")]
    assert r.question is not None  # a place it does not know: asked


def test_a_pause_that_breaks_a_route_is_kept(house_chat: Session) -> None:
    r = house_chat.handle("take the first door on the left... no wait, the second one")
    assert house_chat.truth()["region"] in ("A", "B")
    assert r.rcl


def test_a_lead_before_a_later_going_is_no_turn_and_the_name_is_kept(house_chat: Session) -> None:
    house_chat.handle("you are in the porch")
    house_chat.handle("take the second door on the left")
    r = house_chat.handle("This one is the snug. Right, back to the porch now.")
    assert rcl_pairs(r) == [("save_location", "snug"), ("go_to_location", "porch")]
    assert house_chat.kb.lookup("snug") is not None


def test_a_name_beside_a_known_going_with_other_words_is_kept(house_chat: Session) -> None:
    house_chat.handle("you are in the porch")
    house_chat.handle("take the second door on the left")
    r = house_chat.handle("This is the snug. Back to the porch, mind the cat.")
    assert ("save_location", "snug") in rcl_pairs(r)
    assert house_chat.kb.lookup("snug") is not None


def test_a_question_asked_aloud_beside_a_naming(house_chat: Session) -> None:
    r = house_chat.handle("Which one was the third room again? Never mind, call this the larder.")
    assert rcl_pairs(r) == [("save_location", "larder")]
