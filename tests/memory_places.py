"""The smallest PlaceBook for control tests: names to poses in memory."""

from __future__ import annotations

from nlnav_cli.sim.interfaces import Pose2D


class MemoryPlaces:
    def __init__(self) -> None:
        self.poses: dict[str, Pose2D] = {}

    def lookup(self, name: str) -> Pose2D | None:
        return self.poses.get(name)

    def save(self, name: str, pose: Pose2D) -> None:
        self.poses[name] = pose
