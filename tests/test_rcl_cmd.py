"""`nlnav rcl`: plain and JSON output, and one clear line (exit 2) for every bad input."""

from __future__ import annotations

import json

import pytest

from nlnav_cli.cli import main


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(["rcl", *argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["not json"], "not a valid RCL queue"),
        (['[["fly"]]'], "unknown command 'fly'"),
        (['[["count_left", 0]]'], "whole number"),
        (['{"a": 1}'], "JSON list"),
        (["--world", "nowhere", '[["stop"]]'], "no world called 'nowhere'"),
        (["--start", "attic", '[["stop"]]'], "no pose 'attic'"),
        (["--lidar-dropout", "1.5", '[["stop"]]'], "probability"),
    ],
)
def test_bad_input_is_one_clear_line(capsys, argv: list[str], needle: str) -> None:
    code, out, err = run_cli(capsys, *argv)
    assert code == 2
    assert out == ""
    assert len(err.strip().splitlines()) == 1
    assert needle in err
    assert "Traceback" not in err


def test_json_output_has_the_fields(capsys) -> None:
    code, out, _ = run_cli(capsys, "--json", '[["turn_left"], ["turn_right"]]')
    assert code == 0
    data = json.loads(out.strip().splitlines()[-1])
    assert set(data) == {
        "status",
        "message",
        "final_region",
        "regions",
        "pose",
        "odom_pose",
        "collisions",
        "sim_time_s",
        "wall_time_s",
    }
    assert data["status"] == "Ready" and data["message"] == "Done."
    assert data["final_region"] == "entrance" and data["regions"] == ["entrance"]
    assert set(data["pose"]) == {"x", "y", "yaw"}
    assert abs(data["pose"]["yaw"] - 1.5708) < 0.05  # back to north
    assert data["collisions"] == 0 and data["sim_time_s"] > 1.0


def test_plain_output_names_each_outcome(capsys) -> None:
    code, out, _ = run_cli(capsys, "--world", "house", '[["down_hall_turn", "left"], ["stop"]]')
    assert code == 0
    lines = out.strip().splitlines()
    assert lines[0] == '["down_hall_turn", "left"]: Done.'
    assert lines[1] == '["stop"]: Done.'
    assert lines[-1].startswith("status Ready; ended in B via entrance, hall1, B; collisions 0")


def test_an_error_stops_the_queue_and_exits_1(capsys) -> None:
    code, out, _ = run_cli(capsys, "--start", "in_C", '[["count_left", 1], ["turn_left"]]')
    assert code == 1
    lines = out.strip().splitlines()
    assert lines[0] == '["count_left", 1]: I could not find a 1st opening on the left.'
    assert lines[1] == '["turn_left"]: Not run.'
