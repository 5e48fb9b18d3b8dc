"""Cues in a block that change what its words do, read before frames are built.

"where it turns left" is how the hall goes on, "past the bench" after an opening says
where it is, "the kitchen is on your left" places an opening, "upon reaching the
hallway" is being there, "keep your hand on the wall" is how to go, "almost to the end"
is not the end: none of these is a turn or a drive of the robot's.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.text.lexicon import Lexicon


def without_where_it_turns(block: list[Sym]) -> list[Sym]:
    """ "at the end where it turns left the kitchen door is in front of you": a clause on
    how the hall goes on, said to place a door, is no turn of the robot's."""
    at = next((k for k, s in enumerate(block) if s.text == "where"), None)
    if at is None:
        return block
    clause = block[at : at + 6]
    bend = next((k for k, s in enumerate(clause) if s.cls == "BEND"), None)
    if bend is None:
        return block
    end = at + bend + 1
    if end < len(block) and block[end].cls == "SIDE":
        end += 1
    rest = [*block[:at], *block[end:]]
    return rest if any(s.cls == "ENTR" for s in block[end:]) else block


def past_as_after(block: list[Sym]) -> list[Sym]:
    """ "the wide opening on your right past the two doors", "take the second left past
    the bench": "past" after the opening it places says where that opening is (after
    them), not a pass; after "go" or "pass" it is one."""
    for k, s in enumerate(block):
        if s.cls == "VERB" and s.value in ("skip", "go"):
            return block  # "go past the kitchen": a pass
        if s.cls == "PAST":
            before = {t.cls for t in block[:k]}
            placed = "ENTR" in before or "SIDE" in before and bool(before & {"ORD", "NEXT"})
            if placed:  # "... the second left past the bench": counted after it
                return [*block[:k], Sym("AFTER", s.text, s.text, s.index), *block[k + 1 :]]
            return block
    return block


def placed_on_a_side(block: list[Sym]) -> bool:
    """ "the kitchen is on your left", "it's just ahead on the right": a place said to be on
    a side is an opening there, not a turn on the spot."""
    if any(s.cls == "VERB" for s in block):
        return False
    side_at = next((k for k, s in enumerate(block) if s.cls == "SIDE"), None)
    if side_at is None:
        return False
    cop = next((k for k, s in enumerate(block[:side_at]) if s.text in ("is", "are")), None)
    if cop is None:
        return False
    return any(s.cls in ("OTHER", "ENTR", "PATH") or s.text == "it" for s in block[:cop])


def arriving(block: list[Sym], verbs: list[str], lex: Lexicon) -> bool:
    """ "upon reaching the hallway", "when you get into the corridor": being there, said
    before what to do there. The end of a hallway ("when you reach the end") is a drive."""
    words = [s.text for s in block if s.text not in ("you", "the", "a", "into", "in", "to")]
    if len(words) < 3 or words[0] not in lex.arriving_openers:
        return False
    if words[1] not in lex.arriving_verbs:
        return False
    return all(s.cls in ("PATH", "FILL", "VERB", "CTX", "OTHER") for s in block) and len(verbs) <= 1


_WALLS = frozenset({"wall", "walls"})
_PICKS = frozenset({"ENTR", "ORD", "CARD", "NEXT", "LAST", "JUNC", "BEND", "INDEF"})


def guided_by_a_wall(block: list[Sym], classes: set[str], lex: Lexicon) -> bool:
    """ "keep your left hand on the wall", "follow the wall on your right": the side is the
    wall's, to feel along, not a turn; the hall's end wall ("turn right at the wall") is not.
    A block that also picks an opening is a step of its own."""
    texts = {s.text for s in block}
    if not texts & _WALLS or classes & _PICKS:
        return False
    return bool(texts & lex.wall_guides)


def approaching_end(block: list[Sym], lex: Lexicon) -> bool:
    """ "go almost to the end", "until nearly the final": the end is near where the next
    opening is, not where the robot turns."""
    for s in block:
        if s.cls == "END":
            return False
        if s.text in lex.approach_words:
            return True
    return False
