"""A* on a synthetic map: through the door, clear of the frames, only through known floor."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.control.navigation.planner import PlanParams, clearance_cells, plan_path

RADIUS = 0.255  # waffle_pi footprint radius


def _two_rooms(door_m: float = 0.9, known: bool = True) -> OccupancyGrid:
    """Rooms x 0..4 and 4.1..8, y 0..3, joined by a door in the x=4 wall centred at y=1.5."""
    grid = OccupancyGrid()
    grid.ensure(-0.5, -0.5, 8.5, 3.5)
    xs, ys = grid.cell_centres()
    gx, gy = np.meshgrid(xs, ys)
    inside = (gx > 0) & (gx < 8) & (gy > 0) & (gy < 3)
    wall = (gx > 4.0) & (gx < 4.1) & (np.abs(gy - 1.5) > door_m / 2)
    outer = ~inside & (gx > -0.1) & (gx < 8.1) & (gy > -0.1) & (gy < 3.1)
    lo = grid.logodds
    lo[inside & ~wall] = -3.0 if known else 0.0
    lo[wall | outer] = 3.0
    if not known:
        lo[inside & ~wall & (gx < 4.0)] = -3.0
    return grid


def _min_clearance(grid: OccupancyGrid, path: list[tuple[float, float]]) -> float:
    occ = np.argwhere(grid.occupied())
    xs, ys = grid.cell_centres()
    wx, wy = xs[occ[:, 1]], ys[occ[:, 0]]
    return min(float(np.min(np.hypot(wx - x, wy - y))) for x, y in path)


def test_path_goes_through_the_door_and_keeps_clear() -> None:
    grid = _two_rooms()
    path = plan_path(grid, (1.0, 2.5), (7.0, 0.5), RADIUS)
    assert path is not None
    assert path[0] == (1.0, 2.5) and path[-1] == (7.0, 0.5)
    crossing = [y for x, y in path if 3.95 < x < 4.15]
    assert crossing and all(abs(y - 1.5) < 0.2 for y in crossing)  # the middle of the door
    assert _min_clearance(grid, path[1:-1]) >= RADIUS - 0.03
    steps = [math.dist(a, b) for a, b in zip(path, path[1:], strict=False)]
    assert max(steps) < 0.08  # a connected chain of neighbouring cells
    assert 6.3 < sum(steps) < 7.5  # the straight lines via the door are 6.32 m


def test_no_way_when_the_door_is_too_narrow_for_the_body() -> None:
    assert plan_path(_two_rooms(door_m=0.4), (1.0, 2.5), (7.0, 0.5), RADIUS) is None
    assert plan_path(_two_rooms(door_m=0.4), (1.0, 2.5), (3.0, 0.5), RADIUS) is not None


def test_unknown_space_is_never_entered() -> None:
    assert plan_path(_two_rooms(known=False), (1.0, 2.5), (7.0, 0.5), RADIUS) is None


def test_a_live_obstacle_forces_the_other_way_or_none() -> None:
    grid = _two_rooms()
    blocker = np.array([[4.05, 1.5 + dy] for dy in np.linspace(-0.45, 0.45, 19)])
    assert plan_path(grid, (1.0, 2.5), (7.0, 0.5), RADIUS, extra_blocked=blocker) is None


def test_start_next_to_a_wall_snaps_out() -> None:
    grid = _two_rooms()
    path = plan_path(grid, (0.1, 0.1), (2.0, 1.5), RADIUS, PlanParams(snap_m=0.35))
    assert path is not None and path[-1] == (2.0, 1.5)


@pytest.mark.parametrize("n", [1, 5])
def test_clearance_is_a_distance_in_cells(n: int) -> None:
    blocked = np.zeros((21, 21), dtype=bool)
    blocked[10, 10] = True
    d = clearance_cells(blocked, 8)
    assert d[10, 10] == 0 and d[10, 10 + n] == pytest.approx(n)
    assert d[10 + n, 10 + n] == pytest.approx(n * math.sqrt(2))
    assert d.max() == pytest.approx(9.0)
