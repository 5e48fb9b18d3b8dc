"""Multi-turn mechanisms of the dialog, on the route-graph rig (fast): names said again in
other words, short answers to the robot's own question, lines that only name the place,
errands. Sentences written for these tests, none from the eval corpora."""

from __future__ import annotations

import pytest
from graph_sessions import graph_session

from nlnav_cli.dialog.places.aliases import resolve
from nlnav_cli.dialog.readers.namings.naming import naming_of
from nlnav_cli.dialog.session import Session
from nlnav_cli.dialog.words import default_words, meta_of
from nlnav_cli.language.discourse.answers import place_answer
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.rcl import Command

TITLES = load_lexicon().person_words
WORDS = default_words()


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
    assert resolve(said, known, TITLES, WORDS.aliases) == means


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
    assert resolve(said, known, TITLES, WORDS.aliases) is None


def test_going_to_a_place_by_part_of_its_name(house_chat: Session) -> None:
    house_chat.handle("go in the first door on your left")
    saved = house_chat.handle("this is the blue guest room").rcl
    assert saved == (("save_location", "blue guest room"),)
    house_chat.handle("go back to where you started")
    r = house_chat.handle("now go to the guest room")
    assert r.rcl == (("go_to_location", "blue guest room"),) and r.question is None
    assert r.truth["region"] == "A"


def test_an_errand_to_a_person_whose_room_is_known(house_chat: Session) -> None:
    house_chat.handle("go in the second door on the left")
    house_chat.handle("this is Nadia's study")
    house_chat.handle("go back to the start")
    r = house_chat.handle("take these keys to Nadia")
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


def test_the_start_given_as_an_answer_goes_there_and_names_it(house_chat: Session) -> None:
    house_chat.handle("go in the first door on your left")
    r = house_chat.handle("go to the pantry")
    assert r.question is not None  # "I don't know where the pantry is"
    r = house_chat.handle("oh, it's back where you started")
    assert r.question is None and r.truth["region"] == "entrance"
    assert "pantry" in house_chat.kb
    house_chat.handle("go in the first door on your left")
    assert house_chat.handle("pantry again please").truth["region"] == "entrance"


def test_a_person_said_to_be_where_it_started(house_chat: Session) -> None:
    house_chat.handle("go in the second door on the left")
    r = house_chat.handle("take this cup to Ingrid")
    assert r.question == "Where is Ingrid?"
    r = house_chat.handle("Ingrid is in the room where you started")
    assert r.question is None and r.truth["region"] == "entrance"
    assert "ingrid" in house_chat.kb


def test_an_answer_in_other_words_answers_the_question(house_chat: Session) -> None:
    r = house_chat.handle("go to the front porch")
    assert r.question is not None
    r = house_chat.handle("go up the hall and in the first door on the left, that is the porch")
    assert r.question is None and r.truth["region"] == "A"
    assert "front porch" in house_chat.kb and "porch" in house_chat.kb


# -- naming the place the robot is in, however it is said --------------------------------


@pytest.mark.parametrize(
    ("line", "names"),
    [
        ("this room's the pantry", ("pantry",)),
        ("this one's the sewing room, by the way", ("sewing room",)),
        ("This'll be the nursery.", ("nursery",)),
        ("Is pantry.", ("pantry",)),
        ("we'll call it the boot room", ("boot room",)),
        ("let's call this spot the landing", ("landing",)),
        ("Label this room 'hq'.", ("hq",)),
        ("Record this as the cellar.", ("cellar",)),
        ("name: cellar", ("cellar",)),
        ("name this: boot room", ("boot room",)),
        ("This nook I call the reading corner.", ("reading corner",)),
        ("Okay, you're in the pantry now. Don't forget it.", ("pantry",)),
        ("Right, this is the nursery, our pride and joy.", ("nursery",)),
        ("This is la cucina, the kitchen.", ("la cucina", "kitchen")),
        ("Hmm, wait, I got muddled: this room is the cellar, not the pantry.", ("cellar",)),
        ("This is the attic. No, sorry, it is the loft.", ("loft",)),
        ("That's where the cat sleeps. Call this spot the cat corner.", ("cat corner",)),
        ("This is the snug. Commit it to memory.", ("snug",)),
        ("boot room. remember it.", ("boot room",)),
        ("this is the den lol", ("den",)),
    ],
)
def test_a_line_that_only_names_the_place(line: str, names: tuple[str, ...]) -> None:
    found = naming_of(line, load_lexicon(), WORDS.naming)
    assert found is not None and found.names == names


@pytest.mark.parametrize(
    "line",
    [
        "go in the first door on the left. That's the pantry.",  # a route: the parser's
        "it is the second door on the left",
        "this is weird",
        "that is where you want to be",
        "My pantry.",  # a name alone names the place only on arrival
        "remember the kitchen",
        "moonwalk",
    ],
)
def test_not_only_a_naming(line: str) -> None:
    assert naming_of(line, load_lexicon(), WORDS.naming) is None


