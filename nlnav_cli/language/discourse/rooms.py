"""One room at a time: once the route goes into a room, nothing is chosen until it leaves.

A room is where a route ends, or it is left again by a door, so a decision said after a
door the robot went into, with no way out between, cannot be a next step. It is the same
door said again ("the toilet is the first door on your right. Turn right and go in"), or
the door was said first, as where the goal is, and the steps after are the way there
("The living room is the big opening on the left after the bend. So go up to the end,
turn right and go into it"). Reading it as two decisions is what sends the robot looking
for a second door inside a room.
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.route_tidy import about_a_place
from nlnav_cli.rcl import SIDES

_INTO_ROOM = frozenset({"door", "wide"})  # count kinds that go into a room
_LEAVES = frozenset({"exit", "turn_around"})  # a way out of the room, so the next choice is new
_STEERS = frozenset({"count", "last", "turn", "end_turn", "down_hall", "move", "bend", "cross"})
_ALONG = frozenset({"end_turn", "bend", "cross"})  # steps that reach another decision point
_CHOICES = frozenset({"count", "last", "turn", "end_turn"})
_IT = frozenset({"it", "in", "there"})  # the last word of "take it", "go in", "in there"


def one_room_at_a_time(frames: list[Frame], sentences: list[int]) -> list[Frame]:
    """Merge the decisions said after a door entered with it, as one decision point.
    ``sentences`` gives each frame's sentence (a frame added after the blocks, such as the
    name where the route ends, may have none: it belongs to the last)."""
    out = list(frames)
    said_in = [*sentences, *[sentences[-1] if sentences else 0] * (len(out) - len(sentences))]
    k = 0
    while k < len(out):
        door = out[k]
        if not _enters_a_room(door):
            k += 1
            continue
        after = _until_a_way_out(out, k)
        steering = [j for j in after if out[j].action in _STEERS]
        overview = _described(door) and not _names_its_door(out, door, steering)
        if steering and overview and _goes_on(out, door, steering):
            later = [j for j in steering if said_in[j] > said_in[k]]
            for j in [*range(k), *steering] if later else ():
                same = said_in[j] == said_in[k] and (j > k or _one_clause(out[j], door))
                if same and out[j].action in _STEERS:  # "the lounge is on the right after
                    out[j] = replace(out[j], action="note", problem=None)  # the bend. Go..."
            steering = later or steering
        sides = {out[j].direction for j in steering if out[j].direction in ("left", "right")}
        if steering and _goes_on(out, door, steering):
            if _described(door):  # "take the first door on the left. At the end, ...": steps
                out, said_in = _the_way_then_the_door(out, said_in, k, steering)
        elif steering and not sides - {door.direction}:
            counted = _counts_it(out, k, steering)
            if counted is not None:  # "door on right, count four. Fourth door right, go in"
                out[k] = replace(door, action="note")
                steering = [j for j in steering if j != counted]
            for j in steering:  # "..., turn right and go in": the same door again
                out[j] = replace(out[j], action="note", problem=None)
        k += 1  # nothing chosen after it, or only a choice on the other side: left as said
    return out


def _enters_a_room(f: Frame) -> bool:
    """A door or wide opening counted, or an opening where a named place is ("the toilet
    is on your right")."""
    if f.action != "count" or f.direction is None or f.kind == "hall":
        return False
    if f.kind in _INTO_ROOM:
        return True
    said = f.words[: f.words.index("is")] if "is" in f.words else f.words
    return about_a_place(f) and not set(SIDES) & set(said)  # not "the right one is closer"


def _counts_it(frames: list[Frame], k: int, steering: list[int]) -> int | None:
    """A door said with no number, then counted on the same side: "a door on the right"
    was where the doors are, and the count says which one. The last count said wins. A
    door given its name ("..., a door on the left, that is the kitchen") is the one meant."""
    door = frames[k]
    if not door.loose or door.action != "count":
        return None
    counts = [
        j
        for j in steering
        if frames[j].action in ("count", "last")
        and frames[j].direction == door.direction
        and not frames[j].loose
        and not frames[j].refers
        and frames[j].kind in (None, door.kind)
        and (frames[j].action == "last" or (frames[j].count or 1) > 1)
    ]
    if not counts or any(f.action == "save" for f in frames[k + 1 : counts[-1]]):
        return None
    return counts[-1]


def _described(f: Frame) -> bool:
    """Said as where something is ("the lounge is the opening on the left", "first door on
    the right"), not as a step to take ("take the first door on the left")."""
    return f.bare or "is" in f.words or "are" in f.words


def _until_a_way_out(frames: list[Frame], k: int) -> list[int]:
    """The frames after ``k`` up to the first that leaves the room."""
    out = []
    for j in range(k + 1, len(frames)):
        if frames[j].action in _LEAVES:
            break
        out.append(j)
    return out


def _goes_on(frames: list[Frame], door: Frame, steering: list[int]) -> bool:
    """The steps after the door lead somewhere else: a turn, bend or crossing on the way,
    or a drive to the end with a choice after it. A drive alone ("don't go any further",
    "near the end") says where the door is."""
    for n, j in enumerate(steering):
        if _goes_along(frames[j]) and frames[j].action != "down_hall":
            return True
        later = [frames[i] for i in steering[n + 1 :] if not _the_door_again(frames[i], door)]
        if _goes_along(frames[j]) and any(f.action in _CHOICES for f in later):
            return True
    return False


def _names_its_door(frames: list[Frame], door: Frame, steering: list[int]) -> bool:
    """The steps after the door go on and then choose an opening of their own ("..., past
    the side corridor, and then it's the next door on your right")."""
    along = False
    for j in steering:
        f = frames[j]
        along = along or _goes_along(f)
        named = not _points_at_it(f) and not _the_door_again(f, door)
        if along and f.action in ("count", "last") and f.kind != "hall" and named:
            return True
    return False


def _the_door_again(f: Frame, door: Frame) -> bool:
    """ "Go in there", "the first door on the left" again: a choice that is the door."""
    if f.action not in ("count", "turn") or f.direction not in (None, door.direction):
        return False
    return f.refers or f.count in (None, door.count) and f.kind in (None, door.kind)


def _goes_along(f: Frame) -> bool:
    """A step that takes the robot to another point of the route, not up to the door."""
    if f.action in _ALONG or f.action == "down_hall" and f.destination == "end":
        return True
    return f.action in ("count", "last") and f.kind == "hall"


def _the_way_then_the_door(
    frames: list[Frame], said_in: list[int], k: int, way: list[int]
) -> tuple[list[Frame], list[int]]:
    """The door said first is where the way said after it ends: it takes the place of the
    way's last choice when that only points at it ("take that door", "go into it"), and
    is said by the way itself when it names its own opening ("the second door on the
    right"). A way that ends before any opening ends at the door."""
    door = frames[k]
    out, sents = list(frames), list(said_in)
    out[k] = replace(door, action="note")
    last = way[-1]
    end = out[last]
    named = not _points_at_it(end)  # not "go into it"
    if end.action in ("count", "last") and end.kind != "hall" and named:
        return out, sents  # the way says which door itself
    pointing = _points_at_it(end) or end.direction == door.direction and _loose(end)
    if end.action in ("count", "turn") and not _goes_along(end) and pointing:
        out[last] = door  # "..., turn right into it": the door said first
        return out, sents
    out.insert(last + 1, door)  # "... to the end and turn right." The door comes after
    sents.insert(last + 1, sents[last])
    return out, sents


def _one_clause(a: Frame, b: Frame) -> bool:
    """Two frames of one clause start with the same words."""
    return len(a.words) > 2 and a.words[:3] == b.words[:3]


def _points_at_it(f: Frame) -> bool:
    """ "go in", "turn right into it", "take it": the opening just said, not "it's the next"."""
    words = f.words
    return f.refers or "into" in words or "inside" in words or bool(words) and words[-1] in _IT


def _loose(f: Frame) -> bool:
    return f.loose or f.relative or f.action == "turn"
