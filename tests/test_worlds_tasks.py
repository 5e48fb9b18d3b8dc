"""The hand-drawn worlds and their tasks (worlds/tasks.jsonl, the writer kit's tables) agree:
every pose, region and path exists, and every queue is valid RCL."""

from __future__ import annotations

import pytest

from nlnav_cli.cli import main
from nlnav_cli.eval.robot_figures import world_tasks
from nlnav_cli.rcl import command_from_json
from nlnav_cli.sim.world import load_world

START_HALL = {"apartment": "hall", "school": "main_south", "clinic": "hall", "ring": "south_hall"}
NEW_WORLDS = tuple(START_HALL)


def test_every_task_names_real_poses_regions_and_rcl() -> None:
    tasks = world_tasks()
    assert {t["world"] for t in tasks} == set(NEW_WORLDS)
    for t in tasks:
        w = load_world(t["world"])
        pose = w.poses[t["start"]]
        assert t["path"][0] == w.region_at(pose.x_m, pose.y_m), t
        assert t["path"][-1] == t["goal"] and set(t["path"]) <= set(w.regions), t
        assert all(a != b for a, b in zip(t["path"], t["path"][1:], strict=False)), t
        for c in t["rcl"]:
            command_from_json(c)


@pytest.mark.parametrize("name", NEW_WORLDS)
def test_each_new_world_has_rooms_poses_and_a_start_in_a_hall(name: str) -> None:
    w = load_world(name)
    assert len(w.poses) >= 4 and len(w.regions) >= 7
    start = w.poses["start"]
    assert w.region_at(start.x_m, start.y_m) == START_HALL[name]


def test_robot_command_refuses_unknown_parts(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["robot", "everything"]) == 2
    assert "parts are" in capsys.readouterr().err
