"""Blocks that leave a room: "exit the room to the right", "out you go".

What is left once the leaving words are taken out is done on the way out, and a side
said with the door ("out the door on your right") says which door, not where to turn.
"""

from __future__ import annotations

from nlnav_cli.language.blocks import Sym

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
        after = block[k + 1 : k + 4]
        if not any(s.cls == "ENTR" for s in after):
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
    return [s for k, s in enumerate(block) if k not in drop]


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
