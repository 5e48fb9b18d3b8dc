"""Clock positions: "turn to 3 o'clock", "the door at 9 o'clock", "drive at 12 o'clock".

Pilots, soldiers and many explainers give a bearing as an hour on a clock face with the
robot at its centre, facing twelve. Rewritten into the side words the rest of the parser
reads: after a verb of turning or "to" the hour is the turn ("turn to 3 o'clock" is "turn
right", "to 6 o'clock" is "turn around"); anywhere else it places a thing or a way ("the door at
9 o'clock" is "the door on the left", "at 12 o'clock" is "straight ahead"). Which hour is
which side is data (the lexicon's ``clock_hours``). A bearing has a preposition or "your"
before its hour; "the 10 o'clock meeting" is a time.
"""

from __future__ import annotations

from nlnav_cli.language.text.lexicon import Lexicon

_BEFORE = frozenset({"at", "to", "towards", "toward", "on", "for"})  # "at 9 o'clock"
_OWNERS = frozenset({"your", "my", "ur", "yo"})  # "at your 2 o'clock"
_TOWARD = frozenset({"to", "towards", "toward"})  # "(turn) to 3 o'clock": a way to go
_TURN = "turn"
_ENDINGS = ("s", "ed", "ing")  # "the hall turns to 9 o'clock"


def _turns(word: str, lex: Lexicon) -> bool:
    """A verb of turning, in any of its regular forms."""
    stems = [word] + [word[: -len(e)] for e in _ENDINGS if word.endswith(e)]
    return any(lex.verbs.get(s) == _TURN for s in stems)


def _hour(words: list[str], k: int, lex: Lexicon) -> tuple[str, int] | None:
    """The clock hour said at ``k`` ("9", "nine") and how many words the hour and its
    "o'clock" take; ``None`` when no clock is read there."""
    word = words[k]
    value = lex.cardinals.get(word) if not word.isdigit() else int(word)
    if value is None or str(int(value)) not in lex.clock_hours:
        return None
    nxt = words[k + 1 : k + 3]
    if nxt[:1] and nxt[0] in ("o'clock", "oclock"):
        return str(int(value)), 2
    if nxt == ["o", "clock"]:
        return str(int(value)), 3
    return None


def clock_positions(words: list[str], lex: Lexicon) -> list[str]:
    """The words with every clock bearing said as a side, a turn or "straight ahead"."""
    if not lex.clock_hours or not any(w in ("o'clock", "oclock", "clock") for w in words):
        return words
    out: list[str] = []
    k = 0
    while k < len(words):
        said = _hour(words, k, lex)
        if said is None:
            out.append(words[k])
            k += 1
            continue
        hour, width = said
        if not out or not (out[-1] in _BEFORE or out[-1] in _OWNERS):
            out.append(words[k])  # "the 10 o'clock is starting": a time, not a bearing
            k += 1
            continue
        toward = False
        while out and (out[-1] in _OWNERS or out[-1] in _BEFORE):
            toward = toward or out[-1] in _TOWARD
            out.pop()  # "to", "at your": the rewrite says the relation itself
        turning = toward or bool(out) and _turns(out[-1], lex)
        side = lex.clock_hours[hour]
        out.extend(_said(side, turning))
        k += width
    return out


def _said(side: str, turning: bool) -> tuple[str, ...]:
    if side == "ahead":
        return ("straight", "ahead")
    if side == "behind":
        return ("around",) if turning else ("behind", "you")
    return (side,) if turning else ("on", "the", side)
