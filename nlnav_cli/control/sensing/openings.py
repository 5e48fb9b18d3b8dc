"""Counting openings on one side (thesis 3.3, made robust), as a state machine over sweeps.

Per sweep it is given the side distance (median over beams around 90 degrees)
and the robot's place in the axis frame. The wall line is kept in the axis
frame (so steering around a box does not move it) as a high percentile of
recent wall distances: a box by the wall is nearer than the wall and rarely
fills the window, so it never becomes the baseline that makes the wall behind
it look like an opening. An opening counts once (then re-arms when the wall is
back) when the side is both 1.5x the baseline and ``opening_depth_m`` deeper,
for ``confirm_scans`` sweeps, and the gap along the wall is wide enough.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.params import ControlParams


@dataclass(frozen=True)
class Opening:
    """An opening seen on the side: where it begins and ends along the axis (odometry frame)."""

    near_s: float
    far_s: float  # math.inf until the far jamb is seen
    wall_m: float  # distance from the robot to the side wall when it was found
    threshold_m: float  # side distances beyond this were open


def opening_span(
    ax: np.ndarray, ay: np.ndarray, side: str, threshold_m: float, x_probe_m: float = 0.0
) -> tuple[float, float]:
    """(near, far) x of the nearest points closer than the threshold behind and ahead of the probe.

    Anything on that side nearer than the threshold (a jamb, the end wall, a box)
    bounds the opening; -inf / inf when nothing bounds it in this sweep.
    """
    sign = 1.0 if side == "left" else -1.0
    lat = sign * ay
    sel = (lat > 0.05) & (lat < threshold_m)
    xs = ax[sel]
    behind = xs[xs <= x_probe_m]
    ahead = xs[xs > x_probe_m]
    near = float(np.max(behind)) if behind.size else -math.inf
    far = float(np.min(ahead)) if ahead.size else math.inf
    return near, far


class SideCounter:
    """Counts openings on ``side``; feed it every sweep with ``update``."""

    def __init__(self, side: str, params: ControlParams) -> None:
        self.side = side
        self.sign = 1.0 if side == "left" else -1.0
        self.p = params
        self._walls: deque[tuple[float, float, float]] = deque()  # (s, l, side distance)
        self.armed = False
        self._above = 0
        self._below = 0
        self._closed = 0  # sweeps in a row that the side has not been open
        self.openings: list[Opening] = []
        self.evidence: list[KindEvidence] = []  # per opening, what was seen through it
        self.pending_far = False  # the last opening's far jamb is not seen yet
        self.threshold_m = math.inf
        # facing out of a doorway (standing in it, or just out of a wide one): what opens
        # before this point on the axis is the room behind it, not along the way
        self.from_s = -math.inf

    def wall_distance(self, s: float, l_robot: float) -> float | None:
        """Distance from the robot to the side wall line (robust over the recent window).

        Samples are kept as (s, l, side distance) and re-expressed relative to the
        robot now, so a slow change of the axis estimate cannot shift the line.
        """
        if not self._walls:
            return None
        sign = self.sign  # a list, not a generator: the same values, sorted the same
        lines = sorted([sign * (li - l_robot) + d for _, li, d in self._walls])
        return max(0.05, float(lines[int(0.75 * (len(lines) - 1))]))

    def _threshold(self, wall_m: float) -> float:
        return max(self.p.opening_ratio * wall_m, wall_m + self.p.opening_depth_m)

    def _add_wall(self, s: float, side_m: float, l_robot: float) -> None:
        self._walls.append((s, l_robot, side_m))
        while self._walls and abs(s - self._walls[0][0]) > self.p.baseline_window_m:
            self._walls.popleft()

    def update(
        self, s: float, l_robot: float, side_m: float, ax: np.ndarray, ay: np.ndarray
    ) -> Opening | None:
        """Returns the opening when one is counted at this sweep."""
        p = self.p
        if self.pending_far:
            self._refine_far(s, ax, ay)
        self._look_through(s, l_robot, ax, ay)
        wall = self.wall_distance(s, l_robot)
        if wall is None:
            if side_m < p.far_side_m:  # first wall seen: the baseline (thesis: initial_left)
                self._add_wall(s, side_m, l_robot)
                self.armed = True
            return None
        thr = self._threshold(wall)
        self.threshold_m = thr
        if not self.armed:
            back = min(p.rearm_ratio * wall, wall + 0.25)
            self._below = self._below + 1 if side_m < back else 0
            self._closed = self._closed + 1 if side_m <= thr else 0
            if self._below >= p.confirm_scans or self._closed >= p.confirm_scans + 3:
                self.armed = True
                self._above = 0
            if side_m < p.far_side_m and (self._below or self._closed > p.confirm_scans):
                self._add_wall(s, side_m, l_robot)
            return None
        if side_m <= thr:
            self._above = 0
            if side_m < p.far_side_m:
                self._add_wall(s, side_m, l_robot)
            return None
        self._above += 1
        if self._above < p.confirm_scans:
            return None
        near_x, far_x = opening_span(ax, ay, self.side, thr)
        near_x = max(near_x, -0.6) if math.isfinite(near_x) else -0.05 * p.confirm_scans
        if far_x - near_x < p.min_opening_m:  # a gap the robot cannot use
            self.armed = False
            self._below = 0
            return None
        self.armed = False
        self._below = 0
        op = Opening(s + near_x, s + far_x, wall, thr)
        self.openings.append(op)
        self.pending_far = not math.isfinite(far_x)
        self._look_through(s, l_robot, ax, ay, first=len(self.openings) - 1)
        return op

    def baseline(self, s: float, wall_m: float, l_robot: float) -> None:
        """Start with ``wall_m`` as the side's wall line, armed: what opens beyond it counts."""
        self._add_wall(s, wall_m, l_robot)
        self.armed = True

    def prime(
        self, s: float, l_robot: float, wall_m: float, ax: np.ndarray, ay: np.ndarray
    ) -> None:
        """Start with the wall line read from this sweep's hits on it (``wall_m`` off), armed.

        Where the robot starts beside something that stands against the wall (the
        clinic's bench, 0.55 m in front of it), the first side distance is that thing's
        face: as the only sample it would be the baseline, and the wall behind it would
        then read as one long opening. The hits on the wall line along the window are
        what the counter would have sampled driving up to here, so they are the baseline.
        """
        lat = self.sign * ay
        on = (np.abs(lat - wall_m) < 0.08) & (np.abs(ax) < self.p.baseline_window_m)
        order = np.argsort(ax[on])
        for x, d in zip(ax[on][order], lat[on][order], strict=True):
            self._walls.append((s + float(x), l_robot, float(d)))
        self.armed = True

    def seed(self, op: Opening, s: float, l_robot: float) -> None:
        """Start with ``op`` counted (the robot is beside it); its wall is the baseline."""
        self._add_wall(s, op.wall_m, l_robot)
        self.openings.append(op)
        self.evidence.append(KindEvidence())
        self.threshold_m = op.threshold_m
        self.armed = False
        self._below = 0

    def _look_through(
        self, s: float, l_robot: float, ax: np.ndarray, ay: np.ndarray, first: int = 0
    ) -> None:
        """Add this sweep's hits through each opening near the robot to its evidence."""
        while len(self.evidence) < len(self.openings):
            self.evidence.append(KindEvidence())
        wall_now = self.wall_distance(s, l_robot)
        for i, op in enumerate(self.openings):
            if i < first or op.near_s - s > 3.0 or op.far_s - s < -3.0:
                continue
            wall = wall_now if wall_now is not None else op.wall_m
            room, hall = kind_hits(ax, ay, self.side, wall, op.near_s - s, op.far_s - s)
            ev = self.evidence[i]
            self.evidence[i] = KindEvidence(ev.room + room, ev.hall + hall)

    def kind(self, i: int, s: float) -> str | None:
        """The kind of opening ``i``: known from what was seen, or by width once passed."""
        op = self.openings[i]
        ev = self.evidence[i] if i < len(self.evidence) else KindEvidence()
        width = op.far_s - op.near_s if math.isfinite(op.far_s) else math.inf
        seen = ev.kind(width)
        if seen is not None:
            return seen
        if math.isfinite(op.far_s) and s > op.far_s + 0.3:
            return ev.final_kind(width)
        return None

    def _refine_far(self, s: float, ax: np.ndarray, ay: np.ndarray) -> None:
        last = self.openings[-1]
        _, far_x = opening_span(ax, ay, self.side, last.threshold_m, last.near_s - s + 0.3)
        if math.isfinite(far_x):
            self.openings[-1] = Opening(last.near_s, s + far_x, last.wall_m, last.threshold_m)
            self.pending_far = False


