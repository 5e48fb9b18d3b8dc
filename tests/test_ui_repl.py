"""The real prompt-toolkit application, driven through a pipe input."""

from __future__ import annotations

import asyncio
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


def test_meta_commands_and_quit(session: Session, tmp_path: Path) -> None:
    session.reset()
    hist = tmp_path / "history"
    code, text = _run(session, [":places\n", ":quit\n"], history=FileHistory(str(hist)))
    assert code == 0
    assert "Places I know (1):" in text and "Bye." in text
    assert ":places" in hist.read_text()


def test_ctrl_c_at_the_prompt_keeps_the_chat(session: Session) -> None:
    session.reset()
    code, text = _run(session, ["\x03", ":where\n", ":quit\n"])
    assert code == 0 and "I think I'm at" in text
    assert "(Ctrl-D or :quit leaves" in text


def test_stop_while_driving_stops_the_robot_and_keeps_the_session(session: Session) -> None:
    session.reset()
    code, text = _run(
        session,
        ["go down the hallway\n", _until_running, "stop\n", _until_idle, ":where\n"],
        pace=1.0,
    )
    assert code == 0
    assert "Stopped. I dropped the rest of the directions." in text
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
