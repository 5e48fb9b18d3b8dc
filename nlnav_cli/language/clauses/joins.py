"""Blocks read with their neighbours: merging and relabelling before frames are made.

Some meanings span two blocks. "3rd door, right side" and "left, second
door" are one opening. "at the second right, turn right" and "when you get
to the first door on the left, go in" say where, then what: one count.
"after the first door on the left, turn left" passes that door, but a
block-initial "after" followed by another count is just "afterwards" ("take
the first right, after the first of the left"). A list of passed openings
("go past the first door on the left and the first door on the right")
keeps passing until a new verb or "then".
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frames import Frame

Blocks = list[tuple[str, list[Sym]]]

PASS = Sym("VERB", "skip", "pass", -1)
_SIDE_ONLY = frozenset({"SIDE", "FILL", "CTX", "ENTR", "OTHER"})
_ORDINAL = frozenset({"ORD", "NEXT", "LAST"})
_COUNTED = frozenset({"ORD", "ENTR", "NEXT", "LAST"})
_NUMBERS = frozenset({"ORD", "NEXT", "LAST", "CARD", "INDEF"})
_LOCATING = frozenset({"at", "when", "once", "as", "where", "if", "whenever"})
_NEGATION = frozenset({"not", "never", "dont"})
_LEAD = frozenset({"okay", "so", "now", "then", "and", "just", "please"})


def _classes(block: list[Sym]) -> set[str]:
    return {s.cls for s in block}


def _sides(block: list[Sym]) -> set[str]:
    return {str(s.value) for s in block if s.cls == "SIDE"}


def _verbs(block: list[Sym]) -> set[str]:
    return {str(s.value) for s in block if s.cls == "VERB"}


def _first(block: list[Sym]) -> Sym | None:
    return next((s for s in block if s.text not in _LEAD), None)


def _side_only(block: list[Sym]) -> bool:
    """A side with no number and no verb: "on the left", "the room is on your left"."""
    return bool(_sides(block)) and all(s.cls in _SIDE_ONLY for s in block)


def _placed(block: list[Sym]) -> bool:
    """A side said with where it is ("on the left", "to your right"), not a bare turn."""
    leaving = any(s.text == "out" or s.cls == "VERB" and s.value == "exit" for s in block)
    if any(s.cls == "ENTR" for s in block) and not leaving:
        return True  # "the door of the right": a door on a side ("out the door, right": none)
    words = [s.text for s in block]
    if leaving:  # "out of the room, right": "of" is the room left, not where the side is
        words = [w for k, w in enumerate(words) if not (w == "of" and words[k - 1 : k] == ["out"])]
    return bool({"on", "at", "in", "to", "by", "of", "hand", "side"} & set(words))


def _sideless_count(block: list[Sym], strict: bool) -> bool:
    """A number with no side: "second door"; ``strict`` asks for an ordinal, not just a noun."""
    classes = _classes(block)
    if "SIDE" in classes or ("VERB" in classes and (strict or "ORD" not in classes)):
        return False  # "take the 2nd. left" still pairs: an ordinal waiting for its side
    if "BEND" in classes:
        return False  # "left. Next corner, left.": the next corner is where, not an opening
    return bool(classes & (_ORDINAL if strict else _COUNTED))


def _doors_down(block: list[Sym]) -> bool:
    """ "go two doors down": to the second door, the next block says which side and what."""
    plural = any(s.cls == "ENTR" and s.plural for s in block)
    counted = plural and any(
        s.cls == "CARD" and s.text != "both" and block[k + 1 : k + 2] and block[k + 1].text != "of"
        for k, s in enumerate(block)
    )  # "out through one of the doors": any one of them, no count; "on both sides": no count
    return counted and not _sides(block) and "skip" not in _verbs(block)


def _number_only(block: list[Sym]) -> bool:
    """A block that is only a number: "left door, four, enter"."""
    said = [s for s in block if s.cls != "FILL"]
    return len(said) == 1 and said[0].cls in ("ORD", "CARD")


def _uncounted_door(block: list[Sym]) -> bool:
    """A door on a side, said last and with no count yet: the number said next is its count."""
    said = [s for s in block if s.cls != "FILL"]
    classes = _classes(block)
    return bool(said) and said[-1].cls == "ENTR" and "SIDE" in classes and not classes & _NUMBERS


def _sideless_end(block: list[Sym]) -> bool:
    classes = _classes(block)
    return "END" in classes and "SIDE" not in classes and "VERB" not in classes


_GOING_OFF = frozenset({"going", "running", "leading", "heading", "branching", "opening"})


def _going_off(block: list[Sym]) -> bool:
    """ "there's a narrow corridor | going off to your right": where the corridor goes,
    said of it, with no step of its own."""
    first = _first(block)
    return (
        first is not None
        and first.text in _GOING_OFF
        and bool(_sides(block))
        and not (_classes(block) & {"ORD", "NEXT", "LAST", "CARD", "ENTR", "PATH"})
    )


def _only_ahead(block: list[Sym]) -> bool:
    """ "the kitchen door is at the end, in front of you": where the door just said is."""
    dirs = {str(s.value) for s in block if s.cls == "DIR"}
    return dirs == {"forward"} and all(s.cls in ("DIR", "FILL") for s in block)


_ACROSS = frozenset({"opposite", "across", "facing", "beside"})


def _across_from(block: list[Sym]) -> bool:
    """ "the second one, opposite the double doors on the right": the side is the
    landmark's, said to place the door, not the door's own side."""
    first = _first(block)
    return first is not None and first.text in _ACROSS


_WITHOUT = frozenset({"no", "without"})


def _no_door(block: list[Sym]) -> bool:
    """ "big opening on left, no door, go in": that the opening has no door, said of it."""
    said = {s.text for s in block}
    doors = [s for s in block if s.cls == "ENTR"]
    plain = all(s.cls in ("ENTR", "FILL") for s in block) and len(block) <= 4
    return plain and bool(said & _WITHOUT) and len(doors) == 1 and doors[0].text == "door"


def _side_first(block: list[Sym]) -> bool:
    """ "On right side, pass two doors": a side said first, where, for what follows."""
    first = _first(block)
    located = first is not None and first.text in ("on", "at", "in")
    return located and _side_only(block) and "ENTR" not in _classes(block)


def _sideless_openings(block: list[Sym]) -> bool:
    """Openings with no side: passed ("pass two doors") or there ("there is a big opening")."""
    classes = _classes(block)
    return not _sides(block) and "ENTR" in classes and not classes & {"PATH", "END"}


def _sideless_pass(block: list[Sym]) -> bool:
    """ "(On your left you'll) pass the waiting area": a pass with no side of its own, for
    the side said first, not a turn to it."""
    first = _first(block)
    return first is not None and first.value == "skip" and not _sides(block)


def _drives_to(block: list[Sym]) -> bool:
    """ "R, to the far end": a turn and then a drive to the end, not a side at the end."""
    first = _first(block)
    return first is not None and first.text in ("to", "till", "until", "up", "down", "along")


def _locating(block: list[Sym]) -> bool:
    """ "at the second right", "when you reach the first door on the left", "go to the
    second right": where, not what (the block after says what to do there)."""
    first = _first(block)
    classes = _classes(block)
    if not classes & {"ORD", "NEXT", "ENTR", "SIDE", "JUNC", "BEND"} or _verbs(block) - {"go"}:
        return False
    if first is not None and first.cls == "CTX" and first.text in _LOCATING:
        return True
    words = [s.text for s in block]
    return first is not None and first.cls == "VERB" and "to" in words[:3]


