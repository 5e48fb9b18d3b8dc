"""Counting behaviours: count_left/right N, down_hall_turn, last_left/right N, pass_left/right N.

They find openings with ``SideCounter`` while following the hallway (one the
robot starts beside counts too: ``new_counter``), then share one way in:
centre on the opening (its extent measured from the scan), turn 90 degrees
toward it, advance past the door frame (the landing: short of a doorway across the way
or a corner that ends a short hallway beyond it). count_doors/halls_X: behaviours/kinds.py.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.behaviours.doorway import in_door_frame
from nlnav_cli.control.contracts import Failure
from nlnav_cli.control.motion.drive import drive_to_s, follow
from nlnav_cli.control.motion.driver import CommandFailed, Driver, View
from nlnav_cli.control.motion.hall import way_on
from nlnav_cli.control.motion.turning import turn_by
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import front_gap, side_distance
from nlnav_cli.control.sensing.openings import Opening, SideCounter, kind_hits, straight_wall
from nlnav_cli.messages import ordinal


@dataclass(frozen=True)
class Turned:
    """A turn made where a hallway ends: to which side, and where (odometry s on the new axis)."""

    side: str
    s: float


def feed(drv: Driver, counter: SideCounter, view: View) -> Opening | None:
    """Give the counter this sweep: the side distance and the robot's place on the axis."""
    s, l_robot = drv.along(view)
    window = drv.params.side_half_window_deg
    side_m = side_distance(view.scan, counter.side, window, view.rel_yaw_rad)
    return counter.update(s, l_robot, side_m, view.ax, view.ay)


def new_counter(
    drv: Driver,
    side: str,
    seed: bool = True,
    after_s: float | None = None,
    turned: Turned | None = None,
) -> SideCounter:
    """A counter for ``side`` that already holds an opening the robot starts beside.

    After a turn into a hallway the robot stands up to 1.6 m into it; a door beside
    it there is one a person counts, but the counter would find no wall before it
    and drive past. So the start sweep is read at once: if a straight wall runs
    along that side (behind or ahead), an opening in it abreast of the robot counts.
    So does one beside a robot put at a hallway's end (the oracle's rule too).
    Not with ``seed`` False: the opening beside is the room the robot just came out of.
    Just over a crossing (``after_s``: its far corner, from cross_junction) the wall
    need only run on ahead, and the opening must begin past that corner: "over the
    crossing, then the first door on the left" is the door right after it.
    After a turn where a hallway ends (``turned``: down_hall_turn or round_bend; the landing
    took the robot past the turn point) a door into a room on the far side of the corner
    that spans the turn point counts first too (``corner_door``): a person who has turned
    there counts the door right beside them, though the robot has passed it.
    """
    counter = SideCounter(side, drv.params)
    view = drv.sense()
    in_frame = in_door_frame(view.bx, view.by)
    if in_frame or not seed:
        # the jambs beside are the door the robot stands in (or the room's it just left), not
        # one to count, but the first wall: the hallway running on beyond counts ("out, first
        # right"). The side beams show them only from deep in a narrow door's frame: not from
        # its edge, nor out of a doorless opening wider than a door, so they are read here.
        jamb = jamb_beside(view.ax, view.ay, side, drv.params.far_side_m)
        if jamb is not None:
            s, l_robot = drv.along(view)
            counter.baseline(s, jamb, l_robot)
        if in_frame or jamb is not None:
            counter.from_s = drv.along(view)[0] - OUT_OF_DOOR_M
        return counter
    far = drv.params.far_side_m
    wall = straight_wall(view.ax, view.ay, side, far, one_way=True, behind_too=after_s is None)
    extended = False
    if wall is None and after_s is None:
        # a wide opening beside the robot (up to 3 m) leaves no wall within 2 m ahead; in a
        # hallway only (the other side's wall in reach, under corridor_max_m across): in a
        # room, a wall seen 3 m off is no hallway's side
        other = "right" if side == "left" else "left"
        across = straight_wall(view.ax, view.ay, other, far, one_way=True)
        if across is not None:
            wall = straight_wall(view.ax, view.ay, side, far, one_way=True, reach_m=3.2)
            if wall is not None and wall + across > drv.params.corridor_max_m:
                wall = None
            extended = wall is not None
    if wall is None and after_s is None and _at_end(drv, view):
        # put at a hallway's end (go_down_hall), where it turns to this side: the side's wall
        # runs on behind only, and the opening beside reaches the end wall ("to the end, then
        # the first right" is the bend's way, as the oracle's opening beside)
        wall = straight_wall(-view.ax, view.ay, side, far, behind_too=False)
    if wall is None:
        return counter
    s, l_robot = drv.along(view)
    side_m = side_distance(view.scan, side, drv.params.side_half_window_deg, view.rel_yaw_rad)
    if side_m < wall - drv.params.wall_band_m:  # beside something against the wall (a bench)
        counter.prime(s, l_robot, wall, view.ax, view.ay)
    front = min(front_gap(view.bx, view.by, drv.limits, drv.params.guard_margin_m), 1.0)
    # an opening that starts at the end wall behind is the corner the hallway turns at
    # (a loop's corner), not a door beside the robot; just over a crossing, nor is the
    # crossing itself
    lane = (view.ax < 0.0) & (np.abs(view.ay) < drv.limits.half_width_m)
    rear = float(np.min(-view.ax[lane], initial=np.inf))
    past = -math.inf if after_s is None else after_s - 0.05
    if extended:  # and the wall runs on behind right up to it (not a room's far side)
        past = s - 0.6
    x_to = front + drv.limits.half_length_m
    beside = [
        op
        for op in side_gaps(drv, counter, side, view, x_to, wall)
        if op.near_s <= s + 0.05 and op.far_s >= s - 0.1 and op.near_s - s > 0.15 - rear
        and op.near_s >= past
    ]
    corner = None
    if turned is not None and turned.side != side and after_s is None:
        corner = corner_door(drv, counter, side, view, wall, turned.s, s - rear)
    if corner is not None:
        counter.seed(corner, s, l_robot)
        beside = [op for op in beside if op.near_s > corner.far_s - 0.05]
    if beside:
        op = beside[-1]
        open_on = op.far_s >= s + x_to - 0.02  # runs on past the look: no far jamb seen yet
        if open_on:
            op = Opening(op.near_s, math.inf, op.wall_m, op.threshold_m)
        counter.seed(op, s, l_robot)
        counter.pending_far = open_on  # found as the robot drives on (pass_X stops past it)
    return counter


