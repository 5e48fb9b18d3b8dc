"""Turning a Reply into what a person reads: plain text for pipes and transcripts, rich for a
terminal. Only the front ends call these; the dialog core never prints."""

from __future__ import annotations

import json
import math
from typing import Any

from rich.console import Console, Group
from rich.table import Table
from rich.text import Text

from nlnav_cli.control.contracts import Progress
from nlnav_cli.dialog.reply import Kind, Reply
from nlnav_cli.messages import say
from nlnav_cli.safe_text import clean

ECHO_MAX_CHARS = 200
_STYLE = {"Ready": "green", "Run": "cyan", "Turn": "cyan", "Error": "red"}


def visible(text: str, limit: int = ECHO_MAX_CHARS) -> str:
    """What was typed, safe to print: control characters shown as escapes, long lines cut."""
    return clean(text.rstrip("\r\n"), limit=limit)


def frame_summary(frame: dict[str, Any]) -> str:
    """'(take, left, 2)': the frame's filled slots in thesis order (action, direction, ...)."""
    parts = [frame.get(k) for k in ("action", "direction", "count", "destination")]
    return "(" + ", ".join(str(p) for p in parts if p not in (None, "")) + ")"


def plain_lines(reply: Reply, extra: list[str] | None = None) -> list[str]:
    """The reply as piped mode and the golden transcripts show it (no colour, no timings)."""
    lines: list[str] = []
    if reply.kind is Kind.DIRECTIONS and reply.frames:
        lines.append("frames: " + " ".join(frame_summary(f) for f in reply.frames))
    if reply.rcl and reply.kind in (Kind.DIRECTIONS, Kind.ANSWER):
        lines.append("rcl: " + json.dumps([list(c) for c in reply.rcl]))
    if reply.reply:
        lines.extend(reply.reply.split("\n"))
    lines.extend(extra or [])
    if reply.result is not None:
        lines.append(f"[{reply.status}; truth: {reply.truth.get('region') or 'between regions'}]")
    return [clean(line) for line in lines]  # names from a world or places file, the person's words


def json_line(reply: Reply) -> str:
    return json.dumps(reply.to_json(), ensure_ascii=True)


def frames_table(reply: Reply) -> Table:
    table = Table(title="frames", title_justify="left", expand=False, pad_edge=False)
    for col in ("#", "action", "direction", "count", "destination", "words"):
        table.add_column(col)
    for i, f in enumerate(reply.frames, 1):
        words = f.get("words") or ""
        if isinstance(words, list | tuple):
            words = " ".join(str(w) for w in words)
        cells = [f.get(k) for k in ("action", "direction", "count", "destination")]
        row = [str(i), *("" if c is None else str(c) for c in cells), str(words)]
        table.add_row(*(clean(c) for c in row))
    return table


def rich_reply(reply: Reply) -> Group:
    """Frames table, RCL queue and the answer, for the interactive chat."""
    parts: list[Any] = []
    if reply.kind is Kind.DIRECTIONS and reply.frames:
        parts.append(frames_table(reply))
    if reply.rcl and reply.kind in (Kind.DIRECTIONS, Kind.ANSWER):
        queue = Text("rcl ", style="bold")
        queue.append(json.dumps([list(c) for c in reply.rcl]), style="cyan")
        parts.append(queue)
    style = _STYLE.get(reply.status, "") if reply.result is not None else ""
    if reply.question:
        style = "yellow"
    if reply.reply:
        parts.append(Text(clean(reply.reply, newlines=True), style=style))
    return Group(*parts)


def render_ansi(renderable: Any, *, width: int = 100, color: bool = True) -> str:
    """Render with rich into a string (ANSI codes when ``color``), for prompt-toolkit to print."""
    from io import StringIO

    buf = StringIO()
    console = Console(
        file=buf,
        width=width,
        force_terminal=color,
        color_system="standard" if color else None,
        highlight=False,
        soft_wrap=False,
    )
    console.print(renderable)
    return buf.getvalue()


def live_line(p: Progress) -> str:
    """'Run ["count_left", 2] | openings 1 of 2 | 3.2 m | 12.4 s'."""
    counted = ""
    if p.target is not None:
        counted = say("chat.live_counted", counted=p.counted or 0, target=p.target)
    return say(
        "chat.live",
        state=str(p.state),
        command=str(p.command),
        counted=counted,
        distance_m=p.distance_m,
        sim_time_s=p.sim_time_s,
    )


def _cm(value_m: float) -> float:
    """Rounded to the centimetre, without a '-0.00'."""
    return round(value_m, 2) + 0.0


def toolbar_line(state: str, command: Any, x_m: float, y_m: float, yaw_rad: float) -> str:
    return say(
        "chat.toolbar",
        state=state,
        command=str(command) if command is not None else say("chat.toolbar_idle"),
        x_m=_cm(x_m),
        y_m=_cm(y_m),
        heading_deg=round(math.degrees(yaw_rad)) + 0.0,
    )


def live_pose_line(p: Progress) -> str:
    """The live line with the odometry pose, for the toolbar while the robot drives."""
    return say("chat.live_pose", live=live_line(p), x_m=_cm(p.pose.x_m), y_m=_cm(p.pose.y_m))