def _ended(out: Blocks) -> bool:
    """The side before this block already belongs to an end said before it."""
    return len(out) >= 2 and _sideless_end(out[-2][1])


def _then_what(block: list[Sym], where: list[Sym]) -> bool:
    """A turn or a "go in" with no count of its own, on the same side as ``where``."""
    if _classes(block) & _NUMBERS or _classes(block) & {"PATH", "END"}:
        return False
    sides, here = _sides(block), _sides(where)
    if sides and here and sides != here:
        return False
    verbs = _verbs(block)
    if not sides and verbs == {"turn"} and _classes(block) <= {"VERB", "FILL"}:
        return True  # "at the second door on the left you turn"
    return bool(sides or verbs & {"enter"} or {"in", "inside", "it"} & {s.text for s in block})


def merge_blocks(blocks: Blocks) -> Blocks:
    out: Blocks = []
    told = False  # the block before already says what to do where it places
    ordered = _pass_first(blocks)
    for k, (join, block) in enumerate(ordered):
        if out and join == "?" and _asked_how(out[-1][1]):
            asked = out[-1][1]  # "Which way first? Left.": the answer, not the question's
            out[-1] = (out[-1][0], [Sym("FILL", s.text, s.text, s.index) for s in asked])
            out.append((join, block))
            continue
        if out:
            prev = out[-1][1]
            side_pair = join != "then" and (
                (
                    _side_only(block)
                    and _sideless_count(prev, strict=False)
                    and not _across_from(block)
                )
                or (_side_only(prev) and _sideless_count(block, strict=True))
                or (
                    _side_only(prev)
                    and _placed(prev)  # "right, door at the end" turns, then goes in ahead
                    and _sideless_end(block)
                    and not _ended(out)
                    and not _drives_to(block)
                    and not _places_the_next(join, ordered[k + 1 : k + 2])
                )
            )  # "on the left, at the far end"; but "end, left, end, left" is two turns
            side_pair = side_pair or (_side_first(prev) and _sideless_openings(block))
            side_pair = side_pair or (_side_first(prev) and _sideless_pass(block))
            # "on your right-hand side, there is the first door on the right": where it is
            side_pair = side_pair or (_side_first(prev) and _sides(block) == _sides(prev))
            side_pair = side_pair or (_only_ahead(block) and "ENTR" in _classes(prev))
            side_pair = side_pair or (_no_door(block) and "ENTR" in _classes(prev))
            side_pair = side_pair or (_going_off(block) and bool(_classes(prev) & {"PATH", "ENTR"}))
            side_pair = side_pair or (join == "," and _number_only(block) and _uncounted_door(prev))
            if join != "then" and _same_side_other_word(prev, block):
                side = next(s for s in block if s.cls == "SIDE")
                said = Sym("FILL", side.text, side.text, side.index)
                out[-1] = (out[-1][0], [*prev, *(said if s is side else s for s in block)])
                continue  # "hard left, port": the sailor's word for the same side, one turn
            located = (_locating(prev) or _doors_down(prev)) and not told
            then_what = located and _then_what(block, prev)
            if side_pair or then_what:
                out[-1] = (out[-1][0], [*prev, *block])
                told = then_what  # "to the crossroads, left, door on your left": two steps
                continue
        told = False
        out.append((join, block))
    return _leading_after(out)


