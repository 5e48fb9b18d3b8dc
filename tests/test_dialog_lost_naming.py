"""After the way to a place it was asked about fails, the robot asks "Where should I go
from here?"; naming the place it is in answers that: the name is remembered and it says
it still does not know the place asked about, without asking for it again (the next way
still answers it). Without a failure it asks again. Sentences written for these tests,
none from the eval corpora."""

from __future__ import annotations

from nlnav_cli.dialog.pending import AwaitingPlace
from nlnav_cli.dialog.session import Session


def test_naming_the_place_after_a_failed_way_asks_nothing(house_chat: Session) -> None:
    assert house_chat.handle("could you go to the pantry").question is not None
    lost = house_chat.handle("go up the hall and into the ninth door on the left")
    assert lost.question is not None  # there is no ninth door
    named = house_chat.handle("oh dear. this one is the laundry")
    assert named.question is None, named.reply
    assert "laundry" in house_chat.kb.names()
    assert "I still don't know where the pantry is" in named.reply
    assert isinstance(house_chat.pending, AwaitingPlace) and house_chat.pending.place == "pantry"


def test_without_a_failure_naming_another_place_asks_again(house_chat: Session) -> None:
    house_chat.handle("could you go to the pantry")
    named = house_chat.handle("well, this one is the laundry")
    assert named.question is not None
