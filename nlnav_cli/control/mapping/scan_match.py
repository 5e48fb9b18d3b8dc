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

import functools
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

    @functools.cached_property
    def flat64(self) -> np.ndarray:
        """The values as float64, flat, made once per field: what the interpolating
        searches gather. Their products are float64 anyway: gathering float32 made numpy
        convert each corner value inside every product (the same exact conversion, so
        the same numbers)."""
        return self.values.reshape(-1).astype(np.float64)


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
    occ = np.zeros((n, n), dtype=bool)
    rs, re_ = max(r0, 0), min(r0 + n, ny)
    cs, ce = max(c0, 0), min(c0 + n, nx)
    if rs < re_ and cs < ce:
        np.greater(
            grid.logodds[rs:re_, cs:ce],
            grid.params.occupied_logodds,
            out=occ[rs - r0 : re_ - r0, cs - c0 : ce - c0],
        )
    count = int(np.count_nonzero(occ))
    f = np.zeros((n, n), dtype=np.float32)
    rows, cols = np.flatnonzero(occ.any(axis=1)), np.flatnonzero(occ.any(axis=0))
    if rows.size:
        # the field is zero farther than the radius from every occupied cell: work on the
        # box around them only (what it gives inside is what the whole window would give)
        rad = p.field_radius_cells
        ra, rb = max(int(rows[0]) - rad, 0), min(int(rows[-1]) + rad + 1, n)
        ca, cb = max(int(cols[0]) - rad, 0), min(int(cols[-1]) + rad + 1, n)
        table = _square_table(res, p.sigma_m, rad)
        if table is not None:
            sums = _nearest_square(occ[ra:rb, ca:cb], rad)
            f[ra:rb, ca:cb] = table.take(sums.astype(np.intp))
        else:
            f[ra:rb, ca:cb] = _weighted_max(occ[ra:rb, ca:cb], _weights(res, p.sigma_m, rad))
    x0 = grid.origin_x_m + c0 * res
    y0 = grid.origin_y_m + r0 * res
    return Field(f, x0, y0, res, count)


def _weights(res: float, sigma_m: float, rad: int) -> np.ndarray:
    """The field at 1..rad cells from an occupied cell, along a row or a column (float32)."""
    k = np.arange(1, rad + 1)
    return np.exp(-((k * res) ** 2) / (2 * sigma_m**2)).astype(np.float32)


def _weighted_max(occ: np.ndarray, w: np.ndarray) -> np.ndarray:
    """The field by definition: the weighted max over the neighbours within the radius along
    the columns, then along the rows (float32; a cell at (i, j) from an occupied one gets
    w[j] * w[i], with w[0] = 1)."""
    box = occ.astype(np.float32)
    g = box.copy()
    for i, wi in enumerate(w, start=1):  # separable weighted max along columns, then rows
        np.maximum(g[:, i:], box[:, :-i] * wi, out=g[:, i:])
        np.maximum(g[:, :-i], box[:, i:] * wi, out=g[:, :-i])
    fb = g.copy()
    for i, wi in enumerate(w, start=1):
        np.maximum(fb[i:, :], g[:-i, :] * wi, out=fb[i:, :])
        np.maximum(fb[:-i, :], g[i:, :] * wi, out=fb[:-i, :])
    return fb


@functools.lru_cache(maxsize=16)
def _square_table(res: float, sigma_m: float, rad: int) -> np.ndarray | None:
    """What _weighted_max gives a cell whose nearest occupied cell, by i^2 + j^2, is at
    (i, j) cells: table[i^2 + j^2] (float32), 0 from 3 rad^2 + 1 on (none in reach).

    None when that is not a function of i^2 + j^2 alone, decreasing (float32 rounding could
    make two offsets with the same sum differ, or break the order): then the field is
    computed by definition. For the parameters in use it is, which this checks once."""
    if 3 * rad * rad + 1 > 255 - rad * rad:  # the sums must fit uint8 (_nearest_square)
        return None
    w = _weights(res, sigma_m, rad)
    w0 = np.concatenate((np.ones(1, dtype=np.float32), w))
    got: dict[int, float] = {}
    for i in range(rad + 1):
        for j in range(rad + 1):
            # the two passes: g = w0[j] (1 on the cell itself), then g * w[i] for i > 0
            v = float(w0[j] if i == 0 else np.float32(w0[j] * w0[i]))
            s = i * i + j * j
            if got.setdefault(s, v) != v:
                return None
    sums = sorted(got)
    if any(got[a] <= got[b] for a, b in zip(sums, sums[1:], strict=False)):
        return None
    table = np.zeros(256, dtype=np.float32)
    for s, v in got.items():
        table[s] = v
    table.setflags(write=False)
    return table


