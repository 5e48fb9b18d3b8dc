"""Arrows and pictures that stand for words ("⬆️ up the hall, then the 1st 🚪 on ur ⬅️").

Symbols are dropped before parsing, and with them the side or the door they stood for.
Each symbol of the lexicon's ``symbol_words`` becomes its word first. A symbol said beside
its own word ("turn right ➡️", "← left") or repeated ("⬆️⬆️") is said once. A plain
rightwards arrow is a side only where a side goes ("on the →"); elsewhere it is the
"then" of a list of steps ("forward → door on the right → in"), as "->" already is. An
arrow before a step that says its own side is a picture of it ("⬅️ 1st door on the
left"); where a writer draws each step ("🔄 turn around ➡️ out the door"), an arrow
before a step with no side is the break between steps.
"""

from __future__ import annotations

import re

from nlnav_cli.rcl import SIDES

_VARIATION = re.compile("[\ufe0e\ufe0f\u200d]")  # emoji presentation marks and joiners
_WORD = re.compile(r"[^\W\d_]+")
_THEN_ARROW = "\u2192"  # "→": a step's "then", or a side where one goes
_BEFORE, _AFTER = 4, 2  # words either side where a way's own word is said already
_WAYS = frozenset({"left", "right", "forward", "around"})  # said again a few words off
_SIDE_SLOTS = frozenset({"the", "ur", "your", "yr", "on", "to", "you", "u"})


def symbols_to_words(text: str, words: dict[str, str]) -> str:
    """``text`` with each listed symbol replaced by its word, said once."""
    text = _VARIATION.sub("", text)
    if not any(ch in words or ch == _THEN_ARROW for ch in text):
        return text
    out: list[str] = []
    marks_steps = _marks_its_steps(text, words)
    for k, ch in enumerate(text):
        word = words.get(ch)
        if ch == _THEN_ARROW:
            word = "right" if _before(text, k) in _SIDE_SLOTS else "->"
        if word is None:
            out.append(ch)
            continue
        said = _WORD.findall(word)
        done = "".join(out)
        before, after = (_BEFORE, _AFTER) if said and said[-1] in _WAYS else (1, 1)
        near = {
            *_WORD.findall(done[-30:].lower())[-before:],
            *_WORD.findall(text[k + 1 : k + 30].lower())[:after],
        }
        step = _step_after(text, k + 1, words)
        if said and set(said) <= near | {"turn"}:
            out.append(" ")  # "turn right ➡️", "⬆️⬆️": the word is said already
        elif said and said[-1] in SIDES and said[-1] in step and not _JOINS & set(step):
            out.append(" ")  # "➡️ first door on the right": the step says its own side
        elif marks_steps and said and said[-1] in SIDES and _GOES & set(step[:1]):
            out.append(" then ")  # "➡️ out the door ➡️ turn right": an arrow between steps
        else:
            out.append(f" {word} ")
    return "".join(out)


_JOINS = frozenset({"then", "and", "after"})  # "➡️ then the first right": a step of its own
_GOES = frozenset({"out", "down", "up", "all", "along", "head", "go", "stop", "follow"})
_STEP_ENDS = re.compile(r"[.,;!?()]")


def _step_after(text: str, k: int, words: dict[str, str]) -> list[str]:
    """The words after ``k`` up to the next symbol or punctuation: the step it marks."""
    end = k
    while end < len(text) and text[end] not in words and not _STEP_ENDS.match(text[end]):
        end += 1
    return _WORD.findall(text[k:end].lower())


def _marks_its_steps(text: str, words: dict[str, str]) -> bool:
    """The writer puts a picture before each step and says the step in words too ("🔄 turn
    around ➡️ out the door ➡️ turn right"): an arrow right before its own word."""
    return any(
        _WORD.findall(words[ch])[-1] in _step_after(text, k + 1, words)[:2]
        for k, ch in enumerate(text)
        if ch in words and _WORD.findall(words[ch])
    )


def _before(text: str, k: int) -> str:
    found = _WORD.findall(text[max(0, k - 40) : k].lower())
    return found[-1] if found else ""


def _after(text: str, k: int) -> str:
    found = _WORD.search(text[k : k + 40].lower())
    return found.group(0) if found else ""
