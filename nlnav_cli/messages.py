"""The catalogue of everything nlnav says to a person, kept as data.

Transcripts stay stable because every sentence comes from
``data/messages.toml``; code refers to a message by its key and fills in
named fields.
"""

from __future__ import annotations

import tomllib
from functools import lru_cache
from typing import Any

from nlnav_cli.paths import DATA_DIR


@lru_cache(maxsize=1)
def catalogue() -> dict[str, str]:
    with open(DATA_DIR / "messages.toml", "rb") as fh:
        raw = tomllib.load(fh)
    out: dict[str, str] = {}
    for section, entries in raw.items():
        for key, text in entries.items():
            out[f"{section}.{key}"] = text
    return out


def say(key: str, **fields: Any) -> str:
    """The sentence for ``key`` with ``fields`` filled in; a missing key is a bug, so it raises."""
    return catalogue()[key].format(**fields)


def ordinal(n: int) -> str:
    """1 -> '1st', 2 -> '2nd', 11 -> '11th'."""
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"
