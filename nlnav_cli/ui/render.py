"""Turning a Reply into what a person reads: plain text for pipes and transcripts, rich for a
terminal. Only the front ends call these; the dialog core never prints.

rich is imported by the functions that draw with it, so piped mode starts without it."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

from nlnav_cli.control.contracts import Progress
from nlnav_cli.dialog.meta import heading_deg
from nlnav_cli.dialog.reply import Kind, Reply
from nlnav_cli.messages import say
from nlnav_cli.safe_text import clean

if TYPE_CHECKING:
    from rich.console import Group
    from rich.table import Table

ECHO_MAX_CHARS = 200
_STYLE = {"Ready": "green", "Run": "cyan", "Turn": "cyan", "Error": "red"}


def visible(text: str, limit: int = ECHO_MAX_CHARS) -> str:
    """What was typed, safe to print: control characters shown as escapes, long lines cut."""
    return clean(text.rstrip("\r\n"), limit=limit)


def frame_summary(frame: dict[str, Any]) -> str:
    """'(take, left, 2)': the frame's filled slots in thesis order (action, direction, ...)."""
    parts = [frame.get(k) for k in ("action", "direction", "count", "destination")]
    shown = [str(p) for p in parts if p not in (None, "")]
    if int(frame.get("repeat") or 1) > 1:
        shown.append(f"x{frame['repeat']}")  # 'take two rights': (take, right, 1, x2)
    return "(" + ", ".join(shown) + ")"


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
    """The frames, one row each; a 'times' column when a block repeats ('take two rights')."""
    from rich import box
    from rich.table import Table

    repeats = any(int(f.get("repeat") or 1) > 1 for f in reply.frames)
    table = Table(
        title="frames",
        title_justify="left",
        box=box.SIMPLE_HEAD,
        show_edge=False,
        padding=(0, 1),
        expand=False,
    )
    cols = ["#", "action", "direction", "count", *(["times"] if repeats else []), "destination"]
    for col in [*cols, "words"]:
        table.add_column(col, overflow="fold")
    for i, f in enumerate(reply.frames, 1):
        words = f.get("words") or ""
        if isinstance(words, list | tuple):
            words = " ".join(str(w) for w in words)
        cells = [f.get(k) for k in ("action", "direction", "count")]
        if repeats:
            cells.append(f.get("repeat") or 1)
        cells.append(f.get("destination"))
        row = [str(i), *("" if c is None else str(c) for c in cells), str(words)]
        table.add_row(*(clean(c) for c in row))
    return table


def rich_reply(reply: Reply, *, outcome_only: bool = False) -> Group:
    """Frames table, RCL queue and the answer, for the interactive chat; ``outcome_only``
    after a drive, when the frames and queue were shown before it moved."""
    from rich.console import Group
    from rich.text import Text

    parts: list[Any] = []
    if reply.kind is Kind.DIRECTIONS and reply.frames and not outcome_only:
        parts.append(frames_table(reply))
    if reply.rcl and reply.kind in (Kind.DIRECTIONS, Kind.ANSWER) and not outcome_only:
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

    from rich.console import Console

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


def live_line(p: Progress, to_go_m: float | None = None) -> str:
    """'Run ["count_left", 2] | openings 1 of 2 | 3.2 m driven | 12.4 s'; for a go-to, also
    the straight-line metres still to go."""
    counted = ""
    if p.target is not None:
        counted = say("chat.live_counted", counted=p.counted or 0, target=p.target)
    to_go = say("chat.live_to_go", to_go_m=to_go_m) if to_go_m is not None else ""
    return say(
        "chat.live",
        state=str(p.state),
        command=str(p.command),
        counted=counted,
        distance_m=p.distance_m,
        to_go=to_go,
        sim_time_s=p.sim_time_s,
    )


def _cm(value_m: float) -> float:
    """Rounded to the centimetre, without a '-0.00'."""
    return round(value_m, 2) + 0.0


def toolbar_line(
    state: str,
    command: Any,
    x_m: float,
    y_m: float,
    yaw_rad: float,
    *,
    at_place: str | None = None,
    region: str | None = None,
) -> str:
    """The idle toolbar: state, command, odometry pose, the known place it is at (if any)
    and, marked as such, the simulator's region."""
    extra = say("chat.toolbar_at", place=at_place) if at_place else ""
    if region is not None:
        extra += say("chat.toolbar_truth", region=region or "-")
    return say(
        "chat.toolbar",
        state=state,
        command=str(command) if command is not None else say("chat.toolbar_idle"),
        x_m=_cm(x_m),
        y_m=_cm(y_m),
        heading_deg=heading_deg(yaw_rad),
        at=extra,
    )


def live_pose_line(p: Progress, to_go_m: float | None = None, region: str | None = None) -> str:
    """The live line with the odometry pose, for the toolbar while the robot drives."""
    line = say(
        "chat.live_pose", live=live_line(p, to_go_m), x_m=_cm(p.pose.x_m), y_m=_cm(p.pose.y_m)
    )
    return line + (say("chat.toolbar_truth", region=region or "-") if region is not None else "")
