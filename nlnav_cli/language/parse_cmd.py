"""``nlnav parse [--json] TEXT``: show how a direction is understood, without a robot.

Exits 0 when the text gives at least one robot command, 1 when it understood nothing
(so scripts can tell), 2 for a usage error (argparse).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from nlnav_cli.messages import say


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "parse",
        help="show the frames and RCL queue that a typed direction becomes",
        description="Parse English directions into frames and a Robot Control Language queue."
        " Exits 1 when nothing was understood.",
    )
    p.add_argument("text", nargs="+", help="the directions, e.g. 'take the second left'")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--place",
        action="append",
        default=[],
        metavar="NAME",
        help="a place the robot already knows (repeatable)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from nlnav_cli.language.parser import parse

    result = parse(" ".join(args.text), known_places=args.place)
    if args.json:
        json.dump(result.to_json(), sys.stdout, ensure_ascii=True)  # no raw controls to a tty
        sys.stdout.write("\n")
    else:
        render(result)
    return 0 if result.rcl else 1


def render(result: Any) -> None:
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    from nlnav_cli.rcl import queue_to_json
    from nlnav_cli.safe_text import clean

    console = Console(highlight=False)
    table = Table(title=say("parse.frames_title"))
    repeats = any(getattr(f, "repeat", 1) > 1 for f in result.frames)
    times = ["times"] if repeats else []  # 'take two rights': count 1, two times
    for col in ("#", "action", "direction", "count", *times, "destination", "words"):
        table.add_column(col)
    for i, f in enumerate(result.frames, 1):
        cells = [f.action, f.direction, f.count, *([f.repeat] if repeats else []), f.destination]
        shown = ("" if c is None else escape(clean(c)) for c in cells)
        table.add_row(str(i), *shown, escape(clean(" ".join(f.words))))
    console.print(table)
    console.print(f"[bold]{say('parse.rcl_title')}:[/bold] ", end="")
    console.print(json.dumps(queue_to_json(result.rcl)), markup=False)
    state = say("parse.understood_yes") if result.understood else say("parse.understood_no")
    console.print(state)
    if result.unknown:
        words = ", ".join(result.unknown)
        console.print(clean(say("parse.unknown_words", words=words)), markup=False)
    for note in result.notes:
        console.print(clean(note), markup=False)
