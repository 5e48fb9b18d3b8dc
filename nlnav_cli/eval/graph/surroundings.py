"""What the graph robot's scan would show around it, read from the world file.

The symbolic executor's commands consult these where the legs of ``route_graph``
do not say it: a doorway in the wall that ends the lane, furniture in the lane (the
floor raster holds walls only), the line just behind the robot that the controller's
sweeps still see, the opening abreast of it or spanning the turn point, a jamb seen
end-on, what is visible past a side wall, a side open from the start, the doorway
the follower drives into. Each mirrors one reading of ``nlnav_cli/control``.
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.control.behaviours.counting import CORNER_BEHIND_M
from nlnav_cli.control.behaviours.things import BESIDE_M, THING_MIN_DEPTH_M
from nlnav_cli.eval.graph.graph_robot import GraphRobot
from nlnav_cli.eval.graph.route_graph import Leg, Opening
from nlnav_cli.eval.graph.side_counter import LIDAR_RANGE_M

OBSTACLE_MAX_M = 0.9  # hall.obstacle_ahead: a surface narrower than this is an obstacle...
JOIN_M = 0.15  # ...unless it is this near a wall (one chain of hits with it)
DOOR_THICK_M = 0.15  # a door in the world file is its wall's thickness (0.1 m) deep
OPEN_M = 1.4  # both sides farther than this at the start: a room, as the controller reads it


def door_across(robot: GraphRobot, leg: Leg) -> float | None:
    """The line move_forward's follower takes into a doorway in the wall that ends its
    lane, or None: ``hall.HallFollower`` centres on the free gap ahead that holds the
    robot's line, and in the wall ahead that gap is the door's (if the robot fits)."""
    g, p = robot.graph, robot.graph.params
    need = g.limits.half_width_m + p.side_clearance_m
    view = g.floor.view(leg.h)
    for x0, y0, x1, y1 in g.world.doors:
        us, vs = zip(*(view.to_view(x, y) for x in (x0, x1) for y in (y0, y1)), strict=True)
        lo, hi = min(vs), max(vs)
        if max(us) - min(us) > DOOR_THICK_M or abs(min(us) - leg.lane_end_m) > DOOR_THICK_M:
            continue  # not a door in the wall across the way that ends the lane
        if not lo <= leg.line_m <= hi or hi - lo < 2.0 * need:
            continue  # the line misses it (the follower keeps its line), or too narrow
        if hi - lo <= p.corridor_max_m:
            return 0.5 * (lo + hi)
        return min(max(leg.line_m, lo + need + 0.1), hi - need - 0.1)
    return None


def furniture_ahead(robot: GraphRobot, leg: Leg) -> tuple[float | None, bool]:
    """The face (view metres along) of the nearest furniture in the lane before the way
    ends, and whether the guard reads it as an obstacle (``hall.obstacle_ahead``: a
    surface under 0.9 m across, not joined to a wall within 0.15 m; follow() stops with
    robot.blocked there), or (None, False). The floor raster has walls only."""
    g = robot.graph
    view = g.floor.view(leg.h)
    half = g.limits.half_width_m + g.params.guard_margin_m
    best: tuple[float, float, float, float] | None = None
    for f in g.world.furniture:
        u, v = view.to_view(f.x_m, f.y_m)
        r = 0.5 * f.size_m
        if u - r <= leg.start_m or u - r >= leg.end_m or abs(v - leg.line_m) >= r + half:
            continue  # behind, past the end, or beside the lane
        if best is None or u - r < best[0]:
            best = (u - r, f.x_m, f.y_m, f.size_m)
    if best is None:
        return None, False
    face, x, y, size = best
    r = 0.5 * size
    ring = np.linspace(0.0, 2.0 * math.pi, 24, endpoint=False)
    free = all(
        g.floor.is_free(x + (r + JOIN_M) * math.cos(a), y + (r + JOIN_M) * math.sin(a))
        for a in ring
    )
    return face, free and size < OBSTACLE_MAX_M


def leg_behind(r: GraphRobot, leg: Leg) -> Leg | None:
    """The same line driven from up to 2 m behind the robot, or None: what the scan shows
    beside and just behind it (``side_gaps`` reads 2 m back), which a leg from here lacks.
    """
    g = r.graph
    view = g.floor.view(leg.h)
    u0 = view.to_view(r.x_m, r.y_m)[0]
    here = g.floor.region_at(r.x_m, r.y_m)
    for back in (2.0, 1.5, 1.0, 0.6, 0.4, 0.3, 0.2):  # (an end wall may be near behind)
        x, y = view.to_world(u0 - back, leg.line_m)
        there = g.floor.region_at(x, y)
        # the way behind: this region, or the hallway that ran into this one (at a T's
        # end the robot stands in the hall across, and the straight wall the counter
        # reads runs on behind it along the hall it came up)
        if g.floor.is_free(x, y) and (there == here or g.is_hall(here) and g.is_hall(there)):
            return g.leg(x, y, leg.h, line_m=leg.line_m)
    return None


def jamb_ahead(r: GraphRobot) -> bool:
    """Standing in a door frame facing along the wall: the jamb is right ahead, and the
    controller's guard takes a jamb seen end-on (a short surface) for an obstacle."""
    for x0, y0, x1, y1 in r.graph.world.doors:
        if x0 <= r.x_m <= x1 and y0 <= r.y_m <= y1:
            along_y = (x1 - x0) < (y1 - y0)  # a door in a wall running north-south
            return along_y == (r.h % 2 == 1)  # facing along that wall
    return False


