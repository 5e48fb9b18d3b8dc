"""Command blocks to frames: (action, direction, count, destination), as thesis 3.4.

A frame records what one block *says*; whether "turn left" is an in-place
turn or the next opening depends on the rest of the route and is decided in
``to_rcl``. Actions: stop, turn_around, turn (a side, no count), count (a
side with a count or an opening noun), end_turn (a side at the end of the
hall), last (Nth from the end), skip (openings passed and not taken),
down_hall, move, enter, exit, save, goto, repeat, note, and mention ("you
will see a door on your left": an opening that a later "ignore it" passes
or "take it" enters). A frame whose parts
cannot be completed (no side, a count of zero or minus one) is kept with
``problem`` set, never dropped.

This module is the dispatcher (``block_frames``) and the builders that call it again
(``before``, bends). What it asks of a block lives by concept: ``opening_kinds`` (door,
hallway, wide, furniture), ``leaving`` (out of a room), ``clause_cues`` (words that
change what the others do) and ``hall_frames`` (crossings, junctions, a door ahead).
"""

from __future__ import annotations

import math
from dataclasses import replace

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.clause_cues import (
    approaching_end,
    arriving,
    guided_by_a_wall,
    past_as_after,
    placed_on_a_side,
    without_where_it_turns,
)
from nlnav_cli.language.clauses.counts import SHORT, count_info, drives_until, from_end, starts_with
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.clauses.hall_frames import (
    after_a_crossing,
    door_ahead,
    junction_frames,
    passes_a_hallway,
)
from nlnav_cli.language.clauses.leaving import (
    BY_DOOR,
    OUT_ALONE,
    door_on_side,
    leaving_part,
    out_you_go,
)
from nlnav_cli.language.clauses.opening_kinds import (
    furniture_named,
    furniture_passed,
    is_wide,
    opening_kind,
)
from nlnav_cli.language.names import IT, LEAD_FILLERS, named_frame
from nlnav_cli.language.text.lexicon import Lexicon

__all__ = ["Frame", "block_frames"]


def _before(
    block: list[Sym], cut: int, lex: Lexicon, known: frozenset[str], side_hint: str | None
) -> list[Frame]:
    """ "before you enter the room, turn left": what comes after "before" is a landmark
    ahead, so the robot drives on and the turn is the next opening before it."""
    used = frozenset(s.index for s in block)
    head = [s for s in block[:cut] if s.text not in LEAD_FILLERS]
    words = tuple(s.text for s in block)
    said = [s for s in head if s.cls not in ("FILL", "CTX")]  # "located right before ..."
    if any(s.cls in ("BEND", "END") for s in block[cut + 1 :]) and not said:
        return [Frame("note", words=words, used=used)]  # "just before the hall turns": where
    if not head:
        return [Frame("move", "forward", words=words, used=used)]
    out = []
    for f in block_frames(block[:cut], lex, known, side_hint):
        if f.action == "turn":
            f = replace(f, action="count", count=None, relative=True)
        out.append(replace(f, words=tuple(s.text for s in block), used=used))
    return out


_ROUND = frozenset({"around", "round"})


def _round_to_a_side(texts: list[str], block: list[Sym]) -> bool:
    """ "down the end and round to the left", "go round left": round with the way it goes
    is round a corner; a U-turn has no side."""
    for k, t in enumerate(texts):
        if t in _ROUND:
            rest = [s for s in block[k + 1 : k + 4] if s.text not in ("to", "the", "your")]
            return bool(rest) and rest[0].cls == "SIDE"
    return False


def _with_the_way(block: list[Sym]) -> bool:
    """ "turn right with the hall", "turn with the corridor to the left": the hall turns
    and the robot with it, a bend; not "turn right with the door on your left"."""
    texts = [s.text for s in block]
    for k, t in enumerate(texts):
        if t == "with":
            rest = [s for s in block[k + 1 : k + 3] if s.text != "the"]
            return bool(rest) and rest[0].cls == "PATH"
    return False


