"""cross_junction: straight on across the next junction into the way opposite, or through the
doorway straight ahead where the hallway ends first.

In a hallway, driving on, both sides are counted as for count_halls_X: the junction is the
first opening on either side that is a hallway (a door into a room is passed
by), together with any opening across from it; the robot stops once its whole
body is past their far corners, in the way opposite. Started where no wall is
near on a side (a door frame facing a cross hall, a junction, a room), the
junction is where the robot is, and the way opposite begins where both sides
close in; a door frame that opens onto the head of a hallway (both sides close
at once) is no junction, and the robot goes on down that hallway as from inside it.

A doorway the robot drives into before it is across (the hallway ends in it,
a dead end or an L-bend with the door in the wall straight ahead, or it is the
way opposite the junction) is gone through: the follower steers into the gap,
and the robot stops inside the room as far in as count_X leaves it
(``enter_extra_m`` past the wall line), facing in. Seen with the controller's
own tests, from the scan only: ``doorway_ahead`` (a narrow hallway ends in a
door) and ``in_door_frame`` (standing in one). No way opposite and no doorway
(the front closes first) fails, and so does coming to no junction.
"""

from __future__ import annotations

import math

from nlnav_cli.control.behaviours.counting import feed
from nlnav_cli.control.behaviours.doorway import WALL_HALF_M, in_door_frame, in_hallway
from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.drive import drive_to_s, follow
from nlnav_cli.control.motion.driver import CommandFailed, Driver, View
from nlnav_cli.control.motion.hall import doorway_ahead
from nlnav_cli.control.sensing.geometry import base_points, side_distance
from nlnav_cli.control.sensing.openings import HALL, Opening, SideCounter

OPEN_M = 1.4  # a hallway is at most 2.5 m wide: centred in it, each side is nearer than this
INTO_M = 0.45  # the robot's centre this far past the far corner: its body is in the way on
DOOR_IS_OPPOSITE_M = 0.3  # a doorway at most this far past the junction's far side is its way on
CLEAR_OF_FRAME_M = 0.25  # from a door frame's middle (exit_room stops there), clear of it
INSIDE_M = 0.3  # past the door's plane by this much, furniture just inside ends the drive


def cross_junction(drv: Driver) -> float | None:
    """Returns the junction's far corner (odometry s along the axis) when the robot crossed
    one and stopped past it (a count next starts from there), None through a doorway."""
    p = drv.params
    bx, by = base_points(drv.sense().scan, drv.limits)
    from_open = in_door_frame(bx, by) or not in_hallway(bx, by, p)
    door_s = math.inf
    if from_open:
        done, far_s, door_s = _cross_from_open(drv)
        if done:
            return far_s
    return _cross_in_hall(drv, door_s)


SIDES = ("left", "right")


class DoorAhead:
    """The doorway the robot is driving into, as a plane along the axis (its near face).

    From ``doorway_ahead`` (a narrow hallway ends in a door: seen up to 2.5 m off) and
    from ``in_door_frame`` (jambs right beside: the frame's middle less half a wall).
    A frame within ``CLEAR_OF_FRAME_M`` of the start is the one the robot started in
    (exit_room leaves it there), not one to go through.
    """

    def __init__(
        self, drv: Driver, view: View, *, way_out: bool = False, seen_s: float = math.inf
    ) -> None:
        self.drv = drv
        self._from_s = drv.along(view)[0] + CLEAR_OF_FRAME_M
        self._far_s = seen_s  # seen ahead by doorway_ahead (before, too: ``seen_s``)
        self._frame_s: list[float] = []  # sweeps taken standing in the frame
        self._frame_done = False
        self._way_out = way_out  # the first frame is the room's way out: passed, not entered

    def feed(self, view: View) -> None:
        drv, s = self.drv, self.drv.along(view)[0]
        x = doorway_ahead(view, drv.limits.half_width_m, drv.params.doorway_hall_max_m)
        if x is not None:
            self._far_s = min(self._far_s, s + x)
        if s < self._from_s or self._frame_done:
            return
        if in_door_frame(view.bx, view.by):
            self._frame_s.append(s)
        elif self._frame_s and self._way_out:
            self._frame_s.clear()  # out of the room: the next doorway is one to go through
            self._way_out = False
        elif self._frame_s:
            self._frame_done = True  # through it: a second frame is the room's far side

    @property
    def _frame_plane_s(self) -> float:
        if not self._frame_s or self._way_out:
            return math.inf
        return sum(self._frame_s) / len(self._frame_s) - WALL_HALF_M

    @property
    def plane_s(self) -> float:
        """The door's near face along the axis (inf: none seen)."""
        return min(self._far_s, self._frame_plane_s)

    def goal(self) -> float:
        return self.plane_s + self.drv.params.enter_extra_m

    def inside(self, s: float) -> bool:
        """Past the door's plane far enough that the body is through the frame."""
        return s > self.plane_s + INSIDE_M


def _drive_to_door(drv: Driver, hook, door) -> str | None:  # type: ignore[no-untyped-def]
    """As ``_drive``; None when the way is blocked inside the doorway ahead (it is gone into)."""
    try:
        return _drive(drv, hook)
    except CommandFailed as exc:
        if exc.failure.key != "robot.blocked" or not door.inside(drv.along()[0]):
            raise
        return None


def _drive(drv: Driver, hook) -> str:  # type: ignore[no-untyped-def]
    """Follow (through doorways: the follower steers into the gap) until the hook says stop."""
    p = drv.params
    return follow(
        drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook, doorway_ends=False
    )


