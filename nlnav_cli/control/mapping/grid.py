"""The robot's own map: a 5 cm log-odds occupancy grid that grows as the robot explores.

Every integrated scan marks the cells its beams passed through as more likely
free and the cells they ended in as more likely occupied. Beams with no return
clear nothing: with lidar dropout a missing beam says nothing about the wall
behind it, and carving free space through walls would let the planner leave
the house. The grid is in the map frame (the session's start pose).
"""

from __future__ import annotations

import base64
import math
import zlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from nlnav_cli.sim.interfaces import Pose2D


@dataclass(frozen=True)
class GridParams:
    resolution_m: float = 0.05
    hit_logodds: float = 1.5  # added to a cell a beam ended in
    miss_logodds: float = -0.65  # added to a cell a beam passed through (once is enough for free)
    clamp_logodds: float = 6.0  # |log-odds| never exceeds this, so the map can change its mind
    occupied_logodds: float = 0.6  # above: occupied
    free_logodds: float = -0.6  # below: free; between: unknown
    grow_margin_m: float = 2.0  # extra room added whenever the map has to grow
    free_step_cells: float = 1.0  # spacing of the samples along a beam that clear cells
    no_return_clear_m: float = 2.0  # a beam with no return, among others with none, clears this far


class GridFormatError(ValueError):
    """A stored map that cannot be read back; the message says what is wrong."""


