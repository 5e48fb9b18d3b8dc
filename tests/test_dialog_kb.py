"""The knowledge base of places: atomic JSON per world, and every bad file named and left alone."""

from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest
from numpy.testing import assert_allclose

from nlnav_cli.dialog.places.kb import (
    KbError,
    KnowledgeBase,
    atomic_write_json,
    default_kb_path,
    place_key,
    read_places_file,
)
from nlnav_cli.sim.interfaces import Pose2D


def test_save_writes_the_file_at_once_and_reloads(tmp_path: Path) -> None:
    path = tmp_path / "house.json"
    kb = KnowledgeBase("house", "start", path)
    kb.save("Kitchen", Pose2D(-1.2, 7.05, 3.14))
    assert path.exists()
    again = KnowledgeBase("house", "start", path)
    pose = again.lookup("the kitchen")
    assert pose is not None
    assert_allclose([pose.x_m, pose.y_m, pose.yaw_rad], [-1.2, 7.05, 3.14], atol=1e-12)
    assert again.names() == ["Kitchen"]
    assert again.take_notices() == []


def test_names_compare_without_case_spacing_or_the() -> None:
    assert place_key("  The   Kitchen ") == "kitchen"
    assert place_key("room 101") == "room 101"
    kb = KnowledgeBase("house", "start", None)
    kb.save("room 101", Pose2D(1, 2, 0))
    assert "Room  101" in kb
    assert kb.lookup("room 102") is None


