"""The real prompt-toolkit application, driven through a pipe input."""

from __future__ import annotations

import asyncio
import math
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.history import FileHistory
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from nlnav_cli.dialog.session import Session
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.ui.repl import ChatCompleter, Repl, lexicon_words


@pytest.fixture(scope="module")
def session() -> Iterator[Session]:
    s = Session("house", "start", seed=0, memory_only=True)
    yield s
    s.close()


def _run(session: Session, feed: list[str], **kw: object) -> tuple[int, str]:
    """Run the REPL; each item of ``feed`` is sent when the previous one has been read."""
    out: list[str] = []
    with create_pipe_input() as pipe:
        repl = Repl(session, input=pipe, output=DummyOutput(), write=out.append, color=False, **kw)

        SENT[0] = 0

        def feeder() -> None:
            for item in feed:
                if callable(item):
                    item(repl)
                else:
                    pipe.send_text(item)
                    SENT[0] += item.count("\n")
                    time.sleep(0.05)
            pipe.close()

        t = threading.Thread(target=feeder, daemon=True)
        t.start()
        code = asyncio.run(repl.run_async())
        t.join(timeout=30)
    return code, "".join(out)


SENT = [0]  # lines the feeder has sent in the current run


def _until_running(repl: Repl) -> None:
    deadline = time.monotonic() + 20
    while not repl.running and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.2)


def _until_idle(repl: Repl) -> None:
    """Wait until the prompt has read every line sent so far and the robot is idle."""
    deadline = time.monotonic() + 60
    while (repl.running or repl.submitted < SENT[0]) and time.monotonic() < deadline:
        time.sleep(0.02)


def _pause(repl: Repl) -> None:
    time.sleep(0.3)  # completion runs in the background: let it land before Enter


def _until_driving(repl: Repl) -> None:
    deadline = time.monotonic() + 30
    while not (repl.running and repl.session.driving) and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.2)


def test_meta_commands_and_quit(session: Session, tmp_path: Path) -> None:
    session.reset()
    hist = tmp_path / "history"
    code, text = _run(session, [":places\n", ":quit\n"], history=FileHistory(str(hist)))
    assert code == 0
    assert "I know 1 place:" in text and "Bye." in text
    assert ":places" in hist.read_text()


def test_first_screen_names_the_world_an_example_and_the_map(session: Session) -> None:
    session.reset()
    code, text = _run(session, [":quit\n"], width=80)
    first = text.split("Bye.")[0]
    assert "'house'" in first and "go down the hallway" in first and ":map" in first
    assert "for this session only" in first  # memory-only session: says where places go
    for row in first.splitlines():
        assert len(row) <= 80
        assert not row.endswith(("hallwa", "th", "lef"))  # wrapped between words, not in one


@pytest.mark.parametrize("word", ["quit", "bye", "exit"])
def test_quit_without_the_colon_leaves(session: Session, word: str) -> None:
    session.reset()
    code, text = _run(session, [f"{word}\n", ":where\n"])
    assert code == 0 and "Bye." in text
    assert "I think I'm at" not in text  # it left before reading the next line


def test_history_recalls_the_last_line(session: Session, tmp_path: Path) -> None:
    session.reset()
    hist = FileHistory(str(tmp_path / "history"))
    feed = [":places\n", _pause, "\x1b[A", _pause, "\n", ":quit\n"]
    code, text = _run(session, feed, history=hist)
    assert code == 0 and text.count("I know 1 place:") == 2  # up arrow + Enter ran it again


def test_tab_completes_at_the_prompt(session: Session) -> None:
    session.reset()
    code, text = _run(session, [":pla\t", _pause, "\n", ":quit\n"])
    assert code == 0 and "I know 1 place:" in text
def test_ctrl_c_at_the_prompt_keeps_the_chat(session: Session) -> None:
    session.reset()
    code, text = _run(session, ["\x03", ":where\n", ":quit\n"])
    assert code == 0 and "I think I'm at" in text
    assert "(Ctrl-D or :quit leaves" in text


