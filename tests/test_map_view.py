"""The map pictures: terminal text from a synthetic map, and the PNG."""

from __future__ import annotations

import math

import numpy as np
import pytest
from map_synth import cast, room_with_features

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.ui.map_view import ARROWS, PLACE, TRAIL, WALL, MapScene, render, save_png

ANGLES = np.radians(np.arange(360.0))


def _scene(yaw: float = 0.0) -> MapScene:
    walls = room_with_features()
    grid = OccupancyGrid()
    for x, y in [(0.0, 0.0), (1.0, 0.5), (3.0, 1.8), (4.2, -0.5)]:
        pose = Pose2D(x, y, 0.0)
        grid.integrate(pose, cast(walls, pose), ANGLES, range_min_m=0.12, range_max_m=3.5)
    trail = tuple((x, 0.0) for x in np.arange(0.0, 3.0, 0.05))
    places = (("start", Pose2D(0.0, 0.0, 0.0)), ("lab", Pose2D(4.2, -0.5, 0.0)))
    return MapScene(grid, Pose2D(3.0, 0.0, yaw), trail, places)


@pytest.mark.parametrize("width", [30, 60, 120])
def test_text_fits_the_width_and_shows_everything(width: int) -> None:
    text = render(_scene(), width).plain
    lines = text.splitlines()
    assert max(len(ln) for ln in lines) <= width
    assert WALL in text and "·" in text and TRAIL in text and PLACE in text
    assert "lab" in text and "start" in text
    assert sum(text.count(a) for a in ARROWS) == 1


@pytest.mark.parametrize(
    ("yaw", "arrow"), [(0.0, "↑"), (math.pi / 2, "←"), (math.pi, "↓"), (-math.pi / 2, "→")]
)
def test_start_heading_points_up(yaw: float, arrow: str) -> None:
    assert arrow in render(_scene(yaw), 60).plain


def test_the_room_is_drawn_upright() -> None:
    """The room is 6 m along the start heading and 4 m across: taller than wide on paper."""
    lines = render(_scene(), 40).plain.splitlines()
    rows = [i for i, ln in enumerate(lines) if WALL in ln]
    cols = [j for ln in lines for j, ch in enumerate(ln) if ch == WALL]
    tall_m, wide_m = (rows[-1] - rows[0]) * 2, max(cols) - min(cols)  # in column widths
    assert 1.2 < tall_m / wide_m < 1.8  # 6 m by 4 m


def test_png_is_written(tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("matplotlib")
    out = tmp_path / "map.png"
    walls = [(-1.1, -1.6, 5.1, -1.5), (-1.1, 2.5, 5.1, 2.6)]
    drawn = save_png(out, _scene(), true_walls=walls, start_world=Pose2D(0.6, 0.6, math.pi / 2),
                     true_trail=[(0.6, 0.6), (0.6, 2.0)], title="after t.txt")  # fmt: skip
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert drawn["title"] == "after t.txt"
    assert drawn["legend"] == ["estimated trail (the robot's own)", "true trail (simulator)"]
    untitled = save_png(tmp_path / "m2.png", _scene())  # no truth: no true trail listed
    assert untitled["title"] and untitled["legend"] == ["estimated trail (the robot's own)"]


@pytest.mark.parametrize(("width", "height"), [(80, 24), (120, 40), (120, 12)])
def test_text_fits_the_terminal_both_ways(width: int, height: int) -> None:
    """:map fits the terminal's width and height, so the robot's marker never scrolls away."""
    lines = render(_scene(), width, height).plain.splitlines()
    assert len(lines) <= height and max(len(ln) for ln in lines) <= width
    assert sum(ln.count(a) for ln in lines for a in ARROWS) == 1


def test_the_legend_names_every_mark() -> None:
    from nlnav_cli.ui.map_view import legend

    text = legend()
    for mark, word in [(WALL, "wall"), (TRAIL, "trail"), (PLACE, "place"), ("↑", "me")]:
        assert f"{mark} " in text and word in text
