"""The Robot Control Language: the contract between the language and control layers.

A command is written as a JSON array, as in the thesis (section 3.3):
``["turn_right"]``, ``["count_left", 2]``, ``["down_hall_turn", "right"]``,
``["save_location", "kitchen"]``. The language layer produces a queue of
``Command``; the control layer runs it. Neither imports the other.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any

# name -> kind of argument: None (no argument), "count" (whole number >= 1),
# "side" ("left" | "right"), "name" (a place name), "distance" (optional metres > 0).
SPEC: dict[str, str | None] = {
    "move_forward": "distance",  # the thesis's increase_linear_speed; optional distance in metres
    "stop": None,
    "turn_left": None,  # 90 degrees by odometry heading
    "turn_right": None,
    "turn_around": None,  # 180 degrees
    "count_left": "count",  # drive forward counting openings on that side, enter the Nth
    "count_right": "count",
    "last_left": "count",  # drive to the end remembering openings, enter the Nth from the end
    "last_right": "count",
    "count_doors_left": "count",  # as count_*, but only doorways into rooms count, not side halls
    "count_doors_right": "count",  # ("the third door on the right" with a corridor between doors)
    "count_halls_left": "count",  # only hallways branching off count: "the second corridor on the
    "count_halls_right": "count",  # left", "at the intersection turn right" (count_halls_right 1)
    "count_wide_left": "count",  # only wide doorless openings into rooms count (wider than any
    "count_wide_right": "count",  # door): "the big opening on the left, no door"
    "cross_junction": None,  # straight on across the next junction into the way opposite, or,
    # when the hall ends first (a dead end, an L-bend) in a doorway straight ahead, or the robot
    # stands at the end or a junction facing one, through it into the room ("the door dead
    # ahead at the end of the hall"), stopping inside as count_* does, facing in
    "pass_left": "count",  # drive past N openings on that side without turning, stop just past
    "pass_right": "count",  # the Nth: "go past the first door on the right, then the next left"
    "pass_things_left": "count",  # drive past N things standing against that side's wall (a
    "pass_things_right": "count",  # bench, a plant), stop just past the Nth: "after the second
    # plant, the next door on the right" ([pass_things_right, 2], [count_doors_right, 1])
    "exit_room": None,  # face the room's doorway (seen by the lidar), drive up into the door frame
    "go_down_hall": None,  # follow the hallway, round its bends, to a junction or a dead end
    "down_hall_turn": "side",  # go to the end, then turn to that side if it is open
    "round_bend": None,  # to where the hall bends, then turn the one way it goes on
    "save_location": "name",
    "go_to_location": "name",
}

SIDES = ("left", "right")
PLACE_COMMANDS = frozenset({"go_to_location", "save_location"})  # the commands naming a place


class RclError(ValueError):
    """A queue or command that is not valid RCL; the message says why, for a person."""


@dataclass(frozen=True)
class Command:
    """One RCL command. ``arg`` is None, an int count, a side, a place name or metres."""

    name: str
    arg: int | float | str | None = None

    def __post_init__(self) -> None:
        validate(self)

    def to_json(self) -> list[Any]:
        return [self.name] if self.arg is None else [self.name, self.arg]

    def __str__(self) -> str:
        return json.dumps(self.to_json())


def validate(cmd: Command) -> None:
    if cmd.name not in SPEC:
        raise RclError(f"unknown command {cmd.name!r}")
    kind = SPEC[cmd.name]
    arg = cmd.arg
    if kind is None:
        if arg is not None:
            raise RclError(f"{cmd.name} takes no argument")
    elif kind == "count":
        if isinstance(arg, bool) or not isinstance(arg, int) or arg < 1:
            raise RclError(f"{cmd.name} needs a whole number of 1 or more, got {arg!r}")
    elif kind == "side":
        if arg not in SIDES:
            raise RclError(f"{cmd.name} needs 'left' or 'right', got {arg!r}")
    elif kind == "name":
        if not isinstance(arg, str) or not arg.strip():
            raise RclError(f"{cmd.name} needs a place name")
    elif kind == "distance" and arg is not None:
        ok = isinstance(arg, int | float) and not isinstance(arg, bool)
        if not ok or not math.isfinite(float(arg)) or float(arg) <= 0:
            raise RclError(f"{cmd.name} needs a distance in metres above 0, got {arg!r}")


def command_from_json(item: Any) -> Command:
    if isinstance(item, str):
        item = [item]
    if not isinstance(item, list) or not item or not isinstance(item[0], str):
        raise RclError(f'each command is a JSON array like ["turn_left"], got {item!r}')
    if len(item) > 2:
        raise RclError(f"a command has at most one argument, got {item!r}")
    name = item[0].lower()
    arg = item[1] if len(item) == 2 else None
    if SPEC.get(name) == "count" and isinstance(arg, float) and arg.is_integer():
        arg = int(arg)
    return Command(name, arg)


def parse_queue(text: str) -> tuple[Command, ...]:
    """Parse a JSON list of commands; raises RclError with a reason a person can act on."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise RclError(f"not JSON ({exc.msg} at column {exc.colno})") from None
    except RecursionError:
        raise RclError("not a queue (lists nested too deeply)") from None
    if not isinstance(data, list):
        raise RclError('a queue is a JSON list of commands, e.g. [["count_left", 2]]')
    bare = data and isinstance(data[0], str) and len(data) <= 2 and data[0] in SPEC
    if bare and (len(data) == 1 or not isinstance(data[1], list)):
        return (command_from_json(data),)  # a single bare command such as ["count_left", 2]
    return tuple(command_from_json(item) for item in data)


def queue_to_json(queue: tuple[Command, ...] | list[Command]) -> list[list[Any]]:
    return [c.to_json() for c in queue]
