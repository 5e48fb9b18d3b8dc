"""Pure scan geometry: what the lidar says about walls, openings and the way ahead.

Everything here works on one ``Scan`` and numbers, so it is unit-tested on
hand-built scans. Frames: the *base* frame has x forward and y left of the
wheel axle; the *axis* frame is the base frame rotated so that x runs along
the hallway's axis (``rel_yaw_rad`` = robot heading minus axis heading).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from nlnav_cli.sim.interfaces import RobotLimits, Scan, beam_angles

FAR_M = 10.0  # stands in for "no return" in statistics


def median(values: np.ndarray) -> float:
    """``float(np.median(values))`` of a 1-D array of finite numbers, bit for bit, without
    np.median's generic machinery (about 30 us a call; the controller takes several a sweep).
    The middle element, or the mean of the middle two, of a partition."""
    n = values.size
    if n == 0:
        return math.nan
    k = n // 2
    part = values.copy()  # np.partition's own first step, without its wrapper
    if n % 2:
        part.partition(k)
        return float(part[k])
    part.partition((k - 1, k))
    return float((part[k - 1] + part[k]) / 2.0)


def beam_trig(scan: Scan) -> tuple[np.ndarray, np.ndarray]:
    """cos and sin of every beam's direction (read-only), computed once per sweep layout."""
    return _trig(len(scan.ranges_m), scan.angle_min_rad, scan.angle_increment_rad)


@functools.lru_cache(maxsize=16)
def _trig(n_beams: int, angle_min_rad: float, angle_increment_rad: float) -> tuple[np.ndarray, ...]:
    a = beam_angles(n_beams, angle_min_rad, angle_increment_rad)
    cos, sin = np.cos(a), np.sin(a)
    cos.setflags(write=False)
    sin.setflags(write=False)
    return cos, sin


def base_points(scan: Scan, limits: RobotLimits) -> tuple[np.ndarray, np.ndarray]:
    """Hit points (x, y) in the base frame; beams with no return are left out."""
    r = np.asarray(scan.ranges_m, dtype=float)
    cos, sin = beam_trig(scan)
    ok = np.isfinite(r) & (r >= scan.range_min_m)
    hit = r[ok]
    x = limits.lidar_offset_x_m + hit * cos[ok]
    y = limits.lidar_offset_y_m + hit * sin[ok]
    return x, y


def to_axis(x: np.ndarray, y: np.ndarray, rel_yaw_rad: float) -> tuple[np.ndarray, np.ndarray]:
    """Rotate base-frame points into the axis frame."""
    c, s = math.cos(rel_yaw_rad), math.sin(rel_yaw_rad)
    return c * x - s * y, s * x + c * y


def side_distance(scan: Scan, side: str, half_window_deg: float, rel_yaw_rad: float = 0.0) -> float:
    """Median perpendicular distance to the side over beams within +-half_window of 90 degrees.

    The median of many beams ignores a few dropped or stray returns; beams with
    no return count as far. ``rel_yaw_rad`` turns the window so it looks square
    to the hallway even when the robot is a little askew.
    """
    sign = 1.0 if side == "left" else -1.0
    r = np.asarray(scan.ranges_m, dtype=float)
    a = scan.angles_rad()
    centre = sign * math.pi / 2 - rel_yaw_rad
    d = np.mod(a - centre + math.pi, 2.0 * math.pi) - math.pi
    sel = np.abs(d) <= math.radians(half_window_deg) + 1e-9
    if not _COUNT(sel):
        return FAR_M
    rw = r[sel]
    rs = np.where(np.isfinite(rw) & (rw >= scan.range_min_m), rw, FAR_M)
    perp = rs * np.cos(d[sel])
    return median(perp)


def front_gap(x: np.ndarray, y: np.ndarray, limits: RobotLimits, margin_m: float) -> float:
    """Free distance ahead of the bumper inside the swept rectangle (body width + margins)."""
    half = limits.half_width_m + margin_m
    sel = (x > limits.half_length_m - 0.02) & (np.abs(y) <= half)
    # the reduction's own `where` and `initial`: no copy of the lane's points (the front
    # guard runs every sweep); a lane with no point in it leaves the initial, "far"
    near = float(_MIN(x, initial=math.inf, where=sel))
    return FAR_M if near == math.inf else near - limits.half_length_m


def wall_direction(
    ax: np.ndarray, ay: np.ndarray, side: str, near_m: float, span_m: float = 1.2
) -> tuple[float, int] | None:
    """Angle (rad, axis frame) of the side wall near the robot, by a trimmed line fit.

    Uses points within ``span_m`` fore and aft whose lateral distance is within
    0.25 m of the wall line ``near_m``; returns (angle, n points) or None.
    """
    lat = ay if side == "left" else -ay  # sign * ay
    return wall_fit(ax, ay, lat, (np.abs(ax) <= span_m) & (lat > 0.05), near_m)


def wall_fit(
    ax: np.ndarray, ay: np.ndarray, lat: np.ndarray, window: np.ndarray, near_m: float
) -> tuple[float, int] | None:
    """``wall_direction`` with the side's lateral distances ``lat`` and its window (the span
    fore and aft, on that side) given: the hall follower has them at hand every sweep."""
    sel = window & (np.abs(lat - near_m) <= 0.25)
    if _COUNT(sel) < 12:
        return None
    px, py = ax[sel], ay[sel]
    slope, icpt = _line_fit(px, py)
    res = np.abs(py - (slope * px + icpt))
    for _ in range(2):  # drop the worst quarter (box faces, jambs), refit
        k = int(0.75 * (res.size - 1))
        cut = res.copy()
        cut.partition(k)
        keep = res <= float(cut[k]) + 0.01
        n_keep = _COUNT(keep)
        # Too few left, or none dropped: the points stay, and so does their fit (a refit
        # of the same points is the same fit; a clean wall keeps every point at once).
        if n_keep < 10 or n_keep == res.size:
            break
        px, py = px[keep], py[keep]
        slope, icpt = _line_fit(px, py)
        res = np.abs(py - (slope * px + icpt))
    if float(_MAX(px)) - float(_MIN(px)) < 0.6:
        return None
    rms = math.sqrt(float(np.dot(res, res)) / res.size)  # |res|: the same squares
    if rms > 0.03:  # not a straight wall (an arc of a cylinder, a jamb and a box)
        return None
    return math.atan(slope), int(px.size)


# The reductions called straight, not through ndarray.sum / np.min and their wrappers:
# the same pairwise sums and extrema, for a fraction of the dispatch (they run dozens of
# times a sweep on arrays of a few hundred points, where the dispatch is most of the cost).
_SUM = np.add.reduce
_MIN = np.minimum.reduce
_MAX = np.maximum.reduce
_COUNT = np.count_nonzero


def _line_fit(px: np.ndarray, py: np.ndarray) -> tuple[float, float]:
    """Least-squares y = slope * x + icpt (closed form: this runs on every sweep)."""
    n = px.size  # sum / n: the mean without np.mean's per-call overhead (runs 5x a sweep)
    mx, my = float(_SUM(px)) / n, float(_SUM(py)) / n
    dx = px - mx
    den = float(np.dot(dx, dx))
    slope = float(np.dot(dx, py - my)) / den if den > 1e-12 else 0.0
    return slope, my - slope * mx
