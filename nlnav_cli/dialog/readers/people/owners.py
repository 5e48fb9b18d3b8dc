"""Whose a place is, said after its name: "go to the room of my boss, Señora Rivera",
"take this to my son's room, Diego". The person named after a place that says whose it
is (my, his, her, our, their) is found there: once the robot knows the place, it knows
where that person is too ("take the box to Señora Rivera" then goes there)."""

from __future__ import annotations

import re

_OWNERS = frozenset({"my", "our", "his", "her", "their"})
_NAME_MAX = 3  # "Doctor Ana Lima"
_WORD = re.compile(r"[\w'.\u00c0-\u024f-]+")


def owner_after(text: str, place: str, titles: frozenset[str]) -> str | None:
    """The name said with capitals right after ``place`` and a comma, at the end of its
    sentence, when ``place`` says whose it is; else None."""
    if not _OWNERS & set(place.split()):
        return None
    low = text.lower()
    at = low.find(place)
    if at < 0:
        return None
    after = text[at + len(place) :]
    if not after.startswith(","):
        return None
    sentence = re.split(r"[.!?;]\s|[.!?;]$", after[1:] + " ", maxsplit=1)[0]
    words = _WORD.findall(sentence)
    if not words or len(words) > _NAME_MAX + 1:
        return None
    named = [w for w in words if w.lower().rstrip(".") not in titles]
    if not named or len(named) > _NAME_MAX or not all(w[:1].isupper() for w in named):
        return None
    return " ".join(words)
