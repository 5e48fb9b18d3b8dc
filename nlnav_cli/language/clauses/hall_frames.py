"""Frames where hallways meet or a door is straight ahead: crossings and junctions.

"at the intersection turn right" takes a hallway there, "go straight across" crosses
it, "past the side corridor" crosses it too, and "the door in front of you" is the way
on through it; a count said after a crossing crosses it first.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.clauses.opening_kinds import NOUNISH
from nlnav_cli.language.names import IT


def passes_a_hallway(block: list[Sym]) -> bool:
    """ "past the side corridor on the right", "pass the crossing": what is passed is a
    hallway (the first noun after the passing word), so passing it is crossing it."""
    at = next((k for k, s in enumerate(block) if s.cls == "PAST" or s.value == "skip"), None)
    if at is None:
        return False
    nouns = [s for s in block[at + 1 :] if s.cls in NOUNISH or s.text in IT]
    return bool(nouns) and nouns[0].cls in ("PATH", "JUNC")


def after_a_crossing(block: list[Sym]) -> list[Frame]:
    """A count said to start after a crossing crosses it first."""
    at = next((k for k, s in enumerate(block) if s.cls == "AFTER"), None)
    if at is None or not any(s.cls == "JUNC" for s in block[at + 1 : at + 4]):
        return []
    return [Frame("cross", "forward", destination="after", words=tuple(s.text for s in block))]


_OVER = frozenset({"over", "past", "beyond", "across"})


def junction_frames(block, classes, side, verb, dirs, info, base) -> list[Frame] | None:
    """Where hallways meet: "at the intersection turn right" takes a hallway there;
    "cross the hall", "go straight across into the corridor opposite" crosses it."""
    texts = set(s.text for s in block)
    words = [s.text for s in block]
    if verb == "cross" and texts & {"not", "never", "dont"}:
        return [Frame("note", **base)]  # "don't cross into the room opposite": no step
    placed = any(a == "across" and b == "from" for a, b in zip(words, words[1:], strict=False))
    placed = placed or "opposite" in texts and verb is None and words[-1] != "opposite"
    if placed and "JUNC" not in classes:
        return None  # "opposite the lobby doors", "across from the office": where a door is
    across = "across" in texts or "opposite" in texts or verb == "cross"
    over = _OVER & texts or verb == "skip" or "PAST" in classes  # "over/past the crossing"
    over = over and not _passed_on_the_way_to_it(block)
    across = across or (("through" in dirs or over) and "JUNC" in classes)
    if "AFTER" in classes and "JUNC" in classes and not side and verb is None:
        # "(right) after the crossing, the first door on your left": over it, unless it
        # was just crossed (parser: the same crossing)
        return [Frame("cross", "forward", destination="after", **base)]
    bare = "across" in texts and not classes & {"ENTR", "PATH"} and bool({"it", "straight"} & texts)
    if (
        across
        and not side
        and (classes & {"PATH", "JUNC"} or verb == "cross" or "into" in texts or bare)
    ):  # "straight across, then the first left"; "go straight across it"
        on_to_end = _on_to_the_end(block)  # "through the intersection to the end of it"
        if on_to_end and _end_said_first(block):  # "to the end, past the crossroads"
            return [*on_to_end, Frame("cross", "forward", **base)]
        return [Frame("cross", "forward", **base), *on_to_end]
    if "JUNC" not in classes:
        return None
    if side and not classes & {"ENTR", "LAST"}:
        n = info["count"] or 1
        return [Frame("count", side, n, relative=info["count"] is None, kind="hall", **base)]
    if not side and dirs & {"through"}:
        return [Frame("cross", "forward", **base)]
    if not side:
        return [Frame("move", "forward", kind="junction", **base)]  # "go to the crossing"
    return None


_GOALS = frozenset({"to", "till", "until", "til", "upto"})


def _passed_on_the_way_to_it(block: list[Sym]) -> bool:
    """ "go past the toilets to the crossing", "past the library up to where the halls
    cross": something else is passed, the crossing is where the drive goes."""
    junc = next((k for k, s in enumerate(block) if s.cls == "JUNC"), None)
    past = next((k for k, s in enumerate(block) if s.cls == "PAST" or s.value == "skip"), None)
    if junc is None or past is None or past > junc:
        return False
    between = block[past + 1 : junc]
    goal = next((k for k, s in enumerate(between) if s.text in _GOALS), None)
    return goal is not None and any(s.cls in NOUNISH for s in between[:goal])


