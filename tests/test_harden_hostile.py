"""Issue 11: generated garbage through piped mode, `nlnav parse`, `nlnav rcl` and world loading.

One seeded generator (deterministic, a few seconds in all): bytes that are not UTF-8,
terminal escapes, deep JSON, huge and odd numbers, meta-commands with junk arguments.
Every answer must be a message; no traceback, no exception but the documented ones.
"""

from __future__ import annotations

import json
import os
import random
import subprocess
import sys
from pathlib import Path

import pytest

from nlnav_cli.cli import main
from nlnav_cli.rcl import SPEC, RclError, parse_queue
from nlnav_cli.sim.world import WorldError, parse_world

ROOT = Path(__file__).resolve().parent.parent
SEED = 11
WORDS = ["go", "left", "right", "second", "door", "metres", "forward", "the", "kitchen", "turn"]
WORDS += ["nan", "inf", "-1", "1e309", "0.0001", "99999999999", "1st", "last", "save", "stop"]
JUNK = ["\x1b[2J", "\x1b]0;t\x07", "\x9b", "\x00", "\u202e", "\ufeff", "\r", "\t", "\\", "'", '"']


def _text(rng: random.Random, n: int = 12) -> str:
    parts = [rng.choice(WORDS + JUNK) if rng.random() < 0.8 else chr(rng.randrange(1, 0x2FFF))
             for _ in range(rng.randrange(1, n))]  # fmt: skip
    return rng.choice([" ", "", "  "]).join(parts)


def _json(rng: random.Random, depth: int = 0) -> object:
    roll = rng.random()
    if depth > 3 or roll < 0.3:
        return rng.choice([*SPEC, "", None, True, 0, -1, 1.5, 1e308, "left", _text(rng, 4)])
    if roll < 0.8:
        return [_json(rng, depth + 1) for _ in range(rng.randrange(0, 4))]
    return {_text(rng, 3): _json(rng, depth + 1)}


def _queue_text(rng: random.Random) -> str:
    roll = rng.random()
    if roll < 0.1:
        return "[" * rng.randrange(1000, 60_000)
    if roll < 0.2:
        return _text(rng)
    text = json.dumps(_json(rng))
    if rng.random() < 0.2:  # cut or spliced JSON
        cut = rng.randrange(len(text) + 1)
        text = text[:cut] + _text(rng, 3)
    return text


def test_garbage_on_stdin_gives_replies_not_tracebacks(tmp_path: Path) -> None:
    rng = random.Random(SEED)
    lines: list[bytes] = []
    for _ in range(30):
        roll = rng.random()
        if roll < 0.25:
            line = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 80)))
        elif roll < 0.4:
            meta = rng.choice([":load", ":world", ":save", ":where", ":places", ":map", ":help"])
            arg = _text(rng, 4).replace("/", "_")  # :save writes; keep it in the scratch folder
            line = f"{meta} {arg}".encode("utf-8", "surrogatepass")
        else:
            line = _text(rng).encode("utf-8", "surrogatepass")
        lines.append(line.replace(b"\n", b" ").replace(b":quit", b"quit"))
    env = dict(os.environ, XDG_DATA_HOME=str(tmp_path), PYTHONIOENCODING="utf-8:strict")
    for mode, given in (([], lines), (["--json"], lines[:8])):
        out = subprocess.run(
            [sys.executable, "-m", "nlnav_cli", *mode],
            input=b"\n".join(given) + b"\n" + b"z" * 40_000 + b"\n",
            capture_output=True,
            env=env,
            cwd=tmp_path,
            timeout=600,
        )
        assert b"Traceback" not in out.stderr, out.stderr[-3000:]
        assert out.returncode == 0, out.stderr[-3000:]
        assert b"\x1b" not in out.stdout and b"\x9b" not in out.stdout
        assert out.stdout.count(b"\n") >= len(given)


def test_garbage_through_nlnav_parse(capsys: pytest.CaptureFixture[str]) -> None:
    rng = random.Random(SEED + 1)
    for _ in range(30):
        args = ["parse", _text(rng, 20)]
        if rng.random() < 0.3:
            args.append("--json")
        assert main(args) in (0, 1)  # 1: nothing understood (nlnav parse's exit status)
        out = capsys.readouterr()
        assert "\x1b" not in out.out and "\x9b" not in out.out


def test_garbage_through_nlnav_rcl(capsys: pytest.CaptureFixture[str]) -> None:
    rng = random.Random(SEED + 2)
    ran = 0
    for _ in range(200):
        text = _queue_text(rng)
        try:
            parse_queue(text)
        except RclError:
            assert main(["rcl", "--", text]) == 2  # "--": garbage may start with "-"
            err = capsys.readouterr().err
            assert "not a valid RCL queue" in err and "\x1b" not in err
            continue
        if ran < 1:  # a valid queue drives: one, capped at 5 simulated seconds
            ran += 1
            assert main(["rcl", "--max-sim-s", "5", text]) in (0, 1)
            assert "\x1b" not in capsys.readouterr().out


def test_garbage_world_files_give_world_errors(tmp_path: Path) -> None:
    rng = random.Random(SEED + 3)
    house = (ROOT / "worlds" / "house.world").read_text(encoding="utf-8").splitlines()
    keywords = ["space", "door", "pose", "box", "cylinder", "name", "#"]
    for _ in range(150):
        lines = list(house)
        for _ in range(rng.randrange(1, 6)):
            at = rng.randrange(len(lines) + 1)
            junk = f"{rng.choice(keywords)} {_text(rng, 6)} {rng.uniform(-1e9, 1e9)}"
            lines.insert(at, junk if rng.random() < 0.7 else _text(rng, 30))
        if rng.random() < 0.2:
            lines = [ln[::-1] for ln in lines]
        try:
            parse_world("\n".join(lines), tmp_path / "w.world")
        except WorldError as exc:
            assert str(exc)
