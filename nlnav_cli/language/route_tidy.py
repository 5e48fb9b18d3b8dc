"""The route read as a whole once every block has its frames.

A list of passes shares its side; the end of a list that is entered is the goal; the first
door said picks the way out of a room; a name said at the end labels where the route ends."""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.frame import Frame
from nlnav_cli.language.roles import ROUTE_ACTIONS
from nlnav_cli.rcl import SIDES


def share_list_side(frames: list[Frame], where: list[tuple[int, str]]) -> list[Frame]:
    """ "pass the toilet, the pharmacy and the side corridor on your right": the side said
    at the end of a list of places passed is every item's, and each is one opening."""
    out = list(frames)
    k = 0
    while k < len(out):
        m = k
        while (
            m + 1 < len(out)
            and out[m].action == "skip"
            and (
                out[m + 1].action in ("skip", "cross")
                or out[m + 1].action == "note"
                and out[m + 1].direction in SIDES
            )  # "past office 2 and the plant on the right": the plant's side is the list's
            and where[m + 1] in ((where[m][0], ","), (where[m][0], "and"))
        ):
            m += 1
            if out[m].action == "note":
                break
        last = out[m]
        side = last.direction if last.direction in SIDES else None
        if side is None and last.action == "cross":
            side = next((w for w in last.words if w in SIDES), None)
        for j in range(k, m):
            if side is not None and out[j].action == "skip" and out[j].direction is None:
                out[j] = replace(out[j], direction=side, count=max(out[j].count or 0, 1))
        k = m + 1
    return out


def door_to_leave_by(frames: list[Frame]) -> list[Frame]:
    """ "Use the door on your right, go out", "right-hand door out": the first thing said
    picks which of the room's doors to leave by, so the robot faces it and goes out."""
    steps = [k for k, f in enumerate(frames) if f.action not in ("note", "mention")]
    if len(steps) < 2:
        return frames
    first, then = frames[steps[0]], frames[steps[1]]
    door = first.action == "count" and first.kind == "door" and first.loose  # no ordinal said
    if not (door and first.direction and then.action == "exit"):
        return frames
    out = list(frames)
    out[steps[0]] = replace(first, action="turn", count=None, kind=None, bare=False)
    return out


def entered_list_end(frames: list[Frame], continued: set[int]) -> list[Frame]:
    """ "you pass the first door on the left, and the second door on the left, ..., you
    enter in it": the last item of a list of passes that "it" is entered is the goal."""
    out = list(frames)
    for k, f in enumerate(out):
        if not (f.action == "count" and f.refers):
            continue
        before = [j for j in range(k) if out[j].action not in ("note", "move")]
        j = before[-1] if before else None
        if j is not None and j in continued and out[j].action == "skip" and out[j].direction:
            ordinal = not out[j].relative and out[j].count
            if ordinal:
                out[j] = replace(out[j], action="count")
                out[k] = replace(f, action="note")
    return out


def labels_at_the_end(frames: list[Frame]) -> list[Frame]:
    """A label names the route's end; said before more steps it only described the goal."""
    out = list(frames)
    for k, f in enumerate(out):
        later = any(g.action not in ("note", "save", "mention") for g in out[k + 1 :])
        if f.action == "save" and f.kind == "label" and later:
            out[k] = replace(f, action="note")
    return out


def name_where_it_ends(frames: list[Frame]) -> list[Frame]:
    """ "go to room B, it's the second door on the left": the way there is driven, and
    where it ends is remembered as room B, unless the route names its end itself."""
    asked = [f for f in frames if f.action == "note" and f.kind == "way_there" and f.destination]
    if not asked or any(f.action == "save" for f in frames):
        return frames
    return [*frames, Frame("save", destination=asked[-1].destination, words=asked[-1].words)]


def enter_named_rooms(frames: list[Frame], known: frozenset[str]) -> list[Frame]:
    """ "take the second right and go into room C": after a route, going into a room not
    known yet is entering the one reached, not a trip to a saved place."""
    out: list[Frame] = []
    for f in frames:
        routed = any(g.action in ROUTE_ACTIONS for g in out)
        if f.action == "goto" and f.loose and routed and f.destination not in known:
            f = replace(f, action="enter")
        out.append(f)
    return out