def test_a_name_said_alone_on_arrival(house_chat: Session) -> None:
    house_chat.handle("go up the hall and in the second door on the left")
    r = house_chat.handle("My sewing room.")
    assert r.rcl == (("save_location", "sewing room"),) and r.question is None
    assert house_chat.handle("moonwalk").question is not None  # not a name: it did not just arrive


def test_a_known_name_said_alone_on_arrival_goes_there(house_chat: Session) -> None:
    house_chat.handle("this is the coat corner")
    house_chat.handle("go in the first door on the left")
    r = house_chat.handle("coat corner")
    assert r.truth["region"] == "entrance" and r.question is None


def test_the_asides_of_a_naming_line_never_move_the_robot(house_chat: Session) -> None:
    house_chat.handle("go in the first door on the left")
    before = house_chat.truth()["region"]
    for line in (
        "Right, you are in the sewing room. Remember that.",
        "That's where I keep the wool. Call this spot the yarn corner.",
        "Oh no, I mixed it up: this room is the snug, not the sewing room.",
    ):
        r = house_chat.handle(line)
        assert r.question is None and r.truth["region"] == before, line
        assert all(c[0] == "save_location" for c in r.rcl), line


# -- errands ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("line", "place"),
    [
        ("could you pop this scarf over to the laundry?", "laundry"),
        ("run these papers over to the study for me", "study"),
        ("please convey this letter to the library", "library"),
        ("get me my slippers from the bedroom", "bedroom"),
        ("pop this over to Mrs Ito in the sewing room", "sewing room"),  # where she is
    ],
)
def test_an_errand_goes_to_its_place(line: str, place: str) -> None:
    assert parse(line).rcl == (Command("go_to_location", place),)


# -- small talk, sign-offs and "where are you" ---------------------------------------------


@pytest.mark.parametrize(
    "line",
    [
        "Is the oven still on?",
        "is the cat asleep",
        "Did you like it? Oh well, you are only a robot.",
        "That's it from me.",
        "Hello again, how is your battery holding up?",
        "Everything tidy in there?",
        "Much obliged, ttyl",
    ],
)
def test_chat_neither_moves_nor_asks(house_chat: Session, line: str) -> None:
    r = house_chat.handle(line)
    assert r.rcl == () and r.question is None and r.truth["region"] == "entrance", line


@pytest.mark.parametrize("line", ["do a little jig", "moonwalk", "can you go left?"])
def test_an_order_is_not_chat(house_chat: Session, line: str) -> None:
    r = house_chat.handle(line)
    assert r.rcl or r.question is not None, line


@pytest.mark.parametrize(
    "line",
    [
        "Lovely. And where are you now, if I may ask?",
        "are you stuck? where are you",
        "which room are you in now?",
    ],
)
def test_where_are_you_beside_short_asides(line: str) -> None:
    assert meta_of(line, default_words()) == "where"


def test_a_step_beside_where_are_you_is_no_aside() -> None:
    assert meta_of("where are you? go left", default_words()) is None


# -- going back to a known place, however the line is decorated --------------------------


def _named_house() -> Session:
    s = graph_session()
    s.handle("go up the hall and in the first door on the left")
    s.handle("this is the sewing room")
    s.handle("go back to where you started")
    return s


@pytest.mark.parametrize(
    "line",
    [
        "no, actually go to the sewing room again",
        "back 2 the sewing room",
        "hmm no, I meant the sewing room. go back there",
        "Please go once more to the sewing room.",
    ],
)
def test_a_line_that_only_sends_the_robot_to_a_known_place(line: str) -> None:
    s = _named_house()
    try:
        r = s.handle(line)
        assert r.rcl == (("go_to_location", "sewing room"),) and r.question is None, line
        assert r.truth["region"] == "A"
    finally:
        s.close()


def test_where_it_started_said_in_a_line_of_going() -> None:
    s = _named_house()
    try:
        s.handle("go to the sewing room")
        r = s.handle("could you carry my scarf back to the porch, where you started?")
        assert r.rcl == (("go_to_location", "start"),) and r.truth["region"] == "entrance"
        s.handle("go to the sewing room")
        r = s.handle("Where did we begin, do you recall? Go back there.")
        assert r.rcl == (("go_to_location", "start"),)
    finally:
        s.close()


def test_a_route_beside_a_known_place_is_the_parsers() -> None:
    s = _named_house()
    try:
        r = s.handle("go past the sewing room and take the second door on the left")
        assert ("go_to_location", "sewing room") not in r.rcl
        assert resolve("room", ["sewing room"], TITLES, WORDS.aliases) is None  # no name
    finally:
        s.close()