OUT_OF_DOOR_M = 0.4  # facing out of a doorway: the room behind ends this close behind
JAMB_FACE_M = 0.25  # a jamb's end face is a wall thick along the axis (0.1 m), with slack


def jamb_beside(ax: np.ndarray, ay: np.ndarray, side: str, far_m: float) -> float | None:
    """Lateral distance to a jamb abreast of the robot on ``side`` (within ``far_m``), or None.

    The nearest hits beside the body (from just behind it to just ahead), if they lie on a
    short face along the axis: the end of the wall the robot has just come through, not a
    wall that runs along the way."""
    lat = (1.0 if side == "left" else -1.0) * ay
    sel = (ax > -0.35) & (ax < 0.1) & (lat > 0.05) & (lat < far_m)
    if np.count_nonzero(sel) < 3:
        return None
    d = float(np.min(lat[sel]))
    face = (lat > 0.05) & (lat < d + 0.05) & (np.abs(ax) < 0.5)  # (a hall's far wall: 0.6+)
    if np.count_nonzero(face & sel) < 3 or float(np.ptp(ax[face])) > JAMB_FACE_M:
        return None
    return d


def facing_out_s(drv: Driver, view: View, side: str) -> float | None:
    """Where the room behind ends on the axis when the robot faces out of a doorway (stands
    in its frame, or has a jamb abreast on ``side``: just out of a wide one), else None."""
    far = drv.params.far_side_m
    if in_door_frame(view.bx, view.by) or jamb_beside(view.ax, view.ay, side, far) is not None:
        return drv.along(view)[0] - OUT_OF_DOOR_M
    return None


def _at_end(drv: Driver, view: View) -> bool:
    """The robot stands where go_down_hall stops: the end wall ``end_gap_m`` ahead."""
    gap = front_gap(view.bx, view.by, drv.limits, drv.params.guard_margin_m)
    return gap <= drv.params.end_gap_m + AT_END_TOL_M


AT_END_TOL_M = 0.1  # (go_down_hall stops within a centimetre or two of end_gap_m)


