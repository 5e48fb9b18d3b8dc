"""Blocks, frames and the route rules, on token sequences built by hand where the tagger is
not the point, and on real model output where the small model goes wrong."""

from __future__ import annotations

import pytest
from rcl_compare import kind_blind

from nlnav_cli.language.clauses.blocks import split_blocks, symbolize
from nlnav_cli.language.clauses.frames import Frame
from nlnav_cli.language.parser import parse, parse_tokens
from nlnav_cli.language.text.lexicon import RouteRules, load_lexicon
from nlnav_cli.language.text.nlp import Tok, analyse
from nlnav_cli.language.to_rcl import frames_to_rcl
from nlnav_cli.rcl import queue_to_json

LEX = load_lexicon()


def toks(text: str, **tags: tuple[str, str]) -> tuple[Tok, ...]:
    """Tokens with lemma = text unless ``tags`` gives (lemma, pos) for a word."""
    out = []
    for w in text.split():
        lemma, pos = tags.get(w, (w, ""))
        out.append(Tok(w, lemma, pos))
    return tuple(out)


def rcl_of(frames: list[Frame]) -> list:
    return queue_to_json(frames_to_rcl(frames, LEX.max_commands))


def test_model_misparse_of_the_thesis_path_is_split_by_the_lexicon() -> None:
    words = tuple(
        [
            "take",
            "the",
            "first",
            "right",
            ",",
            "then",
            "the",
            "first",
            "left",
            "and",
            "first",
            "left",
            "again",
        ]
    )
    tagged = analyse(words)
    # en_core_web_sm 3.8 tags the second "left" as the verb *leave* (a conjunct of the
    # first "left"), and "first" before it as an adverb: its tree has no "take ... left"
    # clause per step. The frames must not depend on that tree.
    second_left = [t for t in tagged if t.text == "left"][1]
    assert (second_left.pos, second_left.lemma) == ("VERB", "leave")
    result = parse_tokens(" ".join(words), tagged, LEX)
    assert kind_blind(queue_to_json(result.rcl)) == [
        ["count_right", 1],
        ["count_left", 1],
        ["count_left", 1],
    ]


def test_long_path_sentence_on_real_tags() -> None:
    # With the dependency parser loaded, the model makes "go" the ROOT here and hangs
    # "take" off it as a clause (issue 3); the parser pipe is not loaded because the
    # frames never use the tree, only lemmas and tags.
    words = (
        "take the first right , then the first left and first left again , then go down the hallway"
    )
    tagged = analyse(tuple(words.split()))
    assert [t.pos for t in tagged if t.text == "left"] != ["NOUN", "NOUN"]  # not both nouns
    assert kind_blind(queue_to_json(parse_tokens(words, tagged, LEX).rcl)) == [
        ["count_right", 1],
        ["count_left", 1],
        ["count_left", 1],
        ["go_down_hall"],
    ]


def test_left_tagged_as_the_verb_leave_stays_a_side() -> None:
    seq = toks("first left again", left=("leave", "VERB"))
    result = parse_tokens("first left again", seq, LEX)
    assert kind_blind(queue_to_json(result.rcl)) == [["count_left", 1]]


def test_left_after_you_have_is_leaving_the_room() -> None:
    seq = toks("once you have left the room , turn right", left=("leave", "VERB"))
    syms = symbolize(seq, LEX)
    assert [s.cls for s in syms if s.text == "left"] == ["VERB"]
    assert kind_blind(queue_to_json(parse_tokens("", seq, LEX).rcl)) == [
        ["exit_room"],
        ["turn_right"],
    ]


def test_lemmas_make_inflections_the_same() -> None:
    seq = toks("turning left at the second doors", turning=("turn", "VERB"), doors=("door", "NOUN"))
    assert kind_blind(queue_to_json(parse_tokens("", seq, LEX).rcl)) == [["count_left", 2]]


def test_turn_after_a_determiner_is_an_opening() -> None:
    syms = symbolize(toks("take the next turn on the left"), LEX)
    assert [s.cls for s in syms if s.text == "turn"] == ["ENTR"]
    syms = symbolize(toks("turn left"), LEX)
    assert syms[0].cls == "VERB"


def test_an_ing_form_before_a_noun_names_a_thing() -> None:
    wait = ("wait", "VERB")
    syms = symbolize(toks("go past the waiting area", waiting=wait, area=("area", "NOUN")), LEX)
    assert [s.cls for s in syms if s.text == "waiting"] == ["OTHER"]
    syms = symbolize(toks("stop waiting here", waiting=wait, here=("here", "ADV")), LEX)
    assert [s.cls for s in syms if s.text == "waiting"] == ["VERB"]


def test_first_opening_a_sentence_before_a_verb_is_a_sequence_word() -> None:
    syms = symbolize(toks("first , turn around"), LEX)
    assert syms[0].cls == "FILL"
    syms = symbolize(toks("first left"), LEX)
    assert syms[0].cls == "ORD"


