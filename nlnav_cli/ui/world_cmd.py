"""``nlnav world NAME [--png FILE]``: check a world file and see what it contains.

``nlnav world --random SEED`` prints a generated world file instead (stdout holds only the
file, so it can be redirected into one), and ``--png`` draws it.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from nlnav_cli.safe_text import clean
from nlnav_cli.sim.world import WorldError, load_world, parse_world


def register(sub: Any) -> None:
    p = sub.add_parser(
        "world",
        help="check a world file and summarise it (or draw it with --png)",
        description="Load a world by name or path, report errors by file and line, "
        "and print its regions and poses; --png draws it. --random SEED prints a generated "
        "world file instead.",
    )
    p.add_argument("world", nargs="?", default="house", help="a world name or a world file")
    p.add_argument("--png", metavar="FILE", help="write a picture of the world")
    p.add_argument(
        "--random",
        type=int,
        metavar="SEED",
        help="print a world generated from SEED (the same seed, the same file)",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from nlnav_cli.ui.map_view import PlotUnavailable
    from nlnav_cli.ui.world_view import save_world_png, summary

    info = sys.stdout
    try:
        if args.random is not None:
            from nlnav_cli.sim.worldgen import generate

            text = generate(args.random)
            world = parse_world(text, f"random_{args.random}.world")
            sys.stdout.write(text)
            info = sys.stderr  # stdout is the world file
        else:
            world = load_world(args.world)
            print("\n".join(clean(line) for line in summary(world)))  # names come from the file
    except WorldError as exc:
        print(f"nlnav: {clean(exc)}", file=sys.stderr)
        return 2
    if args.png:
        try:
            save_world_png(world, args.png)
        except PlotUnavailable:
            print("nlnav: drawing needs matplotlib: pip install 'nlnav[plot]'", file=sys.stderr)
            return 2
        except OSError as exc:
            print(f"nlnav: cannot write {clean(args.png)}: {exc.strerror}", file=sys.stderr)
            return 2
        print(f"wrote {clean(args.png)}", file=info)
    return 0
