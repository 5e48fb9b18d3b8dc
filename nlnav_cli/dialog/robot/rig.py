"""The robot side of a session: the world, the simulator and the executor, built once.

The executor sees the simulator only through RobotIO (wrapped for pacing); the
truth API (region, true pose) is read here for display and tests only.

The simulator (pybullet) and the executor are built when something first needs them
(a line that drives, ``:where``, ``:map``, a reply's truth being read), so a line
that does not drive is answered without starting the physics. What any of them reads
is what an eager build would have given: nothing steps the robot before the
executor exists, and the truth of an unbuilt robot is its start, read from the
simulator when first looked at (``StartTruth``). A start the checks without physics
cannot prove free (``preflight``) is built at once, so a bad start fails as early as
it always did.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator, Mapping
from typing import TYPE_CHECKING, Any

from nlnav_cli.control.contracts import PlaceBook
from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.sim.faults import Faults
from nlnav_cli.sim.world import World, load_world

if TYPE_CHECKING:
    from nlnav_cli.control.executor import Executor
    from nlnav_cli.dialog.robot.pacing import PacedIO
    from nlnav_cli.sim.simulator import Simulator


def grid_from_json(data: Any) -> OccupancyGrid:
    """A stored map; raises GridFormatError (a ValueError) when it is damaged."""
    return OccupancyGrid.from_json(data)


class StartTruth(Mapping[str, Any]):
    """The truth of a robot not built yet: where it stands at its start. Reading it builds
    the simulator (once) and gives the truth taken right after that build."""

    def __init__(self, rig: Rig) -> None:
        self._rig = rig
        self._data: dict[str, Any] | None = None

    def _get(self) -> dict[str, Any]:
        if self._data is None:
            self._data = self._rig.start_truth()
        return self._data

    def __getitem__(self, key: str) -> Any:
        return self._get()[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._get())

    def __len__(self) -> int:
        return len(self._get())

    def __repr__(self) -> str:
        return repr(self._get())

    def __reduce__(self) -> tuple[Any, ...]:
        return (dict, (self._get(),))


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
        from nlnav_cli.sim.preflight import preflight

        self.world = world if isinstance(world, World) else load_world(world)
        self.start = start
        self.robot = robot
        self.seed = seed
        self.faults = faults
        self._pace = pace
        self._lock = threading.RLock()
        self._sim: Simulator | None = None
        self._io: PacedIO | None = None
        self._start_truth: dict[str, Any] | None = None
        self._closed = False
        self._executor: Executor | None = None
        self._wanted: tuple[PlaceBook, OccupancyGrid | None] | None = None
        if not preflight(self.world, start, robot, faults):
            self._build()  # only the physics can check this start: now, as it always did

    # -- the simulator, built on first use ------------------------------------------------
    def _build(self) -> Simulator:
        with self._lock:
            if self._sim is None:
                from nlnav_cli.dialog.robot.pacing import PacedIO
                from nlnav_cli.sim.simulator import Simulator

                sim = Simulator(
                    self.world, start=self.start, robot=self.robot, seed=self.seed,
                    faults=self.faults,
                )  # fmt: skip
                self._start_truth = _truth_of(sim)
                self._sim, self._io = sim, PacedIO(sim, self._pace)
            return self._sim

    @property
    def built(self) -> bool:
        """The simulator exists (something has needed the physics)."""
        return self._sim is not None

    @property
    def sim(self) -> Simulator:
        return self._sim if self._sim is not None else self._build()

    @property
    def io(self) -> PacedIO:
        self._build()
        assert self._io is not None
        return self._io

    def start_truth(self) -> dict[str, Any]:
        """The truth right after the simulator was built (building it now if need be)."""
        with self._lock:
            if self._start_truth is None:
                self._build()
                if self._closed:  # asked after close(): a look only, freed again
                    self.sim.close()
            assert self._start_truth is not None
            return dict(self._start_truth)

    # -- the executor, built on first use ---------------------------------------------------
    def new_executor(self, places: PlaceBook, grid: OccupancyGrid | None = None) -> None:
        """A fresh executor and pose tracker at the map frame's origin (the start pose),
        building on ``grid`` when the robot already knows the house; built now when the
        simulator runs, else when first needed (``executor``)."""
        with self._lock:
            self._wanted = (places, grid)
            self._executor = None
            if self._sim is not None:
                self._make_executor()

    def _make_executor(self) -> Executor:
        from nlnav_cli.control.executor import Executor
        from nlnav_cli.control.mapping.slam import MappingTracker
        from nlnav_cli.control.navigation.navigate import PlannerNavigator

        assert self._wanted is not None, "new_executor() first"
        places, grid = self._wanted
        io = self.io
        tracker = MappingTracker(io.limits, grid=grid)
        self._executor = Executor(io, places=places, tracker=tracker, navigator=PlannerNavigator())
        return self._executor

    @property
    def executor(self) -> Executor:
        with self._lock:
            return self._executor if self._executor is not None else self._make_executor()

    @property
    def executor_if_built(self) -> Executor | None:
        """The executor, or None while nothing has needed it (its state is then Ready)."""
        return self._executor

    def grid(self) -> OccupancyGrid | None:
        if self._wanted is None:
            return None
        return getattr(self.executor.tracker, "grid", None)

    def reset(self, places: PlaceBook) -> None:
        """Back to the start pose: a new episode that keeps the map built so far."""
        with self._lock:
            grid = self.grid()
            self.sim.reset(self.start)
            self.new_executor(places, grid)

    def truth(self) -> Mapping[str, Any]:
        sim = self._sim
        if sim is None:
            return StartTruth(self)
        return _truth_of(sim)

    def close(self) -> None:
        with self._lock:
            self._closed = True
            if self._sim is not None:
                self._sim.close()


def _truth_of(sim: Simulator) -> dict[str, Any]:
    pose = sim.true_pose()
    return {
        "region": sim.region(),
        "x": round(pose.x_m, 3),
        "y": round(pose.y_m, 3),
        "yaw": round(pose.yaw_rad, 3),  # radians
    }
