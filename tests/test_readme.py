"""The README's sessions are the golden transcripts' output, and its first screen is the
chat's own welcome: an example there gives the same output on every machine."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from rich.text import Text

from nlnav_cli.messages import say
from nlnav_cli.ui.render import render_ansi
from nlnav_cli.ui.transcript import read_transcript

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _block_after(command: str) -> list[str]:
    """The lines of the ```text block that starts with ``$ command``."""
    m = re.search(r"```text\n\$ " + re.escape(command) + r"\n(.*?)```", README, re.S)
    assert m, f"the README has no session for {command!r}"
    return m.group(1).splitlines()


def _body(name: str) -> list[str]:
    text = (ROOT / "transcripts" / name).read_text(encoding="utf-8").splitlines()
    return [ln for ln in text if not ln.startswith("#")]


@pytest.mark.parametrize(
    ("command", "golden", "script"),
    [
        ("nlnav < examples/directions.txt", "readme_session.txt", "directions.txt"),
        ("nlnav --confirm < examples/preview.txt", "preview.txt", "preview.txt"),
    ],
)
def test_readme_sessions_are_golden_transcripts(command: str, golden: str, script: str) -> None:
    assert _block_after(command) == _body(golden)
    inputs = read_transcript(ROOT / "transcripts" / golden).inputs
    lines = (ROOT / "examples" / script).read_text(encoding="utf-8").splitlines()
    assert list(inputs) == lines
    options = read_transcript(ROOT / "transcripts" / golden).options
    assert ("--confirm" in options) == ("--confirm" in command)


def test_readme_first_screen_is_the_welcome_at_80_columns() -> None:
    welcome = say("chat.welcome", world="house", example=say("chat.welcome_example"))
    shown = [ln.rstrip() for ln in render_ansi(Text(welcome), width=80, color=False).splitlines()]
    m = re.search(r"## The first screen\n.*?```text\n(.*?)```", README, re.S)
    assert m
    assert m.group(1).splitlines()[: len(shown)] == shown