def _nearest_square(occ: np.ndarray, rad: int) -> np.ndarray:
    """min(i^2 + j^2) over the occupied cells within rad rows (i) and rad columns (j) of each
    cell, as uint8; 3 rad^2 + 1 or more where there is none. Separable: the nearest along
    the row first (j^2), then i^2 + that, minimised along the column.

    The rows are laid end to end with rad cells of "none" after each, so every shift is one
    operation on a contiguous array (a shift by up to rad cells reads the padding, never
    the next row): four times faster than the same shifts on 2-D slices."""
    h, w = occ.shape
    stride = w + rad
    none = np.uint8(3 * rad * rad + 1)
    start = np.full((h, stride), none, dtype=np.uint8)
    np.multiply(~occ, none, out=start[:, :w])
    a = start.reshape(-1)
    e = a.copy()
    tmp = np.empty_like(a)
    for j in range(1, rad + 1):
        jj = np.uint8(j * j)
        np.add(a[:-j], jj, out=tmp[:-j])
        np.minimum(e[j:], tmp[:-j], out=e[j:])
        np.add(a[j:], jj, out=tmp[:-j])
        np.minimum(e[:-j], tmp[:-j], out=e[:-j])
    s = e.copy()
    for i in range(1, rad + 1):
        ii, k = np.uint8(i * i), i * stride
        if k >= s.size:
            break
        np.add(e[:-k], ii, out=tmp[:-k])
        np.minimum(s[k:], tmp[:-k], out=s[k:])
        np.add(e[k:], ii, out=tmp[:-k])
        np.minimum(s[:-k], tmp[:-k], out=s[:-k])
    return s.reshape(h, stride)[:, :w]


def _nearest(coord: np.ndarray, origin: float, res: float, n: int) -> np.ndarray:
    """Index along one axis of the cell under each coordinate, clamped to the field."""
    u = np.subtract(coord, origin)
    u /= res
    i = u.astype(np.int64)
    np.maximum(i, 0, out=i)
    np.minimum(i, n - 1, out=i)
    return i


