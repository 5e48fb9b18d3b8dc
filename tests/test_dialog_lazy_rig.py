"""The simulator is built when something first needs it, and nothing shows the difference.

A line that does not drive is answered without pybullet (the first answer of
``printf 'moonwalk\\n' | nlnav`` waits only for the language model); the truth, the
first scan, the saved map and a bad start's error are what an eager build gave.
"""

from __future__ import annotations

import json
import math

import pytest

from nlnav_cli.dialog.session import Session
from nlnav_cli.sim.bullet import p
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.preflight import PREFLIGHT_MARGIN_M, preflight
from nlnav_cli.sim.robots import SPECS
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import WorldError, load_world, shipped_worlds
from nlnav_cli.ui.render import json_line


def _eager_truth(world: str = "house", robot: str = "waffle_pi") -> dict[str, object]:
    with Simulator(world, robot=robot) as sim:
        t = sim.true_pose()
        return {
            "region": sim.region(),
            "x": round(t.x_m, 3),
            "y": round(t.y_m, 3),
            "yaw": round(t.yaw_rad, 3),
        }


def test_a_line_that_does_not_drive_leaves_the_physics_unbuilt() -> None:
    s = Session("house", memory_only=True)
    try:
        for line in ("moonwalk", ":help", ":places", "", "thanks"):
            s.handle(line)
        assert not s.rig.built
        assert s.state.value == "Ready" and s.current is None
    finally:
        s.close()


def test_the_truth_of_an_unbuilt_robot_is_the_eager_start_truth() -> None:
    """Read late, after the robot has driven, a first reply still tells where it started."""
    s = Session("house", memory_only=True)
    try:
        first = s.handle("moonwalk")
        assert not s.rig.built
        eager = _eager_truth()
        moved = s.handle("go forward 1 meter")
        assert moved.result is not None and s.rig.built
        assert dict(first.truth) == eager
        assert json.loads(json_line(first))["truth"] == eager
        assert moved.truth["region"] == "hall1" and dict(moved.truth) != eager
    finally:
        s.close()


def test_json_mode_reads_the_truth_and_so_builds_the_robot() -> None:
    s = Session("office", memory_only=True)
    try:
        out = json.loads(json_line(s.handle("moonwalk")))
        assert s.rig.built and out["truth"] == _eager_truth("office")
        assert s.truth() == out["truth"]
    finally:
        s.close()


def test_the_first_scan_and_the_map_are_the_eager_ones() -> None:
    """The executor observes the power-on scan whenever it is built: the same grid."""
    lazy = Session("house", memory_only=True)
    try:
        lazy.handle("moonwalk")
        with Simulator("house") as sim:
            from nlnav_cli.control.executor import Executor
            from nlnav_cli.control.mapping.slam import MappingTracker

            tracker = MappingTracker(sim.limits)
            Executor(sim, tracker=tracker)
            eager = tracker.grid.logodds.copy()
        grid = lazy.rig.grid()
        assert grid is not None and (grid.logodds == eager).all()
    finally:
        lazy.close()


def test_where_and_reset_before_driving_build_the_robot_and_answer_as_before() -> None:
    s = Session("house", memory_only=True)
    try:
        where = s.handle(":where")
        assert s.rig.built and "x=0.0 m, y=0.0 m" in where.reply
        s.handle(":reset")
        assert s.handle("go forward 1 meter").truth["region"] == "hall1"
    finally:
        s.close()


@pytest.mark.parametrize("robot", sorted(SPECS))
def test_the_robot_body_lies_inside_its_footprint_circle(robot: str) -> None:
    """What ``preflight`` rests on: at heading 0 every collision shape's box (pybullet's
    AABB, margins included) lies within a centimetre of the footprint circle round the
    axle, so the body stays inside that circle at any heading, 4 cm short of the margin."""
    with Simulator("house", robot=robot) as sim:
        start = sim.world.poses["start"]
        sim.reset(Pose2D(start.x_m, start.y_m, 0.0))
        t, body, cid = sim.true_pose(), sim._robot, sim._client
        for link in range(-1, p.getNumJoints(body, physicsClientId=cid)):
            lo, hi = p.getAABB(body, link, physicsClientId=cid)
            corners = [(x, y) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])]
            far = max(math.hypot(x - t.x_m, y - t.y_m) for x, y in corners)
            assert far < sim.limits.footprint_radius_m + 0.01, (robot, link)
    assert PREFLIGHT_MARGIN_M >= 0.05


def test_preflight_refuses_what_the_simulator_refuses() -> None:
    house = load_world("house")
    with pytest.raises(WorldError, match=r"World 'house' has no pose 'kitchen'"):
        preflight(house, "kitchen", "waffle_pi")
    with pytest.raises(ValueError, match="unknown robot model"):
        preflight(house, "start", "hoverboard")
    with pytest.raises(WorldError, match=r"The obstacle at 0\.60,0\.80 stands where the robot"):
        preflight(house, "start", "waffle_pi", Faults(obstacle_xy=(0.6, 0.8)))
    # a start in or next to a wall is left to the physics; clutter is drawn there too
    assert not preflight(house, Pose2D(0.05, 4.0, 0.0), "waffle_pi")
    assert not preflight(house, "start", "waffle_pi", Faults(clutter=3))


@pytest.mark.parametrize("name", sorted(shipped_worlds()))
def test_every_start_preflight_passes_builds(name: str) -> None:
    """No false 'free': where preflight passes, the simulator's own contact check does."""
    world = load_world(name)
    for pose_name in world.poses:
        for robot in sorted(SPECS):
            if preflight(world, pose_name, robot):
                Simulator(world, start=pose_name, robot=robot).close()
