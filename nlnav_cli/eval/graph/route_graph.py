"""The route graph: what a person following directions sees, derived from the world file.

A *leg* is a straight drive along one of the four axis headings from a point,
as the controller's hall follower drives it: the line it keeps (the middle of
a hallway up to ``corridor_max_m`` wide, else the line it is on), the openings
on each side in order, and what ends it. Openings are found with the
controller's own rule (``control/sensing/openings.py``): the side distance from the
line jumps past both 1.5x the wall and the wall + 0.5 m, for two sweeps, over
a gap the robot fits through, measured from where the count starts. Each
opening is given a KIND from what lies behind it: a *hall* (a hallway region
goes on there), a *door* (a room behind a gap of at most ``door_max_m``) or a
*wide* doorless opening into a room. The end of a leg is a dead end, a bend
(one way on, to one side), a T (hallways to both sides), a junction (a door
and a hallway), or a doorway straight across a narrow hall (``doorway_ends``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from nlnav_cli.control.motion.hall import ACROSS_M, JAMB_OUT_M
from nlnav_cli.control.params import ControlParams
from nlnav_cli.eval.graph.floor import RES_M, Floor, FloorView, build_floor
from nlnav_cli.eval.graph.side_counter import LIDAR_RANGE_M, SWEEP_M, count_openings
from nlnav_cli.sim.interfaces import RobotLimits
from nlnav_cli.sim.robots import robot_limits
from nlnav_cli.sim.world import World, load_world

HUB_DOORS = 3  # a strip joined to nothing but doors is a hallway with this many doors on it
HALL_MAX_WIDTH_M = 2.5  # hallways are 0.9-2.5 m wide (issue 10); rooms are wider or squarer
KINDS = ("door", "hall", "wide")


@dataclass(frozen=True)
class Opening:
    """An opening on one side of a leg; positions are metres along the leg's view axis."""

    side: str  # "left" | "right"
    near_m: float
    far_m: float
    wall_m: float  # distance from the line to the side wall where it was found
    confirm_m: float  # where the counter has counted it (two sweeps in)
    kind: str  # "door" | "hall" | "wide"
    region: str | None  # what lies behind it
    at_end: bool  # its far side is the wall that ends the leg

    @property
    def width_m(self) -> float:
        return self.far_m - self.near_m


@dataclass(frozen=True)
class Leg:
    """One straight drive from a point along heading ``h`` (0 E, 1 N, 2 W, 3 S)."""

    h: int
    line_m: float  # the lateral line kept, view metres
    start_m: float  # where the drive starts, view metres along
    lane_end_m: float  # the face of the first wall in the robot's lane
    door_ahead_m: float | None  # a doorway straight across a narrow hall (ends the way)
    openings: tuple[Opening, ...]  # both sides, by near_m
    end: str  # dead_end | bend_left | bend_right | T | junction | door

    @property
    def end_m(self) -> float:
        """The plane that ends the way: the doorway across it, else the wall."""
        return min(self.lane_end_m, self.door_ahead_m or math.inf)

    def side(self, side: str) -> list[Opening]:
        return [o for o in self.openings if o.side == side]