def sees(r: GraphRobot, leg: Leg, op: Opening, at_m: float) -> bool:
    """The controller's ``side_gaps`` from where it stopped: beams must pass the side's
    wall line (the side distance there, at most 3 m) by half a metre in the gap."""
    sign = 1.0 if op.side == "left" else -1.0
    view = r.graph.floor.view(leg.h)
    _, dl, dr = view.depths(at_m, at_m + 0.03, leg.line_m, LIDAR_RANGE_M)
    here = (dl if op.side == "left" else dr)[:1]
    wall = min(float(here[0]) if here.size else 3.0, 3.0)
    u0 = r.graph.floor.view(leg.h).to_view(r.x_m, r.y_m)[0]
    for a in np.linspace(op.near_m + 0.05, op.far_m - 0.05, 5):
        # a beam that crosses the wall line (wall + 0.15) at a goes on to wall + 0.5
        k = (wall + 0.5) / (wall + 0.15)
        end = view.to_world(u0 + k * (a - u0), leg.line_m + sign * (wall + 0.5))
        if r.graph.floor.visible((r.x_m, r.y_m), end, LIDAR_RANGE_M):
            return True
    return False


def open_beside(r: GraphRobot, leg: Leg, side: str, s: float) -> list[Opening]:
    """At the end, a side open all the way from where the drive began (no wall was seen
    before it, so nothing was counted): the controller turns into it as it is open."""
    u, dl, dr = r.graph.floor.view(leg.h).depths(leg.start_m, s + 0.05, leg.line_m, 3.0)
    d, other = (dl, dr) if side == "left" else (dr, dl)
    if not d.size or float(d.min()) <= OPEN_M or float(other[-1]) > OPEN_M:
        return []  # not open, or not a hallway (a room is open on every side)
    if not r.graph.is_hall(r.graph.floor.region_at(r.x_m, r.y_m)):
        return []
    wall = min(float(d.min()), 1.0)
    return [Opening(side, s - 0.5, s + 0.5, wall, s, "hall", None, False)]


def door_ahead(r: GraphRobot, leg: Leg) -> tuple[float, float] | None:
    """(near face, middle across) of the doorway the follower drives into on ``leg``: the
    controller's ``doorway_ahead`` (a narrow hall ends in it), or a door in the wall that
    closes the lane with the line through it (``in_door_frame`` as the robot gets there);
    not the frame the robot starts in."""
    g = r.graph
    p, view = g.params, g.floor.view(leg.h)
    fit = 2.0 * (g.limits.half_width_m + p.guard_margin_m)
    found: list[tuple[float, float]] = []
    for x0, y0, x1, y1 in g.world.doors:
        (ua, va), (ub, vb) = view.to_view(x0, y0), view.to_view(x1, y1)
        u0, u1, v0, v1 = min(ua, ub), max(ua, ub), min(va, vb), max(va, vb)
        width = v1 - v0  # a door, not a wide opening: the jambs are beside the robot in it
        across = u1 - u0 < width and fit <= width <= p.door_max_m and v0 < leg.line_m < v1
        if across and leg.start_m + 0.1 < u0 <= leg.lane_end_m + 0.05:
            found.append((u0, 0.5 * (v0 + v1)))
    found.sort()
    _, dl, dr = view.depths(leg.start_m, leg.start_m + 0.03, leg.line_m, LIDAR_RANGE_M)
    room = dl.size and min(dl[0], dr[0]) > OPEN_M and not g.floor.in_door(r.x_m, r.y_m)
    if room and found:
        found.pop(0)  # open on both sides (a room): its own door is the way out, passed
    if leg.door_ahead_m is not None:
        found.append((leg.door_ahead_m, leg.line_m))
    return min(found) if found else None


