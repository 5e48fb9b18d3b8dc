"""Memory figures for ``nlnav bench --memory``: peak resident memory and growth per drive.

Peak memory is measured from outside, the way a person's machine feels it: the
resident memory of the whole process tree (a chat, or eval with its workers), sampled
while it runs. Growth is measured inside one chat session over many drives, after a
warm-up, so caches filled once (the language model, the map's first rooms) do not count.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096
# One drive of the growth figure: there and back along the first hallway.
DRIVE_LINES = ("go forward 2 metres", "turn around")


def rss_mb(pid: int | str = "self") -> float:
    """Resident memory of one process in MB (0 when it is gone)."""
    try:
        with open(f"/proc/{pid}/statm", encoding="ascii") as fh:
            return int(fh.read().split()[1]) * PAGE / 2**20
    except (OSError, ValueError, IndexError):
        return 0.0


def _children() -> dict[int, list[int]]:
    tree: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii", errors="replace") as fh:
                ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        tree.setdefault(ppid, []).append(int(entry))
    return tree


def tree_rss_mb(pid: int) -> float:
    """Resident memory of ``pid`` and all its descendants, in MB."""
    tree = _children()
    total, todo = 0.0, [pid]
    while todo:
        p = todo.pop()
        total += rss_mb(p)
        todo.extend(tree.get(p, ()))
    return total


def peak_tree_mb(argv: Sequence[str], *, stdin: bytes = b"", every_s: float = 0.1) -> float:
    """Run ``argv`` to the end and return the peak resident memory of its process tree.

    The child keeps its places in a scratch data folder, never the person's.
    """
    with tempfile.TemporaryDirectory(prefix="nlnav-mem-") as home:
        env = dict(os.environ, XDG_DATA_HOME=home)
        return _peak(argv, stdin, every_s, env)


def _peak(argv: Sequence[str], stdin: bytes, every_s: float, env: dict[str, str]) -> float:
    proc = subprocess.Popen(
        list(argv),
        stdin=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
    )
    assert proc.stdin is not None
    proc.stdin.write(stdin)
    proc.stdin.close()
    peak = 0.0
    while proc.poll() is None:
        peak = max(peak, tree_rss_mb(proc.pid))
        time.sleep(every_s)
    return peak


def growth_per_drive(drives: int, warmup: int = 20) -> dict[str, float]:
    """Resident memory growth of one chat session over ``drives`` drives (after ``warmup``)."""
    import gc

    from nlnav_cli.dialog.session import Session

    session = Session("house", "start", seed=0, memory_only=True)
    try:

        def drive() -> None:
            for line in DRIVE_LINES:
                reply = session.handle(line)
                if reply.status != "Ready":  # keep the robot in the hallway whatever happens
                    session.handle(":reset")

        for _ in range(warmup):
            drive()
        gc.collect()
        before = rss_mb()
        t0 = time.perf_counter()
        for _ in range(drives):
            drive()
        gc.collect()
        after = rss_mb()
        wall_s = time.perf_counter() - t0
    finally:
        session.close()
    grown = max(0.0, after - before)
    return {
        "mem_drives": float(drives),
        "mem_growth_mb": grown,
        "mem_growth_kb_per_drive": 1024.0 * grown / drives,
        "mem_session_rss_mb": after,
        "mem_drive_wall_s": wall_s / drives,
    }


def chat_peak_mb(python: str, transcript: Path) -> float:
    """Peak of one piped chat session replaying ``transcript``'s inputs."""
    from nlnav_cli.ui.transcript import read_transcript

    lines = [i for i in read_transcript(transcript).inputs if i is not None]
    stdin = ("\n".join(lines) + "\n").encode()
    return peak_tree_mb([python, "-m", "nlnav_cli"], stdin=stdin)


def eval_peak_mb(python: str, corpus: Path, jobs: int) -> float:
    return peak_tree_mb([python, "-m", "nlnav_cli", "eval", str(corpus), "--jobs", str(jobs)])
