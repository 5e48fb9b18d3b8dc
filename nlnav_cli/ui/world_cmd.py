"""``nlnav world NAME [--png FILE]``: check a world file and see what it contains."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from nlnav_cli.safe_text import clean
from nlnav_cli.sim.world import WorldError, load_world


def register(sub: Any) -> None:
    p = sub.add_parser(
        "world",
        help="check a world file and summarise it (or draw it with --png)",
        description="Load a world by name or path, report errors by file and line, "
        "and print its regions and poses; --png draws it.",
    )
    p.add_argument("world", nargs="?", default="house", help="a world name or a world file")
    p.add_argument("--png", metavar="FILE", help="write a picture of the world")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from nlnav_cli.ui.map_view import PlotUnavailable
    from nlnav_cli.ui.world_view import save_world_png, summary

    try:
        world = load_world(args.world)
    except WorldError as exc:
        print(f"nlnav: {clean(exc)}", file=sys.stderr)
        return 2
    print("\n".join(clean(line) for line in summary(world)))  # names come from the file
    if args.png:
        try:
            save_world_png(world, args.png)
        except PlotUnavailable:
            print("nlnav: drawing needs matplotlib: pip install 'nlnav[plot]'", file=sys.stderr)
            return 2
        except OSError as exc:
            print(f"nlnav: cannot write {clean(args.png)}: {exc.strerror}", file=sys.stderr)
            return 2
        print(f"wrote {clean(args.png)}")
    return 0