def _finish(drv: Driver, how: str, goal: float | None, door: DoorAhead, fail: str) -> None:
    """Creep to the goal the hook stopped at, or accept furniture just inside a room."""
    if how == "hook" and goal is not None:
        if drv.along()[0] < goal:
            drive_to_s(drv, goal)
        return
    if door.inside(drv.along()[0]):
        return  # through the doorway; something in the room ends the drive
    raise CommandFailed(Failure(fail))


def _cross_in_hall(drv: Driver, door_s: float = math.inf) -> float | None:
    """``door_s``: a doorway ahead already seen (from a door frame at a hallway's head, it
    may be too near to see from here: doorway_ahead looks 0.3 m on)."""
    p = drv.params
    counters = {side: SideCounter(side, p) for side in SIDES}
    door = DoorAhead(drv, drv.sense(), seen_s=door_s)
    far: list[float] = []  # the junction's far side, once seen (fixed)
    goal: list[float] = []

    def hook(view: View) -> bool:
        for counter in counters.values():
            feed(drv, counter, view)
        door.feed(view)
        s = drv.along(view)[0]
        if not far:
            f = _far_side(counters, s)
            if f is not None:
                far.append(f)
        goal[:] = _goal(door, far[0] if far else None)
        return bool(goal) and s >= goal[0] - 0.1

    how = _drive_to_door(drv, hook, door)
    if how is None:
        return None
    found = bool(far) or any(_first_hall(c, drv.along()[0]) for c in counters.values())
    _finish(drv, how, goal[0] if goal else None, door, _fail_key(found))
    return _corner(far[0] if far else None, goal, how)


def _corner(far_s: float | None, goal: list[float], how: str) -> float | None:
    """The far corner when the stop was the one past it (not inside a doorway)."""
    if how != "hook" or far_s is None or not goal or goal[0] != far_s + INTO_M:
        return None
    return far_s


def _goal(door: DoorAhead, far_s: float | None) -> list[float]:
    """Where to stop: inside the room through a doorway met before the way opposite (the
    hallway ends in it, or it is the way on), else past the junction's far side; [] not yet."""
    if math.isfinite(door.plane_s) and (far_s is None or door.plane_s < far_s + DOOR_IS_OPPOSITE_M):
        return [door.goal()]
    return [] if far_s is None else [far_s + INTO_M]


def _fail_key(found: bool) -> str:
    return "robot.no_way_across" if found else "robot.no_junction"


def _first_hall(counter: SideCounter, s: float) -> Opening | None:
    for i, op in enumerate(counter.openings):
        kind = counter.kind(i, s)
        if kind is None:
            return None  # wait: an earlier opening might be the junction
        if kind == HALL:
            return op
    return None


def _far_side(counters: dict[str, SideCounter], s: float) -> float | None:
    """The far corners of the first hallway and of what is across from it (the farthest)."""
    firsts = [op for c in counters.values() if (op := _first_hall(c, s)) is not None]
    if not firsts:
        return None
    first = min(firsts, key=lambda o: o.near_s)
    lo, hi = first.near_s - 0.5, first.far_s + 0.5
    across = [
        op for c in counters.values() for op in c.openings if op.near_s < hi and op.far_s > lo
    ]
    if any(not math.isfinite(op.far_s) for op in across):
        return None  # a far corner not seen yet
    return max(op.far_s for op in across)


def _cross_from_open(drv: Driver) -> tuple[bool, float | None, float]:
    """From an open spot (a door frame facing a cross hall, a junction): on until both sides
    close in, or into a doorway met first. (False, None) when the way ahead is a hallway from
    the start (a door at a hallway's head): no junction here, the hallway rule goes on from
    there, with the doorway seen ahead so far (its near face, inf: none); else (True, where
    both sides closed in, or None through a doorway).
    """
    p = drv.params
    view0 = drv.sense()
    window = p.side_half_window_deg
    sides0 = [side_distance(view0.scan, d, window, view0.rel_yaw_rad) for d in SIDES]
    # open on both sides and not in a frame: a room (or a crossing's middle); its own door
    # is the way out to the junction, not a doorway to go into
    room = min(sides0) > OPEN_M and not in_door_frame(view0.bx, view0.by)
    door = DoorAhead(drv, view0, way_out=room)
    # the sides are first read clear of the frame started in, or from a room once they close
    # (in its doorway): a hallway straight on from there is no junction
    look_s = [math.inf if room else drv.along(view0)[0] + CLEAR_OF_FRAME_M]
    closed_s: list[float] = []
    first: list[bool] = []  # both sides closed at the first look: the head of a hallway
    goal: list[float] = []

    def hook(view: View) -> bool:
        door.feed(view)
        s = drv.along(view)[0]
        opened = max(side_distance(view.scan, d, window, view.rel_yaw_rad) for d in SIDES) > OPEN_M
        if not opened and not math.isfinite(look_s[0]):
            look_s[0] = s + CLEAR_OF_FRAME_M
        if not first and s >= look_s[0]:
            first.append(not opened)
            if not opened:
                # the head of a hallway (one ending in a doorway close by, too: a short one
                # turned into at a corner): the hallway rule goes on from here
                return True
        if opened:
            closed_s.clear()
        elif not closed_s:
            closed_s.append(s)
        goal[:] = _goal(door, closed_s[0] if closed_s else None)
        return bool(goal) and s >= goal[0] - 0.1

    how = _drive_to_door(drv, hook, door)
    if how is None:
        return True, None, math.inf
    if how == "hook" and first == [True]:
        return False, None, door.plane_s
    _finish(drv, how, goal[0] if goal else None, door, "robot.no_way_across")
    return True, _corner(closed_s[0] if closed_s else None, goal, how), math.inf
