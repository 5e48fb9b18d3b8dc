"""The dialog hears what a person means by the start, a closing, a name taken back, an
errand said without a verb, a person linked to a room, and a description of where a
person is (dialog9). Sentences are our own; the route-graph rig keeps these fast."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from nlnav_cli.dialog.session import Session
from nlnav_cli.eval.graph.graph_rig import GraphRig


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


def _knows_person_at_first_left(s: Session, person: str) -> None:
    s.handle(f"take this book to {person}")
    s.handle("second door on the left")
    assert person.lower().split()[-1] in " ".join(s.kb.names())
    s.handle("go back to the start")


@pytest.mark.parametrize(
    "said",
    [
        "another one for Dr. Ruiz",
        "One more for Dr Ruiz please.",
        "And bring this last one to Dr. Ruiz too",
        "Now carry the next one to Dr. Ruiz as well",
    ],
)
def test_an_errand_with_no_verb_or_a_step_in_the_thing(house: Session, said: str) -> None:
    _knows_person_at_first_left(house, "Dr. Ruiz")
    r = house.handle(said)
    assert r.rcl == (("go_to_location", "ruiz"),), r.reply


def test_a_thing_for_a_person_named_with_a_capital_asks_for_them(house: Session) -> None:
    r = house.handle("Hi, parcel for Lena. Can you take it to her?")
    assert r.rcl == (("go_to_location", "lena"),)
    assert r.question == "Where is Lena?"
    r = house.handle("Envelope for Dr. Ruiz")
    assert r.rcl == (("go_to_location", "ruiz"),)


@pytest.mark.parametrize(
    "said", ["time for lunch", "that's all for now", "this one is for me", "go left to the end"]
)
def test_no_errand_without_a_name_for_someone(house: Session, said: str) -> None:
    r = house.handle(said)
    assert ("go_to_location", "lunch") not in r.rcl
    assert not any(c[0] == "go_to_location" for c in r.rcl), r.rcl


@pytest.mark.parametrize(
    ("person", "saved"),
    [
        ("This is the room of my daughter, Ines", "ines"),
        ("So this is the study of my husband, Carlos.", "carlos"),
    ],
)
def test_a_person_said_beside_whose_room_it_is(house: Session, person: str, saved: str) -> None:
    house.handle("enter the first door on the left")
    r = house.handle(person)
    assert ("save_location", saved) in r.rcl
    house.handle("go back to the start")
    r = house.handle(f"take this jacket to {saved.title()}")
    assert r.rcl == (("go_to_location", saved),)
    r = house.handle(f"go back to the start. Now go to the room of {saved.title()}")
    assert ("go_to_location", saved) in r.rcl


def test_a_name_after_a_name_nobody_owns_is_not_a_person(house: Session) -> None:
    house.handle("enter the first door on the left")
    r = house.handle("this is the study, Diego")
    assert ("save_location", "diego") not in r.rcl


@pytest.mark.parametrize(
    "answer",
    [
        "She's in the room right next door. Leave this room, turn right and it's the first "
        "door on the right.",
        "Lena is in the guest room. Go out of the room, turn right, first door on the right.",
        "shes in the back room. leave the room, turn right, first door on the right",
    ],
)
def test_where_a_person_is_then_the_way_there(answer: str) -> None:
    s = _session()
    try:
        s.handle("go down the hall")  # anywhere; the way is checked, not the world
        s.handle("enter the first door on the left")
        s.handle("take this pen to Lena")
        r = s.handle(answer)
        assert r.rcl[:3] == (("exit_room",), ("turn_right",), ("count_doors_right", 1)), r.reply
        assert ("save_location", "lena") in r.rcl
        assert not r.unknown and r.question is None, r.reply
    finally:
        s.close()


def test_a_person_in_a_counted_room_is_the_route_itself(house: Session) -> None:
    house.handle("take this pen to Lena")
    r = house.handle("She is in the second room on the left. Go up the hall.")
    assert ("count_doors_left", 2) in r.rcl, r.rcl


@pytest.mark.parametrize(
    "said",
    [
        "Thanks a lot. Very tidy driving.",
        "Cheers, comrade. Long shift.",
        "Goodnight, little robot.",
        "Thank you, the visitors loved it.",
    ],
)
def test_thanks_beside_unknown_words_is_courtesy(house: Session, said: str) -> None:
    r = house.handle(said)
    assert r.rcl == () and r.question is None, r.reply


@pytest.mark.parametrize("said", ["thanks, now moonwalk", "cheers. then go left"])
def test_thanks_beside_a_step_is_not_only_courtesy(house: Session, said: str) -> None:
    r = house.handle(said)
    assert r.question is not None or r.rcl, r.reply


@pytest.mark.parametrize(
    "said",
    [
        "Where are you now? Asking for my notes.",
        "Where've you ended up? I can't hear you any more.",
        "Where are you?? The kids hid my phone and I can't see round corners.",
    ],
)
def test_where_are_you_beside_remarks(house: Session, said: str) -> None:
    assert house.meta_name(said) == "where"


@pytest.mark.parametrize(
    "said",
    [
        "Where are you? Go left.",
        "Where are you? I need you in the kitchen.",
        "Where are you? I want you to go to the study.",
    ],
)
def test_where_are_you_beside_an_order_is_not_only_where(house: Session, said: str) -> None:
    assert house.meta_name(said) is None


@pytest.mark.parametrize(
    "said",
    [
        "and lastly where you started",
        "Now come back to the front door, where you started.",
        "ok come back to me, I'm by the front entrance where you started",
    ],
)
def test_the_start_said_alone_or_beside_a_name_of_it(house: Session, said: str) -> None:
    house.handle("enter the first door on the left")
    r = house.handle(said)
    assert r.rcl == (("go_to_location", "start"),), r.reply


def test_where_you_started_asked_is_not_an_order(house: Session) -> None:
    house.handle("enter the first door on the left")
    r = house.handle("where you started?")
    assert ("go_to_location", "start") not in r.rcl


@pytest.mark.parametrize(
    ("said", "place"),
    [
        ("Go check the office.", "office"),
        ("ok, go and inspect the boiler room", "boiler room"),
        ("go fetch me my slippers from the bedroom", "bedroom"),
        ("Could you go to the lab? Sorry to trouble you.", "lab"),
        ("Hello again. Please go to the sewing room. Sorry for the mess.", "sewing room"),
    ],
)
def test_going_to_a_place_beside_asides_asks_the_way(house: Session, said: str, place: str) -> None:
    r = house.handle(said)
    assert r.rcl == (("go_to_location", place),), r.reply
    assert r.question is not None


@pytest.mark.parametrize(
    "said", ["go left and check the office", "Go to the lab. Then turn left.", "go check"]
)
def test_going_to_a_place_beside_a_step_is_the_parsers(house: Session, said: str) -> None:
    r = house.handle(said)
    assert r.rcl != (("go_to_location", "office"),) and r.rcl != (("go_to_location", "lab"),)