def corner_door(
    drv: Driver,
    counter: SideCounter,
    side: str,
    view: View,
    wall_m: float,
    turn_s: float,
    rear_s: float,
) -> Opening | None:
    """The door on ``side`` that spans the turn point ``turn_s`` just made where a hallway
    ended, from this first sweep after the landing, or None.

    The apartment's kitchen door is in the outer wall of its L-bend, from 0.15 m behind
    the turn point to 0.65 m ahead of it: "turn left at the end, the first door on your
    right" is that door. It must begin at or behind the turn point and end ahead of it,
    begin past the wall behind (``rear_s``: an opening from there is the corner itself, or
    the way the robot came) that closes the way within ``CORNER_BEHIND_M`` behind the turn
    point (an L-bend's corner: where the way runs on behind, a T out of a room's door, the
    door across is no corner's), have its far jamb seen (no wider than a door), and show a
    room through it (hits beyond the wall line past its jambs, more than on the lines
    that continue them: a side hallway or the crossing's other arm is no door).
    """
    p = drv.params
    if turn_s - rear_s > CORNER_BEHIND_M:
        return None  # the way runs on behind the turn point: a T or a crossing, no corner
    s = drv.along(view)[0]
    x_to = max(turn_s - s + p.door_max_m, 0.3)
    for op in side_gaps(drv, counter, side, view, x_to, wall_m):
        if op.far_s >= s + x_to - 0.02:  # runs on past the look: no far jamb seen
            continue
        if not (op.near_s <= turn_s + 0.05 and op.far_s >= turn_s + 0.1):
            continue
        if op.near_s - rear_s < 0.15 or op.far_s - op.near_s > p.door_max_m:
            continue
        room, hall = kind_hits(view.ax, view.ay, side, wall_m, op.near_s - s, op.far_s - s)
        if room >= CORNER_ROOM_HITS and room > hall:
            return op
    return None


CORNER_ROOM_HITS = 3  # hits seen through a corner door, past its jambs, in one sweep
CORNER_BEHIND_M = 1.0  # at a corner the wall behind the turn point is within this (an L's end)


def count_and_enter(
    drv: Driver,
    side: str,
    n: int,
    on_turn=None,
    *,
    seed: bool = True,
    after_s: float | None = None,
    turned: Turned | None = None,
) -> None:
    """Drive counting openings on ``side``; enter the Nth, or fail at the end of the hallway."""
    counter = new_counter(drv, side, seed, after_s, turned)
    drv.counted, drv.target = 0, n

    def hook(view: View) -> bool:
        if feed(drv, counter, view) is not None:
            drv.counted = len(counter.openings)
        return len(counter.openings) >= n

    p = drv.params
    how = follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook)
    if how != "hook":
        fields = {"ordinal": ordinal(n), "noun": "opening", "side": side}
        raise CommandFailed(Failure("robot.count_not_found", fields))
    enter(drv, counter, side, on_turn)


DOOR_PLANE_M = 0.3  # the frame turned into: its wall line, a wall's thickness and a slice on
WALK_BACK_M = 1.5  # an opening farther behind than this is walked back to, not reversed to


def enter(drv: Driver, counter: SideCounter, side: str, on_turn=None, index: int = -1) -> float:
    """Centre on the counter's opening ``index``, turn toward it and advance inside; returns
    the turn point (odometry s along the new axis)."""
    p = drv.params
    op = counter.openings[index]
    if index == -1 and not math.isfinite(op.far_s):
        # creep on until the far jamb shows (it usually does, at an angle, well before)
        def seen(view: View) -> bool:
            feed(drv, counter, view)
            return not counter.pending_far or drv.along()[0] > op.near_s + 1.6

        follow(
            drv,
            stop_gap_m=p.stop_gap_m,
            max_m=1.6,
            on_view=seen,
            speed_mps=p.cruise_mps * 0.5,
            doorway_ends=False,
        )
        op = counter.openings[index]
    width = op.far_s - op.near_s if math.isfinite(op.far_s) else 1.0
    centre = op.near_s + min(width / 2.0, 0.9)
    back_m = drv.along()[0] - centre
    if back_m > WALK_BACK_M:
        # far behind (last_X): turn round and walk back, steering past what stands in the
        # hallway as on the way there; the opening is then on the other side
        _turn(drv, math.pi, on_turn)
        s0 = drv.along()[0]
        follow(drv, stop_gap_m=p.stop_gap_m, max_m=back_m, doorway_ends=False)
        drive_to_s(drv, s0 + back_m)
        side = "right" if side == "left" else "left"
    else:
        drive_to_s(drv, centre)
    if on_turn is not None:
        on_turn(True)
    turn_by(drv, math.pi / 2 if side == "left" else -math.pi / 2)
    if on_turn is not None:
        on_turn(False)
    depth = float(np.clip(op.wall_m + p.enter_extra_m, 0.9, enter_cap_m(op.wall_m, p)))
    s0 = drv.along()[0]
    try:
        # the landing: through the opening's own frame, but not on through a doorway across
        # the way beyond it (a short hallway turned into that ends in a door: the robot
        # stands in the hallway with that door ahead, as a person turning there does)
        past = s0 + op.wall_m + DOOR_PLANE_M
        corner = corner_ahead(drv, drv.sense(), op.wall_m + DOOR_PLANE_M)
        if corner is not None:  # nor into the corner where that hallway ends close by
            depth = min(depth, max(corner - drv.limits.half_length_m - p.stop_gap_m, 0.0))
        follow(drv, stop_gap_m=p.stop_gap_m, max_m=depth, doorway_ends=False, doors_past_s=past)
    except CommandFailed as exc:
        # something just inside (a box in the room): fine once the body is past the frame
        if exc.failure.key != "robot.blocked" or drv.along()[0] - s0 < op.wall_m + 0.3:
            raise
    return s0


