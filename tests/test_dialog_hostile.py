"""Issue 7 for the chat: any line, or any run of lines, gets a reply; never a traceback.

One Session is reused; lines are kept from driving far (the robot may start a
short move), and after every line the robot is Ready or Error, not in contact.
"""

from __future__ import annotations

import json
from collections.abc import Iterator

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nlnav_cli.control.contracts import RobotState
from nlnav_cli.dialog.session import Session
from nlnav_cli.ui.render import json_line

HOSTILE = [
    "",
    " ",
    "\t\t",
    "\x00\x01\x1b[31mred\x7f",
    "\u200b\u200d\u2060\ufeff",
    "go\u200bto\u200bthe\u200bkitchen",
    "\U0001f916\U0001f6aa\u27a1\ufe0f",
    "\u0627\u0630\u0647\u0628 \u0625\u0644\u0649 \u0627\u0644\u0645\u0637\u0628\u062e",
    "\u53f3\u306b\u66f2\u304c\u3063\u3066",
    "$(rm -rf /); `reboot`",
    "'; DROP TABLE places; --",
    "take the 1000th door on the left",
    "take the -1 left",
    "take the zeroth right",
    "go 0.5 rooms",
    ":",
    "::::",
    ":load /nonexistent/x.json",
    ":save /proc/forbidden.json",
    ":world ../../etc/passwd",
    "yes",
    "no",
    "stop",
    "go to the",
    "go to the " + "x" * 300,
    "this is " + "\u00e9" * 50,
    "a" * 10_000,
    "left " * 400,
]

# Short, cheap directions and answers a person might mix in.
CHEAP = ["turn left", "turn right", "turn around", "stop", "yes", "no", ":where", ":places"]


@pytest.fixture(scope="module")
def session() -> Iterator[Session]:
    s = Session("house", "start", seed=1, memory_only=True)
    yield s
    s.close()


def _check(session: Session, line: str) -> None:
    reply = session.handle(line)
    assert reply.reply.strip(), f"no reply to {line[:40]!r}"
    assert json.loads(json_line(reply))["input"] == line  # --json can always print it
    assert reply.status in (str(RobotState.READY), str(RobotState.ERROR))
    assert session.internal_errors == []
    assert session.rig.sim.collisions == 0


@pytest.mark.parametrize("line", HOSTILE, ids=range(len(HOSTILE)))
def test_hostile_lines(session: Session, line: str) -> None:
    _check(session, line)


@settings(
    max_examples=25,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    derandomize=True,
)
@given(st.text(max_size=120))
def test_random_text(session: Session, line: str) -> None:
    if any(w in line.lower() for w in ("go", "take", "down", "forward", "straight", "hall")):
        line = line.replace("o", "0")  # keep random text from driving down the hall
    _check(session, line)


@settings(
    max_examples=8,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    derandomize=True,
)
@given(st.lists(st.sampled_from(HOSTILE[:24] + CHEAP), min_size=1, max_size=6))
def test_random_sequences(session: Session, lines: list[str]) -> None:
    session.reset()
    for line in lines:
        _check(session, line)
