"""Multi-turn mechanisms of the dialog, on the route-graph rig (fast): names said again in
other words, short answers to the robot's own question. Sentences written for these tests."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from nlnav_cli.dialog.aliases import resolve
from nlnav_cli.dialog.session import Session
from nlnav_cli.eval.graph_rig import GraphRig
from nlnav_cli.language.answers import place_answer
from nlnav_cli.language.lexicon import load_lexicon


def _session(world: str = "house", start: str = "start") -> Session:
    return Session(world, start, memory_only=True, rig=GraphRig(world, start, "waffle_pi"))


@pytest.fixture
def house() -> Iterator[Session]:
    s = _session()
    yield s
    s.close()


TITLES = load_lexicon().person_words


@pytest.mark.parametrize(
    ("said", "known", "means"),
    [
        ("conservatory", ["start", "big conservatory"], "big conservatory"),
        ("garage of luca", ["start", "luca garage"], "luca garage"),
        ("luca's garage", ["start", "luca garage"], "luca garage"),
        ("nadia", ["start", "nadia office"], "nadia office"),
        ("madame nadia", ["start", "nadia"], "nadia"),
        ("pantry room", ["start", "pantry"], "pantry"),
        ("Pantry", ["start", "pantry"], "pantry"),
    ],
)
def test_a_name_said_another_way_means_the_one_known_place(
    said: str, known: list[str], means: str
) -> None:
    assert resolve(said, known, TITLES) == means


@pytest.mark.parametrize(
    ("said", "known"),
    [
        ("office", ["nadia office", "luca office"]),  # two fit: ask
        ("lab 3", ["lab 4"]),  # numbers must agree
        ("lab", ["lab 4"]),
        ("pantry store", ["pantry"]),  # "store" is no kind of place
        ("cellar", ["pantry"]),
    ],
)
def test_no_guess_when_the_name_fits_none_or_two(said: str, known: list[str]) -> None:
    assert resolve(said, known, TITLES) is None


def test_going_to_a_place_by_part_of_its_name(house: Session) -> None:
    house.handle("go in the first door on your left")
    saved = house.handle("this is the blue guest room").rcl
    assert saved == (("save_location", "blue guest room"),)
    house.handle("go back to where you started")
    r = house.handle("now go to the guest room")
    assert r.rcl == (("go_to_location", "blue guest room"),) and r.question is None
    assert r.truth["region"] == "A"


def test_an_errand_to_a_person_whose_room_is_known(house: Session) -> None:
    house.handle("go in the second door on the left")
    house.handle("this is Nadia's study")
    house.handle("go back to the start")
    r = house.handle("take these keys to Nadia")
    assert r.question is None and r.truth["region"] == "B"


@pytest.mark.parametrize(
    "answer",
    [
        "oh right, it's the room you started in",
        "where you began",
        "She is in the room back where you started.",
        "my pantry is the place where you started",
    ],
)
def test_an_answer_that_names_the_start(answer: str) -> None:
    assert place_answer(answer, person="my pantry") == "start"


def test_the_start_given_as_an_answer_goes_there_and_names_it(house: Session) -> None:
    house.handle("go in the first door on your left")
    r = house.handle("go to the pantry")
    assert r.question is not None  # "I don't know where the pantry is"
    r = house.handle("oh, it's back where you started")
    assert r.question is None and r.truth["region"] == "entrance"
    assert "pantry" in house.kb
    house.handle("go in the first door on your left")
    assert house.handle("pantry again please").truth["region"] == "entrance"


def test_a_person_said_to_be_where_it_started(house: Session) -> None:
    house.handle("go in the second door on the left")
    r = house.handle("take this cup to Ingrid")
    assert r.question == "Where is Ingrid?"
    r = house.handle("Ingrid is in the room where you started")
    assert r.question is None and r.truth["region"] == "entrance"
    assert "ingrid" in house.kb


def test_an_answer_in_other_words_answers_the_question(house: Session) -> None:
    r = house.handle("go to the front porch")
    assert r.question is not None
    r = house.handle("go up the hall and in the first door on the left, that is the porch")
    assert r.question is None and r.truth["region"] == "A"
    assert "front porch" in house.kb and "porch" in house.kb