END_ZONE_M = 0.6  # an opening at the end reaches this close to the end wall (inclusive:
ZONE_TOL_M = 0.025  # jambs are measured to 1-2 cm, openings drawn to 5 cm; the oracle's >=)
CORNER_LOOK_M = 5.0  # an end wall farther ahead than this is no corner close by


def corner_ahead(drv: Driver, view: View, from_x: float) -> float | None:
    """Axis distance ahead to where a side opens at the end of the way (an L-bend, a T),
    or None: an opening on either side, beyond ``from_x``, whose far side is the end wall
    (within ``END_ZONE_M``, as ``bends.bend_side`` reads the end), with that side's wall
    running along the way up to it (a hallway's side wall, ``straight_wall`` ahead only).

    The landing after a turn into a short hallway stops before it, so the corner is still
    ahead: "turn right, then round the corner" (the ring's kitchen)."""
    p, lim = drv.params, drv.limits
    end_x = front_gap(view.bx, view.by, lim, p.guard_margin_m) + lim.half_length_m
    if end_x > CORNER_LOOK_M:
        return None
    s = drv.along(view)[0]
    near: list[float] = []
    for side in ("left", "right"):
        wall = straight_wall(view.ax, view.ay, side, p.far_side_m, one_way=True, behind_too=False)
        if wall is None:
            continue
        counter = SideCounter(side, p)
        for op in side_gaps(drv, counter, side, view, end_x, wall):
            at_end = op.far_s - s >= end_x - END_ZONE_M - ZONE_TOL_M
            if at_end and op.near_s - s > max(from_x, -1.9):  # begins at a wall point ahead
                near.append(op.near_s - s)
    return min(near) if near else None


def enter_cap_m(wall_m: float, p: ControlParams) -> float:
    """The longest advance into an opening: ``enter_max_m``, or farther when the wall line
    is far off (the robot across a wide hall from it), so it still ends inside. Not for a
    side where no wall was seen (``far_side_m`` or more: the side distance stands in)."""
    if wall_m >= p.far_side_m:
        return p.enter_max_m
    return max(p.enter_max_m, wall_m + p.enter_past_m)


def _turn(drv: Driver, delta_rad: float, on_turn=None) -> None:
    if on_turn is not None:
        on_turn(True)
    turn_by(drv, delta_rad)
    if on_turn is not None:
        on_turn(False)


def down_hall_turn(drv: Driver, side: str, on_turn=None, *, seed: bool = True) -> Turned:
    """Go to the end of the hallway, then turn into the opening there on ``side`` if any;
    returns the turn point (a count next counts the door abreast of it: ``new_counter``).

    Not with ``seed`` False into the room the robot just came out of (beside where it
    starts): near the end of a hallway that door is within reach of the end."""
    p = drv.params
    counter = SideCounter(side, p)
    s_start = drv.along()[0]
    from_s = facing_out_s(drv, drv.sense(), side)

    def hook(view: View) -> bool:
        feed(drv, counter, view)
        return False

    follow(drv, stop_gap_m=p.end_gap_m, max_m=p.max_forward_m, on_view=hook)
    # facing out of a doorway, the room just left is behind it, and the hallway running on
    # from its jamb is the way to turn into; else not the room beside where it started
    not_at = None if seed or from_s is not None else s_start
    op = end_opening(drv, counter, side, not_at, from_s)
    if op is None:
        raise CommandFailed(Failure("robot.no_turn_at_end", {"side": side}))
    counter.openings.append(op)
    return Turned(side, enter(drv, counter, side, on_turn))


