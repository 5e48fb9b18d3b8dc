"""`nlnav map TRANSCRIPT [--png FILE]`: replay directions through the chat, then draw the map.

The transcript is a golden transcript or a plain file of lines (the same files
`nlnav run` takes). Options in its '# nlnav ...' header apply unless the same
option is given on the command line with a value other than its default.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from nlnav_cli.cli_common import add_fault_arguments, add_robot_arguments
from nlnav_cli.messages import say
from nlnav_cli.safe_text import clean


def _add_options(p: argparse.ArgumentParser) -> None:
    add_robot_arguments(p)
    add_fault_arguments(p)


def register(sub: Any) -> None:
    p = sub.add_parser("map", help="replay a transcript of directions, then draw the robot's map")
    p.add_argument("transcript", metavar="TRANSCRIPT", help="a transcript or a file of lines")
    _add_options(p)
    p.add_argument("--png", metavar="FILE", help="also write the map as an image (needs [plot])")
    p.add_argument("--width", type=int, default=None, help="characters (default: the terminal)")
    p.add_argument("--quiet", action="store_true", help="draw the map only, not the replies")
    p.set_defaults(func=run)


def _with_header(args: argparse.Namespace, header: tuple[str, ...]) -> argparse.Namespace | str:
    """The header's options where the command line left the default; or why the header is bad."""
    p = argparse.ArgumentParser(add_help=False, exit_on_error=False)
    _add_options(p)
    defaults = vars(p.parse_args([]))
    try:
        given, _ = p.parse_known_args(list(header))
    except (argparse.ArgumentError, SystemExit) as exc:
        return str(exc)
    merged = vars(args).copy()
    for key, value in vars(given).items():
        if merged.get(key) == defaults.get(key):
            merged[key] = value
    return argparse.Namespace(**merged)


def run(args: argparse.Namespace) -> int:
    from nlnav_cli.ui.chat_cmd import map_extra, open_session
    from nlnav_cli.ui.map_view import PlotUnavailable, render, save_png, scene_of
    from nlnav_cli.ui.piped import run_lines
    from nlnav_cli.ui.transcript import read_transcript

    path = Path(args.transcript)
    try:
        script = read_transcript(path)
    except (OSError, UnicodeDecodeError) as exc:
        why = getattr(exc, "strerror", None) or exc.__class__.__name__
        print(clean(say("nav.map_no_transcript", path=path, why=why)), file=sys.stderr)
        return 2
    opts = _with_header(args, script.options)
    if isinstance(opts, str):
        print(say("nav.map_bad_header", path=path, why=opts), file=sys.stderr)
        return 2
    opts.kb = None
    session = open_session(opts, memory_only=True)
    if session is None:
        return 2
    from rich.console import Console

    console = Console(highlight=False, soft_wrap=False)
    sink = sys.stdout if not args.quiet else _Null()
    try:
        chunks: list[list[str]] = [[]]
        for line in script.inputs:  # None marks '# new session': the map is the last one's
            if line is None:
                chunks.append([])
            else:
                chunks[-1].append(line)
        for i, chunk in enumerate(chunks):
            if i:
                session.close()
                session = open_session(opts, memory_only=True)
                if session is None:
                    return 2
            run_lines(session, chunk, sink, extra=map_extra)
        scene = scene_of(session)
        if scene is None:
            print(say("chat.map_unavailable"))
            return 1
        width = args.width or min(console.width, 160)
        console.print(render(scene, width), no_wrap=True, crop=False, soft_wrap=True)
        if args.png:
            sim = session.rig.sim
            try:
                title = say("nav.map_png_title", world=session.world.name, path=path.name)
                save_png(args.png, scene, true_walls=session.world.wall_boxes,
                         start_world=sim.start_pose, true_trail=sim.true_trail,
                         title=title)  # fmt: skip
            except PlotUnavailable:
                print(say("nav.map_needs_plot"), file=sys.stderr)
                return 1
            except OSError as exc:
                print(say("nav.map_png_failed", path=args.png, why=exc.strerror or exc),
                      file=sys.stderr)  # fmt: skip
                return 1
            print(say("nav.map_png_written", path=args.png))
    finally:
        session.close()
    return 0


class _Null:
    def write(self, text: str) -> int:
        return len(text)

    def flush(self) -> None:
        pass
