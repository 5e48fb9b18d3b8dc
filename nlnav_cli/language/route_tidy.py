"""The route read as a whole once every block has its frames.

A list of passes shares its side; the end of a list that is entered is the goal; the first
door said picks the way out of a room; a name said at the end labels where the route ends;
a turn said after reaching a crossing is taken there; a side to watch places the opening
described next."""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.roles import DECISIONS, ROUTE_ACTIONS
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
    enter in it", "..., and the third door on the left, you enter": the last item of a
    list of passes that is then entered is the goal."""
    out = list(frames)
    for k, f in enumerate(out):
        bare_enter = f.action == "enter" and f.direction is None and f.destination is None
        if not (f.action == "count" and f.refers or bare_enter):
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


def one_reversal(frames: list[Frame]) -> list[Frame]:
    """ "It's just behind you. Turn around, go back up": a reversal said twice or three
    times with no step between is one turn around, never a spin on the spot."""
    out: list[Frame] = []
    for f in frames:
        before = next((g for g in reversed(out) if g.action != "note"), None)
        again = "again" in f.words  # "turn around, and turn around again": asked for twice
        if f.action == "turn_around" and before is not None and before.action == "turn_around":
            f = f if again else replace(f, action="note")
        out.append(f)
    return out


def named_mention_is_the_goal(frames: list[Frame]) -> list[Frame]:
    """ "... there's a door on your right. That's the toilet.": an opening only described,
    and then named as the route's end, is the one to go into (nothing is decided after,
    or only the going in: "That's the study, go in there")."""
    steps = [k for k, f in enumerate(frames) if f.action != "note"]
    going_in = None  # "... That's the study, go in there.": the going in is into that door
    if steps and frames[steps[-1]].action == "count" and frames[steps[-1]].refers:
        going_in, steps = steps[-1], steps[:-1]
    if len(steps) < 2:
        return frames
    said, named = frames[steps[-2]], frames[steps[-1]]
    if said.action != "mention" or said.direction is None:
        return frames
    if named.action != "save" or not named.destination:
        return frames
    if going_in is not None and frames[going_in].direction not in (None, said.direction):
        return frames
    out = list(frames)
    out[steps[-2]] = replace(said, action="count", count=None, relative=True)
    if going_in is not None:
        out[going_in] = replace(frames[going_in], action="note")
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


_NOT_A_NAME = frozenset({"the", "a", "an", "my", "your", "it", "that", "this", "there", "which"})
_NOT_A_NAME |= {"you", "i", "he", "she", "they", "we", "its", "what", "where", "here", "one"}


def about_a_place(f: Frame) -> bool:
    """ "The library is the big room on the right", "X-ray is on the right": a place by its
    name said to be somewhere; not "it's the first door" (that picks the door)."""
    words = list(f.words)
    if "is" not in words and "are" not in words:
        return False
    at = words.index("is") if "is" in words else words.index("are")
    subject = [w for w in words[:at] if w not in _NOT_A_NAME]
    return 0 < len(subject) <= 3 and not any(w in ("go", "turn", "take") for w in words[:at])


def _a_way(f: Frame) -> bool:
    """A step that says which opening by itself: counted, from the end, or a crossing."""
    counted = f.action == "count" and not f.loose and not f.refers
    return counted or f.action in ("last", "end_turn", "cross")


def overview_first(frames: list[Frame], where: list[tuple[int, str]]) -> list[Frame]:
    """A description of where the goal is, said before the way there ("The library is the
    big room on the right past the crossing. So go straight up ..."), is the overview: the
    way said in the later sentences is what to do."""
    steps = [k for k, f in enumerate(frames) if f.action in DECISIONS | {"cross", "down_hall"}]
    if not steps:
        return frames
    first_sentence = where[steps[0]][0]
    said = [frames[k] for k in steps if where[k][0] == first_sentence]
    if not all(about_a_place(f) and (f.loose or f.action in ("cross", "down_hall")) for f in said):
        return frames  # "the staff room is the first door on the right": that picks it
    later = [frames[k] for k in steps if where[k][0] > first_sentence]
    if not any(_a_way(f) for f in later):
        return frames  # "... Go in there.": the description was the way
    out = list(frames)
    for k in steps:
        if where[k][0] == first_sentence:
            out[k] = replace(out[k], action="note")
    return out


_THROUGH = frozenset({"through", "thru", "across", "over", "past", "pass", "passed", "beyond"})


def turn_at_the_crossing(frames: list[Frame]) -> list[Frame]:
    """ "go straight. Cross, turn right", "till it crosses another one. You turn right": a
    crossing said as where the robot gets to, and a turn said next, is a turn at that
    crossing; going through it ("straight over the crossing, then left") is not. Driven
    "up to the very end, past the crossing" and turned, the crossing is passed on the way
    and the turn is at the end."""
    out = list(frames)
    steps = [k for k, f in enumerate(out) if f.action != "note"]
    for a, b, c in zip(steps, steps[1:], steps[2:], strict=False):
        end, cross, turn = out[a], out[b], out[c]
        to_end = end.action == "down_hall" and end.destination in ("end", "near_end")
        passed = cross.bare or bool(_PASSED_OVER & set(cross.words))  # "going straight over it"
        if to_end and cross.action == "cross" and passed and _a_side_turn(turn):
            out[a], out[b] = cross, end
    for a, b in zip(steps, steps[1:], strict=False):
        cross, turn = out[a], out[b]
        if cross.action != "cross" or turn.action != "turn" or turn.direction not in SIDES:
            continue
        words = list(cross.words)
        at = next((k for k, w in enumerate(words) if w.startswith("cross")), None)
        through = at is None or bool(_THROUGH & set(words))
        through = through or "straight" in words[at + 1 :]  # "passed straight through"
        has_object = at is not None and at + 1 < len(words) and words[at + 1] in _OBJECT_WORDS
        if through or has_object:
            continue
        out[a] = replace(cross, action="note")
        out[b] = replace(turn, action="count", count=1, relative=True, kind="hall")
    return out


_OBJECT_WORDS = frozenset({"the", "a", "it", "this", "that", "over", "straight", "into"})


_PASSED_OVER = frozenset({"over", "past", "through", "straight"})


def _a_side_turn(f: Frame) -> bool:
    return f.action == "turn" and f.direction in SIDES or f.action == "count" and f.loose


_DESCRIBED_KINDS = frozenset({"door", "wide", "opening"})


def watched_side(frames: list[Frame], watch_words: frozenset[str]) -> list[Frame]:
    """ "Drive along. Look at the right side. There's a door. Go in": the side to watch is
    where the opening described next is, not a turn; that opening is the one mentioned,
    and an opening counted next on that side is the one picked."""
    out = list(frames)
    for k, f in enumerate(out):
        said_how = f.bare or not _TURNING & set(f.words)  # "keep your eyes on the left"
        looks = f.action == "turn" and said_how and f.direction in SIDES
        looks = looks or f.action == "count" and f.loose and f.kind is None  # "keep an eye on"
        if not (looks and watch_words & set(f.words)):
            continue
        for j in range(k + 1, len(out)):
            g = out[j]
            if g.action == "note" and g.kind in _DESCRIBED_KINDS and g.direction is None:
                out[k] = replace(f, action="note")
                out[j] = replace(g, action="mention", direction=f.direction, count=1)
                _go_into_the_mention(out, j)
                break
            if g.action in ("count", "last") and g.direction in (f.direction, None):
                out[k] = replace(f, action="note")  # "watch the left. First door left: in"
                break
            if g.action not in ("note", "down_hall", "move", "skip"):
                break  # ("eyes right. pass three doors, in at the fourth": passed on the way)
    return out


def _go_into_the_mention(frames: list[Frame], j: int) -> None:
    """ "There's a door - that's the office! Go in.": going in takes the door mentioned."""
    seen = frames[j]
    for m in range(j + 1, len(frames)):
        g = frames[m]
        if g.action == "count" and g.refers and g.direction in (None, seen.direction):
            frames[j] = replace(seen, action="count", relative=True)
            frames[m] = replace(g, action="note")
            return
        if g.action not in ("note", "save"):
            return


_TURNING = frozenset({"turn", "bear", "swing", "hang"})  # "go right up the passage" may be along it


def into_the_hall_left_into(frames: list[Frame], path_nouns: frozenset[str]) -> list[Frame]:
    """ "Leave the kitchen, then turn right down the hall": out of a room the robot stands
    in its doorway with the hall across it, so turning to a side "down the hall" turns
    into that hall, not into the first side hallway along it."""
    out = list(frames)
    for k in range(1, len(out)):
        f, before = out[k], out[k - 1]
        counted_hall = f.action == "count" and f.kind == "hall" and f.loose and f.count in (None, 1)
        said = set(f.words)
        turned = bool(said & _TURNING and said & path_nouns) and not said & _A_SIDE_HALL
        if before.action == "exit" and counted_hall and f.direction in SIDES and turned:
            out[k] = Frame("turn", f.direction, words=f.words)
    return out


_A_SIDE_HALL = frozenset({"side", "branch", "other", "second", "next", "another", "small"})
