"""The place commands of a queue: going to a place and naming one, apart from the steps.

A reader that reads a line again keeps its new reading only when no place said in the line
is dropped or changed; the readers share this one set of the place commands, and the lists
of the places a parse goes to and saves, so they all judge "a place said" alike.
"""

from __future__ import annotations

from collections.abc import Iterable

from nlnav_cli.rcl import PLACE_COMMANDS, Command

__all__ = ["PLACE_COMMANDS", "places_gone_to", "places_said", "places_saved"]


def places_gone_to(rcl: Iterable[Command]) -> list[str]:
    """The places the queue goes to, in order."""
    return [str(c.arg) for c in rcl if c.name == "go_to_location"]


def places_saved(rcl: Iterable[Command]) -> list[str]:
    """The names the queue saves, in order."""
    return [str(c.arg) for c in rcl if c.name == "save_location"]


def places_said(rcl: Iterable[Command]) -> list[tuple[str, str]]:
    """Every place command of the queue as (command, place), in order."""
    return [(c.name, str(c.arg)) for c in rcl if c.name in PLACE_COMMANDS]
