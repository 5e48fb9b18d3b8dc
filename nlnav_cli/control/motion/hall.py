"""Hall following with passive alignment and the front guard.

Each sweep updates the hallway axis from the side walls (a line fit on each
side) and picks a lateral target: the middle of the free gap ahead when both
sides are close (a corridor; a box standing by a wall moves the middle), else
the current line kept clear of the nearer side. Between sweeps the robot
holds the heading toward that target by odometry. The guard looks for points
in the rectangle the body sweeps ahead and slows, then stops, before them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from nlnav_cli.control.motion.driver import Driver, View
from nlnav_cli.control.params import ControlParams
from nlnav_cli.control.sensing.geometry import FAR_M, front_gap, median, wall_fit
from nlnav_cli.sim.interfaces import Twist, wrap_angle


def free_gaps(ys: np.ndarray, reach_m: float) -> list[tuple[float, float]]:
    """Free lateral intervals between occupied lateral positions, within +-reach."""
    inside = ys[np.abs(ys) < reach_m]
    inside.sort()
    pts = [-reach_m, *inside.tolist(), reach_m]  # sorted: every point lies inside the reach
    return [(a, b) for a, b in zip(pts, pts[1:], strict=False) if b - a > 1e-6]


def gap_around(ys: np.ndarray, reach_m: float, min_width_m: float) -> tuple[float, float] | None:
    """The first of ``free_gaps(ys, reach_m)`` that holds 0 (the robot's own lateral place) and
    is at least ``min_width_m`` wide, or None.

    The follower centres in that gap only, every sweep; listing every gap in Python to keep
    one cost more than the rest of its update. The gap about 0 is bounded by the nearest
    point on each side (the reach where there is none); a point at 0 itself splits it in
    two, and then the left one comes first, as in the list.
    """
    lo = float(np.maximum.reduce(ys, initial=-reach_m, where=(ys < 0.0) & (ys > -reach_m)))
    hi = float(np.minimum.reduce(ys, initial=reach_m, where=(ys > 0.0) & (ys < reach_m)))
    zero = np.count_nonzero(ys == 0.0) > 0
    for a, b in ((lo, 0.0), (0.0, hi)) if zero else ((lo, hi),):
        if b - a > 1e-6 and b - a >= min_width_m:
            return a, b
    return None


@dataclass(frozen=True)
class Steer:
    """The follower's latest decision: where to point and how much room there is ahead."""

    want_yaw_rad: float
    gap_m: float  # free distance ahead of the bumper at the sweep
    s_at_view_m: float  # along-axis position at the sweep


WALL_SPAN_M = 1.2  # the side walls are fitted this far fore and aft (wall_direction's span)


class HallFollower:
    def __init__(
        self,
        drv: Driver,
        *,
        reverse: bool = False,
        lateral: bool = True,
        doorways: bool = True,
        align: bool = True,
    ) -> None:
        self.drv = drv
        self.reverse = reverse
        self.align = align  # let side walls nudge the axis (not on a drive aimed across them)
        self.lateral = lateral  # steer toward the middle of the way, or only hold the axis
        self.doorways = doorways  # steer into a doorway in a wall across the way, or hold the line
        self.steer = Steer(drv.axis_yaw_rad + (math.pi if reverse else 0.0), FAR_M, drv.along()[0])
        self.last_view: View | None = None

    def update(self, view: View) -> Steer:
        drv, p, lim = self.drv, self.drv.params, self.drv.limits
        self.last_view = view
        ax, ay = view.ax, view.ay
        # passive alignment: the wall direction on each side nudges the axis
        if self.align:
            abs_ax = np.abs(ax)
            close, span = abs_ax < 0.4, abs_ax <= WALL_SPAN_M
            for side_ay in (ay, -ay):
                on_side = side_ay > 0.05  # sign * ay on that side
                lat = side_ay[close & on_side]
                if lat.size >= 5:
                    near = median(lat)
                    if near < p.align_max_m:  # wall_direction, its masks shared
                        fit = wall_fit(ax, ay, side_ay, span & on_side, near)
                        if fit is not None:
                            drv.nudge_axis(fit[0], p.axis_filter)
        # lateral target from the free gap on the way ahead (behind when reversing)
        need = lim.half_width_m + p.side_clearance_m
        reach = p.corridor_max_m * 0.7
        if self.reverse:
            sel = (ax < 0.25) & (ax > -p.lookahead_m)
        else:
            sel = (ax > -0.25) & (ax < p.lookahead_m)
        # only the gap the robot is in counts: one beyond a wall only looks free
        way = gap_around(ay[sel], reach, 2 * need)
        target = 0.0
        if way and not self.doorways and not self.reverse and door_across(view, *way, p):
            way = None  # a way on through a door is no hallway to centre in: the line is kept
        if way and self.lateral:
            lo, hi = way
            # centre only between two walls seen: a side open past the reach (a corner,
            # a junction) is no wall, and the middle with the reach is nowhere
            if hi - lo <= p.corridor_max_m and -reach < lo and hi < reach:
                target = 0.5 * (lo + hi)
            else:
                target = min(max(0.0, lo + need + 0.1), hi - need - 0.1)
        steer = max(-p.max_steer_rad, min(p.max_steer_rad, p.lateral_gain * target))
        want = drv.axis_yaw_rad - steer if self.reverse else drv.axis_yaw_rad + steer
        if self.reverse:
            back = replace(lim, half_length_m=lim.footprint_radius_m)
            gap = front_gap(-view.bx, -view.by, back, p.guard_margin_m)
        else:
            gap = front_gap(view.bx, view.by, lim, p.guard_margin_m)
        self.steer = Steer(wrap_angle(want), gap, drv.along(view)[0])
        return self.steer

    def gap_now(self) -> float:
        """Free distance ahead now: the last sweep's gap less the distance driven since."""
        moved = abs(self.drv.along()[0] - self.steer.s_at_view_m)
        return self.steer.gap_m - moved

    def twist(self, speed_mps: float, stop_gap_m: float) -> Twist:
        """Velocity toward the wanted heading, slowing as the free gap ahead closes."""
        drv, p = self.drv, self.drv.params
        err = wrap_angle(self.steer.want_yaw_rad - drv.odom.pose.yaw_rad)
        w_cap = drv.limits.max_angular_radps * 0.5
        w = max(-w_cap, min(w_cap, p.heading_gain * err))
        room = self.gap_now() - stop_gap_m
        ramp = max(p.slow_gap_m - stop_gap_m, 0.1)
        v = max(0.0, min(speed_mps, 0.03 + room * speed_mps / ramp))
        v *= max(0.2, 1.0 - abs(err) / math.radians(30.0))
        if room <= 0.0:
            v = 0.0
        return Twist(-v if self.reverse else v, w)


WIDE_MAX_M = 3.1  # a doorless opening is up to this wide (issue 10: 1.5-3 m)


def door_across(view: View, lo_m: float, hi_m: float, p: ControlParams) -> bool:
    """True when the free gap ``lo..hi`` ahead is a doorway in a wall across the way.

    Narrower on both sides than the way beside the robot (over the last metre: not
    the frame of a door it is passing through), no wider than a doorless opening
    (``WIDE_MAX_M``: a 1.75 m gap into a room across an L-bend's end is no way on for
    a hallway drive either), and with nothing
    running on along its edges past the wall's face (a room behind it, wider than its
    door); a narrower hallway going on has its walls along those edges.
    """
    ax, ay = view.ax, view.ay
    right, left = -_beside(ax, -ay), _beside(ax, ay)
    if not (lo_m > right + 0.08 and hi_m < left - 0.08 and hi_m - lo_m <= WIDE_MAX_M):
        return False
    edge = (ax > 0.2) & ((np.abs(ay - lo_m) < 0.25) | (np.abs(ay - hi_m) < 0.25))
    face = float(np.minimum.reduce(ax, initial=math.inf, where=edge))
    if face == math.inf:  # no point on either edge
        return False
    runs = (ax > face + 0.4) & (ax < face + 2.5)
    on_lines = [int(np.count_nonzero(runs & (np.abs(ay - y) < 0.1))) for y in (lo_m, hi_m)]
    return min(on_lines) < 5


def _beside(ax: np.ndarray, lat: np.ndarray) -> float:
    """The side wall beside the robot over the last metre: the median of the nearest hit
    per 10 cm (none: far), so the jambs of a door frame the robot stands in do not count."""
    sel = (ax > -1.0) & (ax < 0.25) & (lat > 0.05)
    near = _FAR_13.copy()
    slot = ((ax[sel] + 1.0) / 0.1).astype(int)
    np.maximum(slot, 0, out=slot)  # np.clip for ints, without its wrapper's dtype checks
    np.minimum.at(near, np.minimum(slot, 12, out=slot), lat[sel])
    return median(near)


_FAR_13 = np.full(13, FAR_M)  # never written: copied per call


def obstacle_ahead(view: View, bumper_m: float, half_lane_m: float) -> bool:
    """True when what stops the robot is an obstacle, not the end of the hallway.

    The hits are chained in scan order (a hit closer than 0.15 m to one of the next
    ``CHAIN_SKIP`` hits belongs to the same surface: a beam or two thrown off by lidar noise
    does not cut an end wall in pieces), from each of the nearest few hits in the swept lane
    (the very nearest may be a stray beam itself). An end wall, even seen at a slant, is a
    long chain joined to the side walls; an obstacle is a short one: under 0.9 m across.
    """
    x, y = view.bx, view.by
    if x.size < 3:
        return False
    lane = (x > bumper_m - 0.02) & (np.abs(y) <= half_lane_m)
    if not lane.any():
        return False
    idx = np.nonzero(lane)[0]
    n = x.size
    skip = min(CHAIN_SKIP, n - 1)

    def joined(i: int, sign: int) -> int | None:
        """The farthest of the next ``skip`` hits (scan order ``sign``) joined to hit i."""
        for d in range(skip, 0, -1):
            j = (i + sign * d) % n
            if math.hypot(x[j] - x[i], y[j] - y[i]) < 0.15:
                return j
        return None

    def span(k: int) -> float:
        members = {k}
        for sign in (-1, 1):  # walk back, then forward, while joined
            i = k
            while len(members) < n:
                j = joined(i, sign)
                if j is None or j in members:
                    break
                members.add(j)  # not the beams skipped: a stray one may reach far behind
                i = j
        sel = np.fromiter(members, dtype=int)
        return float(np.hypot(np.ptp(x[sel]), np.ptp(y[sel])))

    # from the nearest few hits in the swept lane: the very nearest may be a stray beam
    nearest = idx[np.argsort(x[idx])[:CHAIN_STARTS]]
    return max(span(int(k)) for k in nearest) < 0.9


CHAIN_SKIP = 3  # hits of one surface may have up to two noisy beams between them
CHAIN_STARTS = 3  # chains are walked from this many of the nearest hits in the lane


BESIDE_AHEAD_M = 0.1  # beside the robot: up to just past the bumper (waffle_pi: 0.077 m)
JAMB_OUT_M = 0.2  # a door's jamb this far past the hallway's wall line (a wall's thickness)
ACROSS_M = 0.25  # ...with the wall across running on past the jamb at least this far


def doorway_ahead(view: View, half_width_m: float, corridor_max_m: float) -> float | None:
    """Distance ahead (axis frame x) of a doorway across the hallway, or None.

    A hallway that runs into a wall with a door-sized hole in it ends there:
    a slice of the way ahead is narrowed from *both* sides to between the
    robot's width and 1.05 m. A box by one wall narrows only one side, so it
    is not a doorway. The hole may also be flush with a side that opens at the
    end (an L-bend whose end wall has a door): narrowed on one side, whose wall
    runs on to it (a door across a crossing hall has none), and on the other the
    jamb lies just past the wall line with the wall across running on beyond it
    in the same slice (a side door's jamb is only a wall thick). Only
    checked while the robot is in a hallway (both walls within ``corridor_max_m``).
    """
    ax, ay = view.ax, view.ay
    # the hallway's width beside the body, not up to a wall across just ahead: close to a
    # room's door, that wall's face (0.3 m off, lidar noise 0.05 m) would read as a 1 m hall.
    # Within 1.6 m to each side: a point farther out cannot beat the initial +-1.6.
    here = (ax > -0.3) & (ax < BESIDE_AHEAD_M)
    lo0 = float(np.maximum.reduce(ay, initial=-1.6, where=here & (ay < 0.0)))
    hi0 = float(np.minimum.reduce(ay, initial=1.6, where=here & (ay > 0.0)))
    if hi0 - lo0 > corridor_max_m:
        return None
    bin_m = 0.1
    reach = JAMB_OUT_M + ACROSS_M + 0.05
    sel = (ax > 0.3) & (ax < 2.5) & (ay > lo0 - reach) & (ay < hi0 + reach)
    if not np.count_nonzero(sel):
        return None
    bins = ((ax[sel] - 0.3) / bin_m).astype(int)
    y = ay[sel]
    n = int(np.maximum.reduce(bins)) + 1
    # Per slice the four extremes (right: the largest y < 0, right_out: the smallest; left:
    # the smallest y >= 0, left_out: the largest) in one scatter: each a maximum of y or -y
    # in its own column of an (n, 4) table (y, -y of the right side; y, -y of the left), -inf
    # where the slice has no point on that side.
    col = bins * 4 + np.where(y < 0.0, 0, 2)
    table = np.full(4 * n, -np.inf)
    np.maximum.at(table, np.concatenate((col, col + 1)), np.concatenate((y, -y)))
    # The slices one by one, in plain floats: at most 22 of them, where a numpy pass would
    # be some forty calls on arrays that short. In each: the narrowing from both sides
    # (in_r, in_l), or from one side whose wall runs on to it (run_r: every slice before
    # it but one has a point on the wall line or nearer) with a jamb flush with the other.
    in_r_m, in_l_m = lo0 + 0.08, hi0 - 0.08
    line_r, line_l = lo0 - 0.08, -hi0 - 0.08
    min_width_m = 2.0 * half_width_m + 0.1
    on_r = on_l = 0
    for i, (right, neg_right_out, left_out, neg_left) in enumerate(table.reshape(n, 4).tolist()):
        right_out, left = -neg_right_out, -neg_left
        on_r += right >= line_r
        on_l += -left >= line_l
        in_r, in_l = right > in_r_m, left < in_l_m
        if not (in_r or in_l):
            continue
        flush_r = right < lo0 - 0.02 and right >= lo0 - JAMB_OUT_M and right - right_out >= ACROSS_M
        flush_l = left > hi0 + 0.02 and left <= hi0 + JAMB_OUT_M and left_out - left >= ACROSS_M
        across = (
            (in_r and in_l) or (in_r and on_r >= i and flush_l) or (flush_r and in_l and on_l >= i)
        )
        width = left - right
        if across and min_width_m <= width <= 1.05:
            return 0.3 + float(i) * bin_m
    return None


def way_on(view: View, reach_x_m: float, need_m: float, near_m: float = 0.5) -> bool:
    """True when the hits up to ``reach_x_m`` ahead leave a lane ``need_m`` wide near the robot.

    What closes the robot's own lane ahead is then furniture to steer past (a bench
    by the wall), not the end of the hallway: an end wall closes every lane. The lane
    must lie between the hallway's walls beside the robot: one reaching past a wall
    line is a bend or a side hallway opening there, not a way past furniture. Out in a
    crossing, with no wall beside, the walls are those of the hall behind (a door across
    a T is no way past furniture either).
    """
    sel = (view.ax > 0.1) & (view.ax < reach_x_m)
    reach = 3.0
    here = (view.ax > -0.5) & (view.ax < 0.3)
    back = (view.ax > -1.5) & (view.ax <= -0.5)  # out in a crossing: the hall it came up
    ys, ys_back = view.ay[here], view.ay[back]
    right = float(np.max(ys[ys < 0.0], initial=np.max(ys_back[ys_back < 0.0], initial=-reach)))
    left = float(np.min(ys[ys > 0.0], initial=np.min(ys_back[ys_back > 0.0], initial=reach)))
    return any(
        hi - lo >= need_m
        and lo < near_m
        and hi > -near_m
        and lo > right - 0.15
        and hi < left + 0.15
        for lo, hi in free_gaps(view.ay[sel], reach)
    )
