"""A* on the robot's own map, through known free space, kept clear of walls by the body's size.

Cells closer to an occupied cell than the footprint radius are forbidden (the
map "inflated" by the robot); cells a little further out cost more, so paths
run down the middle of hallways and doorways instead of grazing the frames.
Unknown cells are never entered: the robot only goes where its lidar has seen
the floor.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.mapping.grid import OccupancyGrid

_SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class PlanParams:
    comfort_m: float = 0.25  # beyond the radius, clearance below this still costs extra
    wall_cost: float = 6.0  # extra cost per metre at zero comfort margin
    snap_m: float = 0.35  # start/goal may be this far from a traversable cell
    margin_cells: int = 4  # the search is cropped to the known area plus this margin


def clearance_cells(blocked: np.ndarray, max_cells: int) -> np.ndarray:
    """Chamfer distance (in cells) from every cell to the nearest blocked one, capped."""
    big = float(max_cells + 1)
    d = np.where(blocked, 0.0, big)
    for _ in range(max_cells + 1):
        prev = d
        d = d.copy()
        np.minimum(d[1:, :], prev[:-1, :] + 1.0, out=d[1:, :])
        np.minimum(d[:-1, :], prev[1:, :] + 1.0, out=d[:-1, :])
        np.minimum(d[:, 1:], prev[:, :-1] + 1.0, out=d[:, 1:])
        np.minimum(d[:, :-1], prev[:, 1:] + 1.0, out=d[:, :-1])
        np.minimum(d[1:, 1:], prev[:-1, :-1] + _SQRT2, out=d[1:, 1:])
        np.minimum(d[:-1, :-1], prev[1:, 1:] + _SQRT2, out=d[:-1, :-1])
        np.minimum(d[1:, :-1], prev[:-1, 1:] + _SQRT2, out=d[1:, :-1])
        np.minimum(d[:-1, 1:], prev[1:, :-1] + _SQRT2, out=d[:-1, 1:])
        if np.array_equal(d, prev):
            break
    return np.minimum(d, big)


@dataclass(frozen=True)
class CostMap:
    """Traversable cells and their step cost over a crop of the grid."""

    ok: np.ndarray  # bool (rows, cols)
    cost: np.ndarray  # float, extra cost factor >= 1
    row0: int
    col0: int
    grid_origin: tuple[float, float]
    resolution_m: float


def cost_map(
    grid: OccupancyGrid,
    radius_m: float,
    params: PlanParams,
    extra_blocked: np.ndarray | None = None,
) -> CostMap:
    """``extra_blocked``: (n, 2) map-frame points to treat as occupied (e.g. a live obstacle)."""
    res = grid.resolution_m
    free = grid.free()
    occ = grid.occupied()
    rows, cols = np.nonzero(free)
    if len(rows) == 0:
        rows, cols = np.array([0]), np.array([0])
    m = params.margin_cells + int(math.ceil((radius_m + params.comfort_m) / res))
    r0, r1 = max(rows.min() - m, 0), min(rows.max() + m + 1, grid.shape[0])
    c0, c1 = max(cols.min() - m, 0), min(cols.max() + m + 1, grid.shape[1])
    free, occ = free[r0:r1, c0:c1], occ[r0:r1, c0:c1].copy()
    if extra_blocked is not None and len(extra_blocked):
        er, ec = grid.to_cell(extra_blocked[:, 0], extra_blocked[:, 1])
        er, ec = er - r0, ec - c0
        inside = (er >= 0) & (er < occ.shape[0]) & (ec >= 0) & (ec < occ.shape[1])
        occ[er[inside], ec[inside]] = True
    max_cells = int(math.ceil((radius_m + params.comfort_m) / res)) + 1
    dist_m = clearance_cells(occ, max_cells) * res
    ok = free & (dist_m >= radius_m)
    short = np.clip((radius_m + params.comfort_m - dist_m) / params.comfort_m, 0.0, 1.0)
    cost = 1.0 + params.wall_cost * short**2
    return CostMap(ok, cost, int(r0), int(c0), (grid.origin_x_m, grid.origin_y_m), res)


def _to_local(cm: CostMap, x: float, y: float) -> tuple[int, int]:
    r = int(math.floor((y - cm.grid_origin[1]) / cm.resolution_m)) - cm.row0
    c = int(math.floor((x - cm.grid_origin[0]) / cm.resolution_m)) - cm.col0
    return r, c


def _centre(cm: CostMap, r: int, c: int) -> tuple[float, float]:
    res = cm.resolution_m
    return (
        cm.grid_origin[0] + (c + cm.col0 + 0.5) * res,
        cm.grid_origin[1] + (r + cm.row0 + 0.5) * res,
    )


def _snap(cm: CostMap, r: int, c: int, snap_cells: int) -> tuple[int, int] | None:
    """The traversable cell nearest (r, c) within snap_cells, or None."""
    n_r, n_c = cm.ok.shape
    if 0 <= r < n_r and 0 <= c < n_c and cm.ok[r, c]:
        return r, c
    ra, rb = max(r - snap_cells, 0), min(r + snap_cells + 1, n_r)
    ca, cb = max(c - snap_cells, 0), min(c + snap_cells + 1, n_c)
    if ra >= rb or ca >= cb:
        return None
    rr, cc = np.nonzero(cm.ok[ra:rb, ca:cb])
    if len(rr) == 0:
        return None
    d2 = (rr + ra - r) ** 2 + (cc + ca - c) ** 2
    i = int(np.argmin(d2))
    if d2[i] > snap_cells**2:
        return None
    return int(rr[i] + ra), int(cc[i] + ca)


def plan_path(
    grid: OccupancyGrid,
    start_xy: tuple[float, float],
    goal_xy: tuple[float, float],
    radius_m: float,
    params: PlanParams | None = None,
    extra_blocked: np.ndarray | None = None,
) -> list[tuple[float, float]] | None:
    """Waypoints (map frame) from start to goal, or None when the known map has no way."""
    p = params or PlanParams()
    cm = cost_map(grid, radius_m, p, extra_blocked)
    snap = int(math.ceil(p.snap_m / grid.resolution_m))
    s = _snap(cm, *_to_local(cm, *start_xy), snap)
    g = _snap(cm, *_to_local(cm, *goal_xy), snap)
    if s is None or g is None:
        return None
    cells = _astar(cm, s, g)
    if cells is None:
        return None
    pts = [_centre(cm, r, c) for r, c in cells]
    return [start_xy, *pts[1:-1], goal_xy] if len(pts) > 1 else [start_xy, goal_xy]


def _astar(cm: CostMap, s: tuple[int, int], g: tuple[int, int]) -> list[tuple[int, int]] | None:
    n_r, n_c = cm.ok.shape
    ok = cm.ok.ravel().tolist()
    cost = cm.cost.ravel().tolist()
    start, goal = s[0] * n_c + s[1], g[0] * n_c + g[1]
    gr, gc = g
    moves = [(dr, dc, math.hypot(dr, dc)) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]
    best = {start: 0.0}
    came: dict[int, int] = {}
    heap = [(math.hypot(s[0] - gr, s[1] - gc), 0.0, start)]
    closed: set[int] = set()
    while heap:
        _, g_cost, cur = heapq.heappop(heap)
        if cur == goal:
            out = [cur]
            while out[-1] in came:
                out.append(came[out[-1]])
            return [(i // n_c, i % n_c) for i in reversed(out)]
        if cur in closed:
            continue
        closed.add(cur)
        r, c = divmod(cur, n_c)
        for dr, dc, step in moves:
            nr, nc = r + dr, c + dc
            if not (0 <= nr < n_r and 0 <= nc < n_c):
                continue
            nxt = nr * n_c + nc
            if not ok[nxt] or nxt in closed:
                continue
            new = g_cost + step * 0.5 * (cost[cur] + cost[nxt])
            if new < best.get(nxt, math.inf):
                best[nxt] = new
                came[nxt] = cur
                heapq.heappush(heap, (new + math.hypot(nr - gr, nc - gc), new, nxt))
    return None
