"""The question the chat is waiting on, if any (thesis 3.3: it asks and waits for the person)."""

from __future__ import annotations

from dataclasses import dataclass

from nlnav_cli.rcl import Command


@dataclass(frozen=True)
class AwaitingPlace:
    """'I don't know where the kitchen is. Can you tell me how to get there?'

    The next directions are the answer; when they end Ready the place is saved.
    """

    place: str
    # the way there failed and the robot asked "Where should I go from here?": naming the
    # place it is in answers that, so the place question is not asked again with it
    lost: bool = False


@dataclass(frozen=True)
class AwaitingConfirm:
    """'I understood: take the 2nd left. I didn't understand 'ignore'. Shall I go ahead?'"""

    queue: tuple[Command, ...]
    place: str | None = None  # a place question this queue answers, if any


Pending = AwaitingPlace | AwaitingConfirm | None


def pending_place(p: Pending) -> str | None:
    if isinstance(p, AwaitingPlace):
        return p.place
    if isinstance(p, AwaitingConfirm):
        return p.place
    return None
