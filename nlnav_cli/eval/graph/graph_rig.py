"""A robot on the route graph that plugs into ``Session`` in place of the physics rig.

It has the Rig's surface (``new_executor``, ``reset``, ``truth``, ``grid``,
``close``) and an executor with the physics executor's (``run`` returns a
``RunResult``; ``state``, ``current``, ``tracker.pose`` in the map frame), so
the real dialog core runs a multi-turn conversation in milliseconds. Places are
saved and found through the session's knowledge base, as with physics.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from nlnav_cli.control.contracts import Failure, PlaceBook, RobotState, RunResult
from nlnav_cli.eval.graph.route_graph import graph_for
from nlnav_cli.eval.graph.symbolic import GraphRobot, Outcome, SymbolicExecutor, region_of
from nlnav_cli.rcl import Command
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.interfaces import Pose2D
from nlnav_cli.sim.world import World


class GraphTracker:
    """The pose estimate is exact on the graph (map frame: the start pose is the origin)."""

    grid = None

    def __init__(self, robot: GraphRobot) -> None:
        self._robot = robot

    @property
    def pose(self) -> Pose2D:
        return self._robot.map_pose()


class GraphExecutor:
    def __init__(self, robot: GraphRobot, places: PlaceBook | None) -> None:
        self.robot = robot
        self.places = places
        self.tracker = GraphTracker(robot)
        self.state = RobotState.READY
        self.current: Command | None = None
        self.failure: Failure | None = None
        self.last: Outcome | None = None

    def run(
        self, queue: Iterable[Command], on_progress: Any = None, should_stop: Any = None
    ) -> RunResult:
        out = SymbolicExecutor(self.robot, self.places).run(tuple(queue))
        self.state, self.failure, self.last = out.status, out.failure, out
        return out.run_result()


class GraphRig:
    def __init__(
        self,
        world: str | World,
        start: str = "start",
        robot: str = "waffle_pi",
        seed: int = 0,
        faults: Faults | None = None,
    ) -> None:
        self.graph = graph_for(world, robot)
        self.world = self.graph.world
        self.start = start
        self.robot = robot
        self.seed = seed
        self.faults = faults or Faults()
        self.bot = GraphRobot.at(self.graph, self.world.poses[start])
        self.executor: GraphExecutor | None = None

    def new_executor(self, places: PlaceBook, grid: Any = None) -> GraphExecutor:
        self.executor = GraphExecutor(self.bot, places)
        return self.executor

    @property
    def executor_if_built(self) -> GraphExecutor | None:
        return self.executor

    def grid(self) -> None:
        return None

    def reset(self, places: PlaceBook) -> GraphExecutor:
        self.bot = GraphRobot.at(self.graph, self.world.poses[self.start])
        return self.new_executor(places)

    def truth(self) -> dict[str, Any]:
        p = self.bot.pose
        return {
            "region": region_of(self.bot),
            "x": round(p.x_m, 3),
            "y": round(p.y_m, 3),
            "yaw": round(p.yaw_rad, 3),
        }

    def close(self) -> None:
        return None
