"""What the dialog core hands to a front end for each input line: a frozen value, no printing."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from nlnav_cli.control.contracts import RunResult
from nlnav_cli.rcl import Command


class Kind(StrEnum):
    """What kind of line it was, so a renderer knows what to show."""

    EMPTY = "empty"
    DIRECTIONS = "directions"  # parsed (and run, unless a question was asked)
    ANSWER = "answer"  # a yes/no answer to the pending question
    META = "meta"  # a :command
    BUSY = "busy"  # typed while the robot was running
    INVALID = "invalid"  # too long, or an internal problem reported plainly


@dataclass(frozen=True)
class Reply:
    input: str
    kind: Kind
    status: str  # the robot's state after the line: Ready, Run, Turn or Error
    reply: str  # everything nlnav said, question included
    question: str | None = None  # the clarification asked, if any
    frames: tuple[dict[str, Any], ...] = ()
    rcl: tuple[tuple[Any, ...], ...] = ()
    plan: str = ""  # the queue in English ("take the 2nd left")
    understood: bool | None = None  # None when the line was not parsed
    unknown: tuple[str, ...] = ()
    # simulator truth, display/tests only (read lazily before the robot first moves)
    truth: Mapping[str, Any] = field(default_factory=dict)
    result: RunResult | None = None  # None when nothing ran
    view: str | None = None  # an extra picture for the front end to draw ("map", "help")
    quit: bool = False
    queued: bool = False  # typed while driving: the front end runs it after the current queue

    def to_json(self) -> dict[str, Any]:
        return {
            "input": self.input,
            "frames": [dict(f) for f in self.frames],
            "rcl": [list(c) for c in self.rcl],
            "status": self.status,
            "reply": self.reply,
            "question": self.question,
            "truth": dict(self.truth),
            "kind": str(self.kind),
            "understood": self.understood,
            "unknown": list(self.unknown),
        }


@dataclass(frozen=True)
class Plan:
    """What a line means before anything moves ("show before it moves").

    ``reply`` is shown first: the frames, the queue and "I understood: ...", or, when
    ``queue`` is empty, the whole answer. ``Session.run(plan)`` drives the queue and
    returns the outcome; ``Session.handle`` composes both for piped mode and tests.
    """

    reply: Reply
    queue: tuple[Command, ...] = ()  # empty: nothing to run
    place: str | None = None  # the unknown place these directions answer
    rest: tuple[Command, ...] = ()  # :step: what stays waiting after ``queue``
    fields: dict[str, Any] = field(default_factory=dict)  # frames, rcl... for the outcome reply

    @property
    def drives(self) -> bool:
        return bool(self.queue)