# -- what kind of opening: a door into a room, or a hallway going on --------------------------
DOOR, HALL = "door", "hall"


@dataclass(frozen=True)
class KindEvidence:
    """Hits seen through one opening, summed over sweeps.

    ``room`` are hits behind the wall line beside the gap (past a jamb along the
    hallway): a room is wider than its door. ``hall`` are hits on the lines that
    continue the two jambs outward: a side hallway's walls run on from them.
    """

    room: int = 0
    hall: int = 0

    def kind(self, width_m: float) -> str | None:
        """DOOR, HALL, or None while the hits do not tell yet."""
        if self.room >= 6 and self.room >= self.hall:
            return DOOR
        if self.hall >= 16 and self.room <= 3:
            return HALL
        return None

    def final_kind(self, width_m: float) -> str:
        """The kind once the robot is past: the hits if they tell, else by width.

        A side hallway's walls run on from the jambs, close by, so passing one always
        shows some of them; nothing at all on those lines is a room deeper than the
        lidar's reach, seen through its door. Mixed hits with more on the jamb lines than
        behind the wall (and plenty of them) are a hallway with a door near its mouth: a
        room shows walls on both jamb lines only if it is no wider than its door, while a
        side hallway's doors show rooms beyond those lines (a ring's 0.9 m corner with a
        door 0.45 m into it: 106 room hits beside 210)."""
        if self.hall < 6:
            return self.kind(width_m) or DOOR
        if self.hall >= 16 and self.hall > self.room:
            return self.kind(width_m) or HALL
        return self.kind(width_m) or (DOOR if width_m <= 1.3 else HALL)


