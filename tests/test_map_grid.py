"""The occupancy grid on synthetic scans: walls become occupied, the floor free, nothing beyond."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from map_synth import box_walls, cast, room_with_features

from nlnav_cli.control.mapping.grid import GridFormatError, OccupancyGrid
from nlnav_cli.sim.interfaces import Pose2D

ANGLES = np.radians(np.arange(360.0))


def _mapped_room() -> tuple[OccupancyGrid, np.ndarray]:
    walls = room_with_features()
    grid = OccupancyGrid()
    for x, y, yaw in [(0.0, 0.0, 0.0), (1.0, 0.5, 0.3), (3.0, 1.8, 2.0), (4.2, -0.5, -1.0)]:
        pose = Pose2D(x, y, yaw)
        grid.integrate(pose, cast(walls, pose), ANGLES, range_min_m=0.12, range_max_m=3.5)
    return grid, walls


def test_walls_occupied_floor_free_outside_untouched() -> None:
    grid, _ = _mapped_room()
    xs, ys = grid.cell_centres()
    gx, gy = np.meshgrid(xs, ys)
    occ, free = grid.occupied(), grid.free()
    # every occupied cell lies within one cell of a wall of the room or pillar
    on_outer = (
        (np.abs(gx + 1.0) < 0.06) | (np.abs(gx - 5.0) < 0.06)
        | (np.abs(gy + 1.5) < 0.06) | (np.abs(gy - 2.5) < 0.06)
    )  # fmt: skip
    near_pillar = (gx > 1.94) & (gx < 2.46) & (gy > 0.54) & (gy < 1.06)
    near_notch = (gx > 3.44) & (gx < 4.06) & (gy < -0.74)
    assert occ.sum() > 200
    assert np.all(on_outer[occ] | near_pillar[occ] | near_notch[occ])
    # no free cell outside the room, none inside the pillar
    outside = (gx < -1.0) | (gx > 5.0) | (gy < -1.5) | (gy > 2.5)
    assert not free[outside].any()
    assert not free[(gx > 2.05) & (gx < 2.35) & (gy > 0.65) & (gy < 0.95)].any()
    # the open floor around the first pose is known free
    r, c = grid.to_cell(np.array([0.5]), np.array([0.0]))
    assert free[r[0], c[0]]


def test_no_return_beams_clear_nothing() -> None:
    grid = OccupancyGrid()
    ranges = np.full(360, np.inf)
    grid.integrate(Pose2D(0, 0, 0), ranges, ANGLES, range_min_m=0.12, range_max_m=3.5)
    assert not grid.free().any() and not grid.occupied().any()


def test_grows_to_fit_far_scans_and_keeps_old_cells() -> None:
    grid = OccupancyGrid()
    walls = np.array(box_walls(-0.5, -0.5, 0.5, 0.5))
    grid.integrate(Pose2D(0, 0, 0), cast(walls, Pose2D(0, 0, 0)), ANGLES, range_min_m=0.12,
                   range_max_m=3.5)  # fmt: skip
    before = int(grid.occupied().sum())
    far = np.array(box_walls(9.5, 9.5, 10.5, 10.5))
    grid.integrate(Pose2D(10, 10, 0), cast(far, Pose2D(10, 10, 0)), ANGLES, range_min_m=0.12,
                   range_max_m=3.5)  # fmt: skip
    x0, y0, x1, y1 = grid.extent()
    assert x0 <= -0.5 and y0 <= -0.5 and x1 >= 10.5 and y1 >= 10.5
    assert int(grid.occupied().sum()) >= 2 * before - 4
    r, c = grid.to_cell(np.array([0.5]), np.array([0.0]))
    assert grid.occupied()[r[0], c[0]]


def test_json_round_trip_keeps_the_states() -> None:
    grid, _ = _mapped_room()
    text = json.dumps(grid.to_json())
    back = OccupancyGrid.from_json(json.loads(text))
    assert back.shape == grid.shape
    np.testing.assert_allclose(back.logodds, grid.logodds, atol=1 / 32)
    assert np.array_equal(back.occupied(), grid.occupied())
    assert np.array_equal(back.free(), grid.free())
    assert math.isclose(back.origin_x_m, grid.origin_x_m)


@pytest.mark.parametrize(
    "bad",
    [{}, {"format": "other"}, {"format": "nlnav-grid-1", "shape": [2, 2]},
     {"format": "nlnav-grid-1", "shape": [3, 3], "resolution_m": 0.05, "origin_m": [0, 0],
      "logodds_int8_div16": "not base64!"}],
)  # fmt: skip
def test_damaged_maps_raise_a_clear_error(bad: dict) -> None:
    with pytest.raises(GridFormatError):
        OccupancyGrid.from_json(bad)
