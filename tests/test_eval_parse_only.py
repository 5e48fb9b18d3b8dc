"""nlnav eval --parse-only, --compare-physics, and dialog corpora on the route-graph rig."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pytest

from nlnav_cli.cli import main
from nlnav_cli.eval.cases.dialogs import Turn
from nlnav_cli.eval.dialog_run import score_turn
from nlnav_cli.language.parser import parse, parse_many

DIALOGS = Path(__file__).parent / "data" / "dialogs_small.jsonl"
CASES = [
    {"id": "p1-1", "world": "house", "start": "start", "text": "take the second left",
     "goal": "B", "path": ["entrance", "hall1", "B"]},
    {"id": "p1-2", "world": "house", "start": "start", "text": "go down the hall and turn left",
     "goal": "B", "path": ["entrance", "hall1", "B"]},
    {"id": "p1-3", "world": "house", "start": "start", "text": "take the first left",
     "goal": "B", "path": ["entrance", "hall1", "B"]},
    {"id": "o-1", "world": "office", "start": "start", "text": "the last door on the left",
     "goal": "L5", "path": ["corridor", "L5"]},
    {"id": "q-1", "world": "house", "start": "start", "text": "moonwalk please",
     "goal": "B", "path": ["entrance", "hall1", "B"]},
]  # fmt: skip


def _corpus(tmp_path: Path) -> Path:
    f = tmp_path / "c.jsonl"
    f.write_text("".join(json.dumps(c) + "\n" for c in CASES), encoding="utf-8")
    return f


def test_parse_many_gives_what_parse_gives() -> None:
    texts = [c["text"] for c in CASES] + ["", "   ", "turn around. take the 2nd right"]
    assert [p.to_json() for p in parse_many(texts)] == [parse(t).to_json() for t in texts]


def test_parse_only_judges_each_case_on_the_graph(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["eval", str(_corpus(tmp_path)), "--parse-only", "--json", "--jobs", "1"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["mode"] == "parse-only"
    ok = {i["id"]: i["ok"] for i in obj["items"]}
    assert ok == {"p1-1": True, "p1-2": True, "p1-3": False, "o-1": True, "q-1": False}
    wrong = next(i for i in obj["items"] if i["id"] == "p1-3")
    assert wrong["final_region"] == "A" and wrong["status"] == "Ready"
    assert next(i for i in obj["items"] if i["id"] == "q-1")["status"] == "Question"
    speed = obj["throughput"]
    assert speed["cases"] == 5 and speed["sentences_per_s"] > 0
    assert obj["total"] == {"n": 5, "ok": 3, "rate": 0.6}


def test_compare_physics_reports_agreement_on_the_cases_physics_passes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A saved physics run (here written by hand) against the graph: p1-1 and o-1 agree,
    p1-2 passed in "physics" but the graph passes it too; p1-3 "passed" only in physics."""
    items = [
        {"id": "p1-1", "ok": True, "status": "Ready", "final_region": "B",
         "regions": ["entrance", "hall1", "B"]},
        {"id": "p1-2", "ok": True, "status": "Ready", "final_region": "B",
         "regions": ["entrance", "hall1", "B"]},
        {"id": "p1-3", "ok": True, "status": "Ready", "final_region": "B",
         "regions": ["entrance", "hall1", "B"]},
        {"id": "o-1", "ok": False, "status": "Error", "final_region": "corridor",
         "regions": ["corridor"]},
    ]  # fmt: skip
    phys = tmp_path / "phys.json"
    phys.write_text(json.dumps({"items": items}), encoding="utf-8")
    args = ["eval", str(_corpus(tmp_path)), "--compare-physics", str(phys), "--jobs", "1"]
    assert main([*args, "--json"]) == 0
    a = json.loads(capsys.readouterr().out)["agreement"]
    assert (a["matched"], a["physics_ok"], a["both_ok"]) == (4, 3, 2)
    assert a["agreement_on_physics_passes"] == pytest.approx(2 / 3, abs=1e-4)
    assert a["same_verdict"] == 2 and a["same_outcome"] == 2
    assert sorted(d["id"] for d in a["disagreements"]) == ["o-1", "p1-3"]
    assert a["graph_only_ok"] == 1  # o-1: the graph passes what "physics" failed
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "agreement with physics: 2/3" in text and "sentences/s" in text
    assert "the graph passes 1 that physics fails" in " ".join(text.split())


