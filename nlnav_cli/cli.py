"""The ``nlnav`` command: a thin dispatcher over subcommands that live with their layers.

Each subcommand module exposes ``register(subparsers)``, which adds its parser
and sets ``func`` to a ``run(args) -> int``. The modules are imported only for the
command line, so the heavy parts (spaCy, pybullet) load when a command needs them.
"""

from __future__ import annotations

import argparse
import atexit
import contextlib
import importlib
import os
import sys
import threading

# Which module registers each subcommand: `nlnav parse ...` imports only parse_cmd, not
# the simulator (pybullet) or rich's progress bars that other subcommands need at import.
# tests/test_dialog_registry.py checks this against what the modules register.
COMMAND_MODULE: dict[str, str] = {
    "chat": "nlnav_cli.ui.chat_cmd",
    "run": "nlnav_cli.ui.chat_cmd",
    "rcl": "nlnav_cli.ui.rcl_cmd",
    "parse": "nlnav_cli.language.parse_cmd",
    "eval": "nlnav_cli.eval.eval_cmd",
    "faults": "nlnav_cli.eval.eval_cmd",
    "bench": "nlnav_cli.eval.bench_cmd",
    "robot": "nlnav_cli.eval.robot_figures",
    "map": "nlnav_cli.ui.map_cmd",
    "world": "nlnav_cli.ui.world_cmd",
}


# Each module's register() adds one or more subcommands.
SUBCOMMANDS: tuple[str, ...] = tuple(dict.fromkeys(COMMAND_MODULE.values()))


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The whole command line, or with ``only`` just the module that registers that command."""
    parser = argparse.ArgumentParser(
        prog="nlnav",
        description="Steer a simulated Turtlebot3 through a house with plain English.",
        epilog="Without a COMMAND, nlnav is the chat: nlnav chat --help lists its options"
        " and says how saved places work.",
    )
    from nlnav_cli import __version__

    parser.add_argument("--version", action="version", version=f"nlnav {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for modname in SUBCOMMANDS if only is None else (COMMAND_MODULE[only],):
        importlib.import_module(modname).register(sub)
    return parser


def command_line(argv: list[str] | None = None) -> list[str]:
    """The arguments, with the implied 'chat' of a bare `nlnav` (or one with only chat
    options) put in front."""
    argv = list(sys.argv[1:] if argv is None else argv)
    bare = not argv or (argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version"))
    return ["chat", *argv] if bare else argv


def main(argv: list[str] | None = None) -> int:
    from nlnav_cli.lazy_spacy_cli import defer

    defer()  # spaCy's own command line loads only if used (nlnav_cli/lazy_spacy_cli.py)
    argv = command_line(argv)
    parser = build_parser(argv[0] if argv and argv[0] in COMMAND_MODULE else None)
    try:
        args = parser.parse_args(argv)
    except SystemExit as done:  # --help, --version, or a usage error argparse has printed
        return done.code if isinstance(done.code, int) else 2
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except BrokenPipeError:
        return reader_went_away()


# Commands that end by the quick exit (``run``): they leave no file to be flushed at
# teardown (places are written and closed as they are made), so the process ends when
# the last answer is out.
QUICK_EXIT = frozenset({"chat", "run", "parse"})


def run(argv: list[str] | None = None) -> int:
    """The process's entry (``nlnav``, ``python -m nlnav_cli``): ``main``, then for the
    commands in QUICK_EXIT the quick exit. Tests call ``main``, which always returns."""
    code = main(argv)
    words = command_line(argv)
    if words and words[0] in QUICK_EXIT:
        quick_exit(code)
    return code


def quick_exit(code: int) -> int:
    """Flush stdout and stderr, run the atexit handlers, and end the process with ``code``
    without the interpreter's teardown.

    Why: after the last answer, tearing down the interpreter (freeing spaCy's model, its
    85,000 strings and some 900 modules one object at a time) took 0.55 s of a 3.3 s
    `printf 'moonwalk\n' | nlnav` under load (measured with and without ``os._exit``);
    the operating system frees the memory at once. Returns (the ordinary exit follows)
    only when a thread other than daemons is still running, which the teardown would wait
    for."""
    main_thread = threading.main_thread()
    if any(t is not main_thread and not t.daemon and t.is_alive() for t in threading.enumerate()):
        return code
    for stream in (sys.stdout, sys.stderr):
        try:
            if stream is not None:
                stream.flush()
        except BrokenPipeError:
            code = reader_went_away()
        except (OSError, ValueError):
            pass
    run_exitfuncs = getattr(atexit, "_run_exitfuncs", None)
    if run_exitfuncs is None:  # not CPython: keep the ordinary exit
        return code
    run_exitfuncs()
    with contextlib.suppress(OSError, ValueError):
        sys.stdout.flush()
        sys.stderr.flush()
    os._exit(code)


def reader_went_away() -> int:
    """Output went to a closed pipe (``nlnav ... | head -1``): leave quietly, as ``cat`` does.

    stdout is pointed at /dev/null so the interpreter's last flush cannot raise again;
    the status is the shell's for a process ended by SIGPIPE (128 + 13).
    """
    with contextlib.suppress(OSError, ValueError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    return 141
