"""Landmarks in directions: places said to pass or to count from.

A place nobody taught the robot is said back when the route decides without it, and asked
about when a count starts from it (issue 14, class 8)."""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.roles import DECISIONS, ROUTE_ACTIONS
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok

_LANDMARK_AT = frozenset({"after", "past", "before", "beyond", "by", "opposite"})


_LANDMARK_WORDS = _LANDMARK_AT | {"pass", "passed", "passing"}


_BESIDE = frozenset({"opposite", "by", "beside", "near", "across"})


def landmarks_in(
    block: list[Sym], toks: tuple[Tok, ...], known: frozenset[str], lex: Lexicon
) -> list[str]:
    """A place used as a landmark that nobody has taught the robot: said back, never
    dropped silently ("after the bathroom" asks whether to go ahead without it)."""
    out = []
    for k, s in enumerate(block):
        passing = s.cls == "VERB" and s.value == "skip"  # "go past the bathroom"
        if s.text not in _LANDMARK_AT and s.cls not in ("AFTER", "PAST") and not passing:
            continue
        rest = block[k + 1 : k + 4]
        nouns = [x for x in rest if x.cls == "OTHER" and toks[x.index].pos in ("NOUN", "PROPN")]
        after = block[block.index(nouns[0]) + 1 :] if nouns else []
        if after and after[0].cls == "ENTR":
            continue  # "past the two exam doors": doors, counted, whatever they are called
        if nouns and nouns[0].text in lex.position_nouns:
            continue  # "past the middle": how far along, not a place
        if nouns and nouns[0].text not in known:
            out.append(" ".join([s.text, *(x.text for x in rest[: rest.index(nouns[0]) + 1])]))
    return out


def weigh_landmarks(
    marks: list[tuple[int, str, list[Frame]]],
    frames: list[Frame],
    where: list[tuple[int, str]],
    lex: Lexicon,
) -> tuple[list[str], list[str]]:
    """Which unknown landmarks to ask about, and which only confirm the route.

    A careful person asks about a landmark only where the route hangs on it. "Go past the
    pharmacy on your left" is read as one opening passed on that side; "the second door
    on the right, past the plant", "the last door, after the kitchen" and "at the end,
    past the bench, turn left" decide by themselves. "Go past the kitchen and take the
    next left" counts from the landmark: that is asked. Furniture by the wall ("the first
    door after the plant") is no opening and no place: the count goes on from here, and
    the robot says it could not use the landmark.
    """
    asked: list[str] = []
    checks: list[str] = []
    for at, words, got in marks:
        what = words.split(" ", 1)[-1] if words.split(" ", 1)[0] in _LANDMARK_WORDS else words
        if any(f.action in ("skip", "mention") and f.direction and f.count for f in got):
            checks.append(what)  # the landmark is an opening passed on a side
            continue
        if lex.furniture_nouns & set(words.split()):
            checks.append(what)  # "after the plant": a thing by the wall, no opening
            continue
        if _counted_afresh(at, frames):
            checks.append(what)  # "past the lab, then straight over the crossing": from there
            continue
        decision = _anchored_decision(at, got, frames, where)
        beside = words.split(" ", 1)[0] in _BESIDE  # "opposite the lab": where, not from where
        if decision is not None and (beside or _decides_alone(decision)):
            checks.append(what)
        else:
            asked.append(words)
    return asked, checks


def _anchored_decision(
    at: int, got: list[Frame], frames: list[Frame], where: list[tuple[int, str]]
) -> Frame | None:
    """The decision a landmark goes with: its own block's, else the next one in its
    sentence, else (said after it: "..., past the plant") the one before it."""
    own = [f for f in got if f.action in DECISIONS]
    if own:
        return own[0]
    sentence = where[at][0] if at < len(where) else None
    for k in range(at, len(frames)):
        if frames[k].action in DECISIONS and where[k][0] == sentence:
            return frames[k]
    for k in range(min(at, len(frames)) - 1, -1, -1):
        if frames[k].action in DECISIONS:
            return frames[k] if where[k][0] == sentence else None
    return None


def _counted_afresh(start: int, frames: list[Frame]) -> bool:
    """The next step after a landmark crosses a junction, takes a bend, or drives to a
    junction or the hall's end: what follows is counted from there, whatever the
    landmark was."""
    for f in frames[start:]:
        if f.action in ("cross", "bend"):
            return True
        if f.action == "move" and f.kind == "junction" or _to_the_end(f):
            return True  # "past the library, up to where the halls meet / to the top"
        if f.action in DECISIONS:
            return f.action == "end_turn"
    return False


def _to_the_end(f: Frame) -> bool:
    return f.action == "down_hall" and f.destination in ("end", "hallway") and bool(
        _END_WORDS & set(f.words)
    )


_END_WORDS = frozenset({"end", "top", "bottom", "meets", "meet"})


def _decides_alone(f: Frame) -> bool:
    """The decision stands without the landmark: from the end, an ordinal past the first,
    or a hallway counted beside a room ("the corridor after the pharmacy": rooms are not
    hallways, so the first one is the first one)."""
    if f.action in ("last", "end_turn") or f.action == "count" and f.kind == "hall":
        return True
    return f.action == "count" and (f.count or 1) > 1 and not f.relative


def landmark_places(frames: list[Frame], known: frozenset[str], lex: Lexicon) -> list[Frame]:
    """ "go down the hall until you get to the entrance": after a route, an entrance
    noun not saved as a place is where the hallway ends, not a trip to a place."""
    out: list[Frame] = []
    for f in frames:
        routed = any(g.action in ROUTE_ACTIONS for g in out)
        place = f.destination in lex.goto_place_nouns and f.destination not in known
        if f.action == "goto" and place and routed:
            f = replace(f, action="down_hall", direction="forward", destination="end")
        out.append(f)
    return out
