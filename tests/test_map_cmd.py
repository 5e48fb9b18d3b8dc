"""`nlnav map`: replay a transcript through the chat and draw the map (slow: real sim + parser)."""

from __future__ import annotations

from pathlib import Path

import pytest

from nlnav_cli.cli import main

pytestmark = pytest.mark.slow


def test_map_after_a_transcript_with_png(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    pytest.importorskip("matplotlib")
    script = tmp_path / "drive.txt"
    script.write_text("# nlnav --world house --seed 0\ngo forward and take the second left\n"
                      "you are in the kitchen\n", encoding="utf-8")  # fmt: skip
    png = tmp_path / "map.png"
    assert main(["map", str(script), "--png", str(png), "--width", "60"]) == 0
    out = capsys.readouterr().out
    assert "> go forward and take the second left" in out
    assert "kitchen" in out and "start" in out and "█" in out
    drawing = out[out.index("[Ready; truth: B]", out.index("kitchen")) :].splitlines()[1:-1]
    assert drawing and max(len(line) for line in drawing) <= 60
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_map_of_a_missing_transcript_says_so(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["map", str(tmp_path / "nope.txt")]) == 2
    assert "I could not read the transcript" in capsys.readouterr().err
