"""A dialog Session on the route-graph rig, in memory: the dialog tests' one way to make it
(no physics, nothing saved), so each test file does not build its own."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from nlnav_cli.dialog.session import Session
from nlnav_cli.eval.graph.graph_rig import GraphRig


def graph_session(world: str = "house", start: str = "start") -> Session:
    return Session(world, start, memory_only=True, rig=GraphRig(world, start, "waffle_pi"))


@contextmanager
def open_session(world: str = "house", start: str = "start") -> Iterator[Session]:
    s = graph_session(world, start)
    try:
        yield s
    finally:
        s.close()


def rcl_pairs(reply: object) -> list[tuple[str, object]]:
    """A reply's RCL queue as (command, argument) pairs, for comparing with a literal."""
    return [tuple(c) for c in reply.rcl]  # type: ignore[attr-defined]
