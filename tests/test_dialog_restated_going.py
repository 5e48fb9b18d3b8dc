"""One going said with the place's name twice, behind a comma ("back to Pip's room,
the dog room"), goes to the name the robot knows and learns the other for it; two goings
joined ("the dog room and then the attic") are two places (places/restated.py).
Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

from graph_sessions import rcl_pairs

from nlnav_cli.dialog.places.restated import restated
from nlnav_cli.dialog.session import Session
from nlnav_cli.rcl import Command

KNOWN = {"dog room": "dog room"}


def _resolve(name: str) -> str | None:
    return KNOWN.get(name)


def _goings(*names: str) -> tuple[Command, ...]:
    return tuple(Command("go_to_location", n) for n in names)


def test_a_name_said_again_behind_a_comma_is_one_going() -> None:
    queue, learnt = restated(
        _goings("pip room", "dog room"), "back to Pip's room now please, the dog room", _resolve
    )
    assert queue == _goings("dog room")
    assert learnt == ("pip room", "dog room")


def test_two_goings_joined_are_two_places() -> None:
    queue, learnt = restated(
        _goings("attic", "dog room"), "go to the attic, and then the dog room", _resolve
    )
    assert queue == _goings("attic", "dog room") and learnt is None


def test_two_new_names_are_not_taken_for_one_place() -> None:
    queue, learnt = restated(_goings("attic", "loft"), "go to the attic, the loft", _resolve)
    assert learnt is None and len(queue) == 2


def test_the_other_name_is_learnt(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    house_chat.handle("this is the dog room")
    house_chat.handle("go back to where you started")
    reply = house_chat.handle("Back to Pip's room now please, the dog room")
    assert rcl_pairs(reply) == [("go_to_location", "dog room")]
    assert reply.question is None
    house_chat.handle("go back to where you started")
    again = house_chat.handle("go to Pip's room")
    assert rcl_pairs(again) == [("go_to_location", "pip's room")]
