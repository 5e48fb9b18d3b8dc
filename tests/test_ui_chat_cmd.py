"""`nlnav` and `nlnav run` as a person runs them: real processes, pipes, signals and files."""

from __future__ import annotations

import contextlib
import json
import os
import queue
import select
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from nlnav_cli.cli import main

ROOT = Path(__file__).resolve().parents[1]


def _nlnav(*args: str, stdin: str = "", env_home: Path) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, XDG_DATA_HOME=str(env_home))
    return subprocess.run(
        [sys.executable, "-m", "nlnav_cli", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=300,
        env=env,
        cwd=ROOT,
    )


def _read_until(proc: subprocess.Popen[str], marker: str, timeout_s: float = 120) -> str:
    """Read the child's stdout in a thread until ``marker`` shows (pipes buffer whole lines)."""
    assert proc.stdout is not None
    lines: queue.Queue[str] = queue.Queue()
    stream = proc.stdout

    def pump() -> None:
        for line in stream:
            lines.put(line)

    threading.Thread(target=pump, daemon=True).start()
    seen = ""
    deadline = time.monotonic() + timeout_s
    while marker not in seen and time.monotonic() < deadline:
        with contextlib.suppress(queue.Empty):
            seen += lines.get(timeout=0.5)
    return seen


def test_piped_eof_in_the_middle_of_a_question_saves_and_exits_0(tmp_path: Path) -> None:
    kb = tmp_path / "kb.json"
    out = _nlnav("--kb", str(kb), stdin="this is the lab\ngo to the kitchen\n", env_home=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[0] == "> this is the lab"
    assert "I don't know where the kitchen is. Can you tell me how to get there?" in out.stdout
    assert "\x1b[" not in out.stdout  # no colour codes when piped
    assert "Traceback" not in out.stderr
    data = json.loads(kb.read_text())
    assert set(data["places"]) == {"lab"} and data["world"] == "house"
    assert data["extra"]["map"]["format"] == "nlnav-grid-1"


def test_sigterm_while_driving_stops_saves_and_exits_0(tmp_path: Path) -> None:
    kb = tmp_path / "kb.json"
    env = dict(os.environ, XDG_DATA_HOME=str(tmp_path))
    proc = subprocess.Popen(
        [sys.executable, "-m", "nlnav_cli", "--kb", str(kb)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
        cwd=ROOT,
    )
    try:
        assert proc.stdin is not None
        proc.stdin.write("you are now in the kitchen\n")
        proc.stdin.flush()
        seen = _read_until(proc, "I'll remember this place as the kitchen.")
        assert "I'll remember this place as the kitchen." in seen
        proc.stdin.write("go down the hallway and turn around and go down the hallway\n")
        proc.stdin.flush()
        time.sleep(1.0)
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert code == 0
    assert "Traceback" not in (proc.stderr.read() if proc.stderr else "")
    assert "kitchen" in json.loads(kb.read_text())["places"]


def test_a_bad_places_file_is_named_and_left_alone(tmp_path: Path) -> None:
    kb = tmp_path / "kb.json"
    kb.write_text('{"format": "nlnav-places", "version": 1, "places": {"a": ')
    before = kb.read_bytes()
    out = _nlnav("--kb", str(kb), stdin="this is the lab\n:places\n", env_home=tmp_path)
    assert out.returncode == 0, out.stderr
    first = out.stdout.splitlines()[0]
    assert first.startswith(f"I could not read the places file {kb}: it is not valid JSON")
    assert "will not overwrite it" in first
    assert "lab: about x=0.0 m" in out.stdout  # kept in memory
    assert kb.read_bytes() == before


def test_run_check_passes_on_a_golden_transcript_and_fails_on_a_changed_one(
    tmp_path: Path,
) -> None:
    golden = ROOT / "transcripts" / "not_understood.txt"
    out = _nlnav("run", "--check", str(golden), env_home=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout == golden.read_text()
    changed = tmp_path / "changed.txt"
    changed.write_text(golden.read_text().replace("Could you say it", "Would you say it", 1))
    out = _nlnav("run", "--check", str(changed), env_home=tmp_path)
    assert out.returncode == 1
    assert any(ln.startswith("-") and "Would you say it" in ln for ln in out.stderr.splitlines())


def test_a_bad_world_or_pose_is_a_message_not_a_traceback(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    assert main(["--world", "nowhere"]) == 2
    err = capsys.readouterr().err
    assert "nowhere" in err and "Traceback" not in err
    bad = tmp_path / "bad.world"
    bad.write_text("name bad\nspace hall 0 0 1\n")
    assert main(["--world", str(bad)]) == 2
    err = capsys.readouterr().err
    assert str(bad) in err and "line 2" in err
    assert main(["--start", "the_moon"]) == 2
    assert "the_moon" in capsys.readouterr().err
    assert main(["run", str(tmp_path / "missing.txt")]) == 2
    assert "missing.txt" in capsys.readouterr().err


def test_startup_check_prints_the_time_to_the_first_prompt(tmp_path: Path) -> None:
    out = _nlnav("--startup-check", env_home=tmp_path)
    assert out.returncode == 0, out.stderr
    fields = dict(item.split("=") for item in out.stdout.split())
    assert set(fields) == {"startup_s", "model_ready_s"}
    assert 0 < float(fields["startup_s"]) <= float(fields["model_ready_s"])


def test_interactive_on_a_terminal_then_sigterm_saves_and_exits_0(tmp_path: Path) -> None:
    """The real chat on a pseudo-terminal: prompt, a reply, then SIGTERM ends it cleanly."""
    kb = tmp_path / "kb.json"
    master, slave = os.openpty()
    env = dict(os.environ, XDG_DATA_HOME=str(tmp_path), TERM="xterm-256color", COLUMNS="100")
    proc = subprocess.Popen(
        [sys.executable, "-m", "nlnav_cli", "--kb", str(kb)],
        stdin=slave,
        stdout=slave,
        stderr=slave,
        env=env,
        cwd=ROOT,
        close_fds=True,
    )
    os.close(slave)
    seen = b""

    def pump(until: bytes, timeout_s: float = 120) -> bool:
        nonlocal seen
        deadline = time.monotonic() + timeout_s
        while until not in seen and time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 65536)
                except OSError:
                    return until in seen
                seen += chunk
                if b"\x1b[6n" in chunk:
                    os.write(master, b"\x1b[1;1R")  # answer the cursor query as a terminal does
        return until in seen

    try:
        assert pump(b"Ctrl-D")
        os.write(master, b"this is the lab\r")
        assert pump(b"I'll remember this place as the lab.")
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(timeout=60)
        pump(b"\x00", timeout_s=0.5)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        os.close(master)
    assert code == 0
    assert b"Traceback" not in seen
    assert "lab" in json.loads(kb.read_text())["places"]
    assert "this is the lab" in (tmp_path / "nlnav" / "history").read_text()


def test_piped_mode_starts_fresh_unless_kb_is_given_and_says_what_it_remembers(
    tmp_path: Path,
) -> None:
    """A README example gives the same output on every machine: saved places stay out of
    piped mode unless --kb names them, and then it says what came back and from where."""
    from nlnav_cli.dialog.places.kb import KnowledgeBase
    from nlnav_cli.sim.interfaces import Pose2D

    saved = tmp_path / "nlnav" / "places" / "house.json"  # the per-world default file
    saved.parent.mkdir(parents=True)  # a save makes no folder outside nlnav's own (issue 11)
    KnowledgeBase("house", "start", saved).save("lab", Pose2D(1.0, 0.0, 0.0))
    assert saved.is_file()
    out = _nlnav(stdin=":places\n", env_home=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == [
        "> :places",
        "I know 1 place:",
        "  start: about x=0.0 m, y=0.0 m, facing about 0 degrees",
    ]
    out = _nlnav("--kb", str(saved), stdin=":places\n", env_home=tmp_path)
    first = out.stdout.splitlines()[0]
    assert first == f"I remember 1 place in house from last time: lab (from {saved}; " + (
        "--fresh starts without them)."
    )
    assert "lab: about x=1.0 m" in out.stdout
    empty = _nlnav(stdin="", env_home=tmp_path)  # stdin already at its end
    assert empty.returncode == 0 and "no directions on standard input" in empty.stderr


def test_fresh_and_confirm_flags_and_version(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from nlnav_cli.cli import build_parser, main
    from nlnav_cli.ui.chat_cmd import open_session

    args = build_parser().parse_args(["chat", "--fresh", "--confirm", "--kb", str(tmp_path / "k")])
    session = open_session(args)
    try:
        assert session.kb.path is None and session.confirm is True
        assert session.memory_notice().startswith("I'm starting fresh in house")
    finally:
        session.close()
    assert main(["--version"]) == 0  # argparse's exit becomes main's status
    assert capsys.readouterr().out.strip() == "nlnav 0.1.0"
    help_text = build_parser()._subparsers._group_actions[0].choices["chat"].format_help()
    assert "Piped input starts fresh unless --kb" in " ".join(help_text.split())
