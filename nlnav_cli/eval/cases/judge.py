"""Deciding a study case: would the chat have asked a question, and did the robot get there right?

Kept apart from the runner so the rules are plain functions that fast tests pin down.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from nlnav_cli.dialog.describe import describe_plan
from nlnav_cli.dialog.words import default_words
from nlnav_cli.messages import say
from nlnav_cli.rcl import command_from_json


def question_for(
    understood: bool,
    unknown: Sequence[str],
    rcl: Sequence[Sequence[Any]],
    known_places: Iterable[str] = (),
) -> str | None:
    """The clarification the chat would ask before moving, or None when it would just go.

    Not understood, partly understood (words it could not use) and a go-to to a place
    nobody has taught it all stop a one-sentence study case, as in the thesis.
    """
    words = " ".join(unknown)
    if not rcl:
        return say("eval.not_understood", words=words) if words else say("eval.nothing_understood")
    places = {p.lower() for p in known_places} | {"start"}  # where it began is always known
    for cmd in rcl:  # the chat asks about an unknown place first, as nlnav's dialog does
        if cmd[0] == "go_to_location" and len(cmd) > 1 and str(cmd[1]).lower() not in places:
            return say("eval.unknown_place", name=cmd[1])
    if unknown or not understood:
        if not words:
            return say("eval.partly_no_words", understood=describe_rcl(rcl))
        return say("eval.partly", understood=describe_rcl(rcl), words=words)
    return None


def describe_rcl(rcl: Sequence[Sequence[Any]]) -> str:
    """The queue in the chat's own words ("take the 2nd left"), so reasons read as its questions."""
    queue = [command_from_json(list(c)) for c in rcl]
    return describe_plan(queue, default_words())


def collapse(regions: Iterable[str | None]) -> tuple[str, ...]:
    """Repeats collapsed and points outside every region skipped."""
    out: list[str] = []
    for r in regions:
        if r is not None and (not out or out[-1] != r):
            out.append(r)
    return tuple(out)


def verdict(
    *,
    goal: str,
    path: Sequence[str],
    final_region: str | None,
    regions: Sequence[str],
    ready: bool,
    failure_message: str | None,
    collisions: int,
) -> str | None:
    """Why the run does not count as a success, or None when it does.

    Success is the thesis's: the requested room, by the requested route, and (past the
    thesis) the run ended in Ready without touching anything.
    """
    if not ready:
        return say("eval.run_error", message=failure_message or "?")
    if collisions > 0:
        return say("eval.collision", count=collisions)
    if final_region != goal:
        final = final_region if final_region is not None else say("eval.outside")
        return say("eval.wrong_room", final=final, goal=goal)
    if tuple(regions) != tuple(path):
        return say("eval.wrong_path", goal=goal, got=" > ".join(regions), want=" > ".join(path))
    return None
