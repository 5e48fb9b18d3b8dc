"""What a block says about numbers: the count, "next", "a", "the last", "after the
first one", a distance in metres, a bad number; and the small clause tests that go
with them ("from the end", "until you reach ...")."""

from __future__ import annotations

from typing import Any

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import IT, LEAD_FILLERS, match_prefix
from nlnav_cli.language.text.lexicon import Phrase


def starts_with(block: list[Sym], prefixes: tuple[Phrase, ...]) -> bool:
    """The block opens with one of ``prefixes``, after lead fillers and a side said first
    ("on your right there are five doors", "at the left you will see a door")."""
    words = [s.text for s in block]
    while words and words[0] in LEAD_FILLERS:
        words = words[1:]
    if match_prefix(words, prefixes) is not None:
        return True
    if not words or words[0] not in ("on", "at", "in"):
        return False
    side = next((k for k, s in enumerate(block) if s.cls == "SIDE"), None)
    if side is None or side > 4:
        return False
    rest = [s.text for s in block[side + 1 :]]
    while rest and rest[0] in ("side", "hand", "wall"):
        rest = rest[1:]
    return match_prefix(rest, prefixes) is not None


SHORT = frozenset({"bit", "little", "slightly", "step", "steps", "few", "meter", "moment"})
SHORT |= {"some", "several", "couple"}  # "after some meters": a way, no number
_UNTIL_TARGETS = frozenset({"ENTR", "OTHER", "START", "PATH", "END"})


def drives_until(block: list[Sym], texts: tuple[str, ...]) -> bool:
    """ "go straight until you reach the entrance", "head straight to the entrance": to the end."""
    for k, s in enumerate(block):
        verbless = not any(x.cls == "VERB" for x in block)  # "..., down the hall, to the entrance"
        if s.text in ("until", "till") or (s.text == "to" and (k > 0 or verbless)):
            rest = [x for x in block[k + 1 :] if x.cls != "FILL" or x.text in ("reach", "get")]
            if rest and (rest[0].cls in _UNTIL_TARGETS or rest[0].text in ("reach", "get")):
                return True
    return False


def from_end(block: list[Sym]) -> bool:
    words = [s.text for s in block if s.text != "the"]
    return any(a == "from" and b in ("end", "last") for a, b in zip(words, words[1:], strict=False))


def _after(block: list[Sym], k: int) -> bool:
    """True when the number at k follows "after" ("the door after the first one")."""
    j = k - 1
    while j >= 0 and block[j].cls == "FILL":
        j -= 1
    return j >= 0 and block[j].cls == "AFTER"


_NAMED_BY_NUMBER = frozenset({"room", "rooms"})  # "room two" names it; "door two" counts


def _names_number(block: list[Sym], k: int) -> bool:
    """A number right after a noun ("exam 2", "classroom 3 door", "room 12") names the
    room: after a word the lexicon does not know (the model may tag "classroom" a verb)
    or an entrance noun, unless openings are counted next ("2 doors", "3 metres")."""
    prev = block[k - 1] if k else None
    if prev is None or prev.cls not in ("OTHER", "ENTR") or prev.value in ("DET", "NUM"):
        return False
    if prev.cls == "ENTR" and block[k].text.isalpha() and prev.text not in _NAMED_BY_NUMBER:
        return False  # "right side door two", "left door, four": the count, said last
    nxt = block[k + 1] if k + 1 < len(block) else None
    return nxt is None or nxt.cls not in ("PATH", "SIDE", "UNIT") and not (
        nxt.cls == "ENTR" and nxt.plural
    )


def count_info(block: list[Sym]) -> dict[str, Any]:
    """The count a block says, the distance it says, and whether it is relative."""
    info: dict[str, Any] = {"count": None, "relative": False, "loose": False, "repeat": 1}
    info.update({"distance": None, "bad": None, "last": None, "after": None})
    for k, s in enumerate(block):
        nxt = block[k + 1] if k + 1 < len(block) else None
        if nxt is not None and nxt.text == "of" and k + 2 < len(block):
            nxt = block[k + 2]  # "a couple of metres": a distance too
        if s.cls in ("CARD", "NUM") and nxt is not None and nxt.cls == "UNIT":
            info["distance"] = float(s.value) * float(nxt.value)  # type: ignore[arg-type]
            continue
        if s.cls == "BADNUM" or s.cls == "NUM":
            info["bad"] = s.text
        elif s.cls == "AFTER":
            after = [x for x in block[k + 1 :] if x.cls != "FILL" or x.text in IT][:1]
            if after and after[0].cls in ("ORD", "CARD"):
                info["after"] = int(after[0].value)  # type: ignore[call-overload]
            elif after and after[0].text in IT:
                info["relative"] = True  # "the door after it"
        elif s.cls == "LAST":
            prev = block[k - 1] if k else None
            n = int(prev.value) if prev is not None and prev.cls in ("ORD", "CARD") else 1  # type: ignore[call-overload]
            info["last"] = n
        elif s.cls == "ORD" and not info.get("ordinal") and not _after(block, k):
            info["count"] = int(s.value)  # type: ignore[call-overload]
            info["ordinal"] = True  # beats a bare number ("go 2 the 3rd door": texting "to")
        elif s.cls == "CARD" and _names_number(block, k):
            continue  # "exam 2", "office 2 is on the left": part of a room's name, not a count
        elif s.cls == "CARD" and not _after(block, k):
            following = [x for x in block[k + 1 :] if x.cls in ("SIDE", "ENTR", "PATH")]
            if following and following[0].plural:
                info["plural_n"] = int(s.value)  # type: ignore[call-overload]
                each_next = info["relative"] and following[0].cls == "ENTR"  # "the next two doors"
                if following[0].cls == "SIDE" or each_next:  # "take two rights": twice
                    info["repeat"] = int(s.value)  # type: ignore[call-overload]
                    info["plural_side"] = True
            elif info["count"] is None:
                info["count"] = int(s.value)  # type: ignore[call-overload]
        elif s.cls == "NEXT":
            info["relative"] = True
        elif s.cls == "INDEF":
            info["loose"] = True
        elif s.cls == "MULT":
            info["repeat"] = int(s.value)  # type: ignore[call-overload]
    if info["after"] is not None:
        info["count"] = info["after"] + 1
    return info
