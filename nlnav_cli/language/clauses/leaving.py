"""Blocks that leave a room: "exit the room to the right", "out you go".

What is left once the leaving words are taken out is done on the way out, and a side
said with the door ("out the door on your right") says which door, not where to turn.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym

_OUT_OF = frozenset({"out", "of"})
BY_DOOR = frozenset({"by", "through", "via", "using", "thru", "from"})  # "exit from the door"
OUT_ALONE = frozenset({("out",), ("out", "of", "here"), ("out", "of", "there")})


def leaving_part(block: list[Sym], verb: str | None) -> list[Sym] | None:
    """ "exit the room to the right", "take a right out of the room", "go straight out
    the door": the block leaves a room; the symbols left once the leaving words are
    taken out (what is done on the way out), or None when it does not leave."""
    texts = [s.text for s in block]
    if verb == "exit":
        drop = {k for k, s in enumerate(block) if s.cls == "VERB" and s.value == "exit"}
    elif "out" in texts:
        k = texts.index("out")
        after = block[k + 1 : k + 5]  # "out through the wide opening"
        placed = _out_of_a_place(block, k, verb) or _out_the_room(block, k, verb)
        if not any(s.cls == "ENTR" for s in after) and not placed:
            return None
        drop = {k}
    else:
        return None
    out_at = texts.index("out") if "out" in texts else len(texts)
    for k, s in enumerate(block):
        if k > min(drop | {out_at}) and (s.cls == "ENTR" or s.text in _OUT_OF):
            drop.add(k)
        if k > min(drop) and s.cls == "OTHER" and k > 0 and block[k - 1].cls == "ENTR":
            drop.add(k)  # "out of room B"
        if k > min(drop) and _the_place_left(block, k, out_at):
            drop.add(k)  # "out of the kitchen", "out into the hall"
        if k > out_at and _out_the_room(block, out_at, verb):
            drop.add(k)  # "out the kitchen"
    return [s for k, s in enumerate(block) if k not in drop]


_INTO = frozenset({"into", "onto", "in"})


def _out_of_a_place(block: list[Sym], k: int, verb: str | None) -> bool:
    """ "turn round, out of the kitchen, and go right", "out into the hall and turn left",
    "out to the corridor, right": with no other verb, "out of" a place or "out into" or
    "out to" a hallway is leaving the room."""
    if verb not in (None, "go"):
        return False
    nxt = [s for s in block[k + 1 : k + 5] if s.text not in ("the", "this", "that", "your")]
    if len(nxt) < 2:
        return False
    if nxt[0].text == "of":
        return nxt[1].cls in ("OTHER", "ENTR")  # "out of the kitchen", "out of room B"
    return nxt[0].text in _INTO | {"to"} and nxt[1].cls == "PATH"  # "out to the hall"


def _out_the_room(block: list[Sym], k: int, verb: str | None) -> bool:
    """ "turn around, out the kitchen, left": "out" and the room's name alone, the "of"
    left out as people do, is leaving it."""
    if verb not in (None, "go") or any(s.cls not in ("FILL", "VERB") for s in block[:k]):
        return False
    rest = [s for s in block[k + 1 :] if s.text not in ("the", "this", "that", "your")]
    return len(rest) == 1 and rest[0].cls == "OTHER" and rest[0].value in ("NOUN", "PROPN")


def _the_place_left(block: list[Sym], k: int, out_at: int) -> bool:
    """The words that name where "out of"/"out into" leads, up to its noun."""
    if out_at >= len(block) or k <= out_at or k > out_at + 4:
        return False
    between = [s.text for s in block[out_at + 1 : k]]
    if not between or between[0] not in {"of", *_INTO}:
        return False
    if any(s.cls in ("OTHER", "ENTR", "PATH") for s in block[out_at + 1 : k]):
        return False  # past the noun: "out of the kitchen on the left" keeps its side
    s = block[k]
    return s.text in _INTO or s.cls in ("FILL", "OTHER", "ENTR", "PATH")


def door_on_side(block: list[Sym]) -> bool:
    """ "go out the door on your right": the side says which door ("on"), not where to
    turn once out ("exit the room to the right")."""
    for k, s in enumerate(block):
        if s.cls == "SIDE":
            before = [t.text for t in block[max(0, k - 3) : k] if t.text not in ("your", "the")]
            doors = any(t.cls == "ENTR" for t in block[:k])
            named = k + 1 < len(block) and block[k + 1].cls == "ENTR"  # "the right-hand door"
            return named or doors and before[-1:] in (["on"], ["in"], ["at"])
    return False


def out_you_go(block: list[Sym]) -> bool:
    """ "out you go", "get out": "out" with nothing but a verb of going and small words."""
    if "out" not in {s.text for s in block}:
        return False
    return all(s.cls == "FILL" or s.cls == "VERB" and s.value == "go" for s in block)
