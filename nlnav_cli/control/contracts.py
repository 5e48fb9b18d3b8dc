"""The types the control layer hands to the layers above it (dialog, eval, ui)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any, Protocol

from nlnav_cli.messages import say
from nlnav_cli.rcl import Command
from nlnav_cli.sim.interfaces import Odometry, Pose2D, RobotIO, Scan


class RobotState(StrEnum):
    """The queue runner's states, thesis Table 3.1."""

    READY = "Ready"  # ready to receive commands
    RUN = "Run"  # in the middle of running a command
    TURN = "Turn"  # in the middle of a turn order
    ERROR = "Error"  # a command failed; further human input is needed


@dataclass(frozen=True)
class Failure:
    """Why a command failed: a message-catalogue key and its fields, so the dialog can rephrase."""

    key: str  # e.g. "robot.count_not_found"
    fields: dict[str, Any] = field(default_factory=dict)

    def text(self) -> str:
        return say(self.key, **self.fields)


@dataclass(frozen=True)
class Progress:
    """A snapshot for the live line while a queue runs."""

    index: int  # position of the running command in the queue
    command: Command
    state: RobotState
    counted: int | None  # openings counted so far (count commands), else None
    target: int | None  # openings wanted
    distance_m: float  # metres travelled since the queue started (odometry)
    sim_time_s: float
    pose: Pose2D  # the controller's pose estimate, map frame


@dataclass(frozen=True)
class RunResult:
    status: RobotState  # READY when every command finished, else ERROR
    completed: int  # how many commands finished
    failure: Failure | None = None
    failed_index: int | None = None
    cancelled: bool = False  # the person said stop / pressed Ctrl-C
    saved: tuple[str, ...] = ()  # places saved by save_location during the run

    @property
    def message(self) -> str:
        return self.failure.text() if self.failure else say("robot.done")


ProgressFn = Callable[[Progress], None]
StopFn = Callable[[], bool]


class PlaceBook(Protocol):
    """Named places in the map frame; the dialog's knowledge base implements it."""

    def lookup(self, name: str) -> Pose2D | None: ...

    def save(self, name: str, pose: Pose2D) -> None: ...


class Tracker(Protocol):
    """Keeps the controller's pose estimate (and map) from odometry and scans."""

    def observe(self, odom: Odometry, scan: Scan | None) -> None:
        """``scan`` is None between lidar sweeps."""
        ...

    @property
    def pose(self) -> Pose2D:
        """Best estimate of the robot's pose in the map frame."""
        ...


class Navigator(Protocol):
    """Drives to a saved pose (go_to_location); the mapping layer implements it."""

    def go_to(
        self,
        io: RobotIO,
        tracker: Tracker,
        goal: Pose2D,
        name: str,
        should_stop: StopFn,
        on_step: Callable[[], None] | None = None,
    ) -> Failure | None:
        """``on_step`` is called after every control step, so the live line keeps moving."""
        ...
