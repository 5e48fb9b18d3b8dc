"""Time from launching the chat to its first prompt, measured under a pseudo-terminal.

The chat only shows its interactive prompt when stdin is a terminal, so it is started
on a pty. prompt-toolkit asks the terminal for the cursor position just before it draws
the first prompt; the answer is sent as a terminal would, and the prompt counts as shown
when the prompt text then appears. The child is closed with Ctrl-D, or ended if it lingers.
"""

from __future__ import annotations

import os
import select
import subprocess
import tempfile
import time
from collections.abc import Sequence

CPR_REQUEST = b"\x1b[6n"
PROMPT_MARKERS: tuple[bytes, ...] = (b">",)  # the chat's prompt is "> "


def time_to_prompt(
    argv: Sequence[str],
    *,
    timeout_s: float = 60.0,
    markers: Sequence[bytes] = PROMPT_MARKERS,
) -> float | None:
    """Seconds until the prompt is drawn, or None when it never appeared in ``timeout_s``."""
    master, slave = os.openpty()
    with tempfile.TemporaryDirectory() as home:
        env = dict(os.environ, TERM="xterm-256color", XDG_DATA_HOME=home, COLUMNS="100")
        env.pop("NO_COLOR", None)
        t0 = time.perf_counter()
        proc = subprocess.Popen(
            list(argv), stdin=slave, stdout=slave, stderr=slave, env=env, close_fds=True
        )
        os.close(slave)
        seen = b""  # output after the cursor-position request
        asked = False
        shown: float | None = None
        try:
            while time.perf_counter() - t0 < timeout_s and proc.poll() is None:
                ready, _, _ = select.select([master], [], [], 0.05)
                if not ready:
                    continue
                try:
                    chunk = os.read(master, 65536)
                except OSError:  # the child closed the terminal
                    break
                if not asked and CPR_REQUEST in chunk:
                    os.write(master, b"\x1b[1;1R")  # answer as a real terminal would
                    asked = True
                    chunk = chunk.split(CPR_REQUEST, 1)[1]
                if asked:
                    seen += chunk
                    if not markers or any(m in seen for m in markers):
                        shown = time.perf_counter() - t0
                        break
        finally:
            _close(proc, master)
        return shown


def _close(proc: subprocess.Popen[bytes], master: int) -> None:
    """Leave politely (Ctrl-D), then end only this child if it does not go."""
    try:
        if proc.poll() is None:
            os.write(master, b"\x04")
            try:
                proc.wait(timeout=3.0)
            except subprocess.TimeoutExpired:
                proc.terminate()
                try:
                    proc.wait(timeout=3.0)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
    finally:
        os.close(master)