class OccupancyGrid:
    """Log-odds cells, row = y, column = x; cell (0, 0) has its corner at ``origin``."""

    def __init__(self, params: GridParams | None = None) -> None:
        self.params = params or GridParams()
        # Cell centres on whole multiples of the resolution: walls at "round" coordinates
        # of the start frame then fall inside a cell, not on a boundary where the
        # smallest noise would scatter their hits between two rows.
        half = self.params.resolution_m / 2
        self.origin_x_m = -1.0 - half
        self.origin_y_m = -1.0 - half
        n = int(round(2.0 / self.params.resolution_m)) + 1
        self.logodds = np.zeros((n, n), dtype=np.float32)

    # -- geometry -----------------------------------------------------------
    @property
    def resolution_m(self) -> float:
        return self.params.resolution_m

    @property
    def shape(self) -> tuple[int, int]:
        return self.logodds.shape  # type: ignore[return-value]

    def extent(self) -> tuple[float, float, float, float]:
        """(x0, y0, x1, y1) of the covered area in metres."""
        ny, nx = self.shape
        res = self.resolution_m
        return (
            self.origin_x_m,
            self.origin_y_m,
            self.origin_x_m + nx * res,
            self.origin_y_m + ny * res,
        )

    def to_cell(self, x_m: np.ndarray, y_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(row, col) integer indices; may be outside the array."""
        res = self.resolution_m
        col = np.floor((np.asarray(x_m) - self.origin_x_m) / res).astype(np.int64)
        row = np.floor((np.asarray(y_m) - self.origin_y_m) / res).astype(np.int64)
        return row, col

    def cell_centres(self) -> tuple[np.ndarray, np.ndarray]:
        """x of every column and y of every row (cell centres)."""
        ny, nx = self.shape
        res = self.resolution_m
        xs = self.origin_x_m + (np.arange(nx) + 0.5) * res
        ys = self.origin_y_m + (np.arange(ny) + 0.5) * res
        return xs, ys

    def ensure(self, x0_m: float, y0_m: float, x1_m: float, y1_m: float) -> None:
        """Grow the array (by at least the margin) so the box fits inside it."""
        ex0, ey0, ex1, ey1 = self.extent()
        if x0_m >= ex0 and y0_m >= ey0 and x1_m < ex1 and y1_m < ey1:
            return
        res = self.resolution_m
        m = self.params.grow_margin_m
        pad_l = math.ceil((ex0 - x0_m + m) / res) if x0_m < ex0 else 0
        pad_b = math.ceil((ey0 - y0_m + m) / res) if y0_m < ey0 else 0
        pad_r = math.ceil((x1_m - ex1 + m) / res) if x1_m >= ex1 else 0
        pad_t = math.ceil((y1_m - ey1 + m) / res) if y1_m >= ey1 else 0
        ny, nx = self.shape
        grown = np.zeros((pad_b + ny + pad_t, pad_l + nx + pad_r), dtype=self.logodds.dtype)
        grown[pad_b : pad_b + ny, pad_l : pad_l + nx] = self.logodds  # np.pad, without its cost
        self.logodds = grown
        self.origin_x_m -= pad_l * res
        self.origin_y_m -= pad_b * res

    # -- states -------------------------------------------------------------
    def occupied(self) -> np.ndarray:
        return self.logodds > self.params.occupied_logodds

    def free(self) -> np.ndarray:
        return self.logodds < self.params.free_logodds

    def unknown(self) -> np.ndarray:
        return ~(self.occupied() | self.free())

    # -- updates ------------------------------------------------------------
    def integrate(
        self,
        sensor: Pose2D,
        ranges_m: np.ndarray,
        angles_rad: np.ndarray,
        *,
        range_min_m: float,
        range_max_m: float,
    ) -> None:
        """Add one scan taken from ``sensor`` (the lidar's pose in the map frame)."""
        integrate_all(
            (self,), sensor, ranges_m, angles_rad, range_min_m=range_min_m, range_max_m=range_max_m
        )

    def _add_sweep(self, sweep: Sweep) -> None:
        """The cells this grid's free samples of ``sweep`` passed through become more likely
        free, the cells its beams ended in more likely occupied."""
        res = self.resolution_m
        s = sweep
        self.ensure(s.x_m - s.reach_m, s.y_m - s.reach_m, s.x_m + s.reach_m, s.y_m + s.reach_m)
        ray = np.where(s.hit, s.r - 0.75 * res, s.clear)  # free length of every beam
        fx, fy = s.free_samples(res * self.params.free_step_cells, ray)
        # Every sample and every return lies inside the grid (ensure), so its offset from the
        # origin is positive: truncation is the floor of to_cell.
        n_cols = self.shape[1]
        free = self._index(fy, self.origin_y_m)
        free *= n_cols
        free += self._index(fx, self.origin_x_m)
        hit = self._index(s.ey, self.origin_y_m)
        hit *= n_cols
        hit += self._index(s.ex, self.origin_x_m)
        # Only the cells the scan touched change: a beam's miss where it passed, its hit where
        # it ended, and a cell both passed and ended in takes the hit alone. Both are added
        # to the values from before the scan, so the hits are read before the misses are
        # written; a cell listed twice gets the same value twice. Every cell is already
        # within the clamp (from_json clamps a stored map), so the cells left alone are as
        # clipping them would leave them.
        if not self.logodds.flags.c_contiguous:
            self.logodds = np.ascontiguousarray(self.logodds)
        flat = self.logodds.reshape(-1)  # a view: written in place
        c = self.params.clamp_logodds
        hit_new = flat.take(hit)
        hit_new += self.params.hit_logodds
        np.clip(hit_new, -c, c, out=hit_new)
        miss_new = flat.take(free)
        miss_new += self.params.miss_logodds
        np.clip(miss_new, -c, c, out=miss_new)
        flat[free] = miss_new
        flat[hit] = hit_new

    def _index(self, coord: np.ndarray, origin: float) -> np.ndarray:
        """Cell index along one axis of coordinates known to lie inside the grid."""
        u = np.subtract(coord, origin)
        u /= self.resolution_m
        return u.astype(np.int64)

    # -- storage ------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        """A JSON-able record: log-odds quantised to int8 (1/16 steps), zlib, base64."""
        q = np.clip(np.round(self.logodds * 16.0), -127, 127).astype(np.int8)
        blob = base64.b64encode(zlib.compress(q.tobytes(), 6)).decode("ascii")
        return {
            "format": "nlnav-grid-1",
            "resolution_m": self.resolution_m,
            "origin_m": [self.origin_x_m, self.origin_y_m],
            "shape": list(self.shape),
            "logodds_int8_div16": blob,
        }

    @classmethod
    def from_json(cls, data: Any, params: GridParams | None = None) -> OccupancyGrid:
        try:
            if data["format"] != "nlnav-grid-1":
                raise GridFormatError(f"unknown map format {data['format']!r}")
            ny, nx = (int(v) for v in data["shape"])
            raw = zlib.decompress(base64.b64decode(data["logodds_int8_div16"]))
            q = np.frombuffer(raw, dtype=np.int8).reshape(ny, nx)
            res = float(data["resolution_m"])
            ox, oy = (float(v) for v in data["origin_m"])
        except GridFormatError:
            raise
        except (KeyError, TypeError, ValueError, zlib.error) as exc:
            raise GridFormatError(f"the stored map is damaged ({exc})") from None
        base = params or GridParams()
        if not math.isclose(res, base.resolution_m):
            raise GridFormatError(f"the stored map has {res} m cells, expected {base.resolution_m}")
        grid = cls(base)
        # within the clamp, as integrating keeps every cell (a map this program wrote is)
        c = base.clamp_logodds
        grid.logodds = np.clip(q.astype(np.float32) / 16.0, -c, c)
        grid.origin_x_m, grid.origin_y_m = ox, oy
        return grid


class Sweep:
    """One scan's beams in the map frame, shared by every grid the scan is added to."""

    def __init__(
        self,
        sensor: Pose2D,
        ranges_m: np.ndarray,
        angles_rad: np.ndarray,
        *,
        range_min_m: float,
        range_max_m: float,
        clear_m: float,
    ) -> None:
        r_all = np.asarray(ranges_m, dtype=np.float64)
        a_all = np.asarray(angles_rad, dtype=np.float64) + sensor.yaw_rad
        self.x_m, self.y_m = sensor.x_m, sensor.y_m
        self.r = r_all
        self.hit = np.isfinite(r_all) & (r_all >= range_min_m) & (r_all < range_max_m)
        self.any_hit = bool(self.hit.any())
        if not self.any_hit:
            return
        self.clear = _no_return_clearance(r_all, self.hit, clear_m)
        self.clear_m = clear_m
        self.cos, self.sin = np.cos(a_all), np.sin(a_all)  # once for the hits and the rays
        r_hit = r_all[self.hit]
        self.ex = sensor.x_m + r_hit * self.cos[self.hit]
        self.ey = sensor.y_m + r_hit * self.sin[self.hit]
        self.reach_m = max(float(r_hit.max()), float(self.clear.max())) + 0.1
        self._along: dict[float, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    def free_samples(self, step_m: float, ray_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(x, y) of the samples at 0, step, 2 step... short of each beam's ``ray_m`` (at
        most its return or its clearance): made once per step, out to the longest beam
        any grid can ask for, and shared by the grids."""
        got = self._along.get(step_m)
        if got is None:
            t = np.arange(0.0, self.reach_m - 0.1, step_m)  # t[j] = j step, whatever the end
            # sensor + t cos(a), beam by beam (rows) and sample by sample (columns)
            fx = self.x_m + t[None, :] * self.cos[:, None]
            fy = self.y_m + t[None, :] * self.sin[:, None]
            got = self._along[step_m] = (t, fx, fy)
        t, fx, fy = got
        keep = t[None, :] < ray_m[:, None]  # the samples t < ray of every beam
        return fx[keep], fy[keep]


def integrate_all(
    grids: tuple[OccupancyGrid, ...],
    sensor: Pose2D,
    ranges_m: np.ndarray,
    angles_rad: np.ndarray,
    *,
    range_min_m: float,
    range_max_m: float,
) -> None:
    """Add one scan taken from ``sensor`` to each grid (the beams' geometry computed once)."""
    sweeps: dict[float, Sweep] = {}
    for grid in grids:
        clear_m = grid.params.no_return_clear_m
        sweep = sweeps.get(clear_m)
        if sweep is None:
            sweep = sweeps[clear_m] = Sweep(
                sensor, ranges_m, angles_rad, range_min_m=range_min_m,
                range_max_m=range_max_m, clear_m=clear_m,
            )  # fmt: skip
        if sweep.any_hit:
            grid._add_sweep(sweep)


def _no_return_clearance(
    r: np.ndarray, hit: np.ndarray, cap_m: float, half_window: int = 3
) -> np.ndarray:
    """How far each no-return beam may clear: up to the nearest return among its neighbours.

    A beam with no return means nothing within range, unless it was dropped; a
    dropped beam beside a wall has neighbours that hit that wall, so it clears
    no further than they reach. Runs of no return (open space) clear ``cap_m``.
    """
    near = np.where(hit, r, np.inf)
    lim = near.copy()
    n, h = near.size, half_window
    if n >= h:  # the sweep wrapped around by h beams each way: slices instead of np.roll
        ring = np.concatenate((near[n - h :], near, near[:h]))
        for k in range(1, h + 1):
            np.minimum(lim, ring[h - k : h - k + n], out=lim)  # np.roll(near, k)
            np.minimum(lim, ring[h + k : h + k + n], out=lim)  # np.roll(near, -k)
    else:
        for k in range(1, h + 1):
            np.minimum(lim, np.roll(near, k), out=lim)
            np.minimum(lim, np.roll(near, -k), out=lim)
    no_return = np.isinf(r) & (r > 0)
    out = np.where(no_return, np.minimum(lim - 0.1, cap_m), 0.0)
    return np.where(np.isfinite(out), out, 0.0)
