"""What is said right after a door is chosen about where that door is: "..., at the top
before the wall", "..., about six metres along", "..., across from another door on the
right". Such a clause places the door; it is no step of its own, so its frames become notes.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.clauses.joins import PASS
from nlnav_cli.language.discourse.asides import SENTENCE_JOINS, how_far, locates
from nlnav_cli.language.discourse.roles import DECISIONS
from nlnav_cli.language.text.nlp import Tok


def how_far_the_door_is(block: list[Sym], got: list[Frame], frames: list[Frame]) -> bool:
    """ "the double doors on your right, about six metres along", "Enter the third one, at
    about ten metres": a distance with no verb of its own, right after a door is chosen,
    says where that door is; the count finds it, a drive of that length would overshoot."""
    said = [f for f in frames if f.action not in ("note", "enter") and not _goes_in(f)]
    if not said:  # "..., enter. Three metres only.": the door's distance, not a drive on
        return False
    to_the_end = said[-1].action == "down_hall" and said[-1].destination == "end"
    door = said[-1].action in ("count", "last") and said[-1].kind != "hall"
    if not (door or to_the_end):  # "to the end of the hall, approximately 5.4 m": how far
        return False
    if any(s.cls == "VERB" for s in block) or "UNIT" not in {s.cls for s in block}:
        return False
    return all(f.action == "move" for f in got)  # "..., a few metres on": vague, still where


def _goes_in(f: Frame) -> bool:
    """ "go in", "enter" after a door is chosen: the count with no number of its own."""
    return f.action == "count" and f.count is None and f.kind is None


_FACING = frozenset({"opposite", "across", "facing"})


def faces_the_door(block: list[Sym], got: list[Frame], frames: list[Frame]) -> bool:
    """ "the music room's door is on your left, across from another door on the right", "the
    one facing a door on the right": the opening on the other wall, said after "across
    from", "facing" or "opposite", places the door just chosen; it is not counted."""
    last = next((f for f in reversed(frames) if f.action != "note"), None)  # not "the one"
    if last is None or last.action not in ("count", "last") or last.direction is None:
        return False
    at = next((k for k, s in enumerate(block) if s.text in _FACING), None)
    if at is None or not any(s.cls == "SIDE" for s in block[at:]):
        return False
    other = {f.direction for f in got} == {"right" if last.direction == "left" else "left"}
    opens = at == 0 or all(s.cls == "FILL" for s in block[:at])  # ", facing the stairs on ..."
    kinds = ("count", "last", "turn") if opens else ("count", "last")
    return other and all(f.action in kinds for f in got)


def places_the_door(frames: list[Frame], blocks: list[tuple[str, list[Sym]]], k: int) -> bool:
    """ "the second door on the left, at the top before the wall": said right after a door is
    chosen and with no step after it in the sentence; "..., at the end | turn left" locates
    the next step instead."""
    if not frames or frames[-1].action not in ("count", "last"):
        return False
    if k + 1 >= len(blocks) or blocks[k + 1][0] in SENTENCE_JOINS:
        return True
    return not any(s.cls in ("VERB", "SIDE", "ORD", "NEXT", "LAST") for s in blocks[k + 1][1])


_PLACING_WORDS = frozenset({"it", "its", "one", "which", "that", "comes", "is", "just", "right"})


def what_it_comes_after(block: list[Sym], got: list[Frame], frames: list[Frame]) -> bool:
    """Said right after an opening is chosen, what it comes after places it: "take the side
    corridor on the right, (the one | it comes) after the second door on the right"; "the
    first door on your left, immediately after you cross". Not a count or crossing of its
    own: the doors are the ones the hallway is counted past, the crossing is behind."""
    last = next((f for f in reversed(frames) if f.action != "note"), None)
    if last is None or last.action not in ("count", "last"):
        return False
    words = [s for s in block if s.cls not in ("FILL", "SEP") and s.text not in _PLACING_WORDS]
    if words and words[0] is PASS:  # the block's "after" read as passing (joins._leading_after)
        words = [Sym("AFTER", "after", "after", -1), *words[1:]]
    if not words or words[0].cls != "AFTER" or any(_a_step(s) for s in words):
        return False  # "..., after enter the first door on the left": afterwards, a step
    if all(f.action == "cross" for f in got):
        return last.kind != "hall"  # "the first door on the left, just after the crossing"
    placed = ("count", "skip") if last.kind == "hall" else ("count",)  # "..., just after the
    same_side = all(f.action in placed and f.direction == last.direction for f in got)  # 2nd"
    other = {"left": "right", "right": "left"}.get(str(last.direction))
    across = all(f.action == "count" and f.direction == other for f in got)
    return same_side and last.kind == "hall" or across  # "..., just after the 3rd on the left"


def _a_step(s: Sym) -> bool:
    """A verb after "after" that is a step of its own ("after, enter the door"), not the
    crossing that places the door ("after you cross")."""
    return s.cls == "VERB" and s.value != "cross"


_RELATIVES = frozenset({"where", "which", "whose"})


def clause_goes_on(before: list[Sym], block: list[Sym], toks: tuple[Tok, ...]) -> bool:
    """ "..., across from where the side passage | goes off on the right": a verb in the
    third person opening the block is the verb of a place clause the block before opened
    ("where", "which"); it says where a place is, it is no order (an order's verb is bare)."""
    if not block or block[0].cls != "VERB" or not 0 <= block[0].index < len(toks):
        return False
    first = toks[block[0].index]
    if not (first.text.endswith("s") and first.text != first.lemma):
        return False
    opened = [k for k, s in enumerate(before) if s.text in _RELATIVES]
    return bool(opened) and not any(s.cls == "VERB" for s in before[opened[-1] :])


_WHERE_ACTIONS = ("move", "down_hall")  # frames a clause that only places a door may give


def only_places(
    blocks: list[tuple[str, list[Sym]]],
    k: int,
    got: list[Frame],
    frames: list[Frame],
    sentence_start: int,
    placing: bool,
    toks: tuple[Tok, ...],
) -> bool:
    """Block ``k`` only says where the opening chosen is, no step of its own: "first door
    on the right, just ahead", "..., about six metres along", "..., across from a door on
    the right", "the corridor, after the 2nd door", "where the passage | goes off".
    ``placing``: it names a place that places the door (``asides.at_a_place``)."""
    join, block = blocks[k]
    where_it_is = locates(block) or how_far(block) or placing
    if (
        where_it_is
        and all(f.action in _WHERE_ACTIONS or placing and f.action == "bend" for f in got)
        and any(f.action in DECISIONS for f in frames[sentence_start:])
    ):
        return True
    if how_far_the_door_is(block, got, frames):
        return True
    if join != "then" and faces_the_door(block, got, frames):
        return True
    if join not in ("then", "and") and what_it_comes_after(block, got, frames):
        return True
    return join == "" and k > 0 and clause_goes_on(blocks[k - 1][1], block, toks)
