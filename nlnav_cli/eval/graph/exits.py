"""Ways out of a room, and whether a spot is a hallway, for exit_room on the route graph.

A way out is a door rectangle that touches one of the room's spaces, or a
stretch of boundary the room shares, with no wall, with a space of another
region (a doorless opening; "wide" above ``door_max_m``). exit_room stops in
the middle of the frame facing out, as the controller does (``doorway.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from nlnav_cli.control.behaviours.doorway import HALL_KEEPS, HALL_LONG_M, HALL_OPEN_M
from nlnav_cli.eval.graph.floor import RES_M
from nlnav_cli.eval.graph.side_counter import LIDAR_RANGE_M

if TYPE_CHECKING:
    from nlnav_cli.eval.graph.route_graph import RouteGraph


@dataclass(frozen=True)
class Exit:
    kind: str  # "door" | "wide"
    width_m: float
    x_m: float  # middle of the frame
    y_m: float
    h: int  # heading out (0 E, 1 N, 2 W, 3 S)
    to_region: str | None


def room_exits(graph: RouteGraph, region: str) -> list[Exit]:
    world = graph.world
    mine = [s[1:] for s in world.spaces if s[0] == region]
    out: list[Exit] = []
    door_max = graph.params.door_max_m + 0.05
    for d in world.doors:
        if not any(_touch(d, s) for s in mine):
            continue
        x0, y0, x1, y1 = d
        cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        if x1 - x0 <= y1 - y0:  # a door in a wall running north-south
            width, sides = y1 - y0, ((x1 + 0.15, cy, 0), (x0 - 0.15, cy, 2))
        else:
            width, sides = x1 - x0, ((cx, y1 + 0.15, 1), (cx, y0 - 0.15, 3))
        for px, py, h in sides:
            beyond = graph.floor.region_at(px, py)
            if beyond is not None and beyond != region:
                kind = "door" if width <= door_max else "wide"
                out.append(Exit(kind, width, cx, cy, h, beyond))
                break
    for s in mine:
        for other in world.spaces:
            if other[0] == region:
                continue
            got = _shared(s, other[1:])
            if got is None or got[0] < graph.params.min_opening_m:
                continue
            width, cx, cy, h = got
            out.append(Exit("door" if width <= door_max else "wide", width, cx, cy, h, other[0]))
    return out


def in_hallway(graph: RouteGraph, x_m: float, y_m: float) -> bool:
    """Straight walls close on both sides along some axis, as ``doorway.in_hallway`` asks."""
    for h in (0, 1):
        view = graph.floor.view(h)
        u, v = view.to_view(x_m, y_m)
        _, dl, dr = view.depths(u - 1.2, u + 1.2, v, 3.5)
        if dl.size < 10:
            continue
        ml, mr = float(np.median(dl)), float(np.median(dr))
        if ml + mr >= graph.params.corridor_max_m:
            continue
        straight = np.mean(np.abs(dl - ml) < 0.08) >= 0.4 and np.mean(np.abs(dr - mr) < 0.08) >= 0.4
        if straight and _goes_on(graph, x_m, y_m, h, ml + mr):
            return True
    return False


def _goes_on(graph: RouteGraph, x_m: float, y_m: float, h: int, width_m: float) -> bool:
    """The controller's test too: one way along the axis is free for 3 m, and 1-2 m out it
    is about as wide as here (a narrow room's door shows the hall beyond, but narrowly);
    end walls both within the lidar's reach must be ``HALL_LONG_M`` apart at least."""
    free = {}
    for way in (h, h + 2):
        view = graph.floor.view(way)
        u, v = view.to_view(x_m, y_m)
        seen = view.lane_end(u, v, 0.25) - u
        free[way] = seen if seen <= LIDAR_RANGE_M else math.inf  # past the lidar's reach: open
    if sum(free.values()) < HALL_LONG_M:
        return False  # both end walls in sight, close together: a narrow room
    for way in (h, h + 2):
        view = graph.floor.view(way)
        u, v = view.to_view(x_m, y_m)
        if free[way] < HALL_OPEN_M:
            continue
        _, dl, dr = view.depths(u + 1.0, u + 2.0, v, 3.5)
        if dl.size and float(np.min(dl)) + float(np.min(dr)) >= HALL_KEEPS * width_m:
            return True
    return False


def nearest_exit(
    graph: RouteGraph, region: str, x_m: float, y_m: float, *, wide: bool = True
) -> Exit | None:
    """The way out nearest the robot (wide doorless openings too, unless ``wide`` is off)."""
    exits = [e for e in room_exits(graph, region) if wide or e.kind == "door"]
    if not exits:
        return None
    return min(exits, key=lambda e: math.hypot(e.x_m - x_m, e.y_m - y_m))


def _touch(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return (w > 1e-9 and h > -1e-9) or (h > 1e-9 and w > -1e-9)


def _shared(a: tuple[float, ...], b: tuple[float, ...]) -> tuple[float, float, float, int] | None:
    """(length, middle x, y, heading from a into b) of the edge two spaces share, if any."""
    ax0, ay0, ax1, ay1 = a[1:] if len(a) == 5 else a
    bx0, by0, bx1, by1 = b
    w = min(ax1, bx1) - max(ax0, bx0)
    h = min(ay1, by1) - max(ay0, by0)
    eps = RES_M / 10
    if abs(h) < eps and w > 0:  # a horizontal edge
        cx = 0.5 * (max(ax0, bx0) + min(ax1, bx1))
        return (w, cx, ay1, 1) if abs(ay1 - by0) < eps else (w, cx, ay0, 3)
    if abs(w) < eps and h > 0:
        cy = 0.5 * (max(ay0, by0) + min(ay1, by1))
        return (h, ax1, cy, 0) if abs(ax1 - bx0) < eps else (h, ax0, cy, 2)
    return None
