"""Numbers as said: "door #2" and "door 2" counted, digits said one by one, "and a half";
and amounts that count no door: a part of the way ("two thirds of the way"), how long to
drive ("about four seconds"), the speaker's pause ("wait a sec,") and a range said with a
comma ("two, three metres").

Read before the lexicon's rewrites and the typo loop, so those see "2nd" where "door 2"
was said.
"""

from __future__ import annotations

import re

from nlnav_cli.language.text.lexicon import Lexicon

_NUMBER_SIGNS = frozenset({"#", "number", "nr", "num"})  # "door #2", "room number 3"


def _ordinal(n: int) -> str:
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def numbers_said(words: list[str], lex: Lexicon) -> list[str]:
    """ "door #2" and "door 2" are the second door ("room number 3" stays a name);
    "thirteen and a half metres" is 13.5 metres."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        nxt = words[k + 1] if k + 1 < len(words) else ""
        counted = bool(out) and out[-1] in lex.door_nouns and not out[-1].startswith("room")
        if w in _NUMBER_SIGNS and nxt.isdigit() and 0 < int(nxt) < 100 and counted:
            out.append(_ordinal(int(nxt)))
            k += 2
            continue
        after = words[k + 1] if k + 1 < len(words) else ""
        unit = lex.abbreviations.get(after, after) in lex.units  # "the door 2 m ahead"
        unit = unit or after == "/"  # "out the door 2/3 right": a step's number
        if counted and w.isdigit() and 0 < int(w) <= lex.max_count and not unit:
            out.append(_ordinal(int(w)))  # "door 1 no, door 2 yes": counted, as "door #2"
            k += 1
            continue
        counting = len(out) > 1 and out[-2] in lex.door_nouns and out[-1][:-2].isdigit()
        if w == "," and counting and nxt == str(int(out[-1][:-2]) + 1):
            out.extend((",", out[-2], _ordinal(int(nxt))))  # "door 1, 2, 3": door 2, door 3
            k += 2
            continue
        digits = _digit_by_digit(words[k:], lex)
        if digits:
            out.append(str(int("".join(map(str, digits)))))  # "turn one-eight-zero": 180
            k += len(digits)
            continue
        value = _value(w, lex)
        if value is not None and words[k + 1 : k + 4] == ["and", "a", "half"]:
            out.append(f"{float(value) + 0.5:g}")
            k += 4
            continue
        out.append(w)
        k += 1
    return out


def _digit_by_digit(words: list[str], lex: Lexicon) -> list[int]:
    """The digits of a number said one by one, as pilots and radio operators say a heading
    ("one-eight-zero", "two seven zero"): three or more digit words in a row, the first not
    zero. Fewer is ordinary speech ("one or two doors"), and "one two three" is counting."""
    run: list[int] = []
    for w in words:
        value = lex.cardinals.get(w)
        if value is None or not 0 <= value <= 9 or value != int(value):
            break
        run.append(int(value))
    counting = all(b == a + 1 for a, b in zip(run, run[1:], strict=False))
    return run if len(run) >= 3 and run[0] != 0 and not counting else []


_PARTS = frozenset({"half", "halves", "third", "thirds", "quarter", "quarters", "fifth", "fifths"})
_HOW_MANY = frozenset({"a", "one", "two", "three", "four", "1", "2", "3", "4"})
_TOWARDS = frozenset({"to", "towards", "toward", "down", "up", "along"})


def part_of_the_way(words: list[str], path_nouns: frozenset[str]) -> list[str]:
    """ "two thirds of the way to the end", "halfway to the end of the hall": where along the
    hall a door is, said as a part of the way, is "halfway". Read as numbers and words,
    "two thirds" counts two doors, and "to the end" drives there."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        part = w in _HOW_MANY and words[k + 1 : k + 2] and words[k + 1] in _PARTS
        if part and words[k + 2 : k + 5] == ["of", "the", "way"]:
            k += 5
        elif w == "halfway":
            k += 1
        else:
            out.append(w)
            k += 1
            continue
        if words[k : k + 1] and words[k] in _TOWARDS and words[k + 1 : k + 3] == ["the", "end"]:
            k += 3
            hall = words[k + 2] if k + 2 < len(words) else ""
            k += 3 if words[k : k + 2] == ["of", "the"] and hall in path_nouns else 0
        out.append("halfway")
    return out


_FEW = frozenset({"few", "couple"})  # "a few seconds", "a couple of minutes"


def durations(words: list[str], lex: Lexicon) -> list[str]:
    """ "drive for about four seconds", "5 secs": how long to drive is a rough way, "a bit";
    read as a number and an ordinal, "four seconds" counts four doors. "Wait a second" has
    no number, and stays."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        pause = _a_pause(words, k, lex)
        if pause and (not out or out[-1] in _BREAKS):
            k += pause  # "Wait a sec, ...", "hang on a moment!": the speaker's pause
            continue
        amount = w in _FEW or _value(w, lex) is not None
        unit = k + 1 + (words[k + 1 : k + 2] == ["of"])
        if amount and words[unit : unit + 1] and words[unit] in lex.time_units:
            if out and out[-1] == "a":
                out.pop()
            out.extend(("a", "bit"))
            k = unit + 1
            continue
        out.append(w)
        k += 1
    return out


def _a_pause(words: list[str], k: int, lex: Lexicon) -> int:
    """How many words "wait a second," or "hold on a moment!" takes at ``k`` (0: none)."""
    lead = 2 if words[k : k + 2] in (["hold", "on"], ["hang", "on"]) else int(words[k] == "wait")
    said = words[k + lead : k + lead + 3]
    if lead and len(said) == 3 and said[0] == "a" and said[1] in lex.time_units:
        return lead + 2 if said[2] in _BREAKS else 0  # the break stays
    return 0


_BREAKS = frozenset({",", ".", "!", "-", ";", ":", "...", "?"})


def ranges_said(words: list[str], lex: Lexicon) -> list[str]:
    """ "two, three metres": a range said with a comma is "two or three metres", not a list."""
    out: list[str] = []
    for k, w in enumerate(words):
        if w == "," and 0 < k < len(words) - 2:
            low, high = _value(words[k - 1], lex), _value(words[k + 1], lex)
            unit = lex.abbreviations.get(words[k + 2], words[k + 2]) in lex.units
            if low is not None and high == low + 1 and unit:
                w = "or"
        out.append(w)
    return out


def _value(word: str, lex: Lexicon) -> float | None:
    if re.fullmatch(r"\d+(?:\.\d+)?", word):
        return float(word)
    return lex.cardinals.get(word)