def corner_door(
    robot: GraphRobot, leg: Leg, side: str, corner_at: tuple[str, int, float, float]
) -> Opening | None:
    """The door into a room on ``side`` (not the side turned to at ``corner_at``, the turn
    point of a down_hall_turn or round_bend) that spans the turn point: it begins at or
    behind it, past the wall behind, and ends ahead of it (``counting.corner_door``)."""
    turned_to, h, x, y = corner_at
    if turned_to == side or h != leg.h:
        return None
    g = robot.graph
    view = g.floor.view(h)
    u_t = view.to_view(x, y)[0]
    here = g.floor.region_at(x, y)
    # the wall behind the turn point closes the way within CORNER_BEHIND_M (an L's end,
    # not a T's way on); the leg starts from the free lane just before it
    backs = np.arange(0.05, CORNER_BEHIND_M + 0.01, 0.05)
    free = [g.floor.is_free(*view.to_world(u_t - b, leg.line_m)) for b in backs]
    if all(free):
        return None
    for back in reversed(backs[: free.index(False)]):
        bx, by = view.to_world(u_t - float(back), leg.line_m)
        if g.floor.region_at(bx, by) == here:
            break
    else:
        return None
    behind = g.leg(bx, by, h, line_m=leg.line_m)
    for o in behind.side(side):
        spans = o.near_m <= u_t + 0.05 and o.far_m >= u_t + 0.1
        if spans and o.kind == "door" and o.near_m > behind.start_m + 0.05:
            return o
    return None


def abreast(r: GraphRobot, leg: Leg, side: str) -> Opening | None:
    """The opening on ``side`` the robot stands abreast of, read on the leg from behind it
    (the controller's first sweep reads it, or its jamb as the wall); None in a door frame."""
    g = r.graph
    if g.floor.in_door(r.x_m, r.y_m):
        return None
    u0 = g.floor.view(leg.h).to_view(r.x_m, r.y_m)[0]
    behind = leg_behind(r, leg)
    if behind is None:
        return None
    for o in behind.side(side):
        if o.near_m <= u0 + 0.05 and o.far_m >= u0 - 0.1:
            return o
    return None


THING_WALL_GAP_M = 0.15  # furniture "against the wall": the wall within this of its far side


def things_beside(robot: GraphRobot, leg: Leg, side: str) -> list[tuple[float, float]]:
    """The furniture against ``side``'s wall along the leg, as (near, far) view metres along,
    in order: what ``pass_things_*`` counts (``behaviours.things``: a thing the scan shows
    standing out from that side's wall line, in the robot's own hallway, not in its lane).

    The lane is the robot's width plus the guard's margin either side of the line; a thing
    reaching into it is one the follower steers round, not one it drives past."""
    g = robot.graph
    view = g.floor.view(leg.h)
    sign = 1.0 if side == "left" else -1.0
    lane = g.limits.half_width_m + g.params.guard_margin_m
    out: list[tuple[float, float]] = []
    for f in g.world.furniture:
        u, v = view.to_view(f.x_m, f.y_m)
        r = 0.5 * f.size_m
        off = sign * (v - leg.line_m)  # the centre's distance out to that side
        if f.size_m < THING_MIN_DEPTH_M:
            continue  # too slight to stand out from the wall line
        if off - r < lane or off - r > g.params.far_side_m or u + r <= leg.start_m - BESIDE_M:
            continue  # in the lane, beyond the side's reach, or already behind
        if g.floor.region_at(*view.to_world(u, leg.line_m)) != g.floor.region_at(f.x_m, f.y_m):
            continue  # in a room beyond the side wall, not in this hallway
        behind = (view.to_world(u, v + sign * (r + d)) for d in (0.05, 0.1, THING_WALL_GAP_M))
        if all(g.floor.is_free(wx, wy) for wx, wy in behind):
            continue  # free floor behind it: it stands in the open, not by the wall
        out.append((u - r, u + r))
    return sorted(out)
