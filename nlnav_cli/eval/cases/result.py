"""One judged study case: what every report, table and comparison reads, from physics or
the route graph alike."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class CaseResult:
    id: str
    group: str
    text: str
    ok: bool
    reason: str | None
    final_region: str | None
    regions: tuple[str, ...]
    status: str  # Ready, Error, or "Question" when the chat would have asked first
    rcl: tuple[tuple[Any, ...], ...]
    frames: tuple[dict[str, Any], ...]
    collisions: int
    sim_time_s: float
    wall_time_s: float

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "group": self.group,
            "text": self.text,
            "ok": self.ok,
            "reason": self.reason,
            "final_region": self.final_region,
            "regions": list(self.regions),
            "status": self.status,
            "rcl": [list(c) for c in self.rcl],
            "frames": list(self.frames),
            "collisions": self.collisions,
            "sim_time_s": round(self.sim_time_s, 3),
        }
