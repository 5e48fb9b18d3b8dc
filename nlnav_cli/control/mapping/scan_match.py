"""Scan-to-map matching: where must the robot be for this scan to fit the map built so far.

A likelihood field (how close each cell is to an occupied cell, as a Gaussian)
is built over a window around the predicted pose. A coarse correlative search
over heading and position (nearest-cell lookups) finds the basin, then two
finer searches on the bilinearly interpolated field refine it below a cell
(Gauss-Newton oscillates on the field's ridges, a small grid does not). A
weak prior towards the odometry prediction keeps the estimate where the scan
says nothing, e.g. along a featureless corridor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.sim.interfaces import Pose2D, wrap_angle


@dataclass(frozen=True)
class MatchParams:
    sigma_m: float = 0.08  # width of the likelihood field around walls
    field_radius_cells: int = 4
    search_xy_m: float = 0.08  # coarse search half-width
    search_xy_step_m: float = 0.04
    search_yaw_rad: float = math.radians(4.5)
    search_yaw_step_rad: float = math.radians(1.5)
    prior_xy_m: float = 0.05  # how far the scan may move the pose before it costs as much as a miss
    prior_yaw_rad: float = math.radians(5.0)
    prior_weight: float = 0.1  # in units of mean field value
    min_points: int = 25
    known_field: float = (
        0.01  # a point takes part only if the field at its predicted spot exceeds this
    )
    min_score: float = 0.45  # mean field value at the best pose; below it the match is refused
    min_map_cells: int = 60  # occupied cells near the robot needed before matching


@dataclass(frozen=True)
class Field:
    """A likelihood field over a window of the grid: values in [0, 1], one per cell."""

    values: np.ndarray  # (rows, cols) float64
    x0_m: float  # corner of cell (0, 0)
    y0_m: float
    resolution_m: float
    occupied_cells: int


@dataclass(frozen=True)
class MatchResult:
    pose: Pose2D
    score: float  # mean field value at the scan points, 0..1
    accepted: bool


def likelihood_field(grid: OccupancyGrid, centre: Pose2D, half_m: float, p: MatchParams) -> Field:
    """exp(-d^2 / 2 sigma^2) with d the distance to the nearest occupied cell, within a window."""
    res = grid.resolution_m
    row0, col0 = grid.to_cell(np.array(centre.x_m - half_m), np.array(centre.y_m - half_m))
    n = int(math.ceil(2 * half_m / res))
    ny, nx = grid.shape
    r0, c0 = int(row0), int(col0)
    occ = np.zeros((n, n), dtype=np.float32)
    rs, re_ = max(r0, 0), min(r0 + n, ny)
    cs, ce = max(c0, 0), min(c0 + n, nx)
    if rs < re_ and cs < ce:
        window = grid.logodds[rs:re_, cs:ce] > grid.params.occupied_logodds
        occ[rs - r0 : re_ - r0, cs - c0 : ce - c0] = window
    count = int(occ.sum())
    k = np.arange(1, p.field_radius_cells + 1)
    w = np.exp(-((k * res) ** 2) / (2 * p.sigma_m**2)).astype(np.float32)
    f = np.zeros_like(occ)
    rows, cols = np.flatnonzero(occ.any(axis=1)), np.flatnonzero(occ.any(axis=0))
    if rows.size:
        # the field is zero farther than the radius from every occupied cell: work on the
        # box around them only (what it gives inside is what the whole window would give)
        rad = p.field_radius_cells
        ra, rb = max(int(rows[0]) - rad, 0), min(int(rows[-1]) + rad + 1, n)
        ca, cb = max(int(cols[0]) - rad, 0), min(int(cols[-1]) + rad + 1, n)
        box = occ[ra:rb, ca:cb]
        g = box.copy()
        for i, wi in zip(k, w, strict=True):  # separable weighted max along columns, then rows
            np.maximum(g[:, i:], box[:, :-i] * wi, out=g[:, i:])
            np.maximum(g[:, :-i], box[:, i:] * wi, out=g[:, :-i])
        fb = g.copy()
        for i, wi in zip(k, w, strict=True):
            np.maximum(fb[i:, :], g[:-i, :] * wi, out=fb[i:, :])
            np.maximum(fb[:-i, :], g[i:, :] * wi, out=fb[:-i, :])
        f[ra:rb, ca:cb] = fb
    x0 = grid.origin_x_m + c0 * res
    y0 = grid.origin_y_m + r0 * res
    return Field(f, x0, y0, res, count)


def _lookup(field: Field, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    n_r, n_c = field.values.shape
    # np.minimum(np.maximum()) is np.clip without its Python wrapper (thousands of calls a run)
    c = np.minimum(np.maximum(((x - field.x0_m) / field.resolution_m).astype(np.int64), 0), n_c - 1)
    r = np.minimum(np.maximum(((y - field.y0_m) / field.resolution_m).astype(np.int64), 0), n_r - 1)
    return field.values[r, c]


def _bilinear(field: Field, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The field's value, interpolated between cell centres."""
    res = field.resolution_m
    n_r, n_c = field.values.shape
    u = np.minimum(np.maximum((x - field.x0_m) / res - 0.5, 0.0), n_c - 1.001)
    v = np.minimum(np.maximum((y - field.y0_m) / res - 0.5, 0.0), n_r - 1.001)
    c, r = u.astype(np.int64), v.astype(np.int64)
    fu, fv = u - c, v - r
    # the four corners by flat index into the C-ordered values: one gather each
    m = field.values.reshape(-1)
    i00 = r * n_c + c
    i10 = i00 + n_c
    m00, m01, m10, m11 = m[i00], m[i00 + 1], m[i10], m[i10 + 1]
    return (1 - fv) * ((1 - fu) * m00 + fu * m01) + fv * ((1 - fu) * m10 + fu * m11)


