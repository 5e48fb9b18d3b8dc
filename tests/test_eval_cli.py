"""nlnav eval / bench helpers that need no simulation: arguments, chart, prompt timing."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from nlnav_cli.cli import main
from nlnav_cli.eval.bench_cmd import percentile
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.eval.reporting.plot import plot_groups, plotting_available
from nlnav_cli.eval.reporting.report import Tally, summarize, to_json
from nlnav_cli.eval.reporting.startup import time_to_prompt
from nlnav_cli.eval.study import study_paths
from nlnav_cli.rcl import Command


def test_missing_corpus_file_exits_2_with_a_message(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["eval", str(tmp_path / "nope.jsonl")]) == 2
    assert "Cannot read the corpus" in capsys.readouterr().err


def test_a_corpus_with_no_usable_line_exits_2_and_names_each_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    f = tmp_path / "bad.jsonl"
    f.write_text('{"id": "x"}\nnot json\n', encoding="utf-8")
    assert main(["eval", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}, line 1: missing field(s)" in err
    assert f"{f}, line 2: not JSON" in err
    assert "has no usable case" in err


@pytest.mark.parametrize(
    "extra, why",
    [
        (["--min-rate", "1.5"], "--min-rate"),
        (["--jobs", "0"], "--jobs"),
        (["--lidar-dropout", "1.5"], "dropout"),
    ],
)
def test_unusable_arguments_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], why: str
) -> None:
    f = tmp_path / "c.jsonl"
    f.write_text("", encoding="utf-8")
    assert main(["eval", str(f), *extra]) == 2
    assert why in capsys.readouterr().err


def _res(group: str, ok: bool) -> CaseResult:
    return CaseResult(
        id=f"{group}-1", group=group, text="t", ok=ok, reason=None if ok else "why",
        final_region="B", regions=("entrance", "B"), status="Ready", rcl=(("count_left", 2),),
        frames=(), collisions=0, sim_time_s=12.3456, wall_time_s=0.1,
    )  # fmt: skip


def test_json_report_has_the_issue_fields() -> None:
    rs = [_res("house-p1", True), _res("office", False)]
    obj = json.loads(to_json(rs, summarize(rs), "c.jsonl"))
    item = obj["items"][0]
    for key in ("id", "ok", "reason", "final_region", "regions", "status", "rcl"):
        assert key in item
    assert item["rcl"] == [["count_left", 2]]
    assert item["sim_time_s"] == pytest.approx(12.346, abs=1e-9)
    assert obj["groups"] == {
        "house-p1": {"n": 1, "ok": 1, "rate": 1.0},
        "office": {"n": 1, "ok": 0, "rate": 0.0},
    }
    assert obj["total"] == {"n": 2, "ok": 1, "rate": 0.5}


@pytest.mark.skipif(not plotting_available(), reason="matplotlib (the plot extra) not installed")
def test_plot_writes_a_png(tmp_path: Path) -> None:
    s = summarize([_res("house-p1", True), _res("house-p2", False), _res("house-p2", True)])
    out = tmp_path / "fig.png"
    plot_groups(s, out, title="study")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_tally_rate_of_nothing_is_zero() -> None:
    assert Tally(0, 0).rate == 0.0


def test_percentile_interpolates() -> None:
    xs = [1.0, 2.0, 3.0, 4.0, 5.0]
    assert percentile(xs, 50) == pytest.approx(3.0, abs=1e-12)
    assert percentile(xs, 95) == pytest.approx(4.8, abs=1e-12)
    assert percentile([7.0], 95) == pytest.approx(7.0, abs=1e-12)


def test_study_paths_are_the_robot_issue_queues() -> None:
    got = {p.name: (p.start, p.goal, p.rcl) for p in study_paths()}
    assert got["path 1"] == ("start", "B", (Command("count_left", 2),))
    assert got["path 2"][2] == (
        Command("turn_around"),
        Command("count_right", 2),
        Command("count_left", 1),
    )
    assert got["path 3"][1] == "entrance"
    assert got["path 3"][2][-1] == Command("go_down_hall")


def test_prompt_timing_sees_a_prompt_toolkit_prompt(tmp_path: Path) -> None:
    script = tmp_path / "p.py"
    script.write_text(
        "from prompt_toolkit import PromptSession\n"
        "try:\n    PromptSession().prompt('> ')\nexcept EOFError:\n    pass\n",
        encoding="utf-8",
    )
    shown = time_to_prompt([sys.executable, str(script)], timeout_s=30)
    assert shown is not None and shown > 0


def test_prompt_timing_is_none_when_no_prompt_comes(tmp_path: Path) -> None:
    assert time_to_prompt([sys.executable, "-c", "print('hello')"], timeout_s=10) is None


def test_the_physical_limit_of_a_route() -> None:
    """Centre-line length at full speed plus in-place turns at the full rate: 1 m north,
    a right-angle turn, 1 m east; a start facing south adds a half turn."""
    import math

    from nlnav_cli.eval.study import StudyPath
    from nlnav_cli.sim.robots import robot_limits

    lim = robot_limits("waffle_pi")
    sp = StudyPath("p", "house", "start", "B", (), (), centre_line=((0.0, 0.0), (0.0, 1.0)))
    north = sp.limit_s((1.0, 1.0), math.pi / 2, lim)
    assert north == pytest.approx(2.0 / 0.26 + (math.pi / 2) / 1.82)
    south = sp.limit_s((1.0, 1.0), -math.pi / 2, lim)
    assert south == pytest.approx(north + math.pi / 1.82)
