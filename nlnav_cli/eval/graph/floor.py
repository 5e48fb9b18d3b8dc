"""The world's free floor as a raster, seen along one of the four axis headings.

The route graph and the symbolic executor reason the way the controller's lidar
does: from a line the robot drives along, how far is the side wall at each
step, and where does the lane ahead close. A 2.5 cm raster of the world file's
free space (spaces and doors; walls are everything else, as the simulator
builds them) answers that with numpy slices. ``FloorView`` rotates the raster
so that "along" is axis 0 and "left" is axis 1 for the heading asked, which
keeps every later rule free of per-heading cases.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from nlnav_cli.sim.world import World

RES_M = 0.025  # the simulator rasterises walls on the same grid
PAD_M = 0.3
HEADINGS = ((1, 0), (0, 1), (-1, 0), (0, -1))  # E, N, W, S: index = quarter turns from east


def heading_index(yaw_rad: float) -> int:
    """The axis heading nearest a yaw (0 east, 1 north, 2 west, 3 south)."""
    return int(round(yaw_rad / (math.pi / 2))) % 4


def heading_yaw(h: int) -> float:
    return math.atan2(math.sin(h * math.pi / 2), math.cos(h * math.pi / 2))


@dataclass(frozen=True)
class Floor:
    """Free cells, region ids (0: none) and door cells of a world, x along axis 0."""

    world: World
    ox_m: float
    oy_m: float
    free: np.ndarray  # bool [nx, ny]
    region_id: np.ndarray  # int16 [nx, ny]; index into regions + 1
    door: np.ndarray  # bool [nx, ny]: inside a door rectangle
    regions: tuple[str, ...]

    @property
    def width_m(self) -> float:
        return self.free.shape[0] * RES_M

    @property
    def height_m(self) -> float:
        return self.free.shape[1] * RES_M

    def cell(self, x_m: float, y_m: float) -> tuple[int, int]:
        return int(math.floor((x_m - self.ox_m) / RES_M)), int(
            math.floor((y_m - self.oy_m) / RES_M)
        )

    def inside(self, i: int, j: int) -> bool:
        return 0 <= i < self.free.shape[0] and 0 <= j < self.free.shape[1]

    def is_free(self, x_m: float, y_m: float) -> bool:
        i, j = self.cell(x_m, y_m)
        return self.inside(i, j) and bool(self.free[i, j])

    def region_at(self, x_m: float, y_m: float) -> str | None:
        """As the simulator names it: the first space containing the point (edges included)."""
        return self.world.region_at(x_m, y_m)

    def regions_along(self, pts: np.ndarray) -> list[str | None]:
        """Region of each point (N x 2, world metres) from the raster (doors, walls: None)."""
        ij = np.floor((pts - (self.ox_m, self.oy_m)) / RES_M).astype(int)
        ij[:, 0] = np.clip(ij[:, 0], 0, self.free.shape[0] - 1)
        ij[:, 1] = np.clip(ij[:, 1], 0, self.free.shape[1] - 1)
        ids = self.region_id[ij[:, 0], ij[:, 1]]
        return [self.regions[k - 1] if k > 0 else None for k in ids.tolist()]

    def region_path(self, pts: np.ndarray) -> tuple[str, ...]:
        """The regions a polyline of points (N x 2) passes through, repeats collapsed."""
        ij = np.floor((pts - (self.ox_m, self.oy_m)) / RES_M).astype(int)
        ij[:, 0] = np.clip(ij[:, 0], 0, self.free.shape[0] - 1)
        ij[:, 1] = np.clip(ij[:, 1], 0, self.free.shape[1] - 1)
        ids = self.region_id[ij[:, 0], ij[:, 1]]
        ids = ids[ids > 0]
        if ids.size == 0:
            return ()
        keep = np.concatenate(([True], ids[1:] != ids[:-1]))
        return tuple(self.regions[k - 1] for k in ids[keep].tolist())

    def visible(self, a: tuple[float, float], b: tuple[float, float], reach_m: float) -> bool:
        """A lidar beam from a reaches b: within reach and free floor all the way."""
        d = math.hypot(b[0] - a[0], b[1] - a[1])
        if d > reach_m:
            return False
        t = np.linspace(0.0, 1.0, max(int(d / (RES_M / 2)), 2))[:, None]
        pts = np.asarray(a) + t * (np.asarray(b) - np.asarray(a))
        ij = np.floor((pts - (self.ox_m, self.oy_m)) / RES_M).astype(int)
        ok = (
            (ij >= 0).all(axis=1)
            & (ij[:, 0] < self.free.shape[0])
            & (ij[:, 1] < self.free.shape[1])
        )
        return bool(ok.all() and self.free[ij[:, 0], ij[:, 1]].all())

    def in_door(self, x_m: float, y_m: float) -> bool:
        i, j = self.cell(x_m, y_m)
        return self.inside(i, j) and bool(self.door[i, j])

    def view(self, h: int) -> FloorView:
        return self._views[h % 4]

    @cached_property
    def _views(self) -> tuple[FloorView, ...]:
        return tuple(FloorView(self, h) for h in range(4))


def build_floor(world: World) -> Floor:
    x0, y0, x1, y1 = world.bounds
    ox, oy = x0 - PAD_M, y0 - PAD_M
    nx = int(math.ceil((x1 - x0 + 2 * PAD_M) / RES_M))
    ny = int(math.ceil((y1 - y0 + 2 * PAD_M) / RES_M))
    cx = ox + (np.arange(nx) + 0.5) * RES_M
    cy = oy + (np.arange(ny) + 0.5) * RES_M
    free = np.zeros((nx, ny), dtype=bool)
    door = np.zeros((nx, ny), dtype=bool)
    region_id = np.zeros((nx, ny), dtype=np.int16)
    regions = tuple(world.regions)

    def mask(r: tuple[float, float, float, float]) -> tuple[slice, slice]:
        i0, i1 = np.searchsorted(cx, r[0]), np.searchsorted(cx, r[2])
        j0, j1 = np.searchsorted(cy, r[1]), np.searchsorted(cy, r[3])
        return slice(int(i0), int(i1)), slice(int(j0), int(j1))

    for region, *rect in reversed(world.spaces):  # the first space wins, as region_at
        si, sj = mask(tuple(rect))  # type: ignore[arg-type]
        free[si, sj] = True
        region_id[si, sj] = regions.index(region) + 1
    for rect in world.doors:
        si, sj = mask(rect)
        free[si, sj] = True
        door[si, sj] = True
        region_id[si, sj] = 0
    return Floor(world, ox, oy, free, region_id, door, regions)


class FloorView:
    """The raster rotated so that heading ``h`` is +axis 0 and its left is +axis 1.

    Positions in a view are (u, v) metres from the view's corner; ``to_world``
    and ``to_view`` convert points.
    """

    def __init__(self, floor: Floor, h: int) -> None:
        self.floor = floor
        self.h = h
        f = floor.free
        views = (f, f.T[:, ::-1], f[::-1, ::-1], f.T[::-1, :])
        self.free = np.ascontiguousarray(views[h])
        w, hgt = floor.width_m, floor.height_m
        self._w, self._h = w, hgt

    def to_view(self, x_m: float, y_m: float) -> tuple[float, float]:
        x, y = x_m - self.floor.ox_m, y_m - self.floor.oy_m
        return ((x, y), (y, self._w - x), (self._w - x, self._h - y), (self._h - y, x))[self.h]

    def to_world(self, u_m: float, v_m: float) -> tuple[float, float]:
        ox, oy = self.floor.ox_m, self.floor.oy_m
        h, w, hh = self.h, self._w, self._h
        if h == 0:
            return ox + u_m, oy + v_m
        if h == 1:
            return ox + w - v_m, oy + u_m
        if h == 2:
            return ox + w - u_m, oy + hh - v_m
        return ox + v_m, oy + hh - u_m

    def depths(
        self, u0_m: float, u1_m: float, v_m: float, reach_m: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rows' along positions (cell centres) from u0 to u1, and the free distance from
        the line v to the wall on the left and on the right of each (capped at ``reach_m``)."""
        n_a, n_l = self.free.shape
        a0 = max(int(math.floor(u0_m / RES_M)), 0)
        a1 = min(int(math.ceil(u1_m / RES_M)), n_a)
        l0 = min(max(int(math.floor(v_m / RES_M)), 0), n_l - 1)
        k = int(math.ceil(reach_m / RES_M)) + 1
        rows = self.free[a0:a1]
        left = rows[:, l0 : l0 + k]
        right = rows[:, max(l0 - k + 1, 0) : l0 + 1][:, ::-1]
        dl = _first_blocked(left) * RES_M - (v_m - l0 * RES_M)
        dr = _first_blocked(right) * RES_M - ((l0 + 1) * RES_M - v_m)
        u = (np.arange(a0, a1) + 0.5) * RES_M
        return u, np.minimum(np.maximum(dl, 0.0), reach_m), np.minimum(np.maximum(dr, 0.0), reach_m)

    def lane_end(self, u0_m: float, v_m: float, half_m: float) -> float:
        """Where the lane ``v +- half`` ahead of u0 first meets a wall (the wall's face)."""
        n_a, n_l = self.free.shape
        a0 = max(int(math.floor(u0_m / RES_M)), 0)
        lo = max(int(math.floor((v_m - half_m) / RES_M)), 0)
        hi = min(int(math.ceil((v_m + half_m) / RES_M)), n_l)
        blocked = ~np.all(self.free[a0:, lo:hi], axis=1)
        idx = np.nonzero(blocked)[0]
        return (a0 + int(idx[0])) * RES_M if idx.size else n_a * RES_M

    def free_at(self, u_m: float, v_m: float) -> bool:
        a, li = int(math.floor(u_m / RES_M)), int(math.floor(v_m / RES_M))
        n_a, n_l = self.free.shape
        return 0 <= a < n_a and 0 <= li < n_l and bool(self.free[a, li])


def _first_blocked(cells: np.ndarray) -> np.ndarray:
    """Index of the first blocked cell in each row (the row's length when all are free)."""
    blocked = ~cells
    any_b = blocked.any(axis=1)
    first = np.argmax(blocked, axis=1)
    return np.where(any_b, first, cells.shape[1]).astype(float)
