"""Exact horizontal ray casts against the scene's static bodies, in numpy.

Everything static in a scene is an upright prism standing on the floor: walls and
boxes are axis-aligned boxes, the rest are cylinders. A horizontal ray meets such a
body exactly where its 2-D ray meets the footprint, so one sweep is a slab test per
(beam, box) and a quadratic per (beam, cylinder): some 30 array operations instead of
pybullet's convex cast per beam and body, which cost more than the physics itself.
The scene registers every static body here as it creates it, so the physics and the
lidar share one geometry; tests compare the result with pybullet's ``rayTestBatch``.
"""

from __future__ import annotations

import math
from collections.abc import Hashable

import numpy as np

_TINY = 1e-12  # direction components closer to zero than this are treated as this


class PrismCaster:
    """The static prisms of one scene, each under a key (its body id, or (body, part))."""

    def __init__(self) -> None:
        self._boxes: dict[Hashable, tuple[float, ...]] = {}
        self._cylinders: dict[Hashable, tuple[float, ...]] = {}
        self._arrays: tuple[np.ndarray, np.ndarray] | None = None

    def __len__(self) -> int:
        return len(self._boxes) + len(self._cylinders)

    def add_box(
        self, key: Hashable, x0: float, y0: float, x1: float, y1: float, top_z: float
    ) -> None:
        self._boxes[key] = (min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1), top_z)
        self._arrays = None

    def add_cylinder(self, key: Hashable, x: float, y: float, radius: float, top_z: float) -> None:
        self._cylinders[key] = (x, y, radius, top_z)
        self._arrays = None

    def remove(self, key: Hashable) -> None:
        self._boxes.pop(key, None)
        self._cylinders.pop(key, None)
        self._arrays = None

    def _built(self) -> tuple[np.ndarray, np.ndarray]:
        if self._arrays is None:
            self._arrays = (
                np.array(list(self._boxes.values()), dtype=np.float64).reshape(-1, 5),
                np.array(list(self._cylinders.values()), dtype=np.float64).reshape(-1, 4),
            )
        return self._arrays

    def clearance(self, x_m: float, y_m: float) -> float:
        """Distance in the plane from (x, y) to the nearest prism's footprint (0 inside one,
        inf with none): what the robot's body may travel before it could touch anything."""
        boxes, cyls = self._built()
        best = math.inf
        if len(boxes):
            gx = np.maximum(np.maximum(boxes[:, 0] - x_m, x_m - boxes[:, 2]), 0.0)
            gy = np.maximum(np.maximum(boxes[:, 1] - y_m, y_m - boxes[:, 3]), 0.0)
            best = math.sqrt(float(np.min(gx * gx + gy * gy)))
        if len(cyls):
            d = np.hypot(cyls[:, 0] - x_m, cyls[:, 1] - y_m) - cyls[:, 2]
            best = min(best, max(float(np.min(d)), 0.0))
        return best

    def cast(
        self, x_m: float, y_m: float, z_m: float, dx: np.ndarray, dy: np.ndarray, max_m: float
    ) -> np.ndarray:
        """Distance along each unit direction (dx, dy) from (x, y) at height z to the first
        surface within ``max_m``; ``np.inf`` where there is none."""
        all_boxes, all_cyls = self._built()
        best = np.empty(dx.shape)
        best.fill(np.inf)  # np.full without its wrapper (once a sweep)
        # only boxes taller than the beams and within range of the origin can be hit
        gap_x = np.maximum(np.maximum(all_boxes[:, 0] - x_m, x_m - all_boxes[:, 2]), 0.0)
        gap_y = np.maximum(np.maximum(all_boxes[:, 1] - y_m, y_m - all_boxes[:, 3]), 0.0)
        near = (gap_x * gap_x + gap_y * gap_y <= max_m * max_m) & (all_boxes[:, 4] > z_m)
        # One row per body, one column per beam: the minimum over bodies is then a reduction
        # down the rows, which numpy does at full speed (across a short inner axis it crawls).
        boxes = all_boxes[near].T[:, :, None]
        if boxes.shape[1]:
            ddx = np.where(np.abs(dx) < _TINY, _TINY, dx)
            ddy = np.where(np.abs(dy) < _TINY, _TINY, dy)
            tx0 = (boxes[0] - x_m) / ddx
            tx1 = (boxes[2] - x_m) / ddx
            ty0 = (boxes[1] - y_m) / ddy
            ty1 = (boxes[3] - y_m) / ddy
            t_in = np.maximum(np.minimum(tx0, tx1), np.minimum(ty0, ty1))
            t_out = np.minimum(np.maximum(tx0, tx1), np.maximum(ty0, ty1))
            # entering in front of the origin; a ray starting inside a box hits it at once
            t = np.maximum(t_in, 0.0)
            t[t_out < t] = np.inf
            np.minimum(best, np.minimum.reduce(t, axis=0), out=best)
        # (a world without cylinders, the usual case, skips even their height test)
        cyls = all_cyls[all_cyls[:, 3] > z_m].T[:, :, None] if len(all_cyls) else all_cyls.T
        if cyls.shape[1]:
            ox = x_m - cyls[0]
            oy = y_m - cyls[1]
            b = dx * ox + dy * oy
            c = ox * ox + oy * oy - cyls[2] ** 2
            disc = b * b - c
            with np.errstate(invalid="ignore"):
                root = np.sqrt(disc)
            t_near = -b - root
            t_far = -b + root
            t = np.where(c <= 0.0, 0.0, t_near)  # the origin inside: hit at once
            t[(disc < 0.0) | (t_far < 0.0)] = np.inf
            np.minimum(best, np.minimum.reduce(t, axis=0), out=best)
        best[best > max_m] = np.inf
        return best
