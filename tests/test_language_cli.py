"""``nlnav parse``: the table and queue for people, one JSON object for scripts."""

from __future__ import annotations

import argparse
import json

import pytest

from nlnav_cli.language import parse_cmd


def run(
    capsys: pytest.CaptureFixture[str], *text: str, as_json: bool = False, code: int = 0
) -> str:
    args = argparse.Namespace(text=list(text), json=as_json, place=[])
    assert parse_cmd.run(args) == code
    return capsys.readouterr().out


def test_json_output(capsys: pytest.CaptureFixture[str]) -> None:
    data = json.loads(run(capsys, "turn around,", "take the second right", as_json=True))
    assert data["rcl"] == [["turn_around"], ["count_right", 2]]
    assert data["understood"] is True
    assert data["unknown"] == []
    assert [f["action"] for f in data["frames"]] == ["turn_around", "count"]
    assert data["normalized"] == "turn around , take the second right"


def test_table_output(capsys: pytest.CaptureFixture[str]) -> None:
    out = run(capsys, "go down the hallway and turn right")
    assert '[["down_hall_turn", "right"]]' in out
    assert "down_hall" in out and "understood" in out


def test_not_understood_output(capsys: pytest.CaptureFixture[str]) -> None:
    out = run(capsys, "moonwalk [bold]now[/bold]", code=1)  # nothing understood: exit 1
    assert "not understood" in out
    assert "moonwalk" in out
    data = json.loads(run(capsys, "moonwalk", as_json=True, code=1))
    assert data["rcl"] == []


def test_table_shows_repeats(capsys: pytest.CaptureFixture[str]) -> None:
    """'take two rights' is one frame said twice: the table says so, beside the queue."""
    out = run(capsys, "take two rights")
    header = next(ln for ln in out.splitlines() if "action" in ln)
    assert "times" in header
    row = next(ln for ln in out.splitlines() if "take two rights" in ln)
    cells = [c.strip() for c in row.strip("│┃ ").split("│")]
    assert cells[header.strip("│┃ ").replace("┃", "│").split("│").index(" times ")] == "2"
    assert '[["count_right", 1], ["count_right", 1]]' in out
    assert "times" not in run(capsys, "take the second left")


def test_registered_in_the_dispatcher() -> None:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers()
    parse_cmd.register(sub)
    args = parser.parse_args(["parse", "--json", "--place", "lab", "go", "to", "the", "lab"])
    assert args.func is parse_cmd.run
    assert args.text == ["go", "to", "the", "lab"] and args.place == ["lab"]