def _on_to_the_end(block: list[Sym]) -> list[Frame]:
    """After the crossing in the same block, "to/till the end (of the corridor)": the drive
    goes on to the end; so it does "to the end, past the crossroads", the crossing passed
    on the way there."""
    junc = next((k for k, s in enumerate(block) if s.cls == "JUNC"), None)
    if junc is None:
        return []
    before = block[:junc]
    ends_first = [k for k, s in enumerate(before) if s.cls == "END"]
    if ends_first and {"to", "till", "until"} & {s.text for s in before[: ends_first[-1]]}:
        return [Frame("down_hall", "down", destination="end", words=tuple(s.text for s in before))]
    after = block[junc + 1 :]
    ends = [k for k, s in enumerate(after) if s.cls == "END"]
    if not ends or not {"to", "till", "until"} & {s.text for s in after[: ends[0]]}:
        return []
    return [Frame("down_hall", "down", destination="end", words=tuple(s.text for s in after))]


def _end_said_first(block: list[Sym]) -> bool:
    classes = [s.cls for s in block]
    return "END" in classes and classes.index("END") < classes.index("JUNC")


_FACING = frozenset({"facing"})  # "opposite the lobby" says where a door is, not that it is ahead


def door_ahead(block, classes, side, dirs, info, negated, lex) -> list[Frame] | None:
    """ "at the end, the door straight ahead is the room", "the door in front of you, go in":
    a doorway named with no side and no count, straight ahead, is the way on through it
    (``cross``, kind "ahead"); said with the end of the hall, the hall is driven to its end
    first. A door ahead *passed* or *counted* is not this."""
    texts = {s.text for s in block}
    words = [s.text for s in block]
    ahead_of_you = any(  # "in front of you" is ahead; "in front of the lobby" is across from it
        s.cls == "DIR"
        and s.value == "forward"
        and (words[k + 1 : k + 2] != ["of"] or _of_you(block, k + 2))
        for k, s in enumerate(block)
    )
    doors = [s for s in block if s.cls == "ENTR" and s.text not in lex.place_nouns]
    at_end = any(  # "the door at the (very) end", "the room at the end of the hall",
        s.cls == "ENTR" and s.text in lex.door_nouns  # "the door is right at the end",
        and (_then_at(words, k + 1) and "END" in {t.cls for t in block[k + 1 : k + 7]}
             or k > 0 and block[k - 1].cls == "END")  # "the end door"
        for k, s in enumerate(block)
    )  # fmt: skip
    facing = ahead_of_you or bool(_FACING & texts) or at_end
    if side or negated or not facing or not doors or "PAST" in classes:
        return None  # "go straight to the entrance": a place at the end, not a door
    if info["count"] is not None or info["last"] is not None or classes & {"ORD", "LAST"}:
        return None
    named = any(  # "the front door", "the front entrance": a name, not where it is
        a.cls == "DIR" and a.value == "forward" and b.cls == "ENTR"
        for a, b in zip(block, block[1:], strict=False)
    )
    if named:
        return None
    base = {"words": tuple(s.text for s in block), "used": frozenset(s.index for s in block)}
    ahead = Frame("cross", "forward", kind="ahead", **base)
    if "END" in classes:
        return [Frame("down_hall", "down", destination="end", **base), ahead]
    return [ahead]


def _of_you(block: list[Sym], k: int) -> bool:
    """ "in front of you", and "in front of yer" (spelt "your") with no noun after it."""
    said = block[k].text if k < len(block) else ""
    if said in ("you", "yourself"):
        return True
    return said == "your" and (k + 1 >= len(block) or block[k + 1].cls in ("CTX", "FILL"))


_ON_THE_WAY_TO_AT = frozenset({"is", "are", "right", "just", "there", "straight", "dead", "ahead"})


def _then_at(words: list[str], k: int) -> bool:
    """From ``k``, "at" after words that only stress it ("is right at", "dead ahead at")."""
    while k < len(words) and words[k] in _ON_THE_WAY_TO_AT:
        k += 1
    return k < len(words) and words[k] == "at"
