"""Issue 11: every file nlnav reads is bounded and must be a regular file; the one sanitiser."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
from pathlib import Path
from typing import Any

import pytest

from nlnav_cli.dialog.places.kb import KbError, KnowledgeBase, read_places_file
from nlnav_cli.eval.cases.corpus import load_corpus, parse_corpus
from nlnav_cli.files import FileRefused, read_bytes
from nlnav_cli.safe_text import clean
from nlnav_cli.sim.world import WorldError, load_world
from nlnav_cli.ui.transcript import read_transcript

ROOT = Path(__file__).resolve().parent.parent


def _nlnav(*args: str, stdin: str = "", env_home: Path, timeout: float = 120) -> Any:
    env = dict(os.environ, XDG_DATA_HOME=str(env_home))
    return subprocess.run(
        [sys.executable, "-m", "nlnav_cli", *args],
        input=stdin,
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=timeout,
    )


def test_read_bytes_refuses_devices_folders_and_fifos(tmp_path: Path) -> None:
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    for path, kind in (("/dev/zero", "a device"), (tmp_path, "a folder"), (fifo, "named pipe")):
        with pytest.raises(FileRefused) as exc:
            read_bytes(path, max_bytes=1024)  # a FIFO with no writer must not hang
        assert kind in str(exc.value) and "not a regular file" in str(exc.value)


def test_read_bytes_caps_the_size(tmp_path: Path) -> None:
    big = tmp_path / "big"
    big.write_bytes(b"x" * 2049)
    with pytest.raises(FileRefused, match="larger than 2 KB"):
        read_bytes(big, max_bytes=2048)
    assert read_bytes(big, max_bytes=4096) == b"x" * 2049
    with pytest.raises(FileRefused, match="NUL"):
        read_bytes("a\0b", max_bytes=10)


def test_every_reader_refuses_dev_zero_with_a_message(tmp_path: Path) -> None:
    with pytest.raises(KbError, match="a device, not a regular file"):
        read_places_file(Path("/dev/zero"))
    with pytest.raises(WorldError, match="a device, not a regular file"):
        load_world("/dev/zero")
    with pytest.raises(OSError, match="a device"):
        read_transcript(Path("/dev/zero"))
    with pytest.raises(OSError, match="a device"):
        load_corpus(Path("/dev/zero"))


def test_a_fifo_as_kb_is_named_and_does_not_hang(tmp_path: Path) -> None:
    fifo = tmp_path / "places.json"
    os.mkfifo(fifo)
    done: list[KnowledgeBase] = []
    t = threading.Thread(target=lambda: done.append(KnowledgeBase("house", "start", fifo)))
    t.start()
    t.join(timeout=10)
    assert done, "opening a FIFO as the places file hung"
    (notice,) = [n.text() for n in done[0].take_notices()]
    assert "named pipe" in notice and "will not overwrite it" in notice


def test_commands_refuse_dev_zero_without_a_traceback(tmp_path: Path) -> None:
    for args in (
        ["run", "/dev/zero"],
        ["map", "/dev/zero"],
        ["eval", "/dev/zero"],
        ["world", "/dev/zero"],
    ):  # commands that only read their file (a --kb device is checked by check_existing)
        out = _nlnav(*args, env_home=tmp_path)
        assert "Traceback" not in out.stderr, args
        assert "a device" in out.stdout + out.stderr, (args, out.stdout, out.stderr)
    fifo = tmp_path / "kb.json"
    os.mkfifo(fifo)
    out = _nlnav("--kb", str(fifo), stdin="this is the lab\n", env_home=tmp_path)
    assert "Traceback" not in out.stderr and "named pipe" in out.stdout
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_deeply_nested_json_is_a_bad_line_not_a_crash(tmp_path: Path) -> None:
    deep = "[" * 100_000 + "]" * 100_000
    cases, errors = parse_corpus([deep, "{}"], lambda name: None)  # type: ignore[arg-type,return-value]
    assert not cases and [e.line for e in errors] == [1, 2]
    assert "nested too deeply" in errors[0].message
    kb = tmp_path / "kb.json"
    kb.write_text(deep)
    with pytest.raises(KbError, match="nested too deeply"):
        read_places_file(kb)


def test_clean_escapes_terminal_controls_and_keeps_text() -> None:
    assert clean("kitchen\x1b]0;pwned\x07\x1b[2J") == "kitchen\\x1b]0;pwned\\x07\\x1b[2J"
    assert clean("a\x9bb\u202ec") == "a\\x9bb\\u202ec"  # 8-bit CSI and a bidi override
    assert clean("caf\u00e9 \U0001f600\tx") == "caf\u00e9 \U0001f600\tx"
    assert clean("two\nlines") == "two\\x0alines"
    assert clean("two\nlines", newlines=True) == "two\nlines"
    assert clean("a" * 50, limit=10) == "aaaaaaaaaa... (50 characters)"


def test_escape_sequences_in_a_world_reach_no_terminal(tmp_path: Path) -> None:
    house = (ROOT / "worlds" / "house.world").read_text(encoding="utf-8")
    evil = "\x1b]0;pwned\x07\x1b[2J"
    text = house.replace("name house", f"name house{evil}").replace("space A ", f"space A{evil} ")
    text = text.replace("pose in_B", f"pose in_B{evil}")
    world = tmp_path / "evil.world"
    world.write_text(text, encoding="utf-8")
    out = _nlnav("world", str(world), env_home=tmp_path)
    assert "\x1b" not in out.stdout + out.stderr and "\x07" not in out.stdout + out.stderr
    assert "\\x1b]0;pwned" in out.stdout, out.stderr
    bad = tmp_path / "bad.world"
    bad.write_text(f"space hall 0 0 2 2\nbogus{evil} 1 2\n", encoding="utf-8")
    out = _nlnav("world", str(bad), env_home=tmp_path)
    assert out.returncode == 2 and "\x1b" not in out.stderr and "bogus\\x1b" in out.stderr





def test_escape_sequences_in_names_are_escaped_in_the_chat_and_rcl(tmp_path: Path) -> None:
    evil = "\x1b]0;pwned\x07"
    house = (ROOT / "worlds" / "house.world").read_text(encoding="utf-8")
    text = house.replace("name house", f"name h{evil}").replace("space entrance", f"space e{evil}")
    world = tmp_path / "evil.world"
    world.write_text(text, encoding="utf-8")
    out = _nlnav("--world", str(world), stdin=f":world {world}\nturn left\n", env_home=tmp_path)
    shown = out.stdout + out.stderr
    assert "Traceback" not in out.stderr and "\x1b" not in shown and "\x07" not in shown
    assert "Now in world h\\x1b]0;pwned\\x07," in out.stdout
    assert "[Ready; truth: e\\x1b]0;pwned\\x07]" in out.stdout
    rcl = _nlnav("rcl", "--world", str(world), '[["turn_left"]]', env_home=tmp_path)
    assert "\x1b" not in rcl.stdout + rcl.stderr and "ended in e\\x1b]0;pwned" in rcl.stdout