class RouteGraph:
    """Legs, openings and rooms of one world, computed on demand and cached."""

    def __init__(
        self,
        world: World,
        robot: str = "waffle_pi",
        params: ControlParams | None = None,
    ) -> None:
        self.world = world
        self.floor: Floor = build_floor(world)
        self.limits: RobotLimits = robot_limits(robot)
        self.params = params or ControlParams()
        self._legs: dict[tuple[int, int, int], Leg] = {}
        self._cache: dict[tuple[object, ...], float] = {}
        self._segs: dict[tuple[object, ...], tuple[str, ...]] = {}

    def segment_regions(self, a: tuple[float, float], b: tuple[float, float]) -> tuple[str, ...]:
        """Regions along the straight drive a -> b (sampled every 5 cm), cached by the cm."""
        key = ("seg", *(int(round(v * 100)) for v in (*a, *b)))
        got = self._segs.get(key)
        if got is None:
            n = max(int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.05)), 1)
            t = np.linspace(0.0, 1.0, n + 1)[:, None]
            pts = np.asarray(a) + t * (np.asarray(b) - np.asarray(a))
            got = self._segs[key] = self.floor.region_path(pts)
        return got

    def lane_end(self, h: int, u_m: float, v_m: float, half_m: float) -> float:
        """``FloorView.lane_end``, cached on the 2.5 cm grid."""
        key = ("lane", h, int(round(u_m / RES_M)), int(round(v_m / RES_M)), half_m)
        got = self._cache.get(key)
        if got is None:
            got = self._cache[key] = self.floor.view(h).lane_end(u_m, v_m, half_m)
        return got

    # -- regions -----------------------------------------------------------------------
    @cached_property
    def hall_regions(self) -> frozenset[str]:
        """Regions drawn as hallways: most of their floor in narrow strips.

        A strip is a space at most 2.5 m across that is long (1.8x its width) or open
        without a door along a whole side to another strip (the entrance end of a hall).
        """
        spaces = self.world.spaces
        narrow = [min(s[3] - s[1], s[4] - s[2]) <= HALL_MAX_WIDTH_M for s in spaces]
        strip = [
            n and max(s[3] - s[1], s[4] - s[2]) >= 1.8 * min(s[3] - s[1], s[4] - s[2])
            for n, s in zip(narrow, spaces, strict=True)
        ]
        changed = True
        while changed:
            changed = False
            for i, s in enumerate(spaces):
                if strip[i] or not narrow[i]:
                    continue
                short = min(s[3] - s[1], s[4] - s[2])
                if any(strip[j] and _shared_edge(s[1:], t[1:]) >= short - 1e-6
                       for j, t in enumerate(spaces) if j != i):  # fmt: skip
                    strip[i] = changed = True
        area: dict[str, list[float]] = {}
        for s, is_strip in zip(spaces, strip, strict=True):
            a = (s[3] - s[1]) * (s[4] - s[2])
            tot = area.setdefault(s[0], [0.0, 0.0])
            tot[0] += a
            tot[1] += a if is_strip else 0.0
        return frozenset(
            r for r, (a, hall) in area.items() if hall >= 0.5 * a and self._hub_or_joined(r)
        )

    def _hub_or_joined(self, region: str) -> bool:
        """A hallway opens straight (no door) onto another region, or many doors open onto it.

        A long narrow room (a 2.3 x 4.3 m classroom) is shaped like a strip, but it is
        reached through one or two doors and joins nothing else: the robot sees a door.
        A region of several spaces (an L-shaped hall) is joined too.
        """
        mine = [s[1:] for s in self.world.spaces if s[0] == region]
        others = [s[1:] for s in self.world.spaces if s[0] != region]
        if len(mine) > 1 or any(_shared_edge(a, b) >= 0.5 for a in mine for b in others):
            return True
        doors = sum(any(_shared_edge(d, a) > 0.0 for a in mine) for d in self.world.doors)
        return doors >= HUB_DOORS

    def is_hall(self, region: str | None) -> bool:
        return region is not None and region in self.hall_regions

    # -- legs --------------------------------------------------------------------------
    def line_for(self, x_m: float, y_m: float, h: int) -> float:
        """The lateral line the follower keeps from here: a hallway's middle, else here.

        Not the middle when a wall across the way is already within the follower's
        lookahead: it steers by the gap ahead then (a doorway in that wall: the line is
        kept, ``hall.door_across``), not by the side walls."""
        view = self.floor.view(h)
        u, v = view.to_view(x_m, y_m)
        key = ("line", h, int(round(u / RES_M)), int(round(v / RES_M)))
        got = self._cache.get(key)
        if got is None:
            _, dl, dr = view.depths(u, u + RES_M, v, LIDAR_RANGE_M)
            got = v
            p, lim = self.params, self.limits
            if dl.size and dl[0] + dr[0] <= p.corridor_max_m:
                mid, half = v + 0.5 * float(dl[0] - dr[0]), 0.5 * float(dl[0] + dr[0])
                across = view.lane_end(u, mid, max(half - 0.05, RES_M)) - u  # wall to wall
                if across > p.lookahead_m + lim.half_length_m:
                    got = mid
            self._cache[key] = got
        return got

    def leg(self, x_m: float, y_m: float, h: int, line_m: float | None = None) -> Leg:
        """The leg from (x, y) heading ``h``; ``line_m`` keeps a line already chosen."""
        view = self.floor.view(h)
        u0, v0 = view.to_view(x_m, y_m)
        line = self.line_for(x_m, y_m, h) if line_m is None else line_m
        key = (h % 4, int(round(u0 / RES_M)), int(round(line / RES_M)))
        got = self._legs.get(key)
        if got is None:
            got = self._legs[key] = self._build_leg(h % 4, u0, line)
        return got

    def _build_leg(self, h: int, u0: float, line: float) -> Leg:
        p, lim = self.params, self.limits
        view = self.floor.view(h)
        lane_end = view.lane_end(u0, line, lim.half_width_m + p.guard_margin_m)
        u, dl, dr = view.depths(u0 - 0.6, lane_end, line, LIDAR_RANGE_M)
        door = self._doorway_ahead(u, dl, dr, u0, view, line)
        stop = min(lane_end, door or math.inf)
        ops: list[Opening] = []
        for side, d in (("left", dl), ("right", dr)):
            for near, far, wall, conf in count_openings(u, d, u0, stop, p):
                ops.append(self._opening(view, h, line, side, near, far, wall, conf, stop))
        ops.sort(key=lambda o: (o.near_m, o.side))
        return Leg(h, line, u0, lane_end, door, tuple(ops), _end_kind(ops, door, lane_end))

    def _doorway_ahead(
        self, u: np.ndarray, dl: np.ndarray, dr: np.ndarray, u0: float, view: FloorView, line: float
    ) -> float | None:
        """The controller's ``doorway_ahead`` on the raster: from a narrow hall (both walls
        within ``doorway_hall_max_m``), a slice 0.3-2.5 m ahead narrowed from both sides to
        a door's width (robot width + 0.1 up to 1.05 m), or narrowed from one side with the
        other jamb just past the wall line and the wall across running on beyond it."""
        p, lim = self.params, self.limits

        def flush(d: np.ndarray, here: float, j: np.ndarray, sign: float) -> np.ndarray:
            near = (d[j] > here + 0.02) & (d[j] <= here + JAMB_OUT_M)
            return near & np.array([
                not any(self.floor.is_free(*view.to_world(float(u[k]), line + sign * v))
                        for v in (float(d[k]) + 0.05, float(d[k]) + ACROSS_M - 0.02))
                for k in j
            ], dtype=bool)  # fmt: skip

        width = dl + dr
        cand = np.nonzero((width >= 2 * lim.half_width_m + 0.1) & (width <= 1.05))[0]
        if cand.size == 0:
            return None
        step = max(int(round(SWEEP_M / RES_M)), 1)
        start = int(np.searchsorted(u, u0))
        for i in range(start, u.size, step):
            if width[i] > p.doorway_hall_max_m:
                continue
            ahead = cand[(u[cand] > u[i] + 0.3) & (u[cand] < u[i] + 2.5)]
            in_l, in_r = dl[ahead] < dl[i] - 0.08, dr[ahead] < dr[i] - 0.08
            across = in_l & in_r
            if not np.all(across):  # the narrowing side's wall runs on to the slice
                run_l = np.array([np.all(dl[i:j] <= dl[i] + 0.08) for j in ahead], dtype=bool)
                run_r = np.array([np.all(dr[i:j] <= dr[i] + 0.08) for j in ahead], dtype=bool)
                across |= in_l & run_l & flush(dr, float(dr[i]), ahead, -1.0)
                across |= in_r & run_r & flush(dl, float(dl[i]), ahead, 1.0)
            hit = ahead[across]
            if hit.size:
                return float(u[hit[0]] - 0.5 * RES_M)
        return None

    def _opening(self, view, h, line, side, near, far, wall, conf, stop) -> Opening:  # type: ignore[no-untyped-def]
        sign = 1.0 if side == "left" else -1.0
        uc = 0.5 * (near + far)
        region = None
        for extra in np.arange(0.15, 1.5, 0.1):
            x, y = view.to_world(uc, line + sign * (wall + float(extra)))
            if self.floor.is_free(x, y) and not self.floor.in_door(x, y):
                region = self.floor.region_at(x, y)
                if region is not None:
                    break
        width = far - near
        at_end = far >= stop - 0.1
        if self.is_hall(region):
            kind = "hall"
        elif at_end or round(width, 2) <= self.params.door_max_m + 0.05:
            # (to the cm: a 1.65 m gap is no wider than a door, as the RCL contract says;
            # a gap whose far side is the wall ending the way is where it turns, not a
            # doorway cut in the side wall: a leg that runs on through a door across its
            # end finds the room's inside there)
            kind = "door"
        else:
            kind = "wide"
        return Opening(side, near, far, wall, conf, kind, region, at_end)

    # -- the graph as a whole (for display and tests) ------------------------------------
    def hall_legs(self) -> list[tuple[str, Leg]]:
        """Every hallway space driven end to end along its length, both ways."""
        out = []
        for region, x0, y0, x1, y1 in self.world.spaces:
            if region not in self.hall_regions:
                continue
            cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
            e = 0.2
            if x1 - x0 >= y1 - y0:
                ends = ((x0 + e, cy, 0), (x1 - e, cy, 2))
            else:
                ends = ((cx, y0 + e, 1), (cx, y1 - e, 3))
            for x, y, h in ends:
                out.append((region, self.leg(x, y, h)))
        return out

    def rooms(self) -> dict[str, list[tuple[str, float]]]:
        """Each room (a region that is not a hallway) and its ways out: (kind, width_m)."""
        from nlnav_cli.eval.graph.exits import room_exits

        return {
            r: [(e.kind, e.width_m) for e in room_exits(self, r)]
            for r in self.world.regions
            if r not in self.hall_regions
        }


