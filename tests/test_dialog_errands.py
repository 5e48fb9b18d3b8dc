"""Errands and people (issue 14, class 11): an errand said with a verb of carrying the parser
does not know, "to" as texted, the thing's own going; an answer that speaks of the one asked
about as a person; the going said without its verb. On the route-graph rig; sentences
written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import graph_session

from nlnav_cli.dialog.readers.goings.errands import errand_line
from nlnav_cli.dialog.readers.goings.going import going_to
from nlnav_cli.dialog.readers.people.persons import described, says_a_person
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words
from nlnav_cli.language.text.lexicon import load_lexicon

LEX = load_lexicon()
WORDS = default_words()


@pytest.mark.parametrize(
    ("line", "means"),
    [
        ("fetch this crate of apples up to the shed", "take this to the shed"),
        ("Now carry the blue folder over to the archive.", "take this to the archive"),
        ("the red binder goes to the archive", "take this to the archive"),
        ("bring this 2 ines", "take this to ines"),
    ],
)
def test_an_errand_said_another_way_is_take_this_to(line: str, means: str) -> None:
    assert errand_line(line, LEX, WORDS.errands, WORDS.naming) == means


@pytest.mark.parametrize(
    "line",
    [
        "the kitchen is next to the study",  # a place placed: nothing is carried
        "bring these 2 crates to Ines",  # a real "to": "2" is a count of the things
        "fetch this and turn left to the archive",  # a step before "to"
    ],
)
def test_what_is_no_errand_to_the_texted_or_placed_name(line: str) -> None:
    said = errand_line(line, LEX, WORDS.errands, WORDS.naming)
    assert said is None or said == "take this to Ines"


def test_an_unknown_place_of_an_errand_is_asked_about(house_chat: Session) -> None:
    reply = house_chat.handle("Now fetch this tray up to the sun lounge.")
    assert reply.question is not None and "sun lounge" in reply.reply
    assert house_chat.truth()["region"] == "entrance"


@pytest.mark.parametrize(
    "line",
    ["she's in the back room", "sorry, he's two doors down", "oh, they are in the study"],
)
def test_an_answer_that_says_he_or_she_speaks_of_a_person(line: str) -> None:
    assert says_a_person(line, LEX, WORDS.persons)


@pytest.mark.parametrize("line", ["it's the second door", "the study is on the left"])
def test_an_answer_about_a_place_is_no_person(line: str) -> None:
    assert not says_a_person(line, LEX, WORDS.persons)


def test_where_a_person_is_is_read_after_a_courtesy_lead() -> None:
    said = described(
        "sorry, she's in the sewing room. Go up the hallway.",
        "odile",
        LEX,
        WORDS.persons,
        LEX.person_words,
    )
    assert said is not None and said[0] == "sewing room"


def test_a_lowercase_name_answered_with_she_is_remembered_as_a_person(house_chat: Session) -> None:
    house_chat.handle("bring this 2 odile")
    reply = house_chat.handle(
        "shes in the first room. go up the hall and its the first door on ur left"
    )
    assert reply.question is None, reply.reply
    assert "odile" in house_chat.kb.names()
    assert "Odile" in reply.reply  # said as a person's name, not "the odile"


def test_the_going_said_without_its_verb_goes_to_the_known_place(house_chat: Session) -> None:
    house_chat.handle("this is the porch")
    house_chat.handle("go forward 1 meter")
    reply = house_chat.handle("And again to the porch, my hat is still there.")
    assert [c[0] for c in reply.rcl] == ["go_to_location"]
    assert house_chat.truth()["region"] == "entrance"


def test_a_place_asked_about_after_to_is_not_gone_to() -> None:
    def known(name: str) -> str | None:
        return "porch" if name == "porch" else None

    assert going_to("and to the porch?", LEX, WORDS.going, known) is None
    assert going_to("then to the porch", LEX, WORDS.going, known) == "porch"


@pytest.mark.parametrize(
    "line",
    [
        "Please head back to where you started, over by the front door.",
        "ok now come back to where u began, I'm waiting by the front door",
        "Right, I'll grab my bag. Go back to where you started, by the front door.",
    ],
)
def test_the_start_said_with_where_it_is_is_only_the_start(line: str) -> None:
    s = graph_session("house", "in_B")
    try:
        s.handle("leave the room")
        reply = s.handle(line)
        assert [c[0] for c in reply.rcl] == ["go_to_location"], reply.rcl
        assert reply.question is None
    finally:
        s.close()


def test_an_errand_inside_a_polite_frame_is_the_errand() -> None:
    line = "Could I trouble you to carry this last plate to Odile as well."
    said = errand_line(line, LEX, WORDS.errands, WORDS.naming)
    assert said is not None and said.startswith("take this to Odile")


@pytest.mark.parametrize(
    ("line", "place"),
    [
        ("go and find my scarf in the attic", "attic"),
        ("Nana wants you to go and look for her glasses in the sunroom", "sunroom"),
    ],
)
def test_going_to_look_for_a_thing_goes_where_it_is(
    house_chat: Session, line: str, place: str
) -> None:
    reply = house_chat.handle(line)
    assert reply.question is not None and place in reply.reply
    assert [c for c in reply.rcl] == [("go_to_location", place)]


def test_a_known_name_as_the_subject_is_not_the_place_gone_to(house_chat: Session) -> None:
    house_chat.handle("this is the nook")
    reply = house_chat.handle("Nook says you should go and look for the cat in the cellar")
    assert ("go_to_location", "nook") not in reply.rcl


def test_an_answer_that_first_says_where_the_place_is_drives_the_way(house_chat: Session) -> None:
    s = graph_session("house", "in_B")
    try:
        s.handle("go to the sewing room")
        reply = s.handle(
            "The sewing room is just next door to this one. "
            "Turn around, go out the door, turn right and it's the first door on your right."
        )
        assert reply.question is None, reply.reply
        assert "sewing room" in s.kb.names()
    finally:
        s.close()


@pytest.mark.parametrize(
    ("line", "person"),
    [("bring Fiona this mug too", "fiona"), ("could you give my aunt the parcel", "aunt")],
)
def test_a_thing_handed_to_a_person_named_before_it(line: str, person: str) -> None:
    """ "bring Fiona this mug": the person said before what is carried, not a turn."""
    s = graph_session()
    reply = s.handle(line)
    assert [tuple(c) for c in reply.rcl] == [("go_to_location", person)]
    assert reply.question == f"Where is {person.title()}?"
    s.close()


@pytest.mark.parametrize(
    "line",
    [
        "I've got a hamper for the pantry, can you take it there?",
        "got a crate for the pantry can u take it",
    ],
)
def test_a_thing_got_for_a_place_then_an_order_is_an_errand(line: str) -> None:
    """ "I've got a hamper for the pantry, can you take it there?": the errand is all
    before the order; the pantry is asked about, so the way given then teaches it."""
    s = graph_session()
    reply = s.handle(line)
    assert [tuple(c) for c in reply.rcl] == [("go_to_location", "pantry")]
    assert reply.question == "Can you tell me how to get there?"
    s.close()
