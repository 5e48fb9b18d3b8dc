"""nlnav eval end to end with the real parser, executor and pybullet.

Two slow tests: a three-line smoke run through the command (worker pool, input order,
a malformed line, a question), and the project's study corpus, run once by a
module-scoped fixture and held to 95% per group as CI does.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from nlnav_cli.cli import main
from nlnav_cli.eval.cases.corpus import load_corpus
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.eval.physics.runner import RunConfig, run_cases
from nlnav_cli.eval.reporting.report import summarize
from nlnav_cli.language.parser import parse_many
from nlnav_cli.rcl import queue_to_json
from nlnav_cli.sim.faults import Faults

ROOT = Path(__file__).resolve().parents[1]
MIN_RATE = 0.95

pytestmark = pytest.mark.slow


def test_smoke_three_cases_through_the_command(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = [
        {
            "id": "p1-a",
            "world": "house",
            "start": "start",
            "text": "go forward and take the second door on the left",
            "goal": "B",
            "path": ["entrance", "hall1", "B"],
        },
        {"id": "broken"},
        {
            "id": "q-a",
            "world": "house",
            "start": "start",
            "text": "moonwalk please",
            "goal": "B",
            "path": ["entrance", "hall1", "B"],
        },
        {
            "id": "o-a",
            "world": "office",
            "start": "start",
            "text": "enter the first door on the right",
            "goal": "R1",
            "path": ["corridor", "R1"],
        },
    ]
    f = tmp_path / "smoke.jsonl"
    f.write_text("\n".join(json.dumps(x) for x in lines) + "\n", encoding="utf-8")
    assert main(["eval", str(f), "--json", "--jobs", "2"]) == 1  # issue 11: a bad line fails
    captured = capsys.readouterr()
    assert f"{f}, line 2: missing field(s)" in captured.err
    out = json.loads(captured.out)
    assert [i["id"] for i in out["items"]] == ["p1-a", "q-a", "o-a"]
    p1, q, office = out["items"]
    assert (p1["ok"], p1["final_region"], p1["regions"]) == (
        True,
        "B",
        ["entrance", "hall1", "B"],
    )
    assert p1["rcl"] == [["count_doors_left", 2]] and p1["status"] == "Ready"
    assert p1["collisions"] == 0 and p1["sim_time_s"] > 0
    assert (q["ok"], q["status"]) == (False, "Question")
    assert "moonwalk" in q["reason"]
    assert (office["ok"], office["final_region"]) == (True, "R1")
    assert out["groups"] == {
        "p1": {"n": 1, "ok": 1, "rate": 1.0},
        "q": {"n": 1, "ok": 0, "rate": 0.0},
        "o": {"n": 1, "ok": 1, "rate": 1.0},
    }
    assert out["errors"] == [
        {"line": 2, "message": "missing field(s): world, start, text, goal, path"}
    ]


@pytest.fixture(scope="module")
def corpus_results() -> list[CaseResult]:
    """Every case's verdict from physics, one drive per distinct (route, queue).

    Without faults a run draws no random number, so cases whose text parses to the same
    queue on the same route end the same way (the graph helper checked it on all 193
    house cases); the ~260 cases need about 40 drives."""
    cases = []
    for name in ("house_paths.jsonl", "office.jsonl"):
        got, errors = load_corpus(ROOT / "eval" / name)
        assert errors == []
        cases.extend(got)
    assert RunConfig().faults == Faults()  # the shortcut holds only without faults
    keys = [
        json.dumps([c.world, c.start, c.goal, c.path, queue_to_json(p.rcl), p.understood])
        for c, p in zip(cases, parse_many([c.text for c in cases]), strict=True)
    ]
    first = {k: c for k, c in reversed(list(zip(keys, cases, strict=True)))}
    driven = dict(zip(first, run_cases(list(first.values()), RunConfig(), jobs=2), strict=True))
    return [
        replace(driven[k], id=c.id, group=c.group, text=c.text)
        for k, c in zip(keys, cases, strict=True)
    ]


@pytest.mark.parametrize("group", ["house-p1", "house-p2", "house-p3", "office"])
def test_study_corpus_reaches_95_percent_per_group(
    corpus_results: list[CaseResult], group: str
) -> None:
    mine = [r for r in corpus_results if r.group == group]
    tally = summarize(mine).groups[group]
    failures = "\n".join(
        f"{r.id}: {r.text!r} -> {list(r.rcl)}: {r.reason}" for r in mine if not r.ok
    )
    print(f"{group}: {tally.ok}/{tally.n}\n{failures}")
    assert tally.n >= 60
    assert tally.rate >= MIN_RATE, f"{group} {tally.ok}/{tally.n}:\n{failures}"