def side_gaps(
    drv: Driver,
    counter: SideCounter,
    side: str,
    view: View,
    x_to: float,
    wall_m: float | None = None,
) -> list[Opening]:
    """Openings on ``side`` in one sweep, from 2 m behind to ``x_to`` ahead (axis frame).

    Gaps between points nearer than the opening threshold, wide enough for the
    robot, that beams really pass through (not merely unseen), in order along
    the axis (odometry s).
    """
    p = drv.params
    s, l_robot = drv.along(view)
    wall = wall_m if wall_m is not None else counter.wall_distance(s, l_robot)
    if wall is None:
        # no wall seen on the way (a room): the opening must be deeper than the side itself
        wall = min(side_distance(view.scan, side, p.side_half_window_deg, view.rel_yaw_rad), 3.0)
    thr = max(p.opening_ratio * wall, wall + p.opening_depth_m)
    sign = 1.0 if side == "left" else -1.0
    lat = sign * view.ay
    xs = np.sort(view.ax[(lat > 0.05) & (lat < thr) & (view.ax > -2.0)])
    pts = np.concatenate(([-2.0], xs[xs < x_to], [x_to]))
    found = []
    for a, b in zip(pts[:-1], pts[1:], strict=True):
        if b - a >= p.min_opening_m and _beams_through(view, sign, wall, a, b):
            found.append(Opening(s + float(a), s + float(b), wall, thr))
    return found


def end_opening(
    drv: Driver,
    counter: SideCounter,
    side: str,
    not_at_s: float | None = None,
    from_s: float | None = None,
) -> Opening | None:
    """The opening on ``side`` beside the robot at the end of the hallway, from the scan
    (not one spanning ``not_at_s``: the room just left; none beginning before ``from_s``:
    the room behind the doorway the robot came out of, facing out)."""
    p = drv.params
    view = drv.sense()
    s = drv.along(view)[0]
    front = p.end_gap_m + drv.limits.half_length_m + 0.3
    gaps = side_gaps(drv, counter, side, view, front)
    # the last opening, up to a metre before the end
    near = [o for o in gaps if o.far_s - s > -1.0 and o.near_s - s < 0.4]
    if not_at_s is not None:
        near = [o for o in near if not o.near_s - 0.1 <= not_at_s <= o.far_s + 0.1]
    if from_s is not None:
        near = [o for o in near if o.near_s >= from_s]
    return near[-1] if near else None


def _beams_through(view: View, sign: float, wall: float, x0: float, x1: float) -> bool:
    """At least three beams cross the wall line between x0 and x1 and go on past it.

    So the gap is really open (deeper than the wall by opening_depth_m), not merely
    unseen; crossing at the wall line works for a door seen at a slant ahead too.
    """
    th = view.beam_th
    sin_t = np.sin(th) * sign
    ok = sin_t > 0.2
    line = wall + 0.15
    r_cross = line / np.where(ok, sin_t, 1.0)
    x_cross = r_cross * np.cos(th)
    deep = view.beam_r * np.where(ok, sin_t, 0.0) > wall + 0.5
    passing = ok & deep & (x_cross > x0 + 0.05) & (x_cross < x1 - 0.05)
    return int(np.count_nonzero(passing)) >= 3


def last_and_enter(
    drv: Driver,
    side: str,
    n: int,
    on_turn=None,
    *,
    seed: bool = True,
    after_s: float | None = None,
    turned: Turned | None = None,
) -> None:
    """Drive to the end remembering openings on ``side``, go back to the Nth from the end, enter."""
    p = drv.params
    counter = new_counter(drv, side, seed, after_s, turned)
    drv.counted, drv.target = 0, None
    s_start = drv.along()[0]

    lim = drv.limits
    need = 2.0 * (lim.half_width_m + p.side_clearance_m)

    def hook(view: View) -> bool:
        if feed(drv, counter, view) is not None:
            drv.counted = len(counter.openings)
        # Stop while the end is still a little way off (so the robot does not drive out
        # into a crossing it will not use) and read the rest of the side from the scan;
        # furniture closing only the robot's lane is no end: the follower steers past it.
        gap = front_gap(view.bx, view.by, lim, p.guard_margin_m)
        return gap <= p.last_look_m and not way_on(view, gap + lim.half_length_m + 0.3, need)

    how = follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook)
    doors = _last_read(drv, counter, side, n, seed, s_start)
    if n > len(doors) and how == "hook":
        # too few read from there (the hall beyond a room's doorway does not show from
        # inside the room): drive on to the end and read again (the oracle's rule too)
        def feed_only(view: View) -> bool:
            if feed(drv, counter, view) is not None:
                drv.counted = len(counter.openings)
            return False

        follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=feed_only)
        doors = _last_read(drv, counter, side, n, seed, s_start)
    if n > len(doors):
        fields = {"ordinal": ordinal(n), "found": len(doors), "side": side}
        raise CommandFailed(Failure("robot.last_not_found", fields))
    counter.openings[:] = doors
    enter(drv, counter, side, on_turn, index=len(doors) - n)


