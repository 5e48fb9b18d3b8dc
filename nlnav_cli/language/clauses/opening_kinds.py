"""What kind of opening a block names: a door, a hallway, a wide one, or furniture.

"the second room" is a door, "the second corridor" a hallway, "the big opening" a wide
one counted by width, "the bench" a thing by the wall and no opening at all; the frame
builders and the parser ask this to count the right openings.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.text.lexicon import Lexicon

NOUNISH = frozenset({"ENTR", "PATH", "JUNC", "OTHER"})


def opening_kind(block: list[Sym], lex: Lexicon) -> str | None:
    """What kind of opening a count names: a door ("the second room"), a hallway ("the
    second corridor", "at the junction"), an opening of any kind named as one ("the wide
    opening": counted, never a turn at the end), or None ("the second left", "the next one")."""
    nouns = [s for s in block if s.cls in ("ENTR", "PATH", "JUNC")]
    if not nouns:
        return None
    counted = [s for k, s in enumerate(block) if s in nouns and not _landmark_at(block, k)]
    nouns = counted or nouns  # "right door, first after crossing": a door; the crossing a place
    count_at = next((k for k, s in enumerate(block) if s.cls in _COUNTING), -1)
    after = [s for s in nouns if s.index > block[count_at].index] if count_at >= 0 else []
    side_at = next((s.index for s in block if s.cls == "SIDE"), None)
    said = [s for s in nouns if side_at is not None and s.index < side_at]
    into = [s for s in nouns if side_at is not None and s.index > side_at and s.cls != "ENTR"]
    if count_at < 0 and said and not into:
        after = said[-1:]  # "the lobby is the double door on your right": a door
    noun = (after or nouns)[0]  # "the first room on the left of the corridor": a room
    if is_wide(block, lex):
        return "wide"
    if noun.cls in ("PATH", "JUNC"):
        return "hall"
    door = noun.text in lex.door_nouns or noun.text.rstrip("s") in lex.door_nouns
    if door:
        return "door"
    return "opening" if noun.text in lex.opening_nouns else None  # "the gap on the right"


def _landmark_at(block: list[Sym], k: int) -> bool:
    """The noun at ``k`` is where the count starts or what it is near ("after the crossing",
    "opposite the lab door"), not what it counts."""
    j = k - 1
    while j >= 0 and block[j].cls in ("FILL", "INDEF"):
        j -= 1
    return j >= 0 and (block[j].cls in ("AFTER", "PAST") or block[j].text in _WHERE_ELSE)


_NO_DOOR = frozenset({"no", "without"})  # "not the door" is a contrast, not a width


def said_wide(block: list[Sym], lex: Lexicon) -> bool:
    """A block that only says an opening is wide or has no door ("..., without door",
    "a big open one"): what the opening just chosen is like, no step of its own."""
    return is_wide(block, lex) and not any(s.cls in ("VERB", "SIDE", "ORD", "NEXT") for s in block)


def is_wide(block: list[Sym], lex: Lexicon) -> bool:
    """An opening picked by its width: a wide word before a noun that is not a door, a
    room or a hallway ("the big opening", "the open waiting area", "a wide gap"), or a
    door said to be missing ("the opening without a door", "no door")."""
    for k, s in enumerate(block):
        if any(t.text in _WHERE_ELSE for t in block[max(0, k - 3) : k]):
            continue  # "opposite the big double doors": a landmark, not the opening counted
        if s.text in lex.wide_words:
            head = _head_noun(block[k + 1 :], lex)
            if head is not None and head.cls in ("ENTR", "OTHER") and not _doorish(head, lex):
                return True
            leaves = any(t.text == "double" for t in block[k + 1 : k + 4])  # door leaves
            if head is not None and not leaves and _wide_doorway(s, head, lex):
                return True
        if s.text in _NO_DOOR:
            nxt = next((t for t in block[k + 1 : k + 3] if t.cls != "INDEF"), None)
            if nxt is not None and nxt.cls == "ENTR" and _doorish(nxt, lex):
                return True
    return False


def furniture_passed(block: list[Sym], lex: Lexicon) -> bool:
    """The first noun after the passing word is a thing standing in the hall, not a room."""
    at = next((k for k, s in enumerate(block) if s.cls == "PAST" or s.value == "skip"), None)
    nouns = [s for s in block[(at or 0) + 1 :] if s.cls in NOUNISH]
    return bool(nouns) and nouns[0].text in lex.furniture_nouns


def furniture_named(block: list[Sym], lex: Lexicon) -> bool:
    """The thing the block counts or points at is furniture ("the second bench on your
    right"), not a landmark it is counted from ("the second left past the bench")."""
    for s in block:
        if s.cls in ("PAST", "AFTER", "CTX") or s.cls == "VERB" and s.value == "skip":
            return False
        if s.cls in NOUNISH and (s.cls != "OTHER" or s.value in ("NOUN", "PROPN")):
            return s.text in lex.furniture_nouns
    return False


_WHERE_ELSE = frozenset({"opposite", "across", "beside", "near", "facing", "past", "after"})


def _head_noun(rest: list[Sym], lex: Lexicon) -> Sym | None:
    """The last noun of the noun phrase that starts ``rest`` ("double doors" -> doors)."""
    head = None
    for t in rest[:4]:
        nounish = (
            t.cls in ("ENTR", "PATH", "JUNC")
            or t.cls == "OTHER"
            and t.value in ("NOUN", "PROPN", "ADJ")
        )
        if nounish:
            head = t
        elif t.text in lex.wide_words or t.cls == "FILL" and head is None:
            continue
        else:
            break
    return head


_DOORS = frozenset({"door", "doors"})
_OPEN = frozenset({"open", "doorless"})


def _wide_doorway(word: Sym, head: Sym, lex: Lexicon) -> bool:
    """ "the big open doorway", "a wide archway", "the big open room": a way in said to be
    wide or open is no door leaf, so it is found by its width; a door said to be big or
    open ("the open door") is still a door, and a big room ("the big room") just a room."""
    if not _doorish(head, lex) or head.text in _DOORS:
        return False
    room = head.text.rstrip("s") == "room"
    return not room or word.text in _OPEN


def _doorish(s: Sym, lex: Lexicon) -> bool:
    return s.text in lex.door_nouns or s.text.rstrip("s") in lex.door_nouns


_COUNTING = frozenset({"ORD", "CARD", "NEXT", "LAST", "INDEF"})
