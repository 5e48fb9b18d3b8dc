"""`nlnav` (the chat, the default subcommand) and `nlnav run FILE` (replay a transcript).

Interactive when stdin is a terminal, piped otherwise. Start-up loads the
simulator and the language model once; `--startup-check` stops at the first
prompt and prints how long that took (for `nlnav bench`).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TextIO

from nlnav_cli.cli_common import add_fault_arguments, add_robot_arguments, faults_from_args

STARTUP_ENV = "NLNAV_STARTUP_CHECK"  # set to 1: same as --startup-check


class Terminated(Exception):
    """SIGTERM, SIGHUP or SIGQUIT arrived: save and leave with status 0."""


# Signals that end the session the way SIGTERM does: stop the robot, save, say so, leave.
# SIGHUP is the terminal going away; SIGQUIT (Ctrl-\\) would otherwise dump core silently.
ENDING_SIGNALS = (signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT)


PLACES_HELP = (
    "Places you teach the robot are saved per world in your data folder and come back in the"
    " next interactive session (it says so at start; --fresh starts without them). Piped"
    " input starts fresh unless --kb FILE is given, so a script gives the same output on"
    " every machine."
)


def _chat_options(p: argparse.ArgumentParser) -> None:
    add_robot_arguments(p)
    p.add_argument(
        "--kb",
        metavar="FILE",
        help="the places file (default: one per world in the terminal; none when piped)",
    )
    p.add_argument(
        "--fresh",
        action="store_true",
        help="start with no saved places and keep new ones for this session only",
    )
    p.add_argument(
        "--confirm",
        action="store_true",
        help="preview mode: show the queue and wait for yes, no, :step or new words",
    )
    p.add_argument("--json", action="store_true", help="one JSON object per input line")
    add_fault_arguments(p)


def register(sub: Any) -> None:
    chat = sub.add_parser(
        "chat",
        help="talk to the robot in plain English (the default)",
        description="Talk to the robot in plain English. " + PLACES_HELP,
    )
    _chat_options(chat)
    chat.add_argument(
        "--pace",
        type=float,
        default=4.0,
        metavar="X",
        help="interactive only: run the simulation at most X times real time (0: full speed)",
    )
    chat.add_argument(
        "--startup-check",
        action="store_true",
        help="start up as usual, print the seconds to the first prompt, and leave",
    )
    chat.set_defaults(func=run_chat)
    run = sub.add_parser("run", help="replay a transcript file through the chat")
    run.add_argument("file", metavar="FILE", help="a transcript (> lines) or a file of lines")
    _chat_options(run)
    run.add_argument("--check", action="store_true", help="compare with the file; 1 if different")
    run.add_argument("--update", action="store_true", help="rewrite the golden transcript")
    run.set_defaults(func=run_file)


def _err(text: str) -> None:
    from nlnav_cli.safe_text import clean

    print(f"nlnav: {clean(text, newlines=True)}", file=sys.stderr)


def open_session(args: argparse.Namespace, *, memory_only: bool = False) -> Any:
    """A Session from the options, or None after saying what is wrong."""
    from nlnav_cli.dialog.session import Session
    from nlnav_cli.sim.world import WorldError

    try:
        faults = faults_from_args(args)
        fresh = bool(getattr(args, "fresh", False))
        session = Session(
            args.world,
            args.start,
            args.robot,
            args.seed,
            faults,
            None if fresh else args.kb,
            memory_only=memory_only or fresh,
        )
        session.confirm = bool(getattr(args, "confirm", False))
        return session
    except WorldError as exc:
        _err(str(exc))
    except (ValueError, KeyError) as exc:
        _err(exc.args[0] if isinstance(exc, KeyError) and exc.args else str(exc))
    return None


def map_extra(session: Any, reply: Any) -> list[str]:
    """The map drawn as plain text for :map (engineer E's renderer), when it is there."""
    if reply.view != "map":
        return []
    try:
        from nlnav_cli.ui.map_view import map_text
    except ImportError:
        from nlnav_cli.messages import say

        return [say("chat.map_unavailable")]
    return map_text(session, width=80, height=40).splitlines()


def _install_signals(session: Any, ended: list[bool]) -> Callable[[], None]:
    """SIGTERM, SIGHUP, SIGQUIT: stop the robot and end after this line (places are saved
    as they are made, and again on close). SIGINT while driving: stop the robot."""

    def on_term(signum: int, frame: Any) -> None:
        if not ended:
            with contextlib.suppress(OSError, ValueError, RuntimeError):
                name = signal.Signals(signum).name
                print(f"nlnav: {name}: stopping; the places are saved.", file=sys.stderr)
        ended.append(True)
        session.stop()
        if not session.running:
            raise Terminated

    def on_int(signum: int, frame: Any) -> None:
        if session.running:
            session.stop()
        else:
            raise KeyboardInterrupt

    old = {sig: signal.signal(sig, on_term) for sig in ENDING_SIGNALS}
    old[signal.SIGINT] = signal.signal(signal.SIGINT, on_int)

    def restore() -> None:
        for sig, handler in old.items():
            signal.signal(sig, handler)

    return restore


class Warmup:
    """Loads the language model in a thread. The interactive chat starts it just after the
    first prompt is drawn (so the prompt comes up fast); the first line that needs the
    parser waits for it (``wait``)."""

    def __init__(self) -> None:
        self._thread = threading.Thread(target=self._load, name="nlnav-warmup", daemon=True)
        self._lock = threading.Lock()
        self.error: BaseException | None = None

    def _load(self) -> None:
        try:
            from nlnav_cli.language.text.nlp import warm_up

            warm_up()
        except BaseException as exc:  # the parser raises it again when first used
            self.error = exc

    def start(self) -> Warmup:
        with self._lock:
            if not self._thread.is_alive() and self._thread.ident is None:
                self._thread.start()
        return self

    def wait(self) -> None:
        self.start()
        self._thread.join()


def run_chat(args: argparse.Namespace) -> int:
    started = time.perf_counter()
    interactive = sys.stdin.isatty() and sys.stdout.isatty() and not args.json
    warm = Warmup()
    # Piped input starts fresh unless --kb is given: the same script, the same output anywhere.
    session = open_session(args, memory_only=not interactive and args.kb is None)
    if session is None:
        return 2
    if args.startup_check or os.environ.get(STARTUP_ENV) == "1":
        import nlnav_cli.ui.repl  # noqa: F401  (what the prompt needs besides the session)

        prompt_s = time.perf_counter() - started
        warm.wait()
        ready_s = time.perf_counter() - started
        print(f"startup_s={prompt_s:.3f} model_ready_s={ready_s:.3f}")
        session.close()
        return 0
    if interactive:
        from nlnav_cli.ui.repl import run_repl

        return run_repl(session, pace=args.pace or None, warmup=warm)
    warm.wait()
    from nlnav_cli.ui.piped import byte_lines

    lines = byte_lines(sys.stdin.buffer)
    return _run_piped(session, lines, sys.stdout, json_mode=args.json, announce=bool(args.kb))


def _run_piped(
    session: Any, lines: Any, out: TextIO, *, json_mode: bool, announce: bool = False
) -> int:
    """``announce``: say what the --kb file brought back (piped mode starts fresh otherwise)."""
    from nlnav_cli.ui.piped import run_lines

    ended: list[bool] = []
    restore = _install_signals(session, ended)
    try:
        if not json_mode:
            if announce and len(session.kb):  # --kb brought places back: say which
                out.write(session.memory_notice() + "\n")
            for notice in session.startup_notices():
                out.write(notice + "\n")
        read = [0]

        def counted() -> Iterator[str]:
            for line in lines:
                read[0] += 1
                yield line

        code = run_lines(
            session,
            counted(),
            out,
            json_mode=json_mode,
            extra=map_extra,
            should_end=lambda: bool(ended),
        )
        if not read[0]:  # stdin was already at its end: say how to use it, not nothing
            from nlnav_cli.messages import say

            print(say("chat.eof_hint"), file=sys.stderr)
        return code
    except Terminated:
        return 0
    except KeyboardInterrupt:
        return 130
    finally:
        restore()
        session.close()


def _options(script: Any, args: argparse.Namespace | None) -> argparse.Namespace | str:
    """The session options: the transcript's '# nlnav ...' header, else the command line's."""
    if script.options or args is None:
        parser = argparse.ArgumentParser(prog="nlnav", add_help=False, exit_on_error=False)
        _chat_options(parser)
        try:
            return parser.parse_args(list(script.options))
        except (SystemExit, argparse.ArgumentError):
            return (
                f"{script.path}: the header '# nlnav {' '.join(script.options)}' has a bad option"
            )
    return args


def replay(path: Path, args: argparse.Namespace | None = None) -> tuple[str, str] | str:
    """(expected, actual) text of a transcript replayed in a fresh session; or an error text.

    The file's '# nlnav ...' header gives the options; without one, ``args`` does.
    """
    from nlnav_cli.ui.piped import run_lines
    from nlnav_cli.ui.transcript import NEW_SESSION, compose, read_transcript

    try:
        script = read_transcript(path)
    except (OSError, UnicodeDecodeError) as exc:
        return f"could not read {path}: {exc}"
    opts = _options(script, args)
    if isinstance(opts, str):
        return opts
    out = io.StringIO()
    segments: list[list[str]] = [[]]
    for item in script.inputs:
        if item is None:
            segments.append([])
        else:
            segments[-1].append(item)
    for n, segment in enumerate(segments):
        if n:
            out.write(NEW_SESSION + "\n")
        session = open_session(opts, memory_only=opts.kb is None)
        if session is None:
            return ""  # open_session has said why
        try:
            for notice in session.startup_notices():
                out.write(notice + "\n")
            run_lines(session, segment, out, extra=map_extra)
        finally:
            session.close()
    return script.text, compose(script.preamble, []) + out.getvalue()


def run_file(args: argparse.Namespace) -> int:
    from nlnav_cli.ui.transcript import normalise

    path = Path(args.file)
    if args.json:
        from nlnav_cli.ui.transcript import read_transcript

        try:
            script = read_transcript(path)
        except (OSError, UnicodeDecodeError) as exc:
            _err(f"could not read {path}: {exc}")
            return 2
        opts = _options(script, args)
        if isinstance(opts, str):
            _err(opts)
            return 2
        session = open_session(opts, memory_only=opts.kb is None)
        if session is None:
            return 2
        lines = iter([i for i in script.inputs if i is not None])
        return _run_piped(session, lines, sys.stdout, json_mode=True)
    result = replay(path, args)
    if isinstance(result, str):
        if result:
            _err(result)
        return 2
    expected, actual = result
    if args.update:
        from nlnav_cli.dialog.places.kb import atomic_write_text

        atomic_write_text(path, actual, like=os.stat(path))  # keep the transcript's mode
        print(f"rewrote {path}")
        return 0
    sys.stdout.write(actual)
    if args.check and normalise(expected) != normalise(actual):
        import difflib

        diff = difflib.unified_diff(
            normalise(expected).splitlines(),
            normalise(actual).splitlines(),
            "expected",
            "actual",
            lineterm="",
        )
        _err("the replay differs from the transcript:\n" + "\n".join(diff))
        return 1
    return 0
