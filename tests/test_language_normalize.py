"""Normalisation: characters, contractions, texting, numbers and typo correction."""

from __future__ import annotations

import pytest

from nlnav_cli.language.clauses.blocks import number_sym
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.nlp import stop_words
from nlnav_cli.language.text.normalize import normalize
from nlnav_cli.language.text.typos import correct_word, osa_distance

LEX = load_lexicon()


def words(text: str) -> tuple[str, ...]:
    return normalize(text, LEX, stop_words()).words


@pytest.mark.parametrize(
    ("typed", "meant"),
    [
        ("seccond", "second"),
        ("rigth", "right"),
        ("hallwya", "hallway"),
        ("secnd", "second"),
        ("lft", "left"),
        ("frist", "first"),
        ("thrid", "third"),
        ("foward", "forward"),
        ("corridoor", "corridor"),
        ("arround", "around"),
        ("trun", "turn"),
        ("rihgt", "right"),
    ],
)
def test_typos_are_corrected_against_the_lexicon(typed: str, meant: str) -> None:
    assert words(typed) == (meant,)


@pytest.mark.parametrize(
    "word",
    [
        "lab",
        "den",
        "kitchen",
        "wall",
        "light",
        "night",
        "tight",
        "lift",
        "hall",
        "floor",
        "office",
        "attic",
        "garage",
    ],
)
def test_real_words_and_place_names_are_left_alone(word: str) -> None:
    assert correct_word(word, LEX, stop_words()) == word


def test_osa_counts_a_swap_as_one() -> None:
    assert osa_distance("rigth", "right", 2) == 1
    assert osa_distance("left", "right", 1) == 2  # capped at limit + 1


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("str8, 2nd r", ("straight", ",", "2nd", "right")),
        ("you'll pass", ("you", "will", "pass")),
        ("do a u-turn", ("do", "a", "uturn")),
        ("go fwd 2m", ("go", "forward", "2", "meters")),
        ("Turn  RIGHT!", ("turn", "right", "!")),
        ("zero\u200bwidth\x07bell", ("zero", "width", "bell")),
        ("left 😀 now", ("left", "now")),
        ("ｔａｋｅ the ２nd left", ("take", "the", "2nd", "left")),
    ],
)
def test_normalised_tokens(text: str, want: tuple[str, ...]) -> None:
    assert words(text) == want


def test_long_text_is_cut_and_flagged() -> None:
    norm = normalize("go " * 5000, LEX, stop_words())
    assert norm.truncated
    assert len(norm.words) <= LEX.max_chars // 2


@pytest.mark.parametrize(
    ("token", "cls", "value"),
    [
        ("2", "CARD", 2),
        ("2nd", "ORD", 2),
        ("21st", "ORD", 21),
        ("-1", "BADNUM", "-1"),
        ("0.5", "NUM", 0.5),
        ("1000th", "ORD", 1000),
    ],
)
def test_numbers(token: str, cls: str, value: object) -> None:
    sym = number_sym(token, 0)
    assert sym is not None
    assert (sym.cls, sym.value) == (cls, value)


def test_words_are_not_numbers() -> None:
    assert number_sym("second", 0) is None


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("u r in the den now", "you are in the den now"),  # not "you right"
        ("turn r at the end", "turn right at the end"),  # a lone "r" is still the side
    ],
)
def test_texters_are_after_a_pronoun(text: str, words: str) -> None:
    got = normalize(text, load_lexicon(), stop_words())
    assert " ".join(got.words) == words


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("drive on to the cross and go left", "drive on to the crossing and go left"),
        ("keep going till cross, then right", "continue until crossing , then right"),
        ("you cross the hallway", "you cross the hallway"),  # the verb, with its object
        ("over the cross ing", "over the crossing"),  # the noun typed apart
    ],
)
def test_a_verb_where_its_noun_goes_is_the_noun(text: str, words: str) -> None:
    got = normalize(text, load_lexicon(), stop_words())
    assert " ".join(got.words) == words


@pytest.mark.parametrize(
    ("text", "words"),
    [
        # "no door" said apart, of the opening before it, is no correction
        ("the gap on your right, close by, no door.", "the gap on your right , close by no door ."),
        # a room said to be absent is not an opening's property
        ("go to the end, no room there.", "go to the end , no room there ."),
        # doors counted with bare numbers after the first: each is a door
        ("left side door 1, 2, 3", "left door 1st , door 2nd , door 3rd"),
        ("door 1, 3", "door 1st , 3"),  # not a count on from the first
    ],
)
def test_doors_and_no_doors_said_in_a_list(text: str, words: str) -> None:
    got = normalize(text, load_lexicon(), stop_words())
    assert " ".join(got.words) == words