_QUESTION_WORDS = frozenset({"which", "what", "where", "how", "when"})


def _asked_how(block: list[Sym]) -> bool:
    """ "Which way first?", "What then?": an explainer's own question, answered next. One
    with a side or a counted opening ("how about the second door?") proposes a step."""
    if not block or block[0].text not in _QUESTION_WORDS:
        return False
    classes = {s.cls for s in block}
    return "SIDE" not in classes and not ({"ORD", "NEXT", "LAST"} & classes and "ENTR" in classes)


def _places_the_next(join: str, after: Blocks) -> bool:
    """ "... the door on your left. At the end, turn left": a new sentence opening with
    where, then an order ("At the end turn left"), places that order, not the sentence
    before."""
    if join not in (".", "!", ";") or not after:
        return False
    nxt_join, nxt = after[0]
    return nxt_join in (",", "") and bool(nxt) and nxt[0].cls == "VERB"


_RESTATING = frozenset({"to", "on", "your", "the", "that", "is", "s", "side", "hand", "i", "mean"})


def _same_side_other_word(prev: list[Sym], block: list[Sym]) -> bool:
    """ "then hard left, port", "bear right round it, starboard", "on your left, to port":
    a block of nothing but the same side in another word restates the side just said."""
    said = [s for s in prev if s.cls == "SIDE"]
    sides = [s for s in block if s.cls == "SIDE"]
    if len(said) != 1 or len(sides) != 1 or said[0].value != sides[0].value:
        return False
    if said[0].text == sides[0].text:
        return False  # "left, left": said twice in the same word may be two turns
    return all(s.cls == "SIDE" or s.text in _RESTATING for s in block)


def _pass_first(blocks: Blocks) -> Blocks:
    """ "turn left after passing one door", "turn left when you reach the end": the
    condition after "after"/"when" happens first, so its block moves in front."""
    out = list(blocks)
    for k in range(len(out) - 1):
        block, nxt = out[k][1], out[k + 1][1]
        cut = len(block)
        while cut and block[cut - 1].cls == "FILL":
            cut -= 1
        hinge = block[cut - 1] if cut else None
        if hinge is None or hinge.cls not in ("AFTER", "CTX") or hinge.text == "at":
            continue
        condition = "skip" in _verbs(nxt) or bool(_classes(nxt) & {"END", "ORD", "ENTR"})
        if condition and _sides(block) and not _sides(nxt) - _sides(block):
            out[k] = (out[k][0], [*block[cut - 1 :], *nxt])
            out[k + 1] = (out[k + 1][0], block[: cut - 1])
    return out


