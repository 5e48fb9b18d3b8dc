"""The counting behaviours: count_left/right N, down_hall_turn, last_left/right N.

All three find openings with ``SideCounter`` while following the hallway, then
share one way in: centre on the opening (its extent measured from the scan),
turn 90 degrees toward it, advance past the door frame.
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.drive import drive_to_s, follow
from nlnav_cli.control.driver import CommandFailed, Driver, View
from nlnav_cli.control.geometry import side_distance
from nlnav_cli.control.openings import Opening, SideCounter
from nlnav_cli.control.turning import turn_by
from nlnav_cli.messages import ordinal


def _feed(drv: Driver, counter: SideCounter, view: View) -> Opening | None:
    s, l_robot = drv.along(view)
    window = drv.params.side_half_window_deg
    side_m = side_distance(view.scan, counter.side, window, view.rel_yaw_rad)
    return counter.update(s, l_robot, side_m, view.ax, view.ay)


def count_and_enter(drv: Driver, side: str, n: int, on_turn=None) -> None:
    """Drive counting openings on ``side``; enter the Nth, or fail at the end of the hallway."""
    counter = SideCounter(side, drv.params)
    drv.counted, drv.target = 0, n

    def hook(view: View) -> bool:
        if _feed(drv, counter, view) is not None:
            drv.counted = len(counter.openings)
        return len(counter.openings) >= n

    p = drv.params
    how = follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook)
    if how != "hook":
        fields = {"ordinal": ordinal(n), "noun": "opening", "side": side}
        raise CommandFailed(Failure("robot.count_not_found", fields))
    enter(drv, counter, side, on_turn)


def enter(drv: Driver, counter: SideCounter, side: str, on_turn=None, index: int = -1) -> None:
    """Centre on the counter's opening ``index``, turn toward it and advance inside."""
    p = drv.params
    op = counter.openings[index]
    if index == -1 and not math.isfinite(op.far_s):
        # creep on until the far jamb shows (it usually does, at an angle, well before)
        def seen(view: View) -> bool:
            _feed(drv, counter, view)
            return not counter.pending_far or drv.along()[0] > op.near_s + 1.6

        follow(drv, stop_gap_m=p.stop_gap_m, max_m=1.6, on_view=seen, speed_mps=p.cruise_mps * 0.5)
        op = counter.openings[index]
    width = op.far_s - op.near_s if math.isfinite(op.far_s) else 1.0
    centre = op.near_s + min(width / 2.0, 0.9)
    drive_to_s(drv, centre)
    if on_turn is not None:
        on_turn(True)
    turn_by(drv, math.pi / 2 if side == "left" else -math.pi / 2)
    if on_turn is not None:
        on_turn(False)
    depth = float(np.clip(op.wall_m + p.enter_extra_m, 0.9, 1.6))
    follow(drv, stop_gap_m=p.stop_gap_m, max_m=depth)


def down_hall_turn(drv: Driver, side: str, on_turn=None) -> None:
    """Go to the end of the hallway, then turn into the opening there on ``side`` if any."""
    p = drv.params
    counter = SideCounter(side, p)

    def hook(view: View) -> bool:
        _feed(drv, counter, view)
        return False

    follow(drv, stop_gap_m=p.end_gap_m, max_m=p.max_forward_m, on_view=hook)
    op = end_opening(drv, counter, side)
    if op is None:
        raise CommandFailed(Failure("robot.no_turn_at_end", {"side": side}))
    counter.openings.append(op)
    enter(drv, counter, side, on_turn)


def end_opening(drv: Driver, counter: SideCounter, side: str) -> Opening | None:
    """The opening on ``side`` beside the robot at the end of the hallway, from the scan."""
    p = drv.params
    view = drv.sense()
    s, l_robot = drv.along(view)
    wall = counter.wall_distance(s, l_robot)
    if wall is None:
        # no wall seen on the way (a room): the opening must be deeper than the side itself
        wall = min(side_distance(view.scan, side, p.side_half_window_deg, view.rel_yaw_rad), 3.0)
    thr = max(p.opening_ratio * wall, wall + p.opening_depth_m)
    sign = 1.0 if side == "left" else -1.0
    lat = sign * view.ay
    xs = np.sort(view.ax[(lat > 0.05) & (lat < thr) & (view.ax > -2.0)])
    front = p.end_gap_m + drv.limits.half_length_m + 0.3
    pts = np.concatenate(([-2.0], xs[xs < front], [front]))
    best: tuple[float, float] | None = None
    for a, b in zip(pts[:-1], pts[1:], strict=True):
        near_robot = b > -0.4 and a < 0.4
        if b - a >= p.min_opening_m and near_robot and _beams_through(view, sign, thr, a, b):
            best = (float(a), float(b))  # the last qualifying gap is nearest the end
    if best is None:
        return None
    return Opening(s + best[0], s + best[1], wall, thr)


def _beams_through(view: View, sign: float, thr: float, x0: float, x1: float) -> bool:
    """At least three beams really pass the threshold line between x0 and x1 (not just unseen)."""
    th = view.beam_th
    sin_t = np.sin(th) * sign
    ok = sin_t > 0.2
    r_cross = thr / np.where(ok, sin_t, 1.0)
    x_cross = r_cross * np.cos(th)
    passing = ok & (view.beam_r > r_cross) & (x_cross > x0 + 0.05) & (x_cross < x1 - 0.05)
    return int(np.count_nonzero(passing)) >= 3


def last_and_enter(drv: Driver, side: str, n: int, on_turn=None) -> None:
    """Drive to the end remembering openings on ``side``, go back to the Nth from the end, enter."""
    p = drv.params
    counter = SideCounter(side, p)
    drv.counted, drv.target = 0, None

    def hook(view: View) -> bool:
        if _feed(drv, counter, view) is not None:
            drv.counted = len(counter.openings)
        return False

    follow(drv, stop_gap_m=p.end_gap_m, max_m=p.max_forward_m, on_view=hook)
    # "the last door" means a door along the hallway, not the crossing at its very end
    # (that is down_hall_turn); the crossing counts only when nothing else would do.
    end_s = drv.along()[0] + p.end_gap_m + drv.limits.half_length_m
    doors = [o for o in counter.openings if o.far_s < end_s - 0.15]
    end = end_opening(drv, counter, side)
    if n > len(doors) and end is not None:
        doors = [o for o in doors if o.far_s <= end.near_s + 0.1] + [end]
    if n > len(doors):
        fields = {"ordinal": ordinal(n), "found": len(doors), "side": side}
        raise CommandFailed(Failure("robot.last_not_found", fields))
    counter.openings[:] = doors
    enter(drv, counter, side, on_turn, index=len(doors) - n)