def _bend_frames(block, classes, side, verb, dirs, base, lex, known) -> list[Frame] | None:
    """The hallway bending: "follow it round the corner to the left", "at the corner go
    right", "where the corridor turns left", "it bends right". Here "round" is not
    turning around. A bend named as the place of a counted door ("the door at the
    corner") is only where that door is."""
    texts = [s.text for s in block]
    said_round = bool(_ROUND & set(texts))
    bendy_round = said_round and (verb == "follow" or "PATH" in classes or bool(IT & set(texts)))
    bendy_round = bendy_round or _round_to_a_side(texts, block)
    bendy_round = bendy_round and verb not in ("turn", "face", "return")
    if verb in ("turn", "go") and "ENTR" not in classes and _with_the_way(block):
        return [Frame("bend", side, **base)]  # "turn right with the hall": where it turns
    if "BEND" not in classes and not bendy_round:
        return None
    first = [s for s in block if s.cls in ("ORD", "NEXT")]
    if "BEND" in classes and not classes & {"ENTR", "LAST"} and all(s.value == 1 for s in first):
        bends = [s for s in block if s.cls == "BEND"]
        cards = [s for s in block if s.cls == "CARD" and isinstance(s.value, int)]
        n = cards[0].value if cards and bends[0].text.endswith("s") and not first else 1
        n = n if isinstance(n, int) and 1 <= n <= lex.max_count else 1
        return [Frame("bend", side, **base) for _ in range(n)]  # "round two left corners"
    if classes & {"ORD", "ENTR", "LAST", "NEXT"}:
        k = next(i for i, s in enumerate(block) if s.cls == "BEND") if "BEND" in classes else 0
        door = next((i for i, s in enumerate(block[:k]) if s.cls == "ENTR"), -1)
        after = {"after", "past", "round", "around", "beyond"} & set(texts[door + 1 : k])
        if not after:
            return None  # "the door at the corner", "past the door at the corner": a door
        rest = [s for s in block if s.cls != "BEND" and s.text not in after]
        counted = block_frames(rest, lex, known)
        return [Frame("bend", None, **base), *counted]  # "the first door after the corner"
    if verb in ("stop",):
        return None
    return [Frame("bend", side, **base)]


def _door_placed_at_the_end(block: list[Sym], lex: Lexicon) -> bool:
    """A door said with its side, then "at the end": "the door on your left at the end",
    "the second left door at the end of the hall". The end places the door; "turn left at
    the end" (no door before the end) turns there."""
    end = next(k for k, s in enumerate(block) if s.cls == "END")
    doors = [k for k, s in enumerate(block[:end]) if s.cls == "ENTR" and s.text in lex.door_nouns]
    sides = [k for k, s in enumerate(block[:end]) if s.cls == "SIDE"]
    if not doors or not sides or block[end - 1].text != "the" or "at" not in (
        s.text for s in block[max(0, end - 3) : end]
    ):
        return False
    turned = any(s.cls == "VERB" and s.value == "turn" for s in block[: sides[0]])
    return not turned or doors[0] < sides[0]  # "turn left into the door at the end": no door


def _valid_count(n: int | None, lex: Lexicon) -> bool:
    return n is None or 1 <= n <= lex.max_count


