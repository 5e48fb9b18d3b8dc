"""The ``nlnav`` command: a thin dispatcher over subcommands that live with their layers.

Each subcommand module exposes ``register(subparsers)``, which adds its parser
and sets ``func`` to a ``run(args) -> int``. The modules are imported only for the
command line, so the heavy parts (spaCy, pybullet) load when a command needs them.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# Each module's register() adds one or more subcommands.
SUBCOMMANDS: tuple[str, ...] = (
    "nlnav_cli.ui.chat_cmd",  # nlnav (chat, default), nlnav run FILE
    "nlnav_cli.control.rcl_cmd",  # nlnav rcl
    "nlnav_cli.language.parse_cmd",  # nlnav parse
    "nlnav_cli.eval.eval_cmd",  # nlnav eval
    "nlnav_cli.eval.bench_cmd",  # nlnav bench
    "nlnav_cli.ui.map_cmd",  # nlnav map
    "nlnav_cli.ui.world_cmd",  # nlnav world
)


# Which module registers each subcommand: `nlnav parse ...` imports only parse_cmd, not
# the simulator (pybullet) or rich's progress bars that other subcommands need at import.
# tests/test_dialog_registry.py checks this against what the modules register.
COMMAND_MODULE: dict[str, str] = {
    "chat": "nlnav_cli.ui.chat_cmd",
    "run": "nlnav_cli.ui.chat_cmd",
    "rcl": "nlnav_cli.control.rcl_cmd",
    "parse": "nlnav_cli.language.parse_cmd",
    "eval": "nlnav_cli.eval.eval_cmd",
    "faults": "nlnav_cli.eval.eval_cmd",
    "bench": "nlnav_cli.eval.bench_cmd",
    "map": "nlnav_cli.ui.map_cmd",
    "world": "nlnav_cli.ui.world_cmd",
}


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The whole command line, or with ``only`` just the module that registers that command."""
    parser = argparse.ArgumentParser(
        prog="nlnav",
        description="Steer a simulated Turtlebot3 through a house with plain English.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for modname in SUBCOMMANDS if only is None else (COMMAND_MODULE[only],):
        importlib.import_module(modname).register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    # A bare `nlnav` (or one with only chat options) is the chat.
    bare = not argv or (argv[0].startswith("-") and argv[0] not in ("-h", "--help"))
    if bare:
        argv = ["chat", *argv]
    parser = build_parser(argv[0] if argv and argv[0] in COMMAND_MODULE else None)
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    return int(args.func(args) or 0)
