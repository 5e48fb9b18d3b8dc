"""The robot side of a session: the world, the simulator and the executor, built once.

The executor sees the simulator only through RobotIO (wrapped for pacing); the
truth API (region, true pose) is read here for display and tests only.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from nlnav_cli.control.contracts import PlaceBook
from nlnav_cli.control.executor import Executor
from nlnav_cli.control.grid import OccupancyGrid
from nlnav_cli.control.navigate import PlannerNavigator
from nlnav_cli.control.slam import MappingTracker
from nlnav_cli.dialog.pacing import PacedIO
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import World, load_world


def grid_from_json(data: Any) -> OccupancyGrid:
    """A stored map; raises GridFormatError (a ValueError) when it is damaged."""
    return OccupancyGrid.from_json(data)


class Rig:
    def __init__(
        self,
        world: str | World,
        start: str,
        robot: str,
        seed: int,
        faults: Faults,
        pace: Callable[[], float | None],
    ) -> None:
        self.world = world if isinstance(world, World) else load_world(world)
        self.start = start
        self.robot = robot
        self.seed = seed
        self.faults = faults
        self.sim = Simulator(self.world, start=start, robot=robot, seed=seed, faults=faults)
        self.io = PacedIO(self.sim, pace)
        self.executor: Executor | None = None

    def new_executor(self, places: PlaceBook, grid: OccupancyGrid | None = None) -> Executor:
        """A fresh executor and pose tracker at the map frame's origin (the start pose),
        building on ``grid`` when the robot already knows the house."""
        tracker = MappingTracker(self.io.limits, grid=grid)
        self.executor = Executor(
            self.io, places=places, tracker=tracker, navigator=PlannerNavigator()
        )
        return self.executor

    def grid(self) -> OccupancyGrid | None:
        return getattr(self.executor.tracker, "grid", None) if self.executor else None

    def reset(self, places: PlaceBook) -> Executor:
        """Back to the start pose: a new episode that keeps the map built so far."""
        grid = self.grid()
        self.sim.reset(self.start)
        return self.new_executor(places, grid)

    def truth(self) -> dict[str, Any]:
        pose = self.sim.true_pose()
        return {
            "region": self.sim.region(),
            "x": round(pose.x_m, 3),
            "y": round(pose.y_m, 3),
            "yaw": round(pose.yaw_rad, 3),  # radians
        }

    def close(self) -> None:
        self.sim.close()