def _search(
    field: Field,
    sx: np.ndarray,
    sy: np.ndarray,
    centre: tuple[float, float, float],
    predicted: Pose2D,
    half_xy: float,
    step_xy: float,
    half_yaw: float,
    step_yaw: float,
    smooth: bool,
    p: MatchParams,
) -> tuple[float, float, float]:
    """Best pose on a grid of candidates around ``centre`` (mean field minus the prior)."""
    yaws = centre[2] + np.arange(-half_yaw, half_yaw + 1e-9, step_yaw)
    offs = np.arange(-half_xy, half_xy + 1e-9, step_xy)
    dx, dy = (a.reshape(-1) + c for a, c in zip(np.meshgrid(offs, offs), centre[:2], strict=True))
    ct, st = np.cos(yaws)[:, None], np.sin(yaws)[:, None]
    wx = dx[None, :, None] + (ct * sx - st * sy)[:, None, :]  # (n_yaw, n_xy, n)
    wy = dy[None, :, None] + (st * sx + ct * sy)[:, None, :]
    val = _bilinear(field, wx, wy) if smooth else _lookup(field, wx, wy)
    ex, ey = dx - predicted.x_m, dy - predicted.y_m
    eyaw = np.array([wrap_angle(a - predicted.yaw_rad) for a in yaws])
    prior = 0.5 * (
        (ex**2 + ey**2)[None, :] / p.prior_xy_m**2 + (eyaw[:, None] / p.prior_yaw_rad) ** 2
    )
    i_yaw, i_xy = np.unravel_index(
        np.argmax(val.mean(axis=2) - p.prior_weight * prior), prior.shape
    )
    return float(dx[i_xy]), float(dy[i_xy]), float(yaws[i_yaw])


def match_scan(
    field: Field, points_base: np.ndarray, predicted: Pose2D, p: MatchParams
) -> MatchResult:
    """Best pose of the base for ``points_base`` ((n, 2) scan points in the base frame)."""
    if len(points_base) < p.min_points or field.occupied_cells < p.min_map_cells:
        return MatchResult(predicted, 0.0, False)
    # Only points that land near a mapped wall at the prediction take part: the ends of
    # walls seen for the first time would otherwise pull the pose back onto the old map.
    c0, s0 = math.cos(predicted.yaw_rad), math.sin(predicted.yaw_rad)
    px0 = predicted.x_m + c0 * points_base[:, 0] - s0 * points_base[:, 1]
    py0 = predicted.y_m + s0 * points_base[:, 0] + c0 * points_base[:, 1]
    pts = points_base[_lookup(field, px0, py0) > p.known_field]
    n = len(pts)
    if n < p.min_points:
        return MatchResult(predicted, 0.0, False)
    sx, sy = pts[:, 0], pts[:, 1]
    x, y, t = predicted.x_m, predicted.y_m, predicted.yaw_rad
    xy, yaw = p.search_xy_step_m, p.search_yaw_step_rad
    levels = [  # (xy half-width, xy step, yaw half-width, yaw step, interpolate)
        (p.search_xy_m, xy, p.search_yaw_rad, yaw, False),
        (xy / 2, xy / 4, yaw / 2, yaw / 2, True),
        (xy / 8, xy / 8, yaw / 4, yaw / 4, True),
        (0.0, 1.0, yaw / 8, yaw / 8, True),
    ]
    for half_xy, step_xy, half_yaw, step_yaw, smooth in levels:
        x, y, t = _search(field, sx, sy, (x, y, t), predicted, half_xy, step_xy, half_yaw,
                          step_yaw, smooth, p)  # fmt: skip
    c, s = math.cos(t), math.sin(t)
    final = _bilinear(field, x + c * sx - s * sy, y + s * sx + c * sy).mean()
    pose = Pose2D(float(x), float(y), wrap_angle(float(t)))
    if final < p.min_score:
        return MatchResult(predicted, float(final), False)
    return MatchResult(pose, float(final), True)