def test_builtin_start_is_known_but_not_written(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    kb = KnowledgeBase("house", "start", path)
    kb.set_builtin("start", Pose2D(0, 0, 0))
    assert kb.lookup("start") == Pose2D(0, 0, 0)
    kb.save("lab", Pose2D(1, 1, 0))
    assert set(json.loads(path.read_text())["places"]) == {"lab"}
    assert kb.names() == ["start", "lab"]


@pytest.mark.parametrize(
    "content, why",
    [
        (b"", "empty"),
        (b"   \n", "empty"),
        (b"{not json", "not valid JSON"),
        (b'{"format": "nlnav-places", "version": 1, "places": {"a": {"x_m": 1', "not valid JSON"),
        (b"\xff\xfe\x00", "not text"),
        (b"[1, 2]", "not an nlnav places file"),
        (b'{"format": "nlnav-places", "version": 9, "places": {}}', "version 9"),
        (b'{"format": "nlnav-places", "version": 1}', 'no "places"'),
        (
            b'{"format": "nlnav-places", "version": 1, "places": {"a": {"x_m": "x"}}}',
            "place 'a' needs numbers",
        ),
        (
            b'{"format": "nlnav-places", "version": 1,'
            b' "places": {"a": {"x_m": NaN, "y_m": 0, "yaw_rad": 0}}}',
            "not a finite number",
        ),
    ],
)
def test_a_bad_file_is_named_left_alone_and_never_overwritten(
    tmp_path: Path, content: bytes, why: str
) -> None:
    path = tmp_path / "house.json"
    path.write_bytes(content)
    kb = KnowledgeBase("house", "start", path)
    assert len(kb) == 0
    notices = [n.text() for n in kb.take_notices()]
    assert len(notices) == 1
    assert str(path) in notices[0] and why in notices[0]
    assert "--kb FILE" in notices[0]
    kb.save("kitchen", Pose2D(1, 2, 3))
    assert path.read_bytes() == content  # untouched
    assert kb.lookup("kitchen") == Pose2D(1, 2, 3)  # kept in memory
    later = [n.text() for n in kb.take_notices()]
    assert later and str(path) in later[0] and ":save FILE" in later[0]


def test_a_file_for_another_world_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    office = KnowledgeBase("office", "start", path)
    office.save("L2", Pose2D(-1.5, 6.5, 3.1))
    before = path.read_bytes()
    house = KnowledgeBase("house", "start", path)
    assert len(house) == 0
    (notice,) = [n.text() for n in house.take_notices()]
    assert "'office'" in notice and "'house'" in notice and str(path) in notice
    house.save("kitchen", Pose2D(0, 0, 0))
    assert path.read_bytes() == before


def test_a_file_from_another_start_pose_is_loaded_with_a_warning(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    first = KnowledgeBase("house", "in_B", path)
    first.extra["map"] = {"format": "nlnav-grid-1"}
    first.save("kitchen", Pose2D(0, 0, 0))
    assert KnowledgeBase("house", "in_B", path).extra["map"] == {"format": "nlnav-grid-1"}
    kb = KnowledgeBase("house", "start", path)
    assert "kitchen" in kb and "map" not in kb.extra
    (notice,) = [n.text() for n in kb.take_notices()]
    assert "'in_B'" in notice and "'start'" in notice


@pytest.mark.skipif(os.geteuid() == 0, reason="root can write anywhere")
def test_an_unwritable_directory_is_reported_not_raised(tmp_path: Path) -> None:
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(stat.S_IRUSR | stat.S_IXUSR)
    try:
        kb = KnowledgeBase("house", "start", ro / "kb.json")
        kb.save("kitchen", Pose2D(0, 0, 0))
        (notice,) = [n.text() for n in kb.take_notices()]
        assert str(ro / "kb.json") in notice and "could not write" in notice
    finally:
        ro.chmod(stat.S_IRWXU)


def test_a_path_that_is_a_directory_is_reported_not_raised(tmp_path: Path) -> None:
    target = tmp_path / "kb.json"
    target.mkdir()  # writing onto a directory fails for root too
    kb = KnowledgeBase("house", "start", target)
    notices = [n.text() for n in kb.take_notices()]
    assert notices and str(target) in notices[0]
    kb.save("kitchen", Pose2D(0, 0, 0))
    assert target.is_dir()


def test_atomic_write_leaves_no_temporary_files(tmp_path: Path) -> None:
    path = tmp_path / "a" / "b.json"
    atomic_write_json(path, {"x": 1})
    atomic_write_json(path, {"x": 2})
    assert json.loads(path.read_text()) == {"x": 2}
    assert [p.name for p in path.parent.iterdir()] == ["b.json"]


def test_a_place_saved_before_a_crash_is_still_there(tmp_path: Path) -> None:
    path = tmp_path / "kb.json"
    code = (
        "import os\n"
        "from nlnav_cli.dialog.places.kb import KnowledgeBase\n"
        "from nlnav_cli.sim.interfaces import Pose2D\n"
        f"kb = KnowledgeBase('house', 'start', __import__('pathlib').Path({str(path)!r}))\n"
        "kb.save('kitchen', Pose2D(1.0, 2.0, 0.5))\n"
        "os._exit(9)  # no clean-up of any kind\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, timeout=60)
    assert proc.returncode == 9
    data = read_places_file(path)
    assert data["places"]["kitchen"] == Pose2D(1.0, 2.0, 0.5)


def test_export_and_import_between_sessions(tmp_path: Path) -> None:
    first = KnowledgeBase("house", "start", None)
    first.save("kitchen", Pose2D(-1.2, 7.0, 3.1))
    first.save("room 101", Pose2D(9.0, 3.4, 0.0))
    out = tmp_path / "export.json"
    assert first.export(out) == 2
    second = KnowledgeBase("house", "start", tmp_path / "second.json")
    assert list(second.import_file(out)["places"]) == ["kitchen", "room 101"]
    assert second.lookup("room 101") == Pose2D(9.0, 3.4, 0.0)
    assert set(json.loads((tmp_path / "second.json").read_text())["places"]) == {
        "kitchen",
        "room 101",
    }
    with pytest.raises(KbError, match="does not exist"):
        second.import_file(tmp_path / "missing.json")
    other = KnowledgeBase("office", "start", None)
    with pytest.raises(KbError, match="world 'house'"):
        other.import_file(out)


def test_default_path_is_per_world_in_the_xdg_data_dir(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_DATA_HOME", "/tmp/xdg-test")
    assert default_kb_path("house") == Path("/tmp/xdg-test/nlnav/places/house.json")
    odd = default_kb_path("../../etc/x")
    assert odd.parent == Path("/tmp/xdg-test/nlnav/places") and "/" not in odd.name
