"""The mapping layer's speed work is bit-identical: the grid update and the matcher's field
lookups give exactly what the straightforward versions (kept here as references) give."""

from __future__ import annotations

import math

import numpy as np
import pytest
from map_synth import cast, room_with_features

from nlnav_cli.control.mapping import scan_match
from nlnav_cli.control.mapping.grid import (
    GridParams,
    OccupancyGrid,
    _no_return_clearance,
    integrate_all,
)
from nlnav_cli.control.mapping.scan_match import Field, MatchParams, likelihood_field
from nlnav_cli.sim.interfaces import Pose2D, wrap_angle

ANGLES = np.radians(np.arange(360.0))


def reference_integrate(
    grid: OccupancyGrid, sensor: Pose2D, ranges_m: np.ndarray, *, rmin: float, rmax: float
) -> None:
    """OccupancyGrid.integrate as it was before the speed work (floor, boolean masks)."""
    r_all = np.asarray(ranges_m, dtype=np.float64)
    a_all = ANGLES + sensor.yaw_rad
    hit = np.isfinite(r_all) & (r_all >= rmin) & (r_all < rmax)
    if not hit.any():
        return
    clear = _no_return_clearance(r_all, hit, grid.params.no_return_clear_m)
    cos_all, sin_all = np.cos(a_all), np.sin(a_all)
    ex = sensor.x_m + r_all[hit] * cos_all[hit]
    ey = sensor.y_m + r_all[hit] * sin_all[hit]
    reach = max(float(r_all[hit].max()), float(clear.max())) + 0.1
    grid.ensure(sensor.x_m - reach, sensor.y_m - reach, sensor.x_m + reach, sensor.y_m + reach)
    res = grid.resolution_m
    ray = np.where(hit, r_all - 0.75 * res, clear)
    use = ray > 0.0
    ray, cos_a, sin_a = ray[use], cos_all[use], sin_all[use]
    t = np.arange(0.0, float(ray.max()), res * grid.params.free_step_cells)
    counts = np.searchsorted(t, ray, side="left")
    beam = np.repeat(np.arange(ray.size), counts)
    at = t[np.arange(beam.size) - np.repeat(np.cumsum(counts) - counts, counts)]
    frow, fcol = grid.to_cell(sensor.x_m + at * cos_a[beam], sensor.y_m + at * sin_a[beam])
    hrow, hcol = grid.to_cell(ex, ey)
    r0 = min(int(frow.min(initial=hrow.min())), int(hrow.min()))
    c0 = min(int(fcol.min(initial=hcol.min())), int(hcol.min()))
    r1 = max(int(frow.max(initial=hrow.max())), int(hrow.max())) + 1
    c1 = max(int(fcol.max(initial=hcol.max())), int(hcol.max())) + 1
    w = c1 - c0
    miss = np.zeros((r1 - r0) * w, dtype=bool)
    miss[(frow - r0) * w + (fcol - c0)] = True
    hits = np.zeros((r1 - r0) * w, dtype=bool)
    hits[(hrow - r0) * w + (hcol - c0)] = True
    miss &= ~hits
    flat = grid.logodds[r0:r1, c0:c1].reshape(-1)
    flat[miss] += grid.params.miss_logodds
    flat[hits] += grid.params.hit_logodds
    c = grid.params.clamp_logodds
    np.clip(flat, -c, c, out=flat)
    grid.logodds[r0:r1, c0:c1] = flat.reshape(r1 - r0, w)


