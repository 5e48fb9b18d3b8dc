"""Every meta-command has a one-line description, and every `nlnav` subcommand has help."""

from __future__ import annotations

import argparse

from nlnav_cli.cli import build_parser
from nlnav_cli.dialog.meta import COMMANDS


def test_every_meta_command_has_a_one_line_description() -> None:
    names = [c.name for c in COMMANDS]
    assert len(names) == len(set(names))
    for required in ("help", "where", "places", "save", "load", "reset", "world", "quit", "map"):
        assert required in names
    for cmd in COMMANDS:
        assert cmd.usage.startswith(f":{cmd.name}")
        assert cmd.needs_arg == (" " in cmd.usage)
        text = cmd.description
        assert text and "\n" not in text and len(text) <= 70


def test_every_subcommand_has_help() -> None:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    helps = {a.dest: a.help for a in sub._choices_actions}
    assert set(sub.choices) == {
        "chat",
        "run",
        "rcl",
        "parse",
        "eval",
        "faults",
        "bench",
        "robot",
        "map",
        "world",
    }
    for name in sub.choices:
        assert helps.get(name), f"nlnav {name} has no help line"