def _between(coord: np.ndarray, origin: float, res: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Along one axis: the index of the cell centre at or before each coordinate, and the
    fraction of the way to the next one (clamped so both cells lie in the field)."""
    u = np.subtract(coord, origin)
    u /= res
    u -= 0.5
    np.maximum(u, 0.0, out=u)
    np.minimum(u, n - 1.001, out=u)
    i = u.astype(np.int64)
    return i, np.subtract(u, i, out=u)


def _lookup(field: Field, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The value of the cell under each point (clamped to the field's edge)."""
    n_r, n_c = field.values.shape
    res = field.resolution_m
    r = _nearest(y, field.y0_m, res, n_r)
    r *= n_c
    r += _nearest(x, field.x0_m, res, n_c)
    return field.values.reshape(-1)[r]  # one gather by flat index


def _blend(m: np.ndarray, i00: np.ndarray, n_c: int, fu: np.ndarray, fv: np.ndarray) -> np.ndarray:
    """(1 - fv) * ((1 - fu) * m00 + fu * m01) + fv * ((1 - fu) * m10 + fu * m11) with the
    corners m00 = m[i00], m01 = m[i00 + 1], m10 = m[i00 + n_c], m11 = m[i00 + n_c + 1]: the
    same operations on the same values, in few temporaries (fu and fv may broadcast). The
    other three corners are the same gather from ``m`` shifted (a view), so no index array
    is made for them; every index stays inside ``m`` (the fractions are clamped so that
    both cells of each axis lie in the field)."""
    gu = np.subtract(1.0, fu)
    top = np.multiply(gu, m.take(i00))
    top += np.multiply(fu, m[1:].take(i00))
    bottom = np.multiply(gu, m[n_c:].take(i00))
    bottom += np.multiply(fu, m[n_c + 1 :].take(i00))
    top *= np.subtract(1.0, fv)
    bottom *= fv
    top += bottom
    return top


def _bilinear(field: Field, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The field's value, interpolated between cell centres."""
    n_r, n_c = field.values.shape
    res = field.resolution_m
    c, fu = _between(x, field.x0_m, res, n_c)
    r, fv = _between(y, field.y0_m, res, n_r)
    r *= n_c
    r += c
    return _blend(field.flat64, r, n_c, fu, fv)


@functools.lru_cache(maxsize=64)
def _candidates(
    half_xy: float, step_xy: float, half_yaw: float, step_yaw: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Yaw steps, the offsets along one axis, and the (x, y) offsets of the square of
    candidates as np.meshgrid gives them, flattened: the same for every keyframe, so made
    once. Read-only."""
    yaws = np.arange(-half_yaw, half_yaw + 1e-9, step_yaw)
    offs = np.arange(-half_xy, half_xy + 1e-9, step_xy)
    ox, oy = (a.reshape(-1) for a in np.meshgrid(offs, offs))
    for a in (yaws, offs, ox, oy):
        a.setflags(write=False)
    return yaws, offs, ox, oy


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
    """Best pose on a grid of candidates around ``centre`` (mean field minus the prior).

    Candidate (yaw, i, j) puts point k at x = centre_x + offs[j] + (rotated point k)_x and
    y = centre_y + offs[i] + (rotated point k)_y: x does not depend on i, nor y on j, so
    each axis's cell index (and fraction) is worked out once per (yaw, offset, point) and
    only the gathers run over every (yaw, i, j, point). Both axes go through each step
    together, as one (2, yaw, offset, point) array: the same operations on the same
    numbers as axis by axis, in half the calls."""
    steps, offs, ox, oy = _candidates(half_xy, step_xy, half_yaw, step_yaw)
    yaws = centre[2] + steps
    ct, st = np.cos(yaws), np.sin(yaws)
    # (rotated point)_x = ct sx - st sy = ct sx + (-st) sy, exactly; _y = st sx + ct sy
    rot = np.multiply(np.array((ct, st))[:, :, None], sx)  # (axis, yaw, k)
    rot += np.array((np.negative(st), ct))[:, :, None] * sy
    at = np.array((offs + centre[0], offs + centre[1]))  # (axis, offset)
    w = at[:, None, :, None] + rot[:, :, None, :]  # (axis, yaw, offset, k)
    n_r, n_c = field.values.shape
    res = field.resolution_m
    origin = np.array((field.x0_m, field.y0_m))[:, None, None, None]
    u = np.subtract(w, origin, out=w)
    u /= res
    _, n_yaw, n_off, n = u.shape
    if smooth:  # as _between, both axes at once
        u -= 0.5
        np.maximum(u, 0.0, out=u)
        np.minimum(u[0], n_c - 1.001, out=u[0])
        np.minimum(u[1], n_r - 1.001, out=u[1])
        cell = u.astype(np.int64)
        frac = np.subtract(u, cell, out=u)
        cell[1] *= n_c
        i00 = cell[1][:, :, None, :] + cell[0][:, None, :, :]  # (yaw, i, j, k)
        val = _blend(field.flat64, i00, n_c, frac[0][:, None, :, :], frac[1][:, :, None, :])
    else:  # as _nearest; the float32 values: the mean below sums them in float32, as always
        cell = u.astype(np.int64)
        np.maximum(cell, 0, out=cell)
        np.minimum(cell[0], n_c - 1, out=cell[0])
        np.minimum(cell[1], n_r - 1, out=cell[1])
        cell[1] *= n_c
        val = field.values.reshape(-1).take(cell[1][:, :, None, :] + cell[0][:, None, :, :])
    val = val.reshape(n_yaw, n_off * n_off, n)  # candidate i * n_off + j, as meshgrid's order
    dx, dy = ox + centre[0], oy + centre[1]
    ex, ey = dx - predicted.x_m, dy - predicted.y_m
    eyaw = np.array([wrap_angle(a - predicted.yaw_rad) for a in yaws.tolist()])
    prior = 0.5 * (
        (ex**2 + ey**2)[None, :] / p.prior_xy_m**2 + (eyaw[:, None] / p.prior_yaw_rad) ** 2
    )
    # val.mean(axis=2), as numpy's mean computes it, without its Python wrapper
    mean = np.add.reduce(val, axis=2)
    np.true_divide(mean, np.intp(n), out=mean, casting="unsafe")
    i_yaw, i_xy = np.unravel_index(np.argmax(mean - p.prior_weight * prior), prior.shape)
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
