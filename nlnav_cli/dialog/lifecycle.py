"""The places file and the robot's map across a session: open, reset, switch world, close.

The knowledge base is opened for the world (the file beside the user's data unless
``--kb`` names one, or none in memory-only mode); the robot's map is saved with the
places and read back when the robot has not moved yet (the same map frame).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from nlnav_cli.control.mapping.grid import OccupancyGrid
from nlnav_cli.dialog.places.kb import KbNotice, KnowledgeBase, default_kb_path
from nlnav_cli.dialog.robot.rig import Rig, grid_from_json
from nlnav_cli.sim.interfaces import Pose2D

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session

START_PLACE = "start"


def open_kb(session: Session, path: Path | None, memory_only: bool) -> KnowledgeBase:
    rig = session.rig
    if path is None and not memory_only:
        path = default_kb_path(rig.world.name)
    kb = KnowledgeBase(rig.world.name, rig.start, path)
    kb.set_builtin(START_PLACE, Pose2D(0.0, 0.0, 0.0))  # map frame origin = start pose
    kb.extra_source = lambda: _map_record(session)
    return kb


def _map_record(session: Session) -> dict[str, Any]:
    """The robot's map, saved with the places (mapping issue)."""
    grid = session.rig.grid()
    return {"map": grid.to_json()} if grid is not None else {}


def stored_grid(kb: KnowledgeBase, record: Any = None) -> OccupancyGrid | None:
    """The map saved with the places (or ``record``); a damaged one is dropped with a notice."""
    record = kb.extra.get("map") if record is None else record
    if record is None:
        return None
    try:
        return grid_from_json(record)
    except ValueError as exc:
        kb.extra.pop("map", None)
        path = str(kb.path) if kb.path else "-"
        kb.notices.append(KbNotice("chat.kb_map_damaged", {"path": path, "why": str(exc)}))
        return None


def adopt_map(session: Session, record: Any) -> bool:
    """Use a map loaded with :load, if the robot has not moved yet (same map frame)."""
    if session.moved:
        return False
    grid = stored_grid(session.kb, record)
    if grid is None:
        return False
    session.rig.new_executor(session.kb, grid)
    return True


def switch_world(session: Session, world: str, memory_only: bool) -> KnowledgeBase:
    """The new world's robot and places (raises WorldError, ValueError, KeyError when the
    world cannot be opened, before anything of the old one is closed)."""
    old = session.rig
    new = Rig(world, "start", old.robot, old.seed, old.faults, lambda: session.pace)
    if len(session.kb) or session.moved:
        session.kb.flush()  # the old world's places and map, before its robot goes
    old.close()
    session.rig = new
    session.pending = None
    session.moved = False
    kb = open_kb(session, None, memory_only)
    session.kb = kb
    new.new_executor(kb, stored_grid(kb))
    return kb


def close(session: Session) -> None:
    """Save the places (already written after each change) and free the simulator."""
    if len(session.kb) or session.moved:
        session.kb.flush()
    session.rig.close()
