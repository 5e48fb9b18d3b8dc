"""Driving behaviours on top of the hall follower: go down the hall, move a distance, go to a spot.

Every drive is bounded (``max_forward_m`` and the driver's command deadline)
and guarded: it stops before the swept rectangle ahead touches anything.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.driver import CommandFailed, Driver, View
from nlnav_cli.control.motion.hall import HallFollower, doorway_ahead, obstacle_ahead

ViewHook = Callable[[View], bool]  # return True to stop driving


def follow(
    drv: Driver,
    *,
    stop_gap_m: float,
    max_m: float,
    on_view: ViewHook | None = None,
    speed_mps: float | None = None,
    doorway_ends: bool = True,
    doors_past_s: float | None = None,
) -> str:
    """Follow the hallway until the hook says stop ('hook'), the front closes ('front'),
    or ``max_m`` is driven ('distance'). Raises robot.blocked for an obstacle ahead.

    With ``doorway_ends`` a doorway straight across the hallway counts as its end
    (the front closes ``stop_gap_m`` before the door's plane), and the follower does not
    steer into a doorway in a wall across the way: it goes on through only if its line
    does (as the route graph's lane). ``doors_past_s`` ends the way at a doorway across it
    only beyond that point on the axis (the landing after a turn into an opening: the
    doorway of that opening is driven through, one at the end of the hall beyond is not),
    and the follower still steers into the doorway it goes through."""
    p = drv.params
    v = min(speed_mps or p.cruise_mps, drv.limits.max_linear_mps)
    fol = HallFollower(drv, doorways=not doorway_ends)
    at_door = [False]  # the gap ahead ends at a doorway, not at an obstacle or wall
    door_s = [math.inf]  # where a doorway across the way was seen (kept once seen)

    def update(view: View) -> None:
        fol.update(view)
        at_door[0] = False
        if not doorway_ends and doors_past_s is None:
            return
        door_x = doorway_ahead(view, drv.limits.half_width_m, p.doorway_hall_max_m)
        s_view = drv.along(view)[0]
        if door_x is not None and (doors_past_s is None or s_view + door_x > doors_past_s):
            door_s[0] = min(door_s[0], s_view + door_x)
        to_door = door_s[0] - s_view - drv.limits.half_length_m
        if to_door < fol.steer.gap_m:
            fol.steer = replace(fol.steer, gap_m=to_door)
            at_door[0] = True

    view = drv.sense()
    update(view)
    if on_view is not None and on_view(view):
        drv.halt()
        return "hook"
    s0, _ = drv.along()
    while True:
        if fol.gap_now() <= stop_gap_m + 0.005:
            drv.halt()
            view = drv.sense()
            update(view)
            if fol.gap_now() > stop_gap_m + 0.05:
                continue  # a passing glitch (dropout) cleared
            lane_m = drv.limits.half_width_m + p.guard_margin_m
            if not at_door[0] and obstacle_ahead(view, drv.limits.half_length_m, lane_m):
                raise CommandFailed(Failure("robot.blocked"))
            return "front"
        if abs(drv.along()[0] - s0) >= max_m:
            drv.halt()
            return "distance"
        view = drv.step(fol.twist(v, stop_gap_m))
        if view is not None:
            update(view)
            if on_view is not None and on_view(view):
                drv.halt()
                return "hook"


def go_down_hall(drv: Driver) -> None:
    follow(drv, stop_gap_m=drv.params.end_gap_m, max_m=drv.params.max_forward_m)


SHORT_TOLERANCE_M = 0.05  # stopping this much short of the distance asked still counts as there


def move_forward(drv: Driver, metres: float | None) -> None:
    """Drive the distance asked, or fail saying how far it got and why (a wall, the cap).

    Without a distance it drives ``default_forward_m`` or up to what is ahead; only
    not moving at all is a failure then.
    """
    p = drv.params
    asked = float(metres) if metres else None
    dist = min(asked if asked is not None else p.default_forward_m, p.max_forward_m)
    s0 = drv.along()[0]
    ended = follow(drv, stop_gap_m=p.stop_gap_m, max_m=dist, doorway_ends=False)
    driven = abs(drv.along()[0] - s0)
    short_of = dist - SHORT_TOLERANCE_M if asked is not None else SHORT_TOLERANCE_M
    if ended == "front" and driven < short_of:
        if driven < SHORT_TOLERANCE_M:
            raise CommandFailed(Failure("robot.no_room_ahead"))
        raise CommandFailed(Failure("robot.stopped_short", {"driven_m": driven}))
    if asked is not None and asked > p.max_forward_m + SHORT_TOLERANCE_M:
        raise CommandFailed(
            Failure("robot.stopped_at_cap", {"driven_m": driven, "max_m": p.max_forward_m})
        )


def drive_to_s(drv: Driver, s_goal: float, tol_m: float = 0.012, *, align: bool = True) -> None:
    """Creep forward or back along the axis to ``s_goal`` (centring on a door).

    Without ``align`` the side walls do not nudge the axis: a drive aimed at a spot a few
    degrees off a wall (exit_room's stage in front of the door) keeps its heading."""
    p = drv.params
    for reverse in (False, True, False):
        err = s_goal - drv.along()[0]
        if abs(err) <= tol_m:
            break
        if (err < 0) != reverse:
            continue
        fol = HallFollower(drv, reverse=reverse, lateral=False, align=align)  # hold the axis
        fol.update(drv.sense())
        while True:
            err = s_goal - drv.along()[0]
            if abs(err) <= tol_m or (err < 0) != reverse:
                break
            if fol.gap_now() <= p.stop_gap_m * 0.6:
                break  # cannot get closer safely; turn from here
            speed = max(p.creep_min_mps, min(p.creep_max_mps, p.creep_gain_per_s * abs(err)))
            view = drv.step(fol.twist(speed, p.stop_gap_m * 0.6))
            if view is not None:
                fol.update(view)
        drv.halt()
