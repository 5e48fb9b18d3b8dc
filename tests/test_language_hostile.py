"""Any text gives a ParseResult, never an exception, in bounded time (issue 7, bad input)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nlnav_cli.language.parser import ParseResult, parse
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.rcl import SPEC, validate

LEX = load_lexicon()
WORDS = [
    "turn",
    "left",
    "right",
    "second",
    "take",
    "the",
    "door",
    "go",
    "down",
    "hall",
    "end",
    "last",
    "ignore",
    "pass",
    "-1",
    "0.5",
    "1000th",
    "zeroth",
    "again",
    "twice",
    "and",
    "then",
    ",",
    "this",
    "is",
    "room",
    "101",
    "to",
    "back",
    "around",
    "u-turn",
    "it",
    "next",
]


def check(result: ParseResult) -> None:
    assert isinstance(result, ParseResult)
    assert len(result.rcl) <= LEX.max_commands
    for cmd in result.rcl:
        assert cmd.name in SPEC
        validate(cmd)
        if SPEC[cmd.name] == "count":
            assert 1 <= int(cmd.arg) <= LEX.max_count  # type: ignore[arg-type]
    if not result.rcl:
        assert not result.understood
    result.to_json()


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.text(max_size=300))
def test_any_text(text: str) -> None:
    check(parse(text))


@settings(max_examples=150, deadline=None)
@given(st.lists(st.sampled_from(WORDS), max_size=30).map(" ".join))
def test_any_mix_of_direction_words(text: str) -> None:
    check(parse(text))


@pytest.mark.parametrize(
    "text",
    [
        "",
        "    \t  ",
        "left " * 2000,
        "x" * 10_000,
        "\x00\x01\x02\x1b[31mred\x1b[0m",
        "\u200b\u200c\u200d\ufeff",
        "😀🚀🤖" * 100,
        "直走然后左转",
        "иди прямо и поверни налево",
        "اذهب إلى اليسار",
        "'; DROP TABLE places; --",
        "$(rm -rf /); `reboot`",
        "take the 99999999999999999999th door on the left",
        "the 1000th door",
        "-1",
        "zeroth",
        "0.5 rooms",
        "turn left " * 500,
        "\n\n\n",
    ],
)
def test_hostile_lines(text: str) -> None:
    result = parse(text)
    check(result)


def test_counts_out_of_range_are_not_understood() -> None:
    for text in ("-1", "zeroth", "0.5 rooms", "the 1000th door on the left"):
        assert not parse(text).understood


def test_ten_thousand_characters_say_they_were_cut() -> None:
    result = parse("take the second left " * 500)
    assert result.notes
    assert len(result.rcl) <= LEX.max_commands
