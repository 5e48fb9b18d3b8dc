"""go_down_hall round the bends: follow the hallway to its end, and on at an L-bend.

At the end of a straight the robot looks at both sides (the same end-of-hall
reading as down_hall_turn). An L-bend is exactly one way on, to one side, that
is a hallway (its walls run on from the corner), with the other side closed; a
door there, a second way, or none at all is a junction or a dead end, and the
robot stops. A doorway straight across the way also ends it. Round a ring, back
on the line it started on facing the same way (by odometry), it stops: too long.
"""

from __future__ import annotations

import math

from nlnav_cli.control.behaviours.counting import END_ZONE_M, ZONE_TOL_M, end_opening, feed
from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.drive import drive_to_s, follow
from nlnav_cli.control.motion.driver import CommandFailed, Driver, View
from nlnav_cli.control.motion.turning import turn_by
from nlnav_cli.control.sensing.geometry import front_gap
from nlnav_cli.control.sensing.openings import HALL, KindEvidence, Opening, SideCounter, kind_hits
from nlnav_cli.sim.interfaces import Pose2D, wrap_angle

MAX_BENDS = 8  # a hallway that keeps bending (a ring) ends after this many
RING_YAW_RAD = math.radians(30.0)  # back on the start's line (odometry): this square to it...
RING_LINE_M = 0.6  # ...and this near it


def go_down_hall(drv: Driver, on_turn=None) -> int:
    """Follow the hallway round its bends to a junction or a dead end; returns the bends taken."""
    p = drv.params
    home = drv.odom.pose
    for bends in range(MAX_BENDS + 1):
        if bends and _back_on_start_line(drv, home):
            # round a ring: the start's hallway again, the same way; on to where the drive
            # began, and stop there (the oracle's rule too)
            _drive_home(drv, home)
            raise CommandFailed(Failure("robot.too_long"))
        counters = {side: SideCounter(side, p) for side in ("left", "right")}

        how = follow(
            drv, stop_gap_m=p.end_gap_m, max_m=p.max_forward_m, on_view=_feeder(drv, counters)
        )
        if how != "front" or bends == MAX_BENDS:
            return bends
        side = bend_side(drv, counters)
        if side is None:
            return bends
        op = counters[side].openings[-1]
        width = op.far_s - op.near_s if math.isfinite(op.far_s) else 1.0
        drive_to_s(drv, op.near_s + min(width / 2.0, 0.9))
        if on_turn is not None:
            on_turn(True)
        turn_by(drv, math.pi / 2 if side == "left" else -math.pi / 2)
        if on_turn is not None:
            on_turn(False)
    return MAX_BENDS


def _back_on_start_line(drv: Driver, home: Pose2D) -> bool:
    """Facing the way the drive began, on its line, with where it began still ahead."""
    q = drv.odom.pose
    if abs(wrap_angle(q.yaw_rad - home.yaw_rad)) > RING_YAW_RAD:
        return False
    c, s = math.cos(home.yaw_rad), math.sin(home.yaw_rad)
    dx, dy = home.x_m - q.x_m, home.y_m - q.y_m
    return abs(-s * dx + c * dy) < RING_LINE_M and c * dx + s * dy > -RING_LINE_M


def _drive_home(drv: Driver, home: Pose2D) -> None:
    c, s = math.cos(home.yaw_rad), math.sin(home.yaw_rad)

    def ahead_m() -> float:
        q = drv.odom.pose
        return c * (home.x_m - q.x_m) + s * (home.y_m - q.y_m)

    if ahead_m() > 0.05:
        p = drv.params
        follow(drv, stop_gap_m=p.end_gap_m, max_m=ahead_m(), on_view=lambda _v: ahead_m() <= 0.05)


def _feeder(drv: Driver, counters: dict[str, SideCounter]):  # noqa: ANN202
    def hook(view: View) -> bool:
        for counter in counters.values():
            feed(drv, counter, view)
        return False

    return hook


def bend_side(drv: Driver, counters: dict[str, SideCounter]) -> str | None:
    """The side of the L-bend the robot stands at, or None (a junction, a door, a dead end)."""
    p = drv.params
    view = drv.sense()
    gap = front_gap(view.bx, view.by, drv.limits, p.guard_margin_m)
    if gap > p.end_gap_m + 0.25:
        return None  # stopped at a doorway across the way, not at an end wall
    ends = {side: end_opening(drv, c, side) for side, c in counters.items()}
    # a door that ends more than END_ZONE_M before the end wall is along the hall, not at
    # its end: the bend is still the only way on (the oracle's rule too)
    end_s = drv.along(view)[0] + gap + drv.limits.half_length_m
    open_sides = [
        side
        for side, op in ends.items()
        if op is not None and op.far_s > end_s - END_ZONE_M - ZONE_TOL_M
    ]
    if len(open_sides) != 1:
        return None
    side = open_sides[0]
    op = ends[side]
    assert op is not None
    if op.far_s > end_s + 0.05:
        # its far side is the end wall: a door in that wall lets beams past the corner, but
        # the side hallway's far wall runs on from the end wall's line
        op = Opening(op.near_s, end_s, op.wall_m, op.threshold_m)
    if kind_here(drv, counters[side], side, op, view) != HALL:
        return None
    counters[side].openings.append(op)
    return side


def kind_here(drv: Driver, counter: SideCounter, side: str, op: Opening, view: View) -> str:
    """The end opening's kind: what the counter saw through it on the way, and this sweep."""
    s = drv.along(view)[0]
    seen = KindEvidence()
    for i, known in enumerate(counter.openings):
        if known.near_s < op.far_s and op.near_s < known.far_s and i < len(counter.evidence):
            seen = counter.evidence[i]
    wall = counter.wall_distance(s, drv.along(view)[1]) or op.wall_m
    room, hall = kind_hits(view.ax, view.ay, side, wall, op.near_s - s, op.far_s - s)
    seen = KindEvidence(seen.room + room, seen.hall + hall)
    width = op.far_s - op.near_s if math.isfinite(op.far_s) else math.inf
    return seen.final_kind(width)
