"""One going said with the place's name twice: "back to Tom's den now please, the study".

The parser reads two go-tos. When the second follows the first after a comma, with no
word that joins two goings between them ("and", "then"), it is the same place said again
in other words (an apposition). If the robot knows one of the names, it goes there, and
the other name is learnt for that place: the person just said they are the same.
"""

from __future__ import annotations

from collections.abc import Callable

from nlnav_cli.dialog.places.typed_names import heard
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.language.text.nlp import real_words, stop_words
from nlnav_cli.language.text.normalize import normalize
from nlnav_cli.rcl import Command

# Words that join two goings: "to the den and then the study" is two places
_JOINS = frozenset({"and", "then", "after", "afterwards", "next", "or", "before", "also"})


def _at(words: tuple[str, ...], name: tuple[str, ...], start: int) -> int | None:
    for k in range(start, len(words) - len(name) + 1):
        if words[k : k + len(name)] == name:
            return k
    return None


def _apposed(text: str, first: str, second: str) -> bool:
    """``second`` is said after ``first`` behind a comma, with nothing joining them."""
    words = normalize(text, load_lexicon(), stop_words(), real_words()).words
    a, b = heard(first), heard(second)
    i = _at(words, a, 0) if a else None
    j = _at(words, b, i + len(a)) if i is not None and b else None
    if i is None or j is None:
        return False
    between = words[i + len(a) : j]
    return "," in between and not _JOINS & set(between)


def restated(
    queue: tuple[Command, ...], text: str, resolve: Callable[[str], str | None]
) -> tuple[tuple[Command, ...], tuple[str, str] | None]:
    """The queue with a going said twice as one going to the known name, and (new name,
    known name) to learn, or the queue as it is and None."""
    for k in range(len(queue) - 1):
        a, b = queue[k], queue[k + 1]
        if a.name != "go_to_location" or b.name != "go_to_location":
            continue
        first, second = str(a.arg), str(b.arg)
        known = [n for n in (first, second) if resolve(n) is not None]
        if len(known) != 1 or not _apposed(text, first, second):
            continue
        place = resolve(known[0]) or known[0]
        other = second if known[0] == first else first
        kept = (*queue[:k], Command("go_to_location", place), *queue[k + 2 :])
        return kept, (other, place)
    return queue, None
