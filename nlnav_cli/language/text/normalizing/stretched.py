"""Words stretched for emphasis: "riiiight", "allll the way", "arooound".

A letter typed three times or more is never English spelling, so each such run is read
as the letter twice or once, whichever makes a word the reader knows ("allll" is "all",
"riiiight" is "right", "sooo" is "so"). A stretched word that stays unknown is left as
typed, for the typo corrector to try.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from itertools import product

_RUN = re.compile(r"([^\W\d_])\1{2,}")  # a letter three times or more
_MAX_RUNS = 4  # more stretched letters in one word than this is no word


def unstretched(word: str, known: Callable[[str], bool]) -> str:
    """The known word a stretched one stands for, else ``word`` unchanged."""
    runs = list(_RUN.finditer(word))
    if not runs or len(runs) > _MAX_RUNS:
        return word
    for sizes in product((2, 1), repeat=len(runs)):
        parts, at = [], 0
        for run, size in zip(runs, sizes, strict=True):
            parts.append(word[at : run.start()] + run.group(1) * size)
            at = run.end()
        candidate = "".join(parts) + word[at:]
        if known(candidate):
            return candidate
    return word
