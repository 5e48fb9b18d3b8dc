"""corpus_physics without driving: outcomes from a cache, sampling, names, and --agree."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from nlnav_cli.eval.physics import corpus_physics
from nlnav_cli.language.parser import parse

CASES = [
    {"id": "p1-1", "world": "house", "start": "start", "text": "take the second left",
     "goal": "B", "path": ["entrance", "hall1", "B"]},
    {"id": "p1-3", "world": "house", "start": "start", "text": "take the first left",
     "goal": "B", "path": ["entrance", "hall1", "B"]},
    {"id": "o-1", "world": "office", "start": "start", "text": "the last door on the left",
     "goal": "L5", "path": ["corridor", "L5"]},
]  # fmt: skip


def _corpus(folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "directions_test.jsonl"
    path.write_text("".join(json.dumps(c) + "\n" for c in CASES), encoding="utf-8")
    return path


def _cached(case: dict, status: str, final: str, regions: list[str]) -> dict:
    rcl = parse(case["text"]).to_json()["rcl"]
    return {"id": json.dumps([case["world"], case["start"], rcl]), "world": case["world"],
            "start": case["start"], "queue": rcl, "status": status, "final_region": final,
            "regions": regions, "collisions": 0, "message": "Done."}  # fmt: skip


def test_out_name_keeps_corpora_with_one_file_name_apart() -> None:
    a, b, c = Path("r3/directions_test.jsonl"), Path("r4/directions_test.jsonl"), Path("x.jsonl")
    assert corpus_physics.out_name(a, [a, b, c]) == "r3_directions_test.physics.json"
    assert corpus_physics.out_name(c, [a, b, c]) == "x.physics.json"


def test_cached_outcomes_limit_zero_and_agree_report_both_directions(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """p1-1 is cached as physics reaches B (the graph agrees); p1-3 is cached as physics
    reaching B too (the graph takes A: physics passes, the graph does not); o-1 is not
    cached, and --limit 0 drives nothing, so it is left out of the file."""
    one, two = _corpus(tmp_path / "r3"), _corpus(tmp_path / "r4")
    cache = tmp_path / "q.jsonl"
    rows = [_cached(CASES[0], "Ready", "B", ["entrance", "hall1", "B"]),
            _cached(CASES[1], "Ready", "B", ["entrance", "hall1", "B"])]  # fmt: skip
    cache.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    args = [str(one), str(two), "--cache", str(cache), "--out", str(tmp_path), "--limit", "0"]
    assert corpus_physics.main([*args, "--agree"]) == 0
    out = capsys.readouterr().out
    items = json.loads((tmp_path / "r3_directions_test.physics.json").read_text())["items"]
    assert [i["id"] for i in items] == ["p1-1", "p1-3"] and all(i["ok"] for i in items)
    assert (tmp_path / "r4_directions_test.physics.json").exists()
    assert "graph passes 1/2 of the cases physics passes (50.0%), and 0 physics fails" in out
    assert "1 case(s) house start" in out  # the one queue whose outcome differs