def block_frames(
    block: list[Sym], lex: Lexicon, known: frozenset[str], side_hint: str | None = None
) -> list[Frame]:
    """The frames of one block (usually one; "go back down the hall" gives two).

    ``side_hint`` is the side of the sentence's previous frame: "pass the first
    door on the left and take the second one" means the second on the left.
    """
    named = named_frame(block, lex, known)
    if named is not None:
        return [named]
    block = without_where_it_turns(past_as_after(block))
    cut = next((k for k, s in enumerate(block) if s.text == "before"), None)
    if cut is not None:
        return _before(block, cut, lex, known, side_hint)
    texts = tuple(s.text for s in block)
    classes = {s.cls for s in block}
    verbs = [str(s.value) for s in block if s.cls == "VERB"]
    verb = verbs[-1] if len(verbs) > 1 and verbs[0] == "go" else (verbs[0] if verbs else None)
    sides = [str(s.value) for s in block if s.cls == "SIDE"]
    side = sides[0] if sides else None
    one = any(s.text == "one" and s.cls == "ENTR" for s in block)
    hintable = bool({"ORD", "NEXT", "LAST"} & classes or one) and not classes & {"END", "BEND"}
    if side is None and side_hint and hintable:
        side = side_hint
    dirs = {str(s.value) for s in block if s.cls == "DIR"}
    info = count_info(block)
    count, rel, loose, rep = info["count"], info["relative"], info["loose"], info["repeat"]
    used = frozenset(s.index for s in block if s.cls not in ("OTHER",))
    has_entr = "ENTR" in classes
    has_path = "PATH" in classes
    negated = bool({"not", "never", "dont"} & set(texts))  # "don't take the first left"
    base = {"words": texts, "used": used, "bare": not verbs}

    def bad(problem: str, action: str = "count") -> list[Frame]:
        return [Frame(action, side, count, None, problem=problem, **base)]

    if side and guided_by_a_wall(block, classes, lex):
        return [Frame("note", side, **base)]  # "keep your right hand on the wall": how to go
    leaving = leaving_part(block, verb)
    if tuple(t for t in texts if t not in LEAD_FILLERS) in OUT_ALONE or out_you_go(block):
        return [Frame("exit", **base)]  # "turn around, out, 2nd r", "out you go"
    if leaving is not None and negated:
        return [Frame("note", **base)]  # "don't leave the room", "don't turn left out of the door"
    if leaving is not None and not negated and not dirs & {"around", "back"}:
        if side is None:
            return [Frame("exit", **base)]  # "go straight out of the room"
        which = BY_DOOR & set(texts) or door_on_side(block)
        if which and has_entr and len(sides) == 1 and not count:
            # "leave by the door on your right": which door, so face it first
            return [Frame("turn", side, **{**base, "bare": False}), Frame("exit", **base)]
        rest = block_frames(leaving, lex, known, side_hint)  # "exit the room to the right"
        return [Frame("exit", **base), *(replace(f, words=texts, used=used) for f in rest)]
    if verb == "stop" and not (side and (count or has_entr or rel)):
        return [Frame("stop", **base)]  # "stop at the second door on the right" is a count
    if starts_with(block, lex.mention_prefixes) and (side or has_entr):
        if side is None and dirs & {"forward", "through"}:
            return [Frame("note", **base)]  # "you'll see a room in front of you"
        n = info.get("plural_n") or count or 1
        return [Frame("mention", side, n, kind=opening_kind(block, lex), **base)]
    if negated and not sides and verb in ("take", "enter", "go", "turn"):
        return [Frame("skip", None, 0, relative=True, **base)]  # "don't go in": pass it
    number_classes = {"ORD", "CARD", "NEXT", "LAST", "INDEF", "SIDE", "PATH", "END", "AFTER"}
    refers = side_hint and not (classes & number_classes) and lex.reference_words & set(texts)
    turning_in = verb == "turn" and bool(IT & set(texts)) and not has_path  # "turn down it"
    refers = refers and not (dirs - ({"through", "down"} if turning_in else {"through"}))
    if refers and verb in ("take", "enter", "go", "turn") and not negated and "PAST" not in classes:
        return [Frame("count", side_hint, None, relative=True, refers=True, **base)]
    if info["bad"] is not None and info["distance"] is None:
        return bad("bad_count")
    for n in (count, info["last"], info.get("plural_n")):
        if n is not None and not _valid_count(n, lex):
            return bad("too_many" if n > lex.max_count else "bad_count")
    if "COMPASS" in classes and not side and not classes & {"ORD", "ENTR", "PATH", "END", "JUNC"}:
        return [Frame("note", **base)]  # "heading west": the robot has no compass
    bend = _bend_frames(block, classes, side, verb, dirs, base, lex, known)
    if bend is not None:
        return bend
    junction = junction_frames(block, classes, side, verb, dirs, info, base)
    if junction is not None:
        return junction
    if verb == "count" and not info["count"] and not info["last"]:
        return [Frame("note", side, **base)]  # "count the doors on your left": how, not which
    if verb == "face" and not side and not dirs & {"around", "back"}:
        return [Frame("note", **base)]  # "so you face the door": a description
    back_to = any(a == "back" and b == "to" for a, b in zip(texts, texts[1:], strict=False))
    pairs = list(zip(texts, texts[1:], strict=False))
    turn_back = any(a in ("turn", "turns") and b == "back" for a, b in pairs)  # "make a turn back"
    turning = verb in (None, "turn", "go", "face", "return") or turn_back
    back = "back" in dirs and not back_to and turning
    if ("around" in dirs or back) and negated and not has_path:
        return [Frame("note", **base)]  # "not the one behind you", "don't turn back"
    if "around" in dirs or back or (verb == "return" and not side):
        through = verb in ("take", "enter") or "through" in dirs or "use" in texts
        through = through and has_entr and "behind" in texts  # "take the door behind you"
        if (leaving is not None or through) and not side and not has_path:
            # "go back out the door", "exit through the door behind you": round to the door
            # and out of it; said after "turn around" it is the same turn (to_rcl)
            return [Frame("turn_around", "around", kind="leaving", **base), Frame("exit", **base)]
        out = [Frame("turn_around", "around", **base)]
        if has_path or "down" in dirs:
            out.append(Frame("down_hall", "down", destination="hallway", **base))
        elif side:
            out.append(Frame("count", side, count or 1, relative=count is None, **base))
        return out
    skip = verb == "skip" or "PAST" in classes
    if skip and not negated and passes_a_hallway(block):
        n = info.get("plural_n") or count or 1  # "past the side corridor on the right": across it
        return [  # kind "passed": an ordinal said next counts the hallway passed too
            Frame("cross", "forward", kind="passed", **base) for _ in range(min(n, lex.max_count))
        ]
    if skip:
        n = info.get("plural_n") or count or (1 if (loose or has_entr or side) else 0)
        if texts and all(s.cls in ("VERB", "FILL", "ENTR") for s in block) and not has_entr:
            n = 0  # "ignore it": the opening already mentioned
        if not has_entr and furniture_passed(block, lex):
            n = 0  # "past the plant on your right": a thing by the wall, no opening
        ordinal = count is not None and not info.get("plural_n") and "ORD" in classes
        corner = "BEND" in classes and "ENTR" in classes  # "skip the door at the corner"
        where = "corner" if corner else None
        kind = opening_kind(block, lex)
        if on_both_sides(texts):
            return _both_sides_passed(block, kind, base)
        return [Frame("skip", side, n, where, relative=not ordinal, kind=kind, **base)]
    ahead_said = "forward" in dirs or bool({"facing", "ahead"} & set(texts))
    if info["last"] == 1 and not sides and ahead_said and has_entr and not negated:
        # "straight to the last door, in front": with no side said, the door at the end
        # ahead of the robot, not the last one on the side said before
        return [Frame("cross", "forward", kind="ahead", **base)]
    if info["last"] is not None:
        if side is None:
            return bad("missing_side", "last")
        return [Frame("last", side, info["last"], **base)]
    if "END" in classes and count is not None and from_end(block):
        if side is None:
            return bad("missing_side", "last")
        return [Frame("last", side, count, **base)]  # "the third room from the end"
    ahead = door_ahead(block, classes, side, dirs, info, negated, lex)
    if ahead is not None:
        return ahead
    if "END" in classes and side and not negated and is_wide(block, lex):
        explicit = count is not None  # "the wide opening on the right near the end": by width
        return [Frame("count", side, count or 1, relative=not explicit, loose=not explicit,
                      kind="wide", **base)]  # fmt: skip
    if "END" in classes:
        door_at_end = side and not negated and _door_placed_at_the_end(block, lex)
        if door_at_end and count is not None:  # "the second left door at the end": the count
            return [Frame("count", side, count, kind="door", **base)]
        if door_at_end:  # "it's the door on your left right at the end": the last one there
            return [Frame("last", side, 1, **base)]
        if side:
            return [Frame("end_turn", side, destination="end", **base)]
        course = "follow" if verb == "follow" else None
        end = "near_end" if approaching_end(block, lex) else "end"
        return [Frame("down_hall", "down", destination=end, kind=course, **base)]
    if side and not has_entr and not has_path and furniture_named(block, lex):
        return [Frame("note", side, **base)]  # "then the second bench on your right": no opening
    if side:
        rep_n = rep if rep > 1 else 1
        counted = count is not None or rel or loose or has_entr or has_path
        counted = counted or placed_on_a_side(block)
        named = any(s.cls == "ENTR" and s.text != "one" for s in block)  # "the door ... not it"
        if negated and count is None and not rel and IT & set(texts) and not named:
            return [Frame("skip", side, 0, relative=True, **base)]  # "don't take that one"
        if negated and count is None and not has_entr and not has_path and not rel:
            return [Frame("note", side, **base)]  # "don't go left (it's a dead end)": no step
        if negated:
            return [Frame("skip", side, count or 1, relative=count is None, **base)]
        entr = [k for k, s in enumerate(block) if s.cls == "ENTR"]
        pair = any(k and block[k - 1].text in lex.multipliers for k in entr)  # "double doors"
        pair = pair or bool(lex.wide_words & set(texts))  # "the big doors": one wide pair
        pair = pair or any(block[k].text in ("turns", "exits") for k in entr)  # "turns right"
        if (
            entr
            and not pair
            and all(block[k].plural for k in entr)
            and count is None
            and not info.get("plural_n")
            and not classes & {"ORD", "NEXT", "LAST", "CARD", "INDEF"}
            and verb not in ("take", "enter", "go", "turn")
        ):
            return [Frame("note", side, **base)]  # "feel for the doorways on your right": how
        if counted or verb in ("take", "enter") or info.get("plural_n"):
            plural_side = info.get("plural_side", False)
            if info.get("plural_n") and not plural_side:
                count = info["plural_n"]  # "two doors down on the left": the second
            n = 1 if plural_side else (count or 1)
            explicit = count is not None and not plural_side
            over = after_a_crossing(block)  # "the first door on the left after the crossing"
            kind = opening_kind(block, lex)
            if kind == "wide" and "AFTER" in classes and not {"ORD", "NEXT"} & classes:
                n, explicit = 1, True  # "the big opening after two doors": they are doors
            return over + [
                Frame(
                    "count",
                    side,
                    n,
                    relative=not explicit,
                    loose=not explicit and not rel,
                    repeat=rep_n,
                    kind=kind,
                    **base,
                )
            ]
        return [Frame("turn", side, repeat=rep_n, **base)]
    if info["distance"] is None and "UNIT" in classes and SHORT & set(texts):
        return [Frame("move", "forward", loose=True, **base)]  # "go straight for a few metres"
    if info["distance"] is not None or "UNIT" in classes and "INDEF" not in classes:
        # A unit with no number read before it ("nan metres") is a distance I cannot drive;
        # the check is on the rounded value, so the RCL made from it is always valid.
        d = round(info["distance"], 3) if info["distance"] is not None else math.nan
        if not (0 < d <= 50):
            return bad("bad_distance", "move")
        return [Frame("move", "forward", distance_m=d, **base)]
    if has_path and not verbs and not dirs and {"in", "inside", "once"} & set(texts):
        return [Frame("note", **base)]  # "once in the hallway, ...": where, not a drive
    if has_path and not dirs and arriving(block, verbs, lex):
        return [Frame("note", **base)]  # "upon reaching the hallway, ...": where, not a drive
    hall = has_path or "down" in dirs or verb == "follow"
    if hall and verb != "enter" and "through" not in dirs:
        course = "follow" if verb == "follow" else None  # along its bends, see to_rcl
        return [Frame("down_hall", "down", destination="hallway", kind=course, **base)]
    if verb == "enter" or (verb == "go" and {"into", "inside", "in"} & set(texts)):
        return [Frame("enter", destination="room" if has_entr else None, **base)]
    if verb == "exit":
        return [Frame("exit", **base)]
    if count is not None or has_entr and (rel or loose):
        deciding = verb in ("take", "enter", "go", "turn") or classes & {"ORD", "NEXT", "LAST"}
        if not deciding:
            return [Frame("note", **base)]  # "it's a fairly big room", "one near you"
        return bad("missing_side")
    if drives_until(block, texts):
        return [Frame("down_hall", "forward", destination="end", **base)]
    if "forward" in dirs or "through" in dirs or has_path:
        short = bool(SHORT & set(texts))  # "go forward a bit"
        return [Frame("move", "forward", loose=short, **base)]
    if verb in ("go", "find"):
        return [Frame("move", None, **base)]  # a bare "go": nothing to do right after a turn in
    if "REPEAT" in classes or (rep > 1 and not verbs):
        return [Frame("repeat", count=max(1, rep - 1) if rep > 1 else 1, **base)]
    if verb == "turn":
        return bad("missing_side", "turn")
    if verb == "take" and has_entr:
        return bad("missing_side")
    return []


_BOTH = frozenset({"each", "both", "either"})


def on_both_sides(texts: list[str]) -> bool:
    pairs = zip(texts, texts[1:], strict=False)
    return any(a in _BOTH and b in ("side", "sides") for a, b in pairs)


def _both_sides_passed(block: list[Sym], kind: str | None, base: dict) -> list[Frame]:
    """ "past two doors on each side", "past all the doors on both sides to the end": so many
    on each side (a number said before the doors), or only what the robot drives past."""
    n = next((int(s.value) for s in block if s.cls == "CARD" and s.text not in _BOTH), 0)
    out = [Frame("skip", side, n, relative=True, kind=kind, **base) for side in ("left", "right")]
    texts = {s.text for s in block}
    if "END" in {s.cls for s in block} and texts & {"to", "till", "until"}:
        out.append(Frame("down_hall", "down", destination="end", **base))  # "... to the end"
    return out
