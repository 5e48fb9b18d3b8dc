"""Frames to an RCL queue: where the context of the whole route decides.

Rules (what a person means, not what the words say one by one):

* A drive without a distance ("go forward", "go straight", "leave the room",
  "before you enter the room") is held back: when a count or a turn follows,
  it is absorbed, because the count drives forward itself and a separate
  move_forward would drive off and lose the count. Only a drive that ends the
  route is emitted as [move_forward].
* A drive that ends a route after it has turned into an opening ("take the
  first left and go straight") follows that hallway: [go_down_hall], not a
  one-metre [move_forward]; "go forward a bit" stays a short drive.
* "go down the hallway" followed by a turn without an ordinal ("turn right",
  "take a left") is one [down_hall_turn, side] (thesis Table 3.6); followed
  by a count with an ordinal it is absorbed (Table 3.8). "the end" ("go to
  the end", "at the end of the hall") followed by a first/any turn is
  down_hall_turn as well.
* A turn with a side and no count ("turn left", "go right", a bare "left")
  is an in-place 90 degree turn only when it is the first thing to do and
  no drive is pending (Table 3.2: "turn right" alone; "turn left and go
  down the hall" at a junction), right after a measured drive ("go
  forward 2 meters and turn left"), or right after leaving a room.
  Anywhere later in a route, including
  right after "turn around" (facing a door, "turn around, go right" means
  out and to the right), it means the next opening on that side:
  [count_left, 1] plus any openings passed.
* Openings passed on a side ("ignore a left", "go past two doors on the
  left") add to the next count on that side; a pass with no side adds to the
  next count on either side. Passes on the other side do not change it. An
  explicit ordinal larger than what was passed is counted from where the
  robot stands ("pass the first door and take the second"); otherwise it is
  counted after them ("skip one, take the first after it"). Doors passed add
  nothing to a count of hallways ([count_halls_right, N] counts hallways only).
* When the only openings passed before a "next"/"first" count are on the
  other side ("go past the first door on the right, then the next left"),
  they are driven past with [pass_right, N] and the count starts there
  (rule ``pass_other_side``). A same-side pass still adds to the count.
* Leaving the room ("leave the room", "go out the door") before anything has
  driven (or right after a go_to_location) is [exit_room]: the robot stands
  in a room and first drives up into its doorway; what follows counts from
  there (rule ``exit_room``). Later in a route it is a drive the next count
  absorbs. "turn right" right after it is [turn_right], made in the hallway
  outside the frame (rule ``in_place_turn_after_exit``): the hall it turns
  into may bend at once, where [count_right, 1] would look for an opening.
  A bare "right" ("out the door, right") is the same turn.
* "turn around and go back out the door": the way out said after the turn is
  that same turn, one [turn_around]. "to the crossing, about nine metres":
  a length said after a drive to a place leaves the place to decide; after
  "down the hall" it says how far ([move_forward, 3.0]).
* "the next door on the right. Turn right!": a turn right after the door on
  that side (or the wide opening) is chosen is the turn into it, no second
  command.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from nlnav_cli.language.clauses.frames import Frame
from nlnav_cli.language.text.lexicon import RouteRules
from nlnav_cli.rcl import Command

_AFTER_ENTERING = frozenset({"count_left", "count_right", "last_left", "last_right"})
_AFTER_ENTERING |= {"down_hall_turn", "round_bend"}
_AFTER_ENTERING |= {f"count_{k}s_{s}" for k in ("door", "hall") for s in ("left", "right")}
_AFTER_ENTERING |= {"count_wide_left", "count_wide_right"}
_DRIVES = _AFTER_ENTERING | {"go_down_hall", "move_forward", "pass_left", "pass_right"}
_DRIVES |= {"pass_things_left", "pass_things_right"}  # "past the plant": a drive
_DRIVES |= {"exit_room", "cross_junction"}
_OTHER = {"left": "right", "right": "left"}
_PASSES_ON = frozenset({"cross_junction", "pass_left", "pass_right", "move_forward"})
_PASSES_ON |= {"pass_things_left", "pass_things_right"}  # "the first sofa, then the second"
_INTO_IT = frozenset({"go", "through", "in", "inside", "it", "there", "on", "and", "then"})
_THROUGH = frozenset({"through", "thru"})
_LANDMARKS = frozenset({"junction", "end", "near_end", "bend"})  # pending drives to a place
_NEGATIONS = frozenset({"not", "never", "dont"})  # "take the second left, not the first"
_REFUSED = _NEGATIONS | {"no", "without", "need", "any"}  # "no need to enter any room"
_CORNERS = frozenset({"turn", "turning", "corner", "bend", "curve"})  # the turn just taken
_OPENING_NOUNS = frozenset({"door", "doorway", "opening", "gap", "entrance", "archway"})
_DOORISH = _OPENING_NOUNS | {"doors", "room", "one"}
_EXIT_DEPTH_M = 3.0  # a distance said with leaving a room, up to this, is the way to its door


class _Route:
    """The queue being built and what the robot will have done so far."""

    def __init__(self, solo: bool, rules: RouteRules) -> None:
        self.rules = rules
        self.out: list[Command] = []
        self.pending: str | None = None  # "move", "hall", "end", "near_end" or "bend"
        self.driven = False
        self.skips: dict[str | None, int] = {"left": 0, "right": 0, None: 0}
        self.skip_kinds: set[str | None] = set()  # of the openings passed since the last count
        self.mentions: dict[str | None, int] = {"left": 0, "right": 0, None: 0}
        self.mentioned_kind: str | None = None  # of the opening mentioned last
        self.mention_kinds: dict[str | None, list[str | None]] = {"left": [], "right": [], None: []}
        self.passed_upto: dict[str | None, int] = {"left": 0, "right": 0, None: 0}
        self.pass_said = False  # a pass was said outright ("go past"), not "not the first"
        self.solo = solo
        self.short = False  # the pending drive is "a bit", not "on down the hall"
        self.only_passing = False  # the pending drive was only implied by a pass
        self.last: Frame | None = None
        self.crossed = False  # the last step crossed a junction
        self.passed_hall = False  # ... said as a hallway passed, not a crossing gone through

    def emit(self, name: str, arg: int | float | str | None = None) -> None:
        self.out.append(Command(name, arg))

    def flush(self) -> None:
        if self.pending == "move" and self.only_passing and self.trailing_pass():
            return
        if self.pending == "bend":
            self.emit("round_bend")
            self.pending = None
            self.driven = True
            return
        if self.pending in ("move", "junction"):
            self.emit("move_forward")
        elif self.pending in ("hall", "end", "near_end", "follow"):
            self.emit("go_down_hall")
        if self.pending:
            self.driven = True
        self.pending = None

    def just_out(self) -> bool:
        return bool(self.out) and self.out[-1].name == "exit_room"

    def just_turned_around(self) -> bool:
        return self.pending is None and bool(self.out) and self.out[-1].name == "turn_around"

    def passed_doors_only(self) -> bool:
        return self.skip_kinds == {"door"} and not any(self.mentions.values())

    def passed_no_doors(self) -> bool:
        """Only wide openings or hallways were passed, none of them doors by name."""
        return bool(self.skip_kinds) and self.skip_kinds <= {"wide", "hall"} and not any(
            self.mentions.values()
        )

    def passed_on(self, side: str) -> bool:
        return bool(self.skips[side] or self.passed_upto[side])

    def reset_skips(self) -> None:
        self.skip_kinds = set()
        self.skips = {"left": 0, "right": 0, None: 0}
        self.mentions = {"left": 0, "right": 0, None: 0}
        self.mention_kinds = {"left": [], "right": [], None: []}
        self.passed_upto = {"left": 0, "right": 0, None: 0}
        self.pass_said = False

    def trailing_pass(self) -> bool:
        """ "go past the first door on the right and stop": a pass on one side that no
        count follows is driven as [pass_right, N]."""
        sides = [k for k in ("left", "right") if self.skips[k] or self.passed_upto[k]]
        others = self.skips[None] or self.passed_upto[None] or any(self.mentions.values())
        if not self.pass_said or len(sides) != 1 or others:
            return False
        side = sides[0]
        self.pending = None
        self.emit(f"pass_{side}", self.skips[side] + self.passed_upto[side])
        self.reset_skips()
        return True

    def passed(self, side: str) -> int:
        """Openings passed: "the first and second doors" pass up to the 2nd; "two doors" add 2."""
        upto = max(self.passed_upto[side], self.passed_upto[None])
        return upto + self.skips[side] + self.skips[None]

    def mentioned(self, side: str) -> int:
        return self.mentions[side] + self.mentions[None]

    def resolve(self, side: str, n: int | None, relative: bool) -> int:
        """Openings to count: "next" is after everything passed or mentioned; an
        ordinal counts from here unless it is within what was passed."""
        passed = self.passed(side)
        if relative or n is None:
            return passed + self.mentioned(side) + 1
        return n if n > passed else passed + n

    def count(self, side: str, n: int, kind: str | None = None) -> None:
        self.pending = None
        if self.rules.count_kinds and kind == "wide":
            self.emit(f"count_wide_{side}", n)
        elif self.rules.count_kinds and kind in ("door", "hall"):
            self.emit(f"count_{kind}s_{side}", n)
        else:
            self.emit(f"count_{side}", n)
        self.driven = True
        self.reset_skips()

    def last_before_end(self, side: str) -> None:
        """ "almost to the end, the door on your right": the last opening on that side."""
        self.pending = None
        self.emit(f"last_{side}", 1)
        self.driven = True
        self.reset_skips()

    def count_mentioned(self, side: str, kinds: tuple[str, ...] = ("wide",)) -> None:
        """Enter the opening just mentioned on ``side``: a wide one (or a corridor) is the
        next of its kind; any other is counted with what was passed before it."""
        kind = self.mentioned_kind if self.mentioned_kind in kinds else None
        self.count(side, 1 if kind else self.passed(side) + self.mentioned(side), kind)

    def end_turn(self, side: str) -> None:
        self.pending = None
        self.emit("down_hall_turn", side)
        self.driven = True
        self.reset_skips()

    def in_room(self) -> bool:
        """Nothing has driven yet, or the last drive went to a saved place."""
        if self.pending not in (None, "move") or (self.pending and self.only_passing):
            return False
        for c in reversed(self.out):
            if c.name == "go_to_location":
                return True
            if c.name in _DRIVES:
                return False
        return True

    def pass_other(self, side: str, n: int | None, relative: bool) -> None:
        """ "go past the first door on the right, then the next left": drive past them."""
        other = _OTHER[side]
        if not self.rules.pass_other_side or not (relative or n == 1 or n is None):
            return
        if self.passed(side) or self.mentioned(side) or self.skips[None] or self.passed_upto[None]:
            return
        k = self.skips[other] + self.passed_upto[other]
        if k > 0:
            self.pending = None
            self.emit(f"pass_{other}", k)
            self.reset_skips()

    def pass_things(self, side: str, n: int, stretch: bool) -> None:
        """ "after the second plant, the next door on the right": on past the things by the
        wall; what was passed before them is behind, and a count starts after them.

        A distance said just before places the same point ("after about four metres, past
        the plant"), so the pass replaces it. "The second plant" (``stretch``: an ordinal)
        is counted from where this stretch of the way began, so the crossings and passes
        said on it before ("past the side corridor, then past the second plant") are
        driven by the pass itself; "then past the plant" is the next one from there."""
        if self.pending == "bend":
            self.flush()  # "round the corner, past the plant": the bend first
        self.pending = None  # else the pass is the drive ("along the hall past the plant")
        while self.out and (
            self.out[-1].name in _PASSES_ON and stretch
            or self.out[-1].name == "move_forward" and self.out[-1].arg is not None
        ):
            self.out.pop()
        self.emit(f"pass_things_{side}", n)
        self.driven = True
        self.reset_skips()

    def turned_at_corner(self) -> bool:
        """The last step turned on the spot or into a side hallway, and nothing has driven
        since: a door at that corner is behind the robot, not ahead. After down_hall_turn or
        round_bend a door spanning the corner is counted first, so skipping it passes one."""
        if self.pending is not None or not self.out:
            return False
        turns = ("turn_left", "turn_right", "count_halls_")
        return self.out[-1].name.startswith(turns)

    def last_done(self) -> str | None:
        """The last command that moves: a name saved is no move."""
        done = [c.name for c in self.out if c.name != "save_location"]
        return done[-1] if done else None

    def just_rounded(self) -> bool:
        """The last step went round the end of a hallway or its bend."""
        return self.pending is None and self.last_done() in ("down_hall_turn", "round_bend")

    def just_entered(self) -> bool:
        last = self.last_done()
        return (last in _AFTER_ENTERING or last == "cross_junction") and self.pending is None


def _apply(route: _Route, f: Frame) -> None:
    crossed = route.crossed
    _apply_one(route, f)
    if f.action not in ("cross", "skip", "mention", "note") and crossed:
        route.crossed = False


def _apply_one(route: _Route, f: Frame) -> None:
    a = f.action
    if a == "stop":
        route.flush()
        route.emit("stop")
    elif a == "turn_around" and f.kind == "leaving" and route.just_turned_around():
        pass  # "turn around and go back out the door": the way out is the turn just made
    elif a == "turn_around":
        route.flush()
        route.emit("turn_around")
        route.reset_skips()
    elif a == "move" and f.distance_m is not None and f.bare and route.pending in _LANDMARKS:
        pass  # "drive to the crossing, about nine metres": the place, not its distance, decides
    elif a == "move":
        if f.distance_m is not None:
            if f.bare and route.pending in ("hall", "move"):
                route.pending = None  # "go down the hall, about 3 m": how far it goes
            route.flush()
            route.emit("move_forward", f.distance_m)
            route.driven = False  # a measured drive ends where a turn is made in place
        elif _through_at_the_end(route, f):
            _apply_one(route, replace(f, action="cross", bare=False))
        elif f.kind == "junction":
            route.pending = "junction"  # "go to the crossing, then turn left": turn there
        elif route.pending is None and _goes_on_in(route, f):
            pass  # "the first door on your left. Turn left and go through": the same door
        elif route.pending is None and not (f.direction is None and route.just_entered()):
            route.pending = "move"
            route.short = f.loose
        route.only_passing = False
    elif a == "exit":
        if route.rules.exit_room == "first" and route.in_room():
            route.pending = None  # "go straight out of the room": the drive is the leaving
            route.emit("exit_room")
            route.reset_skips()
        elif route.pending is None:
            route.pending = "move"
        route.only_passing = False
    elif a == "enter":
        sides = [k for k in ("left", "right") if route.mentions[k]]
        if len(sides) == 1 and not route.mentions[None]:  # "there is a big opening. Enter."
            route.count_mentioned(sides[0])
        elif (
            route.pending == "end"
            and not any(route.mentions.values())
            and not _REFUSED & set(f.words)  # "no need to enter any room"
            and not (f.words and f.words[0].endswith("ing"))  # "pass it without | entering"
            and route.last_done() != "cross_junction"  # "door in front, the end, enter"
        ):
            # "the bedroom's at the end of the hall, go straight in": the room ahead there
            _apply_one(route, replace(f, action="cross", bare=False))
        elif not route.just_entered() and route.pending is None:
            route.pending = "move"
        route.only_passing = False
    elif a == "down_hall":
        if route.pending == "bend":
            route.flush()  # "round the corner, then straight on to the end": the bend first
        following = route.pending == "follow" and f.destination in ("end", "near_end")
        route.pending = f.destination if f.destination in ("end", "near_end") else "hall"
        if f.kind == "follow" or following:
            route.pending = "follow"
    elif a in ("skip", "mention") and f.kind == "hall" and route.crossed:
        route.crossed = False  # "cross the hall; you'll pass a hallway on your right": the same
    elif a == "skip" and f.destination == "corner" and route.turned_at_corner():
        pass  # "go down the hall, turn left; skip the door at the corner": not ahead of it
    elif a == "skip" and _the_corner_itself(f) and route.just_rounded():
        pass  # "until the hall turns right. After the turn, continue": the corner just taken
    elif a == "skip" and f.kind == "thing" and f.direction in _OTHER:
        route.pass_things(f.direction, f.count or 1, stretch=not f.relative)
    elif a == "skip":
        route.skip_kinds.add(f.kind)
        if not f.count:  # "ignore it": what was mentioned is passed
            for k, v in route.mentions.items():
                route.skips[k] += v
            route.mentions = {"left": 0, "right": 0, None: 0}
        if f.relative:
            route.skips[f.direction] += f.count or 0
        else:
            upto = route.passed_upto
            upto[f.direction] = max(upto[f.direction], f.count or 0)
        if f.direction and f.count and not _NEGATIONS & set(f.words):
            route.pass_said = True
        if route.pending is None:
            route.pending = "move"
            route.only_passing = True
    elif a == "mention":
        route.mentions[f.direction] += f.count or 1
        route.mention_kinds[f.direction].extend([f.kind] * (f.count or 1))
        route.mentioned_kind = f.kind
        if route.pending is None:
            route.pending = "move"
            route.only_passing = True
    elif a == "count" and f.refers and f.direction:
        side = f.direction
        if route.mentioned(side):  # "you'll see a big opening on the left. Enter there."
            route.count_mentioned(side, ("wide", "hall"))  # "a corridor on the right. Take it."
        elif not route.just_entered() and route.pending is None:
            route.pending = "move"  # "go in" with nothing mentioned: drive in
    elif a == "count" and f.direction:
        for _ in range(f.repeat):
            _count(route, f)
    elif a == "turn" and f.direction:
        for _ in range(f.repeat):
            _turn(route, f)
    elif a == "end_turn" and f.direction:
        if route.pending in ("bend", "follow"):
            route.flush()  # "round the bend ... at the end turn left": the bend, then the end
        route.end_turn(f.direction)
    elif a == "bend":
        if f.direction:
            route.end_turn(f.direction)  # "round the corner to the left": turn at its end
        else:
            route.pending = "bend"  # a turn said next is the bend's side, else round_bend
    elif a == "cross" and route.out and route.out[-1].name == "cross_junction" and route.crossed:
        pass  # "cross the hall and go into the corridor opposite": one crossing
    elif (
        a == "cross"
        and f.kind == "ahead"
        and route.pending is None
        and route.out
        and (route.out[-1].name == "exit_room")
    ):
        pass  # "leave by the door in front of you": the door it has just gone out by
    elif a == "cross" and f.kind == "ahead" and route.in_room() and not route.driven:
        _apply_one(route, replace(f, action="exit"))  # "go through the door in front of you"
    elif a == "cross":
        if route.pending in ("bend", "follow"):
            route.flush()  # "follow the hall round to its end, go straight into the room"
        if route.rules.cross_junction == "emit":
            route.pending = None
            route.emit("cross_junction")
            route.driven = True
            route.reset_skips()
            route.crossed = True
            route.passed_hall = f.kind == "passed"
        elif route.pending is None:
            route.pending = "move"
    elif a == "last" and f.direction and f.count:
        route.pending = None
        route.emit(f"last_{f.direction}", f.count)
        route.driven = True
        route.reset_skips()
    elif a == "save" and f.destination:
        route.flush()
        route.emit("save_location", f.destination)
    elif a == "goto" and f.destination:
        route.flush()
        route.emit("go_to_location", f.destination)


def _after_following(route: _Route, f: Frame) -> bool:
    """ "follow the hallway (to the end), then turn left": following a hallway keeps to
    its course round bends up to where it ends [go_down_hall], at a junction or a dead end;
    a turn said without a door or a count is made there, on the spot. A counted door along
    it ("follow it, the second door on the left") is counted on the way (Table 3.8)."""
    if route.pending != "follow" or (f.action == "count" and (not f.loose or f.kind)):
        return False
    route.flush()
    route.emit(f"turn_{f.direction}")  # go_down_hall ends where the way turns off: turn there
    route.reset_skips()
    return True


def _at_junction(route: _Route, f: Frame) -> bool:
    """ "go to the crossing, then turn left": the turn is into a hallway there."""
    if route.pending != "junction" or (f.action == "count" and not f.loose):
        return False
    route.count(str(f.direction), 1, "hall")
    return True


def _through_at_the_end(route: _Route, f: Frame) -> bool:
    """ "Go to the end of the hall and go through the door": at the end, with no side and
    no opening seen on one, the door gone through is the one ahead, as in "go straight in"."""
    return (
        route.pending == "end"
        and bool(_THROUGH & set(f.words))
        and not any(route.mentions.values())
    )


def _count(route: _Route, f: Frame) -> None:
    side = str(f.direction)
    if _after_following(route, f) or _at_junction(route, f):
        return
    if route.pending == "bend" and f.loose and f.kind is None:
        route.end_turn(side)  # "at the corner, take a left"; "round it, a door on the left" counts
        return
    if route.pending == "bend":
        route.flush()  # "round the bend, then the first door on the left"
    first = f.loose or f.relative or f.count == 1
    if route.pending in ("end", "near_end") and first and f.kind == "wide":
        route.count(side, 1, "wide")  # "to the far end, the wide opening on the right": by width
        return
    if route.pending == "near_end" and first:
        route.last_before_end(side)  # "almost to the end, the door on your right"
        return
    at_end = route.pending == "end" and first
    down_hall = route.pending == "hall" and f.loose and f.kind not in ("door", "opening", "wide")
    branch = f.kind == "hall" and bool(_BRANCH & set(f.words))  # "right into the side corridor"
    # "the corridor on the right after the pharmacy": partway down, past something, not the end
    branch = branch or f.kind == "hall" and bool(_PAST_A_PLACE & set(f.words))
    down_hall = down_hall and not branch
    down_hall = down_hall and route.rules.hall_then_loose_turn == "down_hall_turn"
    if at_end or down_hall:
        route.end_turn(side)
    else:
        route.pass_other(side, f.count, f.relative)
        if route.crossed and route.passed_hall and f.count and f.count > 1 and not f.relative:
            route.out.pop()  # "go past the first corridor on the right, take the second right"
        n = route.resolve(side, f.count, f.relative)
        n = _nth_door_said(route, side, f) or n
        kind = f.kind
        if kind is None and route.mentioned(side) and route.mentioned_kind == "door":
            kind = "door"  # "there are four doors on your left; you want the third one"
        elif kind is None and f.relative and "one" in f.words and route.passed_doors_only():
            kind = "door"  # "a door on your left - not that one; it's the next one": a door
        if f.kind == "wide" or f.kind == "hall" and route.passed_doors_only():
            # the openings passed are doors: the wide one is found by width, a hallway
            # (count_halls_*) counts hallways only
            n = f.count if f.count and not f.relative else 1
        elif kind == "door" and route.passed_no_doors() and not route.passed_on(side):
            # "go past the big open room and then the door on the right": a wide opening said
            # with no side (or on the other) is no door counted there; one said on this side
            # is a doorway count_doors_* counts too
            n = f.count if f.count and not f.relative else 1
        route.count(side, n, kind)


_BRANCH = frozenset({"side", "little", "small", "narrow", "short", "branch"})
_PAST_A_PLACE = frozenset({"after", "past", "beyond"})


def _nth_door_said(route: _Route, side: str, f: Frame) -> int | None:
    """ "you will see the big opening, then a door, then another door. Enter the second
    door": the second of the doors described, counted with the wide opening before it
    (a wide opening is one of the openings count_doors_* counts)."""
    said = route.mention_kinds[side]
    if f.kind != "door" or f.relative or not f.count or "wide" not in said:
        return None
    doors = [k for k, kind in enumerate(said, start=1) if kind == "door"]
    if len(doors) < f.count:
        return None
    return route.passed(side) + doors[f.count - 1]


def _turn(route: _Route, f: Frame) -> None:
    side = str(f.direction)
    if _after_following(route, f) or _at_junction(route, f):
        return
    last = next((c.name for c in reversed(route.out) if c.name != "save_location"), "")
    if route.pending is None and last in (f"count_doors_{side}", f"count_wide_{side}"):
        return  # "the next door on the right. Turn right!", "... wide opening on your left.
        # Rotate left and enter": the turn into that opening
    again = "again" in f.words  # "left at the first opening, then left again": another turn
    if route.pending is None and last == f"count_{side}" and not again and _names_an_opening(
        route.last, side
    ):
        return  # "First opening on your left, about 2 m. Turn left and enter": the same one
    passed = route.passed(side) + route.mentioned(side)
    if route.mentioned(side):  # "you'll see a wide opening on your left. Turn left through it."
        route.count_mentioned(side)
    elif route.pending == "near_end":
        route.last_before_end(side)  # "go nearly to the end and turn right"
    elif route.pending in ("hall", "end", "bend"):
        route.end_turn(side)
    elif (
        route.pending is None
        and not passed
        and not (f.bare and not route.solo and not route.just_out())
        and _may_turn_in_place(route)
    ):
        route.emit(f"turn_{side}")
        route.reset_skips()
    else:
        route.pass_other(side, None, True)
        route.count(side, route.resolve(side, None, True))


def _goes_on_in(route: _Route, f: Frame) -> bool:
    """ "go through", "go in" right after a door is chosen is going into it, no drive on."""
    done = [c.name for c in route.out if c.name != "save_location"]
    into_door = bool(done) and done[-1].startswith(("count_", "last_")) and "halls" not in done[-1]
    words = set(f.words)
    return into_door and bool(words & {"through", "in", "inside"}) and words <= _INTO_IT


def _names_an_opening(chosen: Frame | None, side: str) -> bool:
    """A door or opening said with no verb ("first opening on your left"): the target, so
    a turn to its side said next is how to go into it, not a second count. "take the first
    left, turn left" has a verb: two turns."""
    if chosen is None or chosen.action != "count" or chosen.direction != side:
        return False
    said = chosen.kind in ("door", "wide", "opening")
    named = bool(_OPENING_NOUNS & set(chosen.words))  # "door on your right, the first one"
    said = said or chosen.kind is None and named
    return chosen.bare and said


def _the_corner_itself(f: Frame) -> bool:
    """ "after the turn": the corner passed, not a door at it ("skip the door at the corner")."""
    said = set(f.words)
    return f.direction is None and bool(_CORNERS & said) and not _DOORISH & said


def _may_turn_in_place(route: _Route) -> bool:
    if not route.out:
        return route.rules.in_place_turn_first
    last = route.out[-1]
    measured = last.name == "move_forward" and last.arg is not None
    if last.name == "exit_room":
        return route.rules.in_place_turn_after_exit
    return measured and route.rules.in_place_turn_after_measured_drive


def frames_to_rcl(
    frames: Sequence[Frame], max_commands: int, rules: RouteRules | None = None
) -> tuple[Command, ...]:
    """The queue for these frames; frames with a problem produce nothing."""
    good = [f for f in frames if f.problem is None and f.action != "note"]
    route = _Route(solo=len(good) == 1, rules=rules or RouteRules())
    for f in good:
        if f.action == "repeat":
            if route.last is not None:
                for _ in range(f.count or 1):
                    _apply(route, route.last)
            continue
        _apply(route, f)
        if f.action not in ("skip", "mention", "move", "exit", "enter", "down_hall"):
            route.last = f
    if route.pending == "move" and route.only_passing and not route.trailing_pass():
        route.pending = None  # "take the second left, not the first": nothing more to drive
    in_a_hall = any(c.name in _AFTER_ENTERING for c in route.out)
    follow = route.rules.final_drive_in_hall == "go_down_hall"
    if route.pending == "move" and in_a_hall and not route.short and follow:
        route.pending = "hall"  # "..., take the first left and go straight": on down that hall
    route.flush()
    return tuple(_measured(route.out)[:max_commands])


def _measured(queue: list[Command]) -> list[Command]:
    """Distances said as well as steps: "proceed about 3 m (10 ft). Door on the left."

    A distance said twice (in other units) is one drive, and a bare drive before a
    measured one is the same drive. A measured drive right before a counted opening says
    where that opening is: the count finds it itself, and a drive first would carry
    the robot past it."""
    out: list[Command] = []
    for c in queue:
        prev = out[-1] if out else None
        if c.name == "move_forward" and prev is not None and prev.name == "move_forward":
            if prev.arg is None:
                out[-1] = c
                continue
            if c.arg is not None and abs(float(c.arg) - float(prev.arg)) <= 0.15 * float(prev.arg):
                continue
        if (
            c.name == "move_forward"
            and prev is not None
            and prev.name == "exit_room"
            and (c.arg is not None and float(c.arg) <= _EXIT_DEPTH_M)
        ):
            continue  # "exit the room through the door (approx. 1.8 m)": how far the door is
        counted = c.name.startswith(("count_", "last_")) and prev is not None
        if counted and prev.name == "move_forward" and prev.arg is not None:
            out.pop()
        out.append(c)
    return out
