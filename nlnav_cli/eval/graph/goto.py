"""go_to_location on the route graph: the shortest way through free floor the body fits.

The free raster is shrunk by the robot's half width plus a margin (so a way is
one the base fits through), coarsened to 10 cm and searched breadth first;
the trail of the path is what the judge reads (which regions it crosses).
"""

from __future__ import annotations

import math
from collections import deque
from typing import TYPE_CHECKING

import numpy as np

from nlnav_cli.eval.graph.floor import RES_M

if TYPE_CHECKING:
    from nlnav_cli.eval.graph.route_graph import RouteGraph

COARSE = 4  # raster cells per search cell (10 cm)


def passable(graph: RouteGraph) -> np.ndarray:
    """Search cells (10 cm) the robot's centre may pass, cached on the graph."""
    got = getattr(graph, "_passable", None)
    if got is not None:
        return got
    free = graph.floor.free.copy()
    k = int(math.ceil((graph.limits.half_width_m + 0.02) / RES_M))
    for _ in range(k):  # erode by one cell per pass (4-neighbour)
        e = free.copy()
        e[1:, :] &= free[:-1, :]
        e[:-1, :] &= free[1:, :]
        e[:, 1:] &= free[:, :-1]
        e[:, :-1] &= free[:, 1:]
        free = e
    nx, ny = free.shape[0] // COARSE, free.shape[1] // COARSE
    coarse = free[: nx * COARSE, : ny * COARSE].reshape(nx, COARSE, ny, COARSE).any(axis=(1, 3))
    graph._passable = coarse  # type: ignore[attr-defined]
    return coarse


def path_between(
    graph: RouteGraph, a: tuple[float, float], b: tuple[float, float]
) -> list[tuple[float, float]] | None:
    """World points from a to b (the centres of the search cells on the way), or None."""
    grid = passable(graph)
    f = graph.floor
    size = RES_M * COARSE

    def cell(p: tuple[float, float]) -> tuple[int, int]:
        i = min(max(int((p[0] - f.ox_m) / size), 0), grid.shape[0] - 1)
        j = min(max(int((p[1] - f.oy_m) / size), 0), grid.shape[1] - 1)
        return i, j

    start, goal = cell(a), cell(b)
    prev: dict[tuple[int, int], tuple[int, int] | None] = {start: None}
    todo = deque([start])
    while todo:
        c = todo.popleft()
        if c == goal:
            break
        i, j = c
        for n in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if n in prev or not (0 <= n[0] < grid.shape[0] and 0 <= n[1] < grid.shape[1]):
                continue
            if grid[n] or n == goal:
                prev[n] = c
                todo.append(n)
    if goal not in prev:
        return None
    out = []
    c: tuple[int, int] | None = goal
    while c is not None:
        out.append((f.ox_m + (c[0] + 0.5) * size, f.oy_m + (c[1] + 0.5) * size))
        c = prev[c]
    out.reverse()
    out[0] = a
    return out
