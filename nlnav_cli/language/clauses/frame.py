"""The frame: what one command block says (thesis 3.4: action, direction, count, destination)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Frame:
    """One command block's meaning. ``count`` is openings; ``relative`` means "the next one"."""

    action: str
    direction: str | None = None
    count: int | None = None
    destination: str | None = None
    words: tuple[str, ...] = ()
    relative: bool = False
    loose: bool = False  # "a left"/"the left": no ordinal was said
    bare: bool = False  # no verb: "2nd left", "left"
    refers: bool = False  # "take it", "go in": the opening just mentioned
    repeat: int = 1
    distance_m: float | None = None
    problem: str | None = None
    kind: str | None = None  # of the counted opening: "door", "hall", "wide" (picked
    # by its width, count_wide_*), "opening" (named, any kind); a turn_around "leaving"
    # (said with the way out: "go back out the door")
    used: frozenset[int] = field(default_factory=frozenset)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "action": self.action,
            "direction": self.direction,
            "count": self.count,
            "destination": self.destination,
            "words": list(self.words),
        }
        if self.distance_m is not None:
            out["distance_m"] = self.distance_m
        if self.problem:
            out["problem"] = self.problem
        if self.kind:
            out["kind"] = self.kind
        return out
