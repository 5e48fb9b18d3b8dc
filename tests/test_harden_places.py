"""Issue 11: saving places never harms what is at the path, and two sessions never lose places."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from nlnav_cli.dialog.places.kb import KbError, KnowledgeBase, check_existing, read_places_file
from nlnav_cli.sim.interfaces import Pose2D

P = Pose2D(1.0, 2.0, 0.5)


def _kb(path: Path | None = None) -> KnowledgeBase:
    return KnowledgeBase("house", "start", path)


def test_save_refuses_a_device() -> None:
    """Checked without writing: a regression here must not be able to replace /dev/null."""
    with pytest.raises(KbError, match="a device, not a regular file"):
        check_existing(Path("/dev/null"), "house")
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_save_refuses_a_folder_a_fifo_and_a_foreign_file(tmp_path: Path) -> None:
    kb = _kb()
    kb.save("kitchen", P)
    notes = tmp_path / "notes.txt"
    notes.write_text("my shopping list\n")
    with pytest.raises(KbError, match="not an nlnav places file"):
        kb.export(notes)
    assert notes.read_text() == "my shopping list\n"
    with pytest.raises(KbError, match="a folder"):
        kb.export(tmp_path)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(KbError, match="named pipe"):
        kb.export(fifo)
    other = tmp_path / "office.json"
    KnowledgeBase("office", "start", other).save("desk", P)
    with pytest.raises(KbError, match="world 'office'"):
        kb.export(other)
    assert list(read_places_file(other)["places"]) == ["desk"]


def test_save_creates_no_folders(tmp_path: Path) -> None:
    kb = _kb()
    kb.save("kitchen", P)
    with pytest.raises(KbError, match="does not exist"):
        kb.export(tmp_path / "no" / "such" / "x.json")
    assert not (tmp_path / "no").exists()
    assert kb.export(tmp_path / "x.json") == 1  # a new file in an existing folder is fine
    with pytest.raises(KbError, match="NUL"):
        kb.export(tmp_path / "a\0b")


def test_save_writes_through_a_symlink_and_keeps_mode(tmp_path: Path) -> None:
    real = tmp_path / "real.json"
    _kb(real).save("hall", P)
    real.chmod(0o644)
    link = tmp_path / "link.json"
    link.symlink_to(real)
    kb = _kb(link)
    kb.save("kitchen", P)
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert set(read_places_file(real)["places"]) == {"hall", "kitchen"}
    assert stat.S_IMODE(real.stat().st_mode) == 0o644
    fresh = tmp_path / "fresh.json"
    _kb(fresh).save("lab", P)
    assert stat.S_IMODE(fresh.stat().st_mode) == 0o600  # a new places file is private


def test_flush_refuses_a_file_replaced_by_something_else(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    kb = _kb(path)
    kb.save("hall", P)
    path.unlink()
    path.write_text("not mine\n")
    kb.save("kitchen", P)
    (notice,) = [n.text() for n in kb.take_notices()]
    assert "not an nlnav places file" in notice
    assert path.read_text() == "not mine\n"


def test_a_stray_temporary_from_a_killed_save_is_removed(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    stray = tmp_path / ".kb.json.abc123.tmp"
    stray.write_text('{"half": ')
    unrelated = tmp_path / ".other.json.x.tmp"
    unrelated.write_text("keep")
    _kb(path).save("hall", P)
    assert not stray.exists() and unrelated.exists()


SAVER = """
import sys, time
from pathlib import Path
from nlnav_cli.dialog.places.kb import KnowledgeBase
from nlnav_cli.sim.interfaces import Pose2D
path, tag, start_at = Path(sys.argv[1]), sys.argv[2], float(sys.argv[3])
kb = KnowledgeBase("house", "start", path)
while time.time() < start_at:
    time.sleep(0.001)
for i in range(20):
    kb.save(f"{tag} {i}", Pose2D(float(i), 0.0, 0.0))
    kb.save("shared", Pose2D(float(i), 1.0 if tag == "a" else 2.0, 0.0))
print(" ".join(n.text() for n in kb.take_notices()))
"""


def test_two_processes_saving_one_file_keep_both_sets(tmp_path: Path) -> None:
    """Two real processes save 20 places each into one file at the same moment."""
    import time

    path = tmp_path / "kb.json"
    go = f"{time.time() + 2.0}"
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", SAVER, str(path), tag, go],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for tag in ("a", "b")
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    assert all(not out.strip() and "Traceback" not in err for out, err in outs), outs
    places = read_places_file(path)["places"]
    assert {f"{t} {i}" for t in "ab" for i in range(20)} <= set(places)
    assert len(places) == 41
    assert places["shared"].y_m in (1.0, 2.0)  # one of the two: the most recent save
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_the_most_recent_save_of_a_name_wins(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    first, second = _kb(path), _kb(path)
    first.save("kitchen", Pose2D(1.0, 0.0, 0.0))
    second.save("kitchen", Pose2D(2.0, 0.0, 0.0))  # later: wins
    first.save("hall", Pose2D(3.0, 0.0, 0.0))  # must not bring back first's old kitchen
    data = json.loads(path.read_text())["places"]
    assert data["kitchen"]["x_m"] == 2.0 and data["hall"]["x_m"] == 3.0
    assert first.lookup("kitchen") == Pose2D(2.0, 0.0, 0.0)  # first now knows it too


def test_a_save_waits_for_the_lock_but_not_forever(tmp_path: Path) -> None:
    from nlnav_cli.dialog.places.kb import folder_lock

    busy = pytest.raises(KbError, match="another nlnav session")
    with folder_lock(tmp_path), busy, folder_lock(tmp_path, wait_s=0.2):  # another is saving
        pass
    with folder_lock(tmp_path, wait_s=0.2):  # released: free again
        pass
