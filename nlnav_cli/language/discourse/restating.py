"""A block that says again a step already given, or only how it goes on.

"take the second right, which is the one at the end", "round it to the right",
"turn right at the second right": the same opening or corner twice must give one
command, so the parser's loop turns such blocks into notes or merges them.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.roles import opens_restatement
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.rcl import SIDES

_POSITION_ONLY = frozenset({"END", "FILL", "CTX", "SIDE", "PATH", "OTHER", "ENTR"})


def joins_the_hall(frames: list[Frame], decision: Frame) -> bool:
    """ "go out, turn right, and it's the first door on your right": a sideless turn right
    after leaving a room is the way into the hallway, so what follows is a new decision."""
    k = next((i for i in range(len(frames) - 1, -1, -1) if frames[i] is decision), None)
    joining = decision.action == "turn" and decision.count is None
    joining = (
        joining
        or decision.action == "count"
        and decision.kind in (None, "hall")
        and ((decision.count or 1) == 1 and (decision.loose or decision.relative or decision.bare))
    )  # "go out, then right down the hall, and it's the first door on your right"
    if k is None or not joining:
        return False
    before = [f for f in frames[:k] if f.action not in ("note", "mention")]
    return bool(before) and before[-1].action == "exit"


def restates(
    block: list[Sym], got: list[Frame], decision: Frame, lex: Lexicon, opener_only: bool = False
) -> bool:
    """A verbless block after a decision in the same sentence that only describes it:
    "take the second right, which is the one at the end", "the second door, near the end".

    It restates when it opens with a restating marker, or says no more than where
    the opening is (the end, the middle); a new side or count is a new step instead."""
    if any(s.cls == "VERB" for s in block):
        return False
    sides = {f.direction for f in got if f.direction in SIDES}
    if sides - {decision.direction}:
        return False
    doors = any(f.action in ("count", "last") and f.kind in ("door", "wide") for f in got)
    if doors and (decision.action == "turn" or decision.kind == "hall"):
        return False  # "turn right at the crossing, and it's the door on your right": a room
    if opens_restatement(block, lex):
        return True
    only = "only" in {s.text for s in block} and all(f.count in (None, 1) for f in got)
    # a door's step: one said to be a door, or "enter there" at one just mentioned (no
    # count of its own); "take right" is a corner, and the only door after it a new step
    door = decision.action in ("count", "last") and (
        decision.kind in ("door", "wide") or decision.count is None
    )
    if only and door and sides == {decision.direction}:
        return True  # "the big double doors, the only door on your right": that one again
    if opener_only:
        return False
    if decision.action == "count" and "LAST" in {s.cls for s in block} and len(got) == 1:
        return True  # "the fourth door on the right, one before the last": one door, twice
    one = any(s.cls == "ENTR" and s.text in ("one", "ones") for s in block)
    classes = {s.cls for s in block}
    if one and classes & {"ORD", "LAST"} and not classes & {"NEXT", "REPEAT", "AFTER"}:
        return True  # "the last door on the left, the fifth one"; "the next one" is another
    classes = {s.cls for s in block}
    where_door = decision.action in ("count", "last") and any(  # "the second door, near the end"
        w in lex.entrance_nouns for w in decision.words
    )
    drives = {"to", "down", "till", "until"} & {s.text for s in block}  # "hallway to the end"
    at_a_place = "END" in classes or bool(lex.position_nouns & {s.text for s in block})
    up = {s.cls for s in block if s.text != "up" and s.cls != "START"}  # "..., up at the top"
    return where_door and not drives and at_a_place and up <= _POSITION_ONLY


def places_the_last(block: list[Sym], got: list[Frame], prev: Frame, same: bool) -> bool:
    """ "the kitchen door is in front of you, in the corner where the corridor turns
    left": a clause that opens with "in"/"at" and says where the hall turns, right after
    the opening it places, describes that opening."""
    texts = [s.text for s in block if s.cls != "FILL" or s.text in ("in", "at")]
    if not same or not texts or texts[0] not in ("in", "at", "where") or "where" not in texts:
        return False  # "..., in the corner where it turns", "..., right where the hall turns"
    placed = prev.action in ("cross", "count", "last")
    return placed and all(f.action in ("bend", "end_turn") for f in got)


def back_after_turn(block: list[Sym], join: str, prev: Frame, same_sentence: bool) -> bool:
    """ "turn right, back down the hall towards the front door", "go left, heading back
    to the entrance": after a turn to a side, "back" is where that way leads, no reversal.
    Right after a turn around ("turn round, go back up the hall"; "Turn around. Go back
    out.") "back" is that same reversal, said again."""
    texts = {s.text for s in block}
    if "back" not in texts or texts & {"around", "round", "turn", "about"}:
        return False
    if prev.action == "turn_around":
        return join in (",", "and", "", "then", ".", "!", ";")
    sided = prev.action in ("turn", "count", "end_turn") and prev.direction in SIDES
    return sided and same_sentence and join in (",", "and", "")


_AT_CORNER = frozenset({"after", "past", "beyond"})


def same_corner(
    block: list[Sym], bend: Frame, prev: Frame, before: Frame | None = None, after: bool = False
) -> bool:
    """ "turn left at the end. The first door on your left after the corner": the corner
    named as a place ("after the corner", no side) is the one just turned, or the one the
    last count was counted round. "the next corner", "right again" is another one.
    ``after``: the block began after its "after" (", just after the corner, enter")."""
    if "REPEAT" in {s.cls for s in block}:
        return False
    for k, s in enumerate(block[1:], 1):
        said = block[k - 1]  # the word before the corner: "the next corner", "the 2nd bend"
        if s.cls == "BEND" and (said.cls == "NEXT" or said.cls == "ORD" and said.value != 1):
            return False
    if prev.action == "bend":
        return True
    # "to its end and turn right. After the bend, ...": a bare corner right after the turn
    # at the end is that corner; after a turn out of a door it is one still ahead
    at_end = prev.action == "end_turn" or (
        prev.action == "turn" and before is not None and before.destination == "end"
    )
    bare = at_end and all(s.cls in ("FILL", "BEND", "SEP", "AFTER") for s in block)
    placed = after or bool(_AT_CORNER & {s.text for s in block}) or bare
    placed = placed and bend.direction is None
    return placed and prev.action in ("end_turn", "count", "turn")


def goes_there(block: list[Sym], got: list[Frame]) -> bool:
    texts = {s.text for s in block}
    return "there" in texts and all(f.action in ("move", "down_hall") for f in got)


_COPULA_SUBJECTS = frozenset({"it", "that", "this", "which", "there"})
_COPULAS = frozenset({"is", "was", "will", "be"})
_DECIDING = frozenset({"SIDE", "ORD", "NEXT", "LAST", "CARD", "VERB"})


def crossed_since_turn(steps: list[Frame]) -> bool:
    """ "through the crossing, past two doors, the third door after the crossing": the
    crossing said again is the one already crossed while the robot has only driven on."""
    for f in reversed(steps):
        if f.action == "cross":
            return True
        if f.action not in ("skip", "move", "down_hall"):
            return False
    return False


def places_past_crossing(
    frames: list[Frame], where: list[tuple[int, str]], moved: list[Frame], sentence: int
) -> bool:
    """A crossing said in the sentence of a door entered after it was crossed places that
    door ("through the crossing, then the first door on your left, just past the junction"):
    no room is left for a second crossing before the door."""
    if not moved or moved[-1].action != "count" or moved[-1].kind != "door":
        return False
    k = max(j for j, f in enumerate(frames) if f is moved[-1])
    return where[k][0] == sentence and crossed_since_turn(moved[:-1])


def describes(block: list[Sym], got: list[Frame]) -> bool:
    """ "it's a dead end", "that is a long hallway": a copula clause that says what a place
    is like, with no side or count of its own, describes; it is not a step."""
    words = [s.text for s in block if s.text not in ("okay", "so", "and", "but", "now")]
    if len(words) < 2 or words[0] not in _COPULA_SUBJECTS or words[1] not in _COPULAS:
        return False
    if any(f.action in ("save", "goto") or f.kind == "ahead" for f in got):
        return False  # "it's the door at the end": which door, not what it is like
    return not any(s.cls in _DECIDING for s in block[2:])


def turns_with_it(got: list[Frame], bend: Frame | None = None) -> bool:
    """ "where the corridor turns, turn with it": a sideless turn right after a bend, or a
    turn to the bend's own side ("it turns right, you turn right too": there is no other
    way to turn there); and "... it turns to the right. Go round": going round that bend,
    not turning around."""
    if all(f.problem == "missing_side" and f.action == "turn" for f in got):
        return True
    with_it = bend is not None and bend.direction is not None and len(got) == 1
    with_it = with_it and not _A_NEW_TURN & set(got[0].words)  # "and left again": the next
    with_it = with_it and not got[0].bare and not _leads_on(bend.words)  # "... to its end"
    if with_it and got[0].action == "turn" and got[0].direction == bend.direction:
        return True
    going_round = len(got) == 1 and got[0].action == "turn_around"
    return going_round and set(got[0].words) <= _GOING_ROUND


_REACHING = frozenset({"until", "till", "untill", "til", "where"})
_HALL_TURNS = frozenset({"turns", "bends", "curves", "goes", "turn", "bend", "curve"})


def takes_the_bend_reached(got: list[Frame], bend: Frame | None) -> bool:
    """ "go straight till the hallway turns right, then take right": the drive stopped
    where the hall turns, and the turn said next ("then take right", "then turn right")
    is going round it, to the one side it goes; not a second turn."""
    if bend is None or bend.action != "bend" or bend.direction not in _SIDES or len(got) != 1:
        return False
    words = bend.words
    at = next((k for k, w in enumerate(words) if w in _REACHING), None)
    if at is None or not _HALL_TURNS & set(words[at:]) or _A_NEW_TURN & set(got[0].words):
        return False  # "... round to the left till it ends, then left": a new turn
    f = got[0]
    taken = f.action == "count" and f.loose and f.kind is None
    turned = f.action == "turn" and f.count is None
    return (taken or turned) and f.direction == bend.direction


def _leads_on(words: tuple[str, ...]) -> bool:
    """The bend is followed to somewhere ("round the left bend to the long hall", "... to
    its end"): a turn said next is made there, a new one ("to the right" is only a side)."""
    for k, w in enumerate(words):
        nxt = words[k + 1 : k + 3]
        if w in ("until", "till", "end") or w == "to" and not (_SIDES | {"where"}) & set(nxt):
            return True  # ("up to where it turns left" is the bend itself)
    return False


_SIDES = frozenset({"left", "right"})
# ("turn right there" after a bend that leads on to somewhere is made there: ``_leads_on``)
_A_NEW_TURN = frozenset({"again", "end", "corner", "then", "next", "junction"})
_GOING_ROUND = frozenset({"go", "come", "head", "keep", "on", "round", "around", "then", "and"})


_AT = frozenset({"at", "on", "into", "onto", "in"})


def same_turn(join: str, block: list[Sym], prev: Frame, f: Frame) -> bool:
    """A turn ("turn right", "make a right") and then, in the same clause and without a
    verb of its own, the counted opening where it is made: "turn right at the second
    right turn" is one command. Without "at"/"on" ("turn right 2nd right") they are two."""
    if join != "" or any(s.cls == "VERB" for s in block) or not prev.words:
        return False
    turn = prev.action == "turn" or (prev.action == "count" and prev.loose and prev.count == 1)
    if not turn or not (prev.words[-1] in _AT or block[0].text in _AT):
        return False
    return f.action == "count" and f.direction == prev.direction and not f.relative


def names_its_number(got: list[Frame], decided: Frame) -> bool:
    """ "the door on your left there, the second door on the left": the door said with no
    number, then again with one on the same side; the number says which, one decision."""
    if len(got) != 1 or decided.action != "count" or not decided.loose:
        return False
    if {"next", "another", "other"} & set(decided.words):
        return False  # "the next door, the second on the left": counted from there
    new = got[0]
    same_kind = new.kind in (None, decided.kind) or decided.kind is None
    return (
        new.action == "count"
        and new.direction == decided.direction
        and bool(new.count)
        and not new.loose
        and not new.relative
        and same_kind
    )


_DRIVES = frozenset({"down_hall", "move", "cross", "bend", "end_turn", "turn"})


def driven_since(frames: list[Frame], decision: Frame) -> bool:
    """The robot is told to drive on after ``decision`` ("turn right into the little
    hallway. Go all the way down and it's the door on the right"): what is said next is
    a new step, not that decision again."""
    at = max((k for k, f in enumerate(frames) if f is decision), default=len(frames))
    return any(f.action in _DRIVES for f in frames[at + 1 :])
