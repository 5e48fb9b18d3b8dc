"""The shared contracts: RCL parsing and validation, the message catalogue, packaging."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest

from nlnav_cli.messages import catalogue, ordinal, say
from nlnav_cli.rcl import SPEC, Command, RclError, parse_queue, queue_to_json

ROOT = Path(__file__).resolve().parents[1]


def test_thesis_queues_round_trip() -> None:
    text = '[["turn_around"], ["count_right", 2], ["count_left", 1], ["down_hall_turn", "left"]]'
    queue = parse_queue(text)
    assert queue == (
        Command("turn_around"),
        Command("count_right", 2),
        Command("count_left", 1),
        Command("down_hall_turn", "left"),
    )
    assert queue_to_json(queue) == [
        ["turn_around"],
        ["count_right", 2],
        ["count_left", 1],
        ["down_hall_turn", "left"],
    ]


def test_single_bare_command_is_a_queue_of_one() -> None:
    assert parse_queue('["count_left", 2]') == (Command("count_left", 2),)
    assert parse_queue('["stop"]') == (Command("stop"),)


@pytest.mark.parametrize(
    "text, why",
    [
        ("not json", "not JSON"),
        ('{"a": 1}', "JSON list"),
        ('[["moonwalk"]]', "unknown command"),
        ('[["count_left", 0]]', "whole number"),
        ('[["count_left", -1]]', "whole number"),
        ('[["count_left", 1.5]]', "whole number"),
        ('[["count_left", true]]', "whole number"),
        ('[["down_hall_turn", "up"]]', "'left' or 'right'"),
        ('[["save_location", "  "]]', "place name"),
        ('[["turn_left", 3]]', "takes no argument"),
        ('[["move_forward", -2]]', "above 0"),
        ('[["count_left", 1, 2]]', "at most one argument"),
    ],
)
def test_bad_queues_say_why(text: str, why: str) -> None:
    with pytest.raises(RclError, match=re.escape(why)):
        parse_queue(text)


def test_whole_float_counts_are_accepted() -> None:
    assert parse_queue('[["count_right", 3.0]]') == (Command("count_right", 3),)


def test_every_command_has_a_known_argument_kind() -> None:
    assert set(SPEC.values()) <= {None, "count", "side", "name", "distance"}


def test_ordinals() -> None:
    assert [ordinal(n) for n in (1, 2, 3, 4, 11, 12, 13, 21, 22, 101, 111)] == [
        "1st",
        "2nd",
        "3rd",
        "4th",
        "11th",
        "12th",
        "13th",
        "21st",
        "22nd",
        "101st",
        "111th",
    ]


def test_catalogue_fills_fields() -> None:
    text = say("robot.count_not_found", ordinal="7th", noun="opening", side="left")
    assert text == "I could not find a 7th opening on the left."
    assert all(isinstance(v, str) and v for v in catalogue().values())


def test_every_subpackage_is_listed_in_pyproject() -> None:
    """pyproject lists packages by hand (so worlds/ can ship inside); none may be forgotten."""
    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    on_disk = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for p in (ROOT / "nlnav_cli").rglob("__init__.py")
    }
    assert on_disk - listed == set()
    dirs_with_code = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for p in (ROOT / "nlnav_cli").rglob("*.py")
        if "__pycache__" not in p.parts
    }
    assert dirs_with_code - listed == set(), "a folder of modules without __init__.py or listing"


def test_shipped_worlds_are_found_where_nlnav_is_installed() -> None:
    from nlnav_cli.paths import worlds_dir

    assert (worlds_dir() / "house.world").is_file()
    assert (worlds_dir() / "office.world").is_file()