def _leading_after(blocks: Blocks) -> Blocks:
    """Block-initial "after X": passing X before a turn, else just "afterwards"."""
    out: Blocks = []
    for k, (join, block) in enumerate(blocks):
        first = _first(block)
        if first is not None and first.cls == "AFTER" and not _verbs(block):
            if k and join == "," and _a_landmark_after(blocks[k - 1][1], block):
                out.append((join, block))  # "the door on the right, after the opening on
                continue  # the left": what places the door just said (placing.py)
            rest = [s for s in block if s is not first]
            nxt = blocks[k + 1][1] if k + 1 < len(blocks) else []
            turns_next = bool(_verbs(nxt) & {"turn", "take", "go"}) and not (
                _classes(nxt) & {"ORD", "NEXT", "LAST", "CARD", "END"}
            )
            said = [s for s in rest if s.cls != "FILL"]
            passes = len(said) >= 2 and said[0].cls == "CARD" and said[1].cls == "ENTR"
            block = [PASS, *rest] if turns_next or passes else rest  # "after two doors, ..."
            join = join or "then"
        out.append((join, block))
    return out


def _a_landmark_after(prev: list[Sym], block: list[Sym]) -> bool:
    """An opening said with no verb or number right after another opening: the one it
    comes after, a landmark."""
    said = _classes(block)
    return "ENTR" in _classes(prev) and "ENTR" in said and not said & {"ORD", "CARD", "NEXT"}


def continues_skip(join: str, block: list[Sym], frames: list[Frame]) -> bool:
    """ "pass the first door on the left and the first on the right": both are passed (a
    thing passed between, "and two benches", is no break in the list)."""
    steps = [f for f in frames if not _a_thing_passed(f)]
    if not steps or steps[-1].action != "skip" or join in (".", "!", "?", ";"):
        return False
    frames = steps
    if join == "then" and not _another_one(block):
        return False  # "pass the first door, then take the next one": a new step
    if _NEGATION & set(frames[-1].words):
        return False  # "the first door on the left is not the one, the second one is"
    classes = _classes(block)
    if classes & {"VERB", "NEXT", "AFTER", "REPEAT", "LAST", "END"}:
        return False
    if {"is", "are", "want", "need"} & {s.text for s in block}:
        return False  # "..., the third one is the room": the goal, not another pass
    if _the_one_after(block, frames) or (_first(block) or block[0]).text == "now":
        return False  # "pass three doors on your left, and the fourth one": that is it
    if join in (",", "and") and "OTHER" in classes and classes <= {"FILL", "OTHER"}:
        return True  # "pass the toilet, the pharmacy and ...": one more place passed
    return bool(classes & {"SIDE", "ENTR"})


_VERDICT = frozenset({"it", "that", "this", "not", "no", "yes", "one", "is", "skip"})


def _a_thing_passed(f: Frame) -> bool:
    """A note that only names something passed ("and two benches"), no verdict on it."""
    if f.action == "note" and f.kind == "thing":
        return True  # "past the plant" (passing_things.py)
    return f.action == "note" and f.kind is None and not _VERDICT & set(f.words)


def _the_one_after(block: list[Sym], frames: list[Frame]) -> bool:
    """The block counts to the opening right after those passed on its side ("pass three
    doors on your left, and the fourth one on the left"): the one to take, not one more
    passed."""
    order = next((s.value for s in block if s.cls == "ORD" and isinstance(s.value, int)), None)
    sides = _sides(block)
    if order is None or len(sides) != 1:
        return False
    (side,) = sides
    passed = 0
    for f in reversed(frames):
        if f.action != "skip":
            break
        if f.direction == side:
            passed += f.count or 0
    return passed > 0 and order == passed + 1


_ANOTHER = frozenset({"one", "another", "a", "an"})


def _another_one(block: list[Sym]) -> bool:
    """ "you pass a door on your left, then one on your right, then another on the left":
    an indefinite opening said after "then" is one more of the list passed ("you pass the
    wide opening and then one door")."""
    first = _first(block)
    said = bool(_sides(block)) or any(s.cls == "ENTR" for s in block)  # "then one door"
    return first is not None and first.text in _ANOTHER and said