def test_run_on_sentence_splits_at_each_new_verb() -> None:
    blocks = split_blocks(
        symbolize(toks("turn around take the second right go down the hall"), LEX)
    )
    assert [[s.text for s in b] for b in blocks] == [
        ["turn", "around"],
        ["take", "the", "second", "right"],
        ["go", "down", "the", "hall"],
    ]


def test_second_side_starts_a_new_block_with_its_count() -> None:
    blocks = split_blocks(symbolize(toks("2nd left 1st right"), LEX))
    assert [[s.text for s in b] for b in blocks] == [["2nd", "left"], ["1st", "right"]]


# Route rules straight on frames.
def F(action: str, direction: str | None = None, count: int | None = None, **kw) -> Frame:
    return Frame(action, direction, count, **kw)


def test_drive_before_a_count_is_absorbed() -> None:
    assert rcl_of([F("move", "forward"), F("count", "left", 2)]) == [["count_left", 2]]


def test_drive_at_the_end_is_emitted() -> None:
    assert rcl_of([F("move", "forward")]) == [["move_forward"]]
    assert rcl_of([F("turn_around", "around"), F("move", "forward")]) == [
        ["turn_around"],
        ["move_forward"],
    ]


def test_drive_after_turning_into_a_hall_follows_it() -> None:
    assert rcl_of([F("count", "left", 1), F("move", "forward")]) == [
        ["count_left", 1],
        ["go_down_hall"],
    ]
    assert rcl_of([F("count", "left", 1), F("move", "forward", loose=True)]) == [
        ["count_left", 1],
        ["move_forward"],
    ]


def test_in_place_turn_only_first() -> None:
    assert rcl_of([F("turn", "left")]) == [["turn_left"]]
    assert rcl_of([F("move", "forward"), F("turn", "left")]) == [["count_left", 1]]
    assert rcl_of([F("turn_around", "around"), F("turn", "right")]) == [
        ["turn_around"],
        ["count_right", 1],
    ]
    assert rcl_of([F("move", "forward", distance_m=2.0), F("turn", "left")]) == [
        ["move_forward", 2.0],
        ["turn_left"],
    ]


def test_down_hall_then_turn_is_one_command() -> None:
    hall = F("down_hall", "down", destination="hallway")
    assert rcl_of([hall, F("turn", "right")]) == [["down_hall_turn", "right"]]
    assert rcl_of([hall, F("count", "left", 1, relative=True, loose=True)]) == [
        ["down_hall_turn", "left"]
    ]
    assert rcl_of([hall, F("count", "left", 4)]) == [["count_left", 4]]


@pytest.mark.parametrize(
    ("frames", "want"),
    [
        ([F("skip", "left", 1, relative=True), F("count", "left", None, relative=True)], 2),
        ([F("skip", None, 2, relative=True), F("count", "left", 3)], 3),
        ([F("skip", "left", 1), F("count", "left", 1)], 2),
        ([F("skip", "left", 1), F("skip", "left", 2), F("count", "left", 3)], 3),
        (
            [
                F("mention", "left", 1),
                F("skip", None, 0, relative=True),
                F("count", "left", None, relative=True),
            ],
            2,
        ),
        ([F("mention", "left", 1), F("count", "left", None, relative=True, refers=True)], 1),
    ],
)
def test_passed_openings_change_the_count_on_their_side(frames: list[Frame], want: int) -> None:
    assert rcl_of(frames) == [["count_left", want]]


def test_frames_with_a_problem_give_no_command() -> None:
    assert rcl_of([F("count", None, 2, problem="missing_side")]) == []


def test_route_rules_are_data() -> None:
    assert LEX.route_rules == RouteRules()  # lexicon.json states the defaults explicitly
    strict = RouteRules(in_place_turn_first=False, final_drive_in_hall="move_forward")
    got = frames_to_rcl([F("turn", "left")], LEX.max_commands, strict)
    assert queue_to_json(got) == [["count_left", 1]]
    got = frames_to_rcl([F("count", "left", 1), F("move", "forward")], LEX.max_commands, strict)
    assert queue_to_json(got) == [["count_left", 1], ["move_forward"]]


def test_before_a_landmark_the_turn_is_the_next_opening() -> None:
    for text in ("before you enter the room turn left", "turn left before you get to the end"):
        assert kind_blind(queue_to_json(parse(text).rcl)) == [["count_left", 1]], text


def test_located_block_and_what_to_do_there_are_one_count() -> None:
    for text in (
        "at the second right turn right",
        "Go to the second right. Turn right.",
        "when you get to the second door on the right, go in",
        "at the second door on the right you turn",
    ):
        assert kind_blind(queue_to_json(parse(text).rcl)) == [["count_right", 2]], text
