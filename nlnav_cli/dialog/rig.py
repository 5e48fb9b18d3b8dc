"""The robot side of a session: the world, the simulator and the executor, built once.

The executor sees the simulator only through RobotIO (wrapped for pacing); the
truth API (region, true pose) is read here for display and tests only.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from nlnav_cli.control.contracts import PlaceBook
from nlnav_cli.control.executor import Executor
from nlnav_cli.dialog.pacing import PacedIO
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.simulator import Simulator
from nlnav_cli.sim.world import World, load_world


def _mapping_parts(io: Any) -> dict[str, Any]:
    """The mapping layer's tracker and navigator (go_to_location), when it is installed."""
    parts: dict[str, Any] = {}
    try:
        from nlnav_cli.control.slam import MappingTracker

        parts["tracker"] = MappingTracker(io.limits)
    except ModuleNotFoundError:
        return parts
    try:
        from nlnav_cli.control.navigate import PlannerNavigator

        parts["navigator"] = PlannerNavigator()
    except ModuleNotFoundError:
        pass
    return parts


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

    def new_executor(self, places: PlaceBook) -> Executor:
        """A fresh executor and tracker: the map frame starts again at the current pose."""
        self.executor = Executor(self.io, places=places, **_mapping_parts(self.io))
        return self.executor

    def reset(self, places: PlaceBook) -> Executor:
        self.sim.reset(self.start)
        return self.new_executor(places)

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