def _last_read(
    drv: Driver, counter: SideCounter, side: str, n: int, seed: bool, s_start: float
) -> list[Opening]:
    """The openings on ``side`` to choose the Nth from the end among: those counted, and
    the rest read from here."""
    p = drv.params
    view = drv.sense()
    ahead = front_gap(view.bx, view.by, drv.limits, p.guard_margin_m)
    end_x = min(ahead, p.last_look_m + 0.3) + drv.limits.half_length_m
    s = drv.along(view)[0]
    seen_to = max((o.far_s for o in counter.openings if math.isfinite(o.far_s)), default=-math.inf)
    gaps = side_gaps(drv, counter, side, view, end_x)
    later = [o for o in gaps if o.near_s > seen_to - 0.1 and o.far_s > s - 0.3]
    # facing out of a doorway, the room just left is behind it (not a way on: "out, the last
    # on the left" is along the hallway); else not the room beside where the robot started
    later = [o for o in later if o.near_s >= counter.from_s]
    if not seed and not math.isfinite(counter.from_s):
        later = [o for o in later if not o.near_s - 0.1 <= s_start <= o.far_s + 0.1]
    counted = [o for o in counter.openings if not any(_overlap(o, g) for g in later)]
    every = counted + later
    # "the last door" means a door along the hallway, not the crossing at its very end
    # (that is down_hall_turn); the crossing counts only when nothing else would do.
    doors = [o for o in every if o.far_s < s + end_x - 0.1]
    return doors if n <= len(doors) else every


def _overlap(a: Opening, b: Opening) -> bool:
    a1 = a.far_s if math.isfinite(a.far_s) else a.near_s + 0.5
    return a.near_s < b.far_s and b.near_s < a1


def pass_openings(
    drv: Driver,
    side: str,
    n: int,
    *,
    seed: bool = True,
    after_s: float | None = None,
    turned: Turned | None = None,
) -> None:
    """Drive on past N openings on ``side`` without turning; stop just past the Nth's far jamb.

    Counted exactly like count_left/right; the stop is far enough past the jamb
    that a count started here does not see that opening again.
    """
    p = drv.params
    counter = new_counter(drv, side, seed, after_s, turned)
    drv.counted, drv.target = 0, n

    def goal() -> float | None:
        if len(counter.openings) < n or not math.isfinite(counter.openings[n - 1].far_s):
            return None
        return counter.openings[n - 1].far_s + p.pass_beyond_m

    def seen(view: View) -> None:
        if feed(drv, counter, view) is not None:
            drv.counted = len(counter.openings)

    def failed(s: float) -> Failure:
        passed = sum(1 for o in counter.openings if o.far_s < s)
        fields = {"counted": passed, "wanted": n, "noun": "opening", "side": side}
        return Failure("robot.pass_not_found", fields)

    drive_past(drv, goal, seen, failed)


def drive_past(
    drv: Driver,
    goal: Callable[[], float | None],
    seen: Callable[[View], None],
    failed: Callable[[float], Failure],
) -> None:
    """Follow the hallway, giving ``seen`` every sweep, until the robot is at ``goal()``
    (a point past what it passes, None until that is known), then creep onto it; where the
    way ends first, fail with ``failed(s)``. pass_left/right and pass_things_left/right."""
    p = drv.params

    def hook(view: View) -> bool:
        seen(view)
        g = goal()
        return g is not None and drv.along(view)[0] >= g - 0.1

    how = follow(drv, stop_gap_m=p.stop_gap_m, max_m=p.max_forward_m, on_view=hook)
    g = goal()
    if how != "hook" or g is None:
        raise CommandFailed(failed(drv.along()[0]))
    if drv.along()[0] < g:
        drive_to_s(drv, g)
