"""The LDS-01 laser scanner: 360 beams cast against the scene's bodies, with optional noise
and dropout.

The sweep is cast by ``raycast.PrismCaster`` (exact, in numpy); ``bullet_cast`` casts the
same beams with pybullet's ``rayTestBatch``, the reference the tests hold it to.
"""

from __future__ import annotations

import math

import numpy as np

from nlnav_cli.sim.bullet import p
from nlnav_cli.sim.raycast import PrismCaster

BEAMS = 360
RANGE_MIN_M = 0.12
RANGE_MAX_M = 3.5


class Lidar:
    """Casts one sweep at a time from the base_scan pose. The robot's own body is masked out
    by collision group, so rays start at the scanner itself: something nearer than the
    minimum range is "no return", as on the real sensor, never a reading from beyond it."""

    def __init__(self, client: int, ray_mask: int, prisms: PrismCaster) -> None:
        self._client = client
        self._mask = ray_mask
        self._prisms = prisms
        angles = np.radians(np.arange(BEAMS, dtype=np.float64))
        self._cos = np.cos(angles)
        self._sin = np.sin(angles)

    def _directions(self, yaw_rad: float) -> tuple[np.ndarray, np.ndarray]:
        c, s = math.cos(yaw_rad), math.sin(yaw_rad)
        return c * self._cos - s * self._sin, s * self._cos + c * self._sin

    def cast(self, x_m: float, y_m: float, z_m: float, yaw_rad: float) -> np.ndarray:
        """True ranges (metres, math.inf for no return) for beams i = i degrees CCW from forward."""
        dx, dy = self._directions(yaw_rad)
        ranges = self._prisms.cast(x_m, y_m, z_m, dx, dy, RANGE_MAX_M)
        ranges[ranges < RANGE_MIN_M] = math.inf
        return ranges

    def bullet_cast(self, x_m: float, y_m: float, z_m: float, yaw_rad: float) -> np.ndarray:
        """The same sweep by pybullet's ray test against the physics bodies (the reference)."""
        dx, dy = self._directions(yaw_rad)
        origin = np.array([x_m, y_m, z_m])
        dirs = np.stack([dx, dy, np.zeros(BEAMS)], axis=1)
        starts = np.broadcast_to(origin, dirs.shape)
        ends = origin + RANGE_MAX_M * dirs
        hits = p.rayTestBatch(
            starts,  # arrays convert faster than lists of lists
            ends,
            collisionFilterMask=self._mask,
            physicsClientId=self._client,
        )
        frac = np.fromiter((h[2] if h[0] >= 0 else 2.0 for h in hits), np.float64, BEAMS)
        ranges = frac * RANGE_MAX_M
        ranges[(frac > 1.0) | (ranges < RANGE_MIN_M)] = math.inf
        return ranges


def corrupt(
    ranges_m: np.ndarray, noise_m: float, dropout: float, rng: np.random.Generator
) -> np.ndarray:
    """Add Gaussian noise and drop beams; out-of-range readings become "no return" (inf)."""
    out = ranges_m.copy()
    if noise_m > 0.0:
        out = out + rng.normal(0.0, noise_m, size=out.shape)
    if dropout > 0.0:
        out[rng.random(out.shape) < dropout] = math.inf
    out[(out < RANGE_MIN_M) | (out > RANGE_MAX_M)] = math.inf
    return out
