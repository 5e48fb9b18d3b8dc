"""Issue 11: piped input bytes, closed pipes, signals and `nlnav rcl` bounds, on the real CLI."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from nlnav_cli.ui.piped import TooLong, byte_lines

ROOT = Path(__file__).resolve().parent.parent


def _env(home: Path, **extra: str) -> dict[str, str]:
    return dict(os.environ, XDG_DATA_HOME=str(home), **extra)


def _run(args: list[str], home: Path, stdin: bytes = b"", **env: str) -> Any:
    return subprocess.run(
        [sys.executable, "-m", "nlnav_cli", *args],
        input=stdin,
        capture_output=True,
        env=_env(home, **env),
        cwd=ROOT,
        timeout=180,
    )


def test_byte_lines_decodes_each_line_alone_and_bounds_length() -> None:
    data = b"this is the lab\n\xff\x9b bad\nok\n" + b"x" * 50 + b"\nlast"
    got = list(byte_lines(io.BytesIO(data), max_bytes=20))
    assert got[:3] == ["this is the lab\n", "\\xff\\x9b bad\n", "ok\n"]
    assert isinstance(got[3], TooLong) and got[3].size == 51
    assert got[4] == "last"


def test_invalid_utf8_under_a_strict_locale_runs_every_line(tmp_path: Path) -> None:
    stdin = b"this is the lab\ngo \x9b\x1b[2J left\xff\n:places\n"
    out = _run(
        ["--kb", str(tmp_path / "kb.json")],
        tmp_path,
        stdin,
        PYTHONIOENCODING="utf-8:strict",
        LC_ALL="en_US.UTF-8",
    )
    text = out.stdout.decode("utf-8")
    assert out.returncode == 0 and b"Traceback" not in out.stderr, out.stderr
    assert "> this is the lab" in text and "lab: about" in text
    assert "> go \\x9b\\x1b[2J left\\xff" in text
    assert "\x1b" not in text and b"\x9b" not in out.stdout


def test_a_line_with_no_end_is_skipped_with_a_message(tmp_path: Path) -> None:
    stdin = b"y" * 100_000 + b"\n:places\n"
    out = _run(["--kb", str(tmp_path / "kb.json")], tmp_path, stdin)
    text = out.stdout.decode()
    assert "That line is longer than 16384 bytes, so I skipped it." in text
    assert out.returncode == 0 and b"Traceback" not in out.stderr


@pytest.mark.parametrize(
    "args",
    [
        ["world"],
        ["rcl", '[["turn_left"]]'],
        ["parse", "take the second left"],
        ["--json"],
        [],
    ],
    ids=["world", "rcl", "parse", "chat-json", "chat"],
)
def test_a_closed_pipe_is_no_traceback(tmp_path: Path, args: list[str]) -> None:
    """`nlnav ... | head -0`: the reader is gone before the output is written."""
    r, w = os.pipe()
    os.close(r)
    proc = subprocess.run(
        [sys.executable, "-m", "nlnav_cli", *args],
        input=b"this is the lab\n:places\n",
        stdout=w,
        stderr=subprocess.PIPE,
        env=_env(tmp_path),
        cwd=ROOT,
        timeout=180,
    )
    os.close(w)
    assert b"Traceback" not in proc.stderr and b"BrokenPipe" not in proc.stderr, proc.stderr
    assert proc.returncode in (1, 141)  # 141: ours (128 + SIGPIPE); 1: rich's own handler


@pytest.mark.parametrize("sig", [signal.SIGHUP, signal.SIGQUIT])
def test_sighup_and_sigquit_save_and_say_so(tmp_path: Path, sig: signal.Signals) -> None:
    kb = tmp_path / "kb.json"
    proc = subprocess.Popen(
        [sys.executable, "-m", "nlnav_cli", "--kb", str(kb)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=_env(tmp_path),
        cwd=ROOT,
    )
    try:
        assert proc.stdin is not None and proc.stdout is not None
        proc.stdin.write(b"this is the lab\n")
        proc.stdin.flush()
        while b"lab" not in proc.stdout.readline():
            pass
        proc.send_signal(sig)
        code = proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = proc.stderr.read().decode() if proc.stderr else ""
    assert code == 0 and "Traceback" not in err
    assert f"{sig.name}: stopping; the places are saved." in err
    assert "lab" in json.loads(kb.read_text())["places"]


def test_rcl_deep_json_and_too_many_commands_are_clear_errors(tmp_path: Path) -> None:
    deep = "[" * 50_000 + "]" * 50_000
    out = _run(["rcl", deep], tmp_path)
    assert out.returncode == 2 and b"nested too deeply" in out.stderr
    assert b"Traceback" not in out.stderr
    many = json.dumps([["turn_left"]] * 201)
    out = _run(["rcl", "--file", "-"], tmp_path, many.encode())
    assert out.returncode == 2 and b"at most 200" in out.stderr


def test_rcl_reads_a_queue_file_and_caps_simulated_time(tmp_path: Path) -> None:
    queue = tmp_path / "q.json"
    queue.write_text(json.dumps([["turn_left"]] * 40))
    out = _run(["rcl", "--file", str(queue), "--max-sim-s", "3"], tmp_path)
    text = out.stdout.decode()
    assert out.returncode == 1, out.stderr
    assert b"I stopped after 3 simulated seconds" in out.stderr
    assert '["turn_left"]: Done.' in text and "Not run." in text
    out = _run(["rcl", "--file", "/dev/zero"], tmp_path)
    assert out.returncode == 2 and b"a device" in out.stderr


def _cpu_s(pid: int) -> float:
    """User + system CPU seconds of a process so far (Linux /proc)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_ctrl_c_during_rcl_reports_what_ran_and_exits_130(tmp_path: Path) -> None:
    queue = [["go_down_hall"], ["turn_around"]] * 100  # to and fro: the 900 s cap, ~6 s CPU
    proc = subprocess.Popen(
        [sys.executable, "-m", "nlnav_cli", "rcl", json.dumps(queue)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=_env(tmp_path),
        cwd=ROOT,
    )
    # Interrupt once the process has worked a while (CPU seconds, not wall time, so a busy
    # machine does not matter): start-up is ~1.5 s of CPU, the drive several more.
    deadline = time.monotonic() + 120
    while _cpu_s(proc.pid) < 3.0 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert b"Traceback" not in err and b"Interrupted" in err
    assert b"status Ready" in out and b"Not run." in out
