"""A name said for the place here before a going to a place the robot does not know is
kept: saved where the robot stands, then the question is asked (readers/namings/
named_first.py, directions._save_then_ask). Sentences written for these tests, none from
the eval corpora."""

from __future__ import annotations

from graph_sessions import rcl_pairs

from nlnav_cli.dialog.session import Session


def test_name_then_errand_to_an_unknown_place_saves_the_name(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    reply = house_chat.handle("Right, this is the pottery room. Now carry the jug to the attic.")
    assert rcl_pairs(reply) == [("save_location", "pottery room")]
    assert "pottery room" in house_chat.kb.names()
    assert reply.question == "Can you tell me how to get there?"
    assert "attic" in reply.reply
    house_chat.handle("turn around, leave the room and turn left")
    assert "attic" in house_chat.kb.names()  # the answer still answers the question
    back = house_chat.handle("go back to the pottery room")
    assert rcl_pairs(back) == [("go_to_location", "pottery room")]


def test_name_then_errand_to_a_person_asks_where_they_are(house_chat: Session) -> None:
    reply = house_chat.handle("This is the boot room. Take these gloves to Imogen.")
    assert rcl_pairs(reply) == [("save_location", "boot room")]
    assert reply.question == "Where is Imogen?"


def test_name_beside_going_back_to_the_start_is_kept(house_chat: Session) -> None:
    house_chat.handle("go into the first door on the left")
    reply = house_chat.handle(
        "That's the quilt room, where the blankets live. Go back to where you began."
    )
    assert ("save_location", "quilt room") in rcl_pairs(reply)
    assert rcl_pairs(reply)[-1] == ("go_to_location", "start")
    assert "quilt room" in house_chat.kb.names()