def test_stop_while_driving_stops_the_robot_and_keeps_the_session(session: Session) -> None:
    """Shown before it moves; :where answers while it drives; new words wait; stop drops them."""
    session.reset()
    feed = [
        "go down the hallway\n",
        _until_driving,
        ":where\n",
        ":reset\n",
        "turn left\n",
        "stop\n",
        _until_idle,
        ":where\n",
    ]
    code, text = _run(session, feed, pace=1.0)
    assert code == 0
    text = " ".join(text.split())  # replies are wrapped to the terminal's width
    understood = text.index("I understood: go down the hallway.")
    where = text.index("I think I'm at")
    stopped = text.index("Stopped. I dropped the rest of the directions.")
    assert understood < where < stopped  # shown before it moved; answered while driving
    assert '"go_down_hall"' in text[:where]  # the queue, before it moved
    assert "I can't do :reset while I drive" in text
    assert "I'll do that when I finish these directions" in text
    assert "I dropped what you typed while I drove: 'turn left'" in text
    assert "I think I'm at" in text
    assert session.state.value == "Ready" and session.rig.sim.collisions == 0
    assert session.truth()["region"] in ("entrance", "hall1")


def test_ctrl_c_while_driving_stops_the_robot(session: Session) -> None:
    session.reset()
    code, text = _run(
        session, ["go down the hallway\n", _until_running, "\x03", _until_idle], pace=1.0
    )
    assert code == 0 and "Stopped. I dropped the rest of the directions." in text


def test_eof_in_the_middle_of_a_question(session: Session) -> None:
    session.reset()
    code, text = _run(session, ["go to the kitchen\n", lambda r: _until_idle(r)])
    assert code == 0 and "Can you tell me how to get there?" in text


def test_map_is_drawn_after_a_drive(session: Session) -> None:
    session.reset()
    code, text = _run(session, ["turn left\n", _until_idle, ":map\n"], width=80)
    assert code == 0
    assert "\u2588" in text  # walls seen by the lidar, drawn as blocks


def test_completion_words_come_from_the_lexicon() -> None:
    words = lexicon_words()
    assert "hallway" in words and "left" in words


def test_completion_of_meta_commands_places_and_words(session: Session) -> None:
    session.kb.save("kitchen", Pose2D(1.0, 2.0, 0.0))
    completer = ChatCompleter(session, ["hallway", "left"])

    def complete(text: str) -> list[str]:
        doc = Document(text, len(text))
        return [c.text for c in completer.get_completions(doc, CompleteEvent())]

    assert complete(":he") == [":help"]
    assert set(complete(":")) >= {":help", ":where", ":quit", ":map"}
    assert complete("go to the kit") == ["kitchen"]
    assert complete("go down the hall") == ["hallway"]
    assert complete("") == []
    assert set(complete(":world ")) >= {"house", "office"}
    assert complete(":world ho") == ["house"]
    assert complete(":confirm o") == ["on", "off"]


def test_completion_offers_real_words_only(tmp_path: Path) -> None:
    words = set(lexicon_words())
    assert {"hallway", "second", "left", "door", "kitchen"} - words == {"kitchen"}
    assert not {"hallwy", "hafta", "kinda", "gonna", "plz", "lft"} & words
    (tmp_path / "places.json").write_text("{}")
    s = Session("house", "start", seed=0, memory_only=True)
    try:
        completer = ChatCompleter(s, words)
        doc = Document(f":load {tmp_path}/pla", len(f":load {tmp_path}/pla"))
        assert [c.text for c in completer.get_completions(doc, CompleteEvent())] == ["ces.json"]
    finally:
        s.close()


def test_preview_mode_waits_for_yes_and_steps(session: Session) -> None:
    session.reset()
    feed = [
        ":confirm on\n",
        "turn left then turn around\n",
        _until_idle,
        ":step\n",
        _until_idle,
        "yes\n",
        _until_idle,
        "turn around\n",
        _until_idle,
        "no\n",
        ":confirm off\n",
    ]
    yaw0 = session.truth()["yaw"]
    try:
        code, text = _run(session, feed)
    finally:
        session.confirm = False
    assert code == 0
    text = " ".join(text.split())  # replies are wrapped to the terminal's width
    assert "I understood: turn left, then turn around. Shall I go ahead?" in text
    assert "One command: turn left." in text and "Next: turn around." in text
    assert "OK, I won't go." in text and "Preview is off" in text
    turned = math.remainder(session.truth()["yaw"] - yaw0, math.tau)
    assert turned == pytest.approx(-math.pi / 2, abs=0.15)  # left, around; not the 2nd around
