"""Walls built from free space: everything within one wall thickness outside it.

Free space (spaces and doors) is rasterised on a fine grid, dilated by the wall
thickness; the ring that is dilated but not free is wall. Wall cells are merged
into a few rectangles (runs along rows, then identical runs stacked), one
static box each in the physics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

Rect = tuple[float, float, float, float]
GRID_RES_M = 0.025  # world coordinates are multiples of 0.05, so rectangles fall on cell edges


@dataclass(frozen=True, eq=False)
class FreeGrid:
    """Free space and wall cells on a regular grid; cell (i, j) covers x0 + i*res .. (i+1)*res."""

    x0_m: float
    y0_m: float
    res_m: float
    free: np.ndarray  # bool, shape (nx, ny)
    wall: np.ndarray  # bool, shape (nx, ny)

    def index(self, x_m: float, y_m: float) -> tuple[int, int]:
        return (
            int(math.floor((x_m - self.x0_m) / self.res_m)),
            int(math.floor((y_m - self.y0_m) / self.res_m)),
        )

    def cell_rect(self, i0: int, j0: int, i1: int, j1: int) -> Rect:
        """Rectangle covering cells i0..i1-1, j0..j1-1."""
        r = self.res_m
        return (self.x0_m + i0 * r, self.y0_m + j0 * r, self.x0_m + i1 * r, self.y0_m + j1 * r)

    def window(self, mask: np.ndarray, rect: Rect) -> np.ndarray:
        """The cells of ``mask`` whose centres lie in ``rect`` (clipped to the grid)."""
        i0, j0, i1, j1 = self._cells(rect)
        return mask[max(i0, 0) : max(i1, 0), max(j0, 0) : max(j1, 0)]

    def _cells(self, rect: Rect) -> tuple[int, int, int, int]:
        r = self.res_m
        return (
            int(math.ceil((rect[0] - self.x0_m) / r - 0.5 - 1e-6)),
            int(math.ceil((rect[1] - self.y0_m) / r - 0.5 - 1e-6)),
            int(math.floor((rect[2] - self.x0_m) / r - 0.5 + 1e-6)) + 1,
            int(math.floor((rect[3] - self.y0_m) / r - 0.5 + 1e-6)) + 1,
        )


def rasterise(free_rects: list[Rect] | tuple[Rect, ...], thickness_m: float) -> FreeGrid:
    res = GRID_RES_M
    pad = thickness_m + 2 * res
    x0 = math.floor((min(r[0] for r in free_rects) - pad) / res) * res
    y0 = math.floor((min(r[1] for r in free_rects) - pad) / res) * res
    x1 = max(r[2] for r in free_rects) + pad
    y1 = max(r[3] for r in free_rects) + pad
    nx = int(math.ceil((x1 - x0) / res))
    ny = int(math.ceil((y1 - y0) / res))
    free = np.zeros((nx, ny), dtype=bool)
    grid = FreeGrid(x0, y0, res, free, free)
    for rect in free_rects:
        i0, j0, i1, j1 = grid._cells(rect)
        free[i0:i1, j0:j1] = True
    k = int(round(thickness_m / res))
    # Square (Chebyshev) dilation, done as one pass along x then one along y: it fills
    # the outside corners of rooms too.
    along_x = free.copy()
    for d in range(1, k + 1):
        along_x[d:, :] |= free[:-d, :]
        along_x[:-d, :] |= free[d:, :]
    dilated = along_x.copy()
    for d in range(1, k + 1):
        dilated[:, d:] |= along_x[:, :-d]
        dilated[:, :-d] |= along_x[:, d:]
    return FreeGrid(x0, y0, res, free, dilated & ~free)


def merge_cells(grid: FreeGrid, mask: np.ndarray) -> list[Rect]:
    """Cover the True cells of ``mask`` exactly with few rectangles: runs along each column,
    and identical runs in neighbouring columns merged into one rectangle."""
    nx, _ = mask.shape
    open_runs: dict[tuple[int, int], int] = {}  # (j0, j1) run in column i -> start column
    out: list[Rect] = []
    previous: np.ndarray | None = None
    runs: set[tuple[int, int]] = set()
    for i in range(nx + 1):
        if i < nx:
            col = mask[i]
            if previous is not None and np.array_equal(col, previous):
                continue  # same runs as the column before: the open rectangles grow
            edges = np.flatnonzero(np.diff(np.concatenate(([0], col.view(np.int8), [0]))))
            runs = set(zip(edges[0::2].tolist(), edges[1::2].tolist(), strict=True))
            previous = col
        else:
            runs = set()
        for run in [r for r in open_runs if r not in runs]:
            out.append(grid.cell_rect(open_runs.pop(run), run[0], i, run[1]))
        for run in runs:
            open_runs.setdefault(run, i)
    return out


def wall_rectangles(free_rects: list[Rect] | tuple[Rect, ...], thickness_m: float) -> list[Rect]:
    grid = rasterise(free_rects, thickness_m)
    return [tuple(round(v, 4) for v in r) for r in merge_cells(grid, grid.wall)]  # type: ignore[misc]
