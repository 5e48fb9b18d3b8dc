"""cross_junction: straight on across the next junction (or a hall), into the way opposite.

In a hallway, driving on, both sides are counted as for count_halls_X: the junction is the
first opening on either side that is a hallway (a door into a room is passed
by), together with any opening across from it; the robot stops once its whole
body is past their far corners, in the way opposite. Started where no wall is
near on a side (a door frame facing a hall, a room), the junction is where the
robot is, and the way opposite begins where both sides close in. No way
opposite (the front closes first) fails, and so does coming to no junction.
"""

from __future__ import annotations

import math

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.counting import feed
from nlnav_cli.control.doorway import in_door_frame, in_hallway
from nlnav_cli.control.drive import drive_to_s, follow
from nlnav_cli.control.driver import CommandFailed, Driver, View
from nlnav_cli.control.geometry import base_points, side_distance
from nlnav_cli.control.openings import HALL, Opening, SideCounter

OPEN_M = 1.4  # a hallway is at most 2.5 m wide: centred in it, each side is nearer than this
INTO_M = 0.45  # the robot's centre this far past the far corner: its body is in the way on


def cross_junction(drv: Driver) -> None:
    p = drv.params
    bx, by = base_points(drv.sense().scan, drv.limits)
    if in_door_frame(bx, by) or not in_hallway(bx, by, p):
        _cross_from_open(drv)
        return
    counters = {side: SideCounter(side, p) for side in SIDES}
    goal: list[float] = []

    def hook(view: View) -> bool:
        for counter in counters.values():
            feed(drv, counter, view)
        if not goal:
            g = _goal(counters, drv.along(view)[0])
            if g is None:
                return False
            goal.append(g)
        return drv.along(view)[0] >= goal[0] - 0.1

    how = follow(
        drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook, doorway_ends=False
    )
    if how != "hook":
        found = any(_first_hall(c, drv.along()[0]) for c in counters.values())
        raise CommandFailed(Failure("robot.no_way_across" if found else "robot.no_junction"))
    if drv.along()[0] < goal[0]:
        drive_to_s(drv, goal[0])


SIDES = ("left", "right")


def _first_hall(counter: SideCounter, s: float) -> Opening | None:
    for i, op in enumerate(counter.openings):
        kind = counter.kind(i, s)
        if kind is None:
            return None  # wait: an earlier opening might be the junction
        if kind == HALL:
            return op
    return None


def _goal(counters: dict[str, SideCounter], s: float) -> float | None:
    """Where to stop: past the far corners of the first hallway and what is across from it."""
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
    return max(op.far_s for op in across) + INTO_M


def _cross_from_open(drv: Driver) -> None:
    """From an open spot (a door frame facing a hall): on until both sides close in."""
    p = drv.params
    closed_s: list[float] = []

    def hook(view: View) -> bool:
        s = drv.along(view)[0]
        window = p.side_half_window_deg
        if max(side_distance(view.scan, d, window, view.rel_yaw_rad) for d in SIDES) > OPEN_M:
            closed_s.clear()
            return False
        if not closed_s:
            closed_s.append(s)
        return s - closed_s[0] >= INTO_M - 0.1

    how = follow(
        drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook, doorway_ends=False
    )
    if how != "hook":
        raise CommandFailed(Failure("robot.no_way_across"))
    if drv.along()[0] < closed_s[0] + INTO_M:
        drive_to_s(drv, closed_s[0] + INTO_M)
