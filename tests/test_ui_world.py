"""nlnav world: a summary a person can check, a picture, and file errors by line."""

from __future__ import annotations

from pathlib import Path

import pytest

from nlnav_cli.cli import main
from nlnav_cli.sim.world import load_world
from nlnav_cli.ui.world_view import summary


def test_summary_names_regions_and_poses() -> None:
    lines = summary(load_world("house"))
    assert lines[1] == "regions: entrance, hall1, A, B, hall2, C"
    assert "pose start: x=0.60 y=0.60 heading 90 deg" in lines
    assert "pose in_C: x=9.20 y=3.45 heading 0 deg" in lines
    assert "pose in_B: x=-1.20 y=7.05 heading 180 deg" in lines
    assert not any(" heading 270 deg" in ln for ln in lines)  # signed, as in the chat


def test_png_is_written(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("matplotlib")
    out = tmp_path / "office.png"
    assert main(["world", "office", "--png", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "north_hall" in capsys.readouterr().out


def test_a_broken_world_names_file_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.world"
    bad.write_text("name bad\nspace room 0 0 3 3\nspace hall 3 0 oops 1\npose start 1 1 90\n")
    assert main(["world", str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "line 3" in err


def test_region_names_stay_inside_their_space(tmp_path: Path) -> None:
    """'entrance' in the house's narrow entrance is shrunk to fit between its walls."""
    pytest.importorskip("matplotlib")
    from nlnav_cli.sim.world import load_world
    from nlnav_cli.ui.world_view import save_world_png

    world = load_world("house")
    labels = save_world_png(world, tmp_path / "w.png")
    assert set(labels) == set(world.regions)
    for region, (lx0, ly0, lx1, ly1) in labels.items():
        assert any(
            rx0 <= lx0 and lx1 <= rx1 and ry0 <= ly0 and ly1 <= ry1
            for name, rx0, ry0, rx1, ry1 in world.spaces
            if name == region
        ), region
