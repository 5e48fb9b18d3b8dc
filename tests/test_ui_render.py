"""Rendering replies: plain text for pipes and transcripts, rich for the terminal; transcripts."""

from __future__ import annotations

import json
import math
import re
from io import StringIO
from pathlib import Path

from rich.console import Console

from nlnav_cli.control.contracts import Progress, RobotState, RunResult
from nlnav_cli.dialog.reply import Kind, Reply
from nlnav_cli.rcl import Command
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.ui.render import (
    frame_summary,
    json_line,
    live_line,
    live_pose_line,
    plain_lines,
    rich_reply,
    toolbar_line,
    visible,
)
from nlnav_cli.ui.transcript import NEW_SESSION, compose, normalise, read_transcript

FRAMES = (
    {"action": "go", "direction": "forward", "count": None, "destination": None, "words": ["go"]},
    {"action": "take", "direction": "left", "count": 2, "destination": None, "words": ["take"]},
)


def _reply(**kw: object) -> Reply:
    base: dict[str, object] = {
        "input": "go forward and take the second left",
        "kind": Kind.DIRECTIONS,
        "status": "Ready",
        "reply": "Done.",
        "frames": FRAMES,
        "rcl": (("count_left", 2),),
        "truth": {"region": "B", "x": -1.2, "y": 7.0, "yaw": 3.1},
        "result": RunResult(RobotState.READY, 1),
    }
    base.update(kw)
    return Reply(**base)  # type: ignore[arg-type]


def test_plain_lines_show_frames_rcl_reply_and_truth() -> None:
    assert plain_lines(_reply()) == [
        "frames: (go, forward) (take, left, 2)",
        'rcl: [["count_left", 2]]',
        "Done.",
        "[Ready; truth: B]",
    ]


def test_plain_lines_of_a_question_have_no_truth_line() -> None:
    reply = _reply(
        reply="I don't know where the kitchen is. Can you tell me how to get there?",
        question="Can you tell me how to get there?",
        frames=(),
        rcl=(("go_to_location", "kitchen"),),
        result=None,
    )
    assert plain_lines(reply) == [
        'rcl: [["go_to_location", "kitchen"]]',
        "I don't know where the kitchen is. Can you tell me how to get there?",
    ]


def test_json_line_has_the_documented_fields() -> None:
    obj = json.loads(json_line(_reply()))
    for key in ("input", "frames", "rcl", "status", "reply", "question", "truth"):
        assert key in obj
    assert obj["rcl"] == [["count_left", 2]]
    assert obj["truth"]["region"] == "B" and obj["question"] is None


def test_visible_escapes_control_characters_and_cuts_long_lines() -> None:
    assert visible("go\x1b[2J left\x00") == "go\\x1b[2J left\\x00"
    long = visible("a" * 10_000)
    assert long.startswith("a" * 200 + "...") and "(10000 characters)" in long
    assert visible("caf\u00e9 \U0001f600") == "caf\u00e9 \U0001f600"


def test_frame_summary_skips_empty_slots() -> None:
    assert frame_summary({"action": "go", "direction": None, "count": None}) == "(go)"


def test_rich_reply_renders_a_frames_table_and_queue() -> None:
    buf = StringIO()
    Console(file=buf, width=100, color_system=None).print(rich_reply(_reply()))
    text = buf.getvalue()
    assert "frames" in text and "action" in text and "destination" in text
    assert "take" in text and "left" in text
    assert '[["count_left", 2]]' in text and "Done." in text
    row = next(ln for ln in text.splitlines() if "take" in ln and "left" in ln)
    assert re.search(r"take\s{3,}left\s{3,}2", row), row  # cells padded, not cramped


def test_live_and_toolbar_lines() -> None:
    p = Progress(1, Command("count_left", 2), RobotState.RUN, 1, 2, 3.24, 12.5, Pose2D(0, 3, 0))
    assert live_line(p) == 'Run ["count_left", 2] | openings 1 of 2 | 3.2 m driven | 12.5 s'
    line = toolbar_line("Ready", None, 0.5, 1.25, math.pi / 2)
    assert line == "Ready | - | odom x=0.50 y=1.25 heading=90 deg"
    assert toolbar_line("Error", None, -0.001, 0.0, -0.001).endswith("x=0.00 y=0.00 heading=0 deg")
    assert live_pose_line(p) == f"{live_line(p)} | odom x=0.00 y=3.00"
    go = Progress(0, Command("go_to_location", "kitchen"), RobotState.RUN, None, None, 2.0, 9.0,
                  Pose2D(0, 0, 0))  # fmt: skip
    assert "2.0 m driven, 4.5 m to go" in live_pose_line(go, 4.5, "hall1")
    assert live_pose_line(go, 4.5, "hall1").endswith("| sim: hall1")


def test_one_heading_convention_everywhere() -> None:
    """The toolbar and :places/:where agree: degrees from the start, left positive."""
    from nlnav_cli.dialog.meta import heading_deg

    right = -math.pi / 2
    assert heading_deg(right) == -90.0 and heading_deg(3 * math.pi / 2) == -90.0
    assert heading_deg(math.pi) == 180.0 and heading_deg(-math.pi) == 180.0
    assert toolbar_line("Ready", None, 0, 0, right).endswith("heading=-90 deg")
    line = toolbar_line("Ready", None, 0, 0, 0.0, at_place="the kitchen", region="kitchen")
    assert line.endswith("heading=0 deg | at the kitchen | sim: kitchen")


def test_transcripts_read_header_inputs_and_new_sessions(tmp_path: Path) -> None:
    path = tmp_path / "t.txt"
    path.write_text(
        "# nlnav --world office --seed 3\n# a comment\n> go left\nDone.\n>\nTell me.\n"
        f"{NEW_SESSION}\n> :places\nnone\n"
    )
    t = read_transcript(path)
    assert t.options == ("--world", "office", "--seed", "3")
    assert t.preamble == ("# nlnav --world office --seed 3", "# a comment")
    assert t.inputs == ("go left", "", None, ":places")
    assert compose(t.preamble, [["> go left", "Done."]]).endswith("> go left\nDone.\n")


def test_a_plain_script_is_every_line(tmp_path: Path) -> None:
    path = tmp_path / "s.txt"
    path.write_text("# my directions\ngo forward\n\ntake the second left\n")
    t = read_transcript(path)
    assert t.inputs == ("go forward", "take the second left") and t.options == ()


def test_normalise_leaves_out_wall_clock_times() -> None:
    assert normalise("took 1.25 s wall  \n\n") == normalise("took 3 s wall\n")