def test_compare_physics_with_an_unusable_file_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]", encoding="utf-8")
    assert main(["eval", str(_corpus(tmp_path)), "--compare-physics", str(bad)]) == 2
    assert "--compare-physics" in capsys.readouterr().err


def test_a_dialog_corpus_runs_every_turn_through_the_session(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["eval", str(DIALOGS), "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["mode"] == "graph"
    assert obj["dialogs"] == {"n": 6, "ok": 6} and obj["turns"] == {"n": 21, "ok": 21}
    kitchen = next(d for d in obj["items"] if d["id"] == "d-kitchen")
    assert [t["got"] for t in kitchen["turns"]] == ["ask", "B", "entrance", "B"]
    assert kitchen["turns"][1]["rcl"][-1] == ["save_location", "kitchen"]


def test_a_bad_dialog_line_is_named_and_the_rest_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f = tmp_path / "d.jsonl"
    good = DIALOGS.read_text(encoding="utf-8").splitlines()[0]
    bad = json.dumps({"id": "x", "world": "house", "start": "start",
                      "turns": [{"user": "hi", "expect": "kitchen"}]})  # fmt: skip
    f.write_text(f"{good}\n{bad}\n", encoding="utf-8")
    assert main(["eval", str(f), "--min-rate", "0.5"]) == 1  # a bad line fails --min-rate
    captured = capsys.readouterr()
    assert "line 2: turn 1: 'expect' must be ask, stay or a region" in captured.err
    assert "dialogs 1/1, turns 4/4" in captured.out


@pytest.mark.parametrize(
    "expect, moved, asked, region, ok",
    [
        ("ask", False, True, "entrance", True),
        ("ask", True, True, "hall1", False),  # drove, then asked
        ("stay", False, False, "entrance", True),
        ("stay", False, True, "entrance", False),
        ("B", True, False, "B", True),
        ("B", True, True, "B", False),  # got there but asked
        ("B", True, False, "A", False),
    ],
)
def test_score_turn(expect: str, moved: bool, asked: bool, region: str, ok: bool) -> None:
    before = {"region": "entrance", "x": 0.6, "y": 0.6, "yaw": 1.571}
    after = {"region": region, "x": 0.6, "y": 3.0 if moved else 0.6, "yaw": 1.571}
    reply = SimpleNamespace(question="Where?" if asked else None, reply="...", rcl=())
    assert score_turn(Turn("u", expect), before, after, reply).ok is ok


def test_corpus_physics_drives_each_distinct_queue_once(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Physics itself is stubbed here: the point is the bookkeeping (one drive per distinct
    queue, a cache that resumes, verdicts as the study runner gives them)."""
    from nlnav_cli.eval.physics import corpus_physics

    driven: list[str] = []

    def fake(cases, jobs, save=None, each=None):  # type: ignore[no-untyped-def]
        out = []
        for c in cases:
            driven.append(c["id"])
            got = {"count_left": "B"}.get(c["queue"][0][0], "corridor")
            rec = {**c, "status": "Ready", "final_region": got, "collisions": 0,
                   "regions": ["entrance", "hall1", got], "message": "Done."}  # fmt: skip
            each.write(json.dumps(rec) + "\n")
            out.append(rec)
        return out

    monkeypatch.setattr(corpus_physics, "run_physics", fake)
    corpus = _corpus(tmp_path)
    args = [str(corpus), "--cache", str(tmp_path / "q.jsonl"), "--out", str(tmp_path)]
    assert corpus_physics.main(args) == 0
    n_first = len(driven)
    assert n_first == len(set(driven)) == 4  # four distinct queues; the question is not driven
    items = {i["id"]: i for i in json.loads((tmp_path / "c.physics.json").read_text())["items"]}
    assert items["p1-1"]["ok"] and items["q-1"]["status"] == "Question"
    assert corpus_physics.main(args) == 0 and len(driven) == n_first  # all from the cache
