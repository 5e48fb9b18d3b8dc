"""Issue 11: eval reports unusable lines and fails; its table cuts long texts and escapes ids."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from nlnav_cli.cli import main


def test_bad_lines_are_listed_and_the_exit_is_not_0(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    huge = "moonwalk " * 12_000  # ~100 KB of text the parser cannot use: fails fast
    good = {
        "id": "evil\x1b]0;pwned\x07-1",
        "world": "house",
        "start": "start",
        "text": huge,
        "goal": "B",
        "path": ["entrance", "hall1", "B"],
    }
    deep = "[" * 50_000 + "]" * 50_000
    f = tmp_path / "c.jsonl"
    f.write_text("\n".join([json.dumps(good), "not json", deep, '{"id": 1}']) + "\n")
    assert main(["eval", str(f), "--jobs", "1"]) == 1
    cap = capsys.readouterr()
    for line in (2, 3, 4):
        assert f"{f}, line {line}:" in cap.err
    assert "nested too deeply" in cap.err
    assert "3 line(s) of" in cap.err
    assert "\x1b" not in cap.out + cap.err and "evil\\x1b]0;pwned" in cap.out
    assert len(cap.out) < 5_000  # not the 100 KB text
    assert f"... ({len(huge)} characters)" in cap.out
