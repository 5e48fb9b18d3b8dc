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


def test_every_help_example_is_understood() -> None:
    """:help's example sentences are real: each gives a queue (answers are the chat's words)."""
    from nlnav_cli.dialog.meta import help_examples
    from nlnav_cli.dialog.words import answer_of, default_words, is_stop
    from nlnav_cli.language.parser import parse

    examples = help_examples()
    assert len(examples) >= 5
    for kind, sentences in examples.items():
        for sentence in sentences:
            words = default_words()
            if answer_of(sentence, words) is not None or is_stop(sentence, words):
                continue
            parsed = parse(sentence, known_places=["kitchen"])
            assert parsed.rcl and not parsed.unknown, (kind, sentence)


def test_help_fits_an_80_column_terminal() -> None:
    from nlnav_cli.dialog.session import Session

    s = Session("house", "start", seed=0, memory_only=True)
    try:
        rows = s.handle(":help").reply.splitlines()
    finally:
        s.close()
    assert max(len(r) for r in rows) <= 80, max(rows, key=len)


def test_each_subcommand_is_found_in_the_module_that_registers_it() -> None:
    """`nlnav CMD` builds only CMD's module (fast start-up): the map must be right."""
    from nlnav_cli.cli import COMMAND_MODULE

    full = build_parser()
    sub = next(a for a in full._actions if isinstance(a, argparse._SubParsersAction))
    assert set(COMMAND_MODULE) == set(sub.choices)
    for name in COMMAND_MODULE:
        one = build_parser(name)
        one_sub = next(a for a in one._actions if isinstance(a, argparse._SubParsersAction))
        assert name in one_sub.choices