def kind_hits(
    ax: np.ndarray,
    ay: np.ndarray,
    side: str,
    wall_m: float,
    near_x: float,
    far_x: float,
) -> tuple[int, int]:
    """(room, hall) hits in one sweep through the gap ``near_x``..``far_x`` (axis frame x).

    Only hits whose ray from the robot crosses the wall line inside the gap count,
    so what shows through the next door or at the hallway's end is left out.
    """
    sign = 1.0 if side == "left" else -1.0
    lat = sign * ay
    behind = (lat > wall_m + 0.3) & (lat < wall_m + 3.4)  # a room's back wall, up to its reach
    x_cross = ax * wall_m / np.where(lat > 0.0, lat, 1.0)
    through = behind & (x_cross > near_x + 0.02) & (x_cross < far_x - 0.02)
    x = ax[through]
    outside = (x < near_x - 0.3) | (x > far_x + 0.3)
    lat_t = lat[through]
    deep = lat_t > wall_m + 0.4
    # a side hallway has walls on both jamb lines; a room whose side wall runs on from
    # one jamb (a door by the room's corner) has one
    # (and a wall along the line shows at several depths; a back wall crossing it, at one)
    counts = []
    for jamb_x in (near_x, far_x):
        on = (np.abs(x - jamb_x) < 0.12) & deep
        n_on = int(np.count_nonzero(on))
        spread = 0.0
        if n_on:  # np.ptp, without its wrapper
            depths = lat_t[on]
            spread = float(np.maximum.reduce(depths) - np.minimum.reduce(depths))
        counts.append(n_on if spread >= 0.25 else 0)
    return int(np.count_nonzero(outside)), 2 * min(counts)


def straight_wall(
    ax: np.ndarray,
    ay: np.ndarray,
    side: str,
    far_m: float,
    one_way: bool = False,
    *,
    behind_too: bool = True,
    reach_m: float = 2.0,
) -> float | None:
    """Distance to a straight wall along the axis on ``side``, seen ``reach_m`` fore and aft,
    or None.

    The lateral distance most hits share (5 cm bins), if those hits lie on a line along
    the axis over at least 1.2 m: a hallway's side wall, not the walls of a room or of a
    door frame (those run across the axis, and share no distance along it). Without
    ``behind_too`` the wall is read ahead only (just past a crossing, none runs behind: what
    is there is the crossing's corner, off the line when the axis is a little askew).
    """
    sign = 1.0 if side == "left" else -1.0
    lat = sign * ay
    sel = (np.abs(ax) < reach_m) & (lat > 0.05) & (lat < far_m) & (behind_too | (ax > 0.0))
    if np.count_nonzero(sel) < 12:
        return None
    bins = np.round(lat[sel] / 0.05)
    vals, counts = np.unique(bins, return_counts=True)
    peak = float(vals[int(np.argmax(counts))]) * 0.05
    on = sel & (np.abs(lat - peak) < 0.08)
    xs = np.sort(ax[on])
    if xs.size < 12:
        return None
    # along the axis: a stretch of the line at least 0.3 m long behind and ahead of the
    # robot (a wall across the axis meets the line in a point), no hole wider than 3 m
    # (``one_way``: at a hallway's end the wall behind may be as short as 0.1 m)
    behind, ahead = xs[xs < 0.0], xs[xs > 0.0]
    # (``behind_too`` False: after a crossing only the stretch ahead is this hall's wall)
    short = 0.1 if one_way else 0.3
    if behind_too and (
        behind.size < 3 or float(np.ptp(behind)) < short or float(np.min(behind)) > -short
    ):
        return None
    if ahead.size < 4 or float(np.ptp(ahead)) < 0.3:
        return None
    if float(np.max(np.diff(xs))) > 3.1:
        return None
    return float(np.median(lat[on]))
