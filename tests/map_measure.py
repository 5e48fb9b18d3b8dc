"""Truth-side measures of the robot's own map, for the mapping tests and the README figures.

They use the world file and the simulator's true trail, which the control layer never sees.
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.control.mapping.slam import compose, inverse
from nlnav_cli.sim.interfaces import Pose2D, wrap_angle
from nlnav_cli.sim.world import World


def pose_error(estimate: Pose2D, true_world: Pose2D, start_world: Pose2D) -> tuple[float, float]:
    """(metres, degrees) between a map-frame estimate and the true pose (map = start frame)."""
    t = compose(inverse(start_world), true_world)
    return (
        math.hypot(estimate.x_m - t.x_m, estimate.y_m - t.y_m),
        abs(math.degrees(wrap_angle(estimate.yaw_rad - t.yaw_rad))),
    )


def _inside(rects: np.ndarray, x: np.ndarray, y: np.ndarray, margin: float) -> np.ndarray:
    x0, y0, x1, y1 = (rects[:, i][None, :] for i in range(4))
    xs, ys = x[:, None], y[:, None]
    return np.any((xs > x0 - margin) & (xs < x1 + margin) & (ys > y0 - margin) & (ys < y1 + margin),
                  axis=1)  # fmt: skip


def wall_surface_points(world: World, step_m: float = 0.05) -> np.ndarray:
    """Points on the faces of the wall boxes that look onto free space (world frame)."""
    free = np.array(world.free_rects())
    pts = []
    for x0, y0, x1, y1 in world.wall_boxes:
        for (ax, ay), (bx, by), (nx, ny) in [
            ((x0, y0), (x1, y0), (0, -1)), ((x1, y0), (x1, y1), (1, 0)),
            ((x1, y1), (x0, y1), (0, 1)), ((x0, y1), (x0, y0), (-1, 0)),
        ]:  # fmt: skip
            n = max(2, int(math.hypot(bx - ax, by - ay) / step_m) + 1)
            f = np.linspace(0.0, 1.0, n)
            px, py = ax + f * (bx - ax), ay + f * (by - ay)
            faces = _inside(free, px + 0.03 * nx, py + 0.03 * ny, -0.005)
            pts.append(np.stack([px[faces], py[faces]], axis=1))
    return np.concatenate(pts)


def _visible(boxes: np.ndarray, origin: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """Segments origin->target that cross no wall box (slab test, boxes shrunk by 1 cm)."""
    b = boxes + np.array([0.01, 0.01, -0.01, -0.01])
    d = targets - origin  # (n, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        tx0 = (b[None, :, 0] - origin[0]) / d[:, None, 0]
        tx1 = (b[None, :, 2] - origin[0]) / d[:, None, 0]
        ty0 = (b[None, :, 1] - origin[1]) / d[:, None, 1]
        ty1 = (b[None, :, 3] - origin[1]) / d[:, None, 1]
    tmin = np.maximum(np.minimum(tx0, tx1), np.minimum(ty0, ty1))
    tmax = np.minimum(np.maximum(tx0, tx1), np.maximum(ty0, ty1))
    hit = (tmax >= np.maximum(tmin, 0.0)) & (tmin <= 1.0)
    return ~np.any(np.nan_to_num(hit, nan=False), axis=1)


def map_coverage(
    grid: OccupancyGrid,
    world: World,
    start_world: Pose2D,
    true_trail: list[tuple[float, float]],
    radius_m: float = 3.0,
) -> dict[str, float]:
    """Share of true wall surface points near the trail that have an occupied cell within a cell.

    ``near``: within radius_m of the trail; ``seen``: also in line of sight from it.
    ``free_outside``: free map cells farther than one cell from every free rectangle.
    """
    walls = wall_surface_points(world)
    trail = np.asarray(true_trail)[:: max(1, len(true_trail) // 400)]
    boxes = np.array(world.wall_boxes)
    near = np.zeros(len(walls), dtype=bool)
    seen = np.zeros(len(walls), dtype=bool)
    for o in trail:
        close = np.hypot(walls[:, 0] - o[0], walls[:, 1] - o[1]) < radius_m
        near |= close
        idx = np.flatnonzero(close & ~seen)
        if len(idx):
            seen[idx[_visible(boxes, o, walls[idx])]] = True
    inv = inverse(start_world)
    c, s = math.cos(inv.yaw_rad), math.sin(inv.yaw_rad)
    mx = inv.x_m + c * walls[:, 0] - s * walls[:, 1]
    my = inv.y_m + s * walls[:, 0] + c * walls[:, 1]
    occ = np.pad(grid.occupied(), 1)
    r, col = grid.to_cell(mx, my)
    covered = np.zeros(len(walls), dtype=bool)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            rr = np.clip(r + 1 + dr, 0, occ.shape[0] - 1)
            cc = np.clip(col + 1 + dc, 0, occ.shape[1] - 1)
            covered |= occ[rr, cc]
    xs, ys = grid.cell_centres()
    fr, fc = np.nonzero(grid.free())
    st = start_world
    c2, s2 = math.cos(st.yaw_rad), math.sin(st.yaw_rad)
    wx = st.x_m + c2 * xs[fc] - s2 * ys[fr]
    wy = st.y_m + s2 * xs[fc] + c2 * ys[fr]
    outside = ~_inside(np.array(world.free_rects()), wx, wy, grid.resolution_m)
    return {
        "near": float(covered[near].mean()) if near.any() else 0.0,
        "seen": float(covered[seen].mean()) if seen.any() else 0.0,
        "n_seen": float(seen.sum()),
        "free_outside": float(outside.sum()),
        "free_cells": float(len(fr)),
    }
