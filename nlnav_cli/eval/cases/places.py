"""A place book in memory, for one study case or one symbolic run (names without case)."""

from __future__ import annotations

from nlnav_cli.sim.interfaces import Pose2D


class MemoryPlaces:
    """A PlaceBook whose places live only as long as the object."""

    def __init__(self) -> None:
        self._places: dict[str, Pose2D] = {}

    def lookup(self, name: str) -> Pose2D | None:
        return self._places.get(name.lower())

    def save(self, name: str, pose: Pose2D) -> None:
        self._places[name.lower()] = pose
