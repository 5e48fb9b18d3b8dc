"""A name taken back ("sorry, that's not the kitchen, it's the pantry") is forgotten here.

The person corrects a name they gave the place the robot is at. When the name taken back
is a known place saved where the robot now is (its own pose estimate, within
``near_place_m``), that save was the mistake, and it is forgotten; a new name in the same
line is saved as usual, so together that is a rename. A known place saved elsewhere is
kept: the person only says this place is not it. Nothing else is touched.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

from nlnav_cli.dialog.places.kb import KbNotice

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def forget_here(
    session: Session, names: tuple[str, ...], resolve: Callable[[str], str | None]
) -> list[KbNotice]:
    """Forget the names taken back that were saved here; returns what to tell the person
    (the caller adds it to the reply that says how the line ended)."""
    gone = []
    for said in names:
        known = resolve(said)
        pose = session.kb.lookup(known) if known is not None else None
        if known is None or pose is None:
            continue
        here = session.pose()
        if math.hypot(here.x_m - pose.x_m, here.y_m - pose.y_m) > session.words.near_place_m:
            continue
        if session.kb.forget(known):
            gone.append(KbNotice("chat.forgot_place", {"place": session.place_phrase(known)}))
    return gone