END_ZONE_M = 0.6  # openings whose far side is this near the end wall are part of the end


def _end_kind(ops: list[Opening], door: float | None, lane_end: float) -> str:
    """What a person sees at the end: a bend has one way on and nothing else beside it."""
    if door is not None and door < lane_end - 0.05:
        return "door"
    at_end = [o for o in ops if o.far_m >= lane_end - END_ZONE_M]
    halls = {o.side for o in at_end if o.kind == "hall"}
    others = [o for o in at_end if o.kind != "hall"]
    if not at_end:
        return "dead_end"
    if halls == {"left", "right"}:
        return "T"
    if len(halls) == 1 and not others and len(at_end) == 1:
        return f"bend_{next(iter(halls))}"
    return "junction"


def _shared_edge(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    """Length of the boundary two touching rectangles share (0 when they do not touch)."""
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    if abs(w) < 1e-6 and h > 0:
        return h
    if abs(h) < 1e-6 and w > 0:
        return w
    return 0.0


_GRAPHS: dict[tuple[object, str], RouteGraph] = {}


def graph_for(world: str | World, robot: str = "waffle_pi") -> RouteGraph:
    """A cached graph per world (a shipped name or path, or a loaded World) and robot model."""
    key: tuple[object, str] = (world if isinstance(world, str) else id(world), robot)
    got = _GRAPHS.get(key)
    if got is None or (not isinstance(world, str) and got.world is not world):
        w = world if isinstance(world, World) else load_world(world)
        got = _GRAPHS[key] = RouteGraph(w, robot)
    return got