def reference_lookup(field: Field, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    n_r, n_c = field.values.shape
    c = np.clip(((x - field.x0_m) / field.resolution_m).astype(np.int64), 0, n_c - 1)
    r = np.clip(((y - field.y0_m) / field.resolution_m).astype(np.int64), 0, n_r - 1)
    return field.values[r, c]


def reference_bilinear(field: Field, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    res = field.resolution_m
    n_r, n_c = field.values.shape
    u = np.clip((x - field.x0_m) / res - 0.5, 0.0, n_c - 1.001)
    v = np.clip((y - field.y0_m) / res - 0.5, 0.0, n_r - 1.001)
    c, r = u.astype(np.int64), v.astype(np.int64)
    fu, fv = u - c, v - r
    m = field.values
    m00, m01, m10, m11 = m[r, c], m[r, c + 1], m[r + 1, c], m[r + 1, c + 1]
    return (1 - fv) * ((1 - fu) * m00 + fu * m01) + fv * ((1 - fu) * m10 + fu * m11)


def reference_search(
    field: Field, sx: np.ndarray, sy: np.ndarray, centre: tuple[float, float, float],
    predicted: Pose2D, half_xy: float, step_xy: float, half_yaw: float, step_yaw: float,
    smooth: bool, p: MatchParams,
) -> tuple[float, float, float]:  # fmt: skip
    yaws = centre[2] + np.arange(-half_yaw, half_yaw + 1e-9, step_yaw)
    offs = np.arange(-half_xy, half_xy + 1e-9, step_xy)
    dx, dy = (a.reshape(-1) + c for a, c in zip(np.meshgrid(offs, offs), centre[:2], strict=True))
    ct, st = np.cos(yaws)[:, None], np.sin(yaws)[:, None]
    wx = dx[None, :, None] + (ct * sx - st * sy)[:, None, :]
    wy = dy[None, :, None] + (st * sx + ct * sy)[:, None, :]
    val = reference_bilinear(field, wx, wy) if smooth else reference_lookup(field, wx, wy)
    ex, ey = dx - predicted.x_m, dy - predicted.y_m
    eyaw = np.array([wrap_angle(a - predicted.yaw_rad) for a in yaws])
    prior = 0.5 * (
        (ex**2 + ey**2)[None, :] / p.prior_xy_m**2 + (eyaw[:, None] / p.prior_yaw_rad) ** 2
    )
    i_yaw, i_xy = np.unravel_index(
        np.argmax(val.mean(axis=2) - p.prior_weight * prior), prior.shape
    )
    return float(dx[i_xy]), float(dy[i_xy]), float(yaws[i_yaw])


def _scans(seed: int, n: int = 12) -> list[tuple[Pose2D, np.ndarray]]:
    """Noisy scans with dropout from poses around the synthetic room."""
    rng = np.random.default_rng(seed)
    walls = room_with_features()
    out = []
    for _ in range(n):
        pose = Pose2D(
            rng.uniform(-0.5, 4.5), rng.uniform(-1.0, 2.0), rng.uniform(-math.pi, math.pi)
        )
        r = cast(walls, pose) + rng.normal(0.0, 0.01, 360)
        r[rng.random(360) < 0.1] = np.inf
        r[r < 0.12] = np.inf
        out.append((pose, r))
    return out


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_integrate_is_bit_identical_to_the_reference(seed: int) -> None:
    coarse, fine = GridParams(), GridParams(resolution_m=0.025, free_step_cells=2.0)
    new = (OccupancyGrid(coarse), OccupancyGrid(fine))
    ref = (OccupancyGrid(coarse), OccupancyGrid(fine))
    alone = OccupancyGrid(fine)
    for pose, r in _scans(seed):
        integrate_all(new, pose, r, ANGLES, range_min_m=0.12, range_max_m=3.5)
        alone.integrate(pose, r, ANGLES, range_min_m=0.12, range_max_m=3.5)
        for g in ref:
            reference_integrate(g, pose, r, rmin=0.12, rmax=3.5)
    for a, b in [*zip(new, ref, strict=True), (alone, ref[1])]:
        assert a.logodds.shape == b.logodds.shape
        assert a.logodds.tobytes() == b.logodds.tobytes()
        assert (a.origin_x_m, a.origin_y_m) == (b.origin_x_m, b.origin_y_m)


def test_a_stored_map_beyond_the_clamp_is_clamped_on_load() -> None:
    """A stored map may hold log-odds beyond the clamp (a hand-made file): loading clamps
    every cell, so integrating (which touches only the cells a scan reaches) then gives
    what the reference (which clips the whole block) gives."""
    pose, r = _scans(3, 1)[0]
    src = OccupancyGrid()
    src.ensure(-3.0, -3.0, 7.0, 5.0)
    src.logodds[:] = 7.5
    new, ref = (OccupancyGrid.from_json(src.to_json()) for _ in range(2))
    c = new.params.clamp_logodds
    np.testing.assert_allclose(new.logodds, c, rtol=0.0, atol=0.0)
    new.integrate(pose, r, ANGLES, range_min_m=0.12, range_max_m=3.5)
    reference_integrate(ref, pose, r, rmin=0.12, rmax=3.5)
    assert new.logodds.tobytes() == ref.logodds.tobytes()


def test_field_lookups_and_search_are_bit_identical() -> None:
    grid = OccupancyGrid(GridParams(resolution_m=0.025, free_step_cells=2.0))
    scans = _scans(4)
    for pose, r in scans:
        grid.integrate(pose, r, ANGLES, range_min_m=0.12, range_max_m=3.5)
    p = MatchParams(field_radius_cells=6)
    rng = np.random.default_rng(5)
    for pose, _ in scans[:4]:
        field = likelihood_field(grid, pose, 4.2, p)
        x = pose.x_m + rng.uniform(-4.5, 4.5, (3, 5, 40))
        y = pose.y_m + rng.uniform(-4.5, 4.5, (3, 5, 40))
        assert np.array_equal(scan_match._lookup(field, x, y), reference_lookup(field, x, y))
        b_new, b_ref = scan_match._bilinear(field, x, y), reference_bilinear(field, x, y)
        assert b_new.dtype == b_ref.dtype and b_new.tobytes() == b_ref.tobytes()
        sx, sy = rng.uniform(-3.0, 3.0, 80), rng.uniform(-3.0, 3.0, 80)
        centre = (pose.x_m + 0.01, pose.y_m - 0.02, pose.yaw_rad + 0.01)
        for level in [(0.08, 0.04, math.radians(4.5), math.radians(1.5), False),
                      (0.02, 0.01, math.radians(0.75), math.radians(0.75), True),
                      (0.0, 1.0, math.radians(0.1875), math.radians(0.1875), True)]:  # fmt: skip
            args = (field, sx, sy, centre, pose, *level, p)
            assert scan_match._search(*args) == reference_search(*args)


@pytest.mark.parametrize("density", [0.0, 0.002, 0.03, 0.3])
def test_likelihood_field_by_sums_is_the_weighted_max(density: float) -> None:
    """The field by nearest i^2 + j^2 and a table equals the separable weighted max."""
    rng = np.random.default_rng(int(density * 1000))
    occ = rng.random((57, 83)) < density
    occ[:, :2] = occ[:, -2:] = False  # and some touching the edges
    occ[0, 40] = occ[-1, 3] = occ[20, 0] = occ[30, -1] = True
    for res, sigma, rad in [(0.025, 0.08, 6), (0.05, 0.08, 4)]:
        table = scan_match._square_table(res, sigma, rad)
        assert table is not None
        sums = scan_match._nearest_square(occ, rad)
        want = scan_match._weighted_max(occ, scan_match._weights(res, sigma, rad))
        assert table.take(sums.astype(np.intp)).tobytes() == want.tobytes()
