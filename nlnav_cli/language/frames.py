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
"""

from __future__ import annotations

import math
from dataclasses import replace

from nlnav_cli.language.blocks import Sym
from nlnav_cli.language.counts import SHORT, count_info, drives_until, from_end, starts_with
from nlnav_cli.language.frame import Frame
from nlnav_cli.language.lexicon import Lexicon
from nlnav_cli.language.names import IT, LEAD_FILLERS, named_frame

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


_OUT_OF = frozenset({"out", "of"})
_BY_DOOR = frozenset({"by", "through", "via", "using", "thru", "from"})  # "exit from the door"
_OUT_ALONE = frozenset({("out",), ("out", "of", "here"), ("out", "of", "there")})


def _leaving_part(block: list[Sym], verb: str | None) -> list[Sym] | None:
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


def _without_where_it_turns(block: list[Sym]) -> list[Sym]:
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


def _past_as_after(block: list[Sym]) -> list[Sym]:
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


def _door_on_side(block: list[Sym]) -> bool:
    """ "go out the door on your right": the side says which door ("on"), not where to
    turn once out ("exit the room to the right")."""
    for k, s in enumerate(block):
        if s.cls == "SIDE":
            before = [t.text for t in block[max(0, k - 3) : k] if t.text not in ("your", "the")]
            doors = any(t.cls == "ENTR" for t in block[:k])
            named = k + 1 < len(block) and block[k + 1].cls == "ENTR"  # "the right-hand door"
            return named or doors and before[-1:] in (["on"], ["in"], ["at"])
    return False


_NOUNISH = frozenset({"ENTR", "PATH", "JUNC", "OTHER"})


def _passes_a_hallway(block: list[Sym]) -> bool:
    """ "past the side corridor on the right", "pass the crossing": what is passed is a
    hallway (the first noun after the passing word), so passing it is crossing it."""
    at = next((k for k, s in enumerate(block) if s.cls == "PAST" or s.value == "skip"), None)
    if at is None:
        return False
    nouns = [s for s in block[at + 1 :] if s.cls in _NOUNISH or s.text in IT]
    return bool(nouns) and nouns[0].cls in ("PATH", "JUNC")


def _out_you_go(block: list[Sym]) -> bool:
    """ "out you go", "get out": "out" with nothing but a verb of going and small words."""
    if "out" not in {s.text for s in block}:
        return False
    return all(s.cls == "FILL" or s.cls == "VERB" and s.value == "go" for s in block)


def _kind(block: list[Sym], lex: Lexicon) -> str | None:
    """What kind of opening a count names: a door ("the second room"), a hallway ("the
    second corridor", "at the junction"), an opening of any kind named as one ("the wide
    opening": counted, never a turn at the end), or None ("the second left", "the next one")."""
    nouns = [s for s in block if s.cls in ("ENTR", "PATH", "JUNC")]
    if not nouns:
        return None
    count_at = next((k for k, s in enumerate(block) if s.cls in _COUNTING), -1)
    after = [s for s in nouns if s.index > block[count_at].index] if count_at >= 0 else []
    side_at = next((s.index for s in block if s.cls == "SIDE"), None)
    said = [s for s in nouns if side_at is not None and s.index < side_at]
    into = [s for s in nouns if side_at is not None and s.index > side_at and s.cls != "ENTR"]
    if count_at < 0 and said and not into:
        after = said[-1:]  # "the lobby is the double door on your right": a door
    noun = (after or nouns)[0]  # "the first room on the left of the corridor": a room
    if _wide(block, lex):
        return "wide"
    if noun.cls in ("PATH", "JUNC"):
        return "hall"
    door = noun.text in lex.door_nouns or noun.text.rstrip("s") in lex.door_nouns
    if door:
        return "door"
    return "opening" if noun.text in lex.opening_nouns else None  # "the gap on the right"


_NO_DOOR = frozenset({"no", "without"})  # "not the door" is a contrast, not a width


def said_wide(block: list[Sym], lex: Lexicon) -> bool:
    """A block that only says an opening is wide or has no door ("..., without door",
    "a big open one"): what the opening just chosen is like, no step of its own."""
    return _wide(block, lex) and not any(s.cls in ("VERB", "SIDE", "ORD", "NEXT") for s in block)


def _wide(block: list[Sym], lex: Lexicon) -> bool:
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
        if s.text in _NO_DOOR:
            nxt = next((t for t in block[k + 1 : k + 3] if t.cls != "INDEF"), None)
            if nxt is not None and nxt.cls == "ENTR" and _doorish(nxt, lex):
                return True
    return False


def _after_a_crossing(block: list[Sym]) -> list[Frame]:
    """A count said to start after a crossing crosses it first."""
    at = next((k for k, s in enumerate(block) if s.cls == "AFTER"), None)
    if at is None or not any(s.cls == "JUNC" for s in block[at + 1 : at + 4]):
        return []
    return [Frame("cross", "forward", destination="after", words=tuple(s.text for s in block))]


def _placed_on_a_side(block: list[Sym]) -> bool:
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


def furniture_passed(block: list[Sym], lex: Lexicon) -> bool:
    """The first noun after the passing word is a thing standing in the hall, not a room."""
    at = next((k for k, s in enumerate(block) if s.cls == "PAST" or s.value == "skip"), None)
    nouns = [s for s in block[(at or 0) + 1 :] if s.cls in _NOUNISH]
    return bool(nouns) and nouns[0].text in lex.furniture_nouns


def _furniture_named(block: list[Sym], lex: Lexicon) -> bool:
    """The thing the block counts or points at is furniture ("the second bench on your
    right"), not a landmark it is counted from ("the second left past the bench")."""
    for s in block:
        if s.cls in ("PAST", "AFTER", "CTX") or s.cls == "VERB" and s.value == "skip":
            return False
        if s.cls in _NOUNISH and (s.cls != "OTHER" or s.value in ("NOUN", "PROPN")):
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


def _doorish(s: Sym, lex: Lexicon) -> bool:
    return s.text in lex.door_nouns or s.text.rstrip("s") in lex.door_nouns


_ROUND = frozenset({"around", "round"})
_OVER = frozenset({"over", "past", "beyond", "across"})
_COUNTING = frozenset({"ORD", "CARD", "NEXT", "LAST", "INDEF"})


def _bend_frames(block, classes, side, verb, dirs, base, lex, known) -> list[Frame] | None:
    """The hallway bending: "follow it round the corner to the left", "at the corner go
    right", "where the corridor turns left", "it bends right". Here "round" is not
    turning around. A bend named as the place of a counted door ("the door at the
    corner") is only where that door is."""
    texts = [s.text for s in block]
    said_round = bool(_ROUND & set(texts))
    bendy_round = said_round and (verb == "follow" or "PATH" in classes or bool(IT & set(texts)))
    bendy_round = bendy_round and verb not in ("turn", "face", "return")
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


def _junction_frames(block, classes, side, verb, dirs, info, base) -> list[Frame] | None:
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
        return [Frame("cross", "forward", **base)]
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


_FACING = frozenset({"facing"})  # "opposite the lobby" says where a door is, not that it is ahead


def _door_ahead(block, classes, side, dirs, info, negated, lex) -> list[Frame] | None:
    """ "at the end, the door straight ahead is the room", "the door in front of you, go in":
    a doorway named with no side and no count, straight ahead, is the way on through it
    (``cross``, kind "ahead"); said with the end of the hall, the hall is driven to its end
    first. A door ahead *passed* or *counted* is not this."""
    texts = {s.text for s in block}
    words = [s.text for s in block]
    ahead_of_you = any(  # "in front of you" is ahead; "in front of the lobby" is across from it
        s.cls == "DIR"
        and s.value == "forward"
        and (words[k + 1 : k + 2] != ["of"] or words[k + 2 : k + 3] in (["you"], ["yourself"]))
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


_ON_THE_WAY_TO_AT = frozenset({"is", "are", "right", "just", "there", "straight", "dead", "ahead"})


def _then_at(words: list[str], k: int) -> bool:
    """From ``k``, "at" after words that only stress it ("is right at", "dead ahead at")."""
    while k < len(words) and words[k] in _ON_THE_WAY_TO_AT:
        k += 1
    return k < len(words) and words[k] == "at"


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
    block = _without_where_it_turns(_past_as_after(block))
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

    if side and _guided_by_a_wall(block, classes, lex):
        return [Frame("note", side, **base)]  # "keep your right hand on the wall": how to go
    leaving = _leaving_part(block, verb)
    if tuple(t for t in texts if t not in LEAD_FILLERS) in _OUT_ALONE or _out_you_go(block):
        return [Frame("exit", **base)]  # "turn around, out, 2nd r", "out you go"
    if leaving is not None and negated:
        return [Frame("note", **base)]  # "don't leave the room", "don't turn left out of the door"
    if leaving is not None and not negated and not dirs & {"around", "back"}:
        if side is None:
            return [Frame("exit", **base)]  # "go straight out of the room"
        which = _BY_DOOR & set(texts) or _door_on_side(block)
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
        return [Frame("mention", side, n, kind=_kind(block, lex), **base)]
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
    junction = _junction_frames(block, classes, side, verb, dirs, info, base)
    if junction is not None:
        return junction
    if verb == "count" and not info["count"] and not info["last"]:
        return [Frame("note", side, **base)]  # "count the doors on your left": how, not which
    if verb == "face" and not side and not dirs & {"around", "back"}:
        return [Frame("note", **base)]  # "so you face the door": a description
    back_to = any(a == "back" and b == "to" for a, b in zip(texts, texts[1:], strict=False))
    back = "back" in dirs and not back_to and verb in (None, "turn", "go", "face", "return")
    if ("around" in dirs or back) and negated and not has_path:
        return [Frame("note", **base)]  # "not the one behind you", "don't turn back"
    if "around" in dirs or back or (verb == "return" and not side):
        out = [Frame("turn_around", "around", **base)]
        if has_path or "down" in dirs:
            out.append(Frame("down_hall", "down", destination="hallway", **base))
        elif side:
            out.append(Frame("count", side, count or 1, relative=count is None, **base))
        return out
    skip = verb == "skip" or "PAST" in classes
    if skip and not negated and _passes_a_hallway(block):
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
        kind = _kind(block, lex)
        return [Frame("skip", side, n, where, relative=not ordinal, kind=kind, **base)]
    if info["last"] is not None:
        if side is None:
            return bad("missing_side", "last")
        return [Frame("last", side, info["last"], **base)]
    if "END" in classes and count is not None and from_end(block):
        if side is None:
            return bad("missing_side", "last")
        return [Frame("last", side, count, **base)]  # "the third room from the end"
    ahead = _door_ahead(block, classes, side, dirs, info, negated, lex)
    if ahead is not None:
        return ahead
    if "END" in classes and side and not negated and _wide(block, lex):
        explicit = count is not None  # "the wide opening on the right near the end": by width
        return [Frame("count", side, count or 1, relative=not explicit, loose=not explicit,
                      kind="wide", **base)]  # fmt: skip
    if "END" in classes:
        if side:
            return [Frame("end_turn", side, destination="end", **base)]
        course = "follow" if verb == "follow" else None
        end = "near_end" if _approaching_end(block, lex) else "end"
        return [Frame("down_hall", "down", destination=end, kind=course, **base)]
    if side and not has_entr and not has_path and _furniture_named(block, lex):
        return [Frame("note", side, **base)]  # "then the second bench on your right": no opening
    if side:
        rep_n = rep if rep > 1 else 1
        counted = count is not None or rel or loose or has_entr or has_path
        counted = counted or _placed_on_a_side(block)
        if negated and count is None and not rel and IT & set(texts):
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
            over = _after_a_crossing(block)  # "the first door on the left after the crossing"
            kind = _kind(block, lex)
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
    if has_path and not dirs and _arriving(block, verbs, lex):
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


def _arriving(block: list[Sym], verbs: list[str], lex: Lexicon) -> bool:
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


def _guided_by_a_wall(block: list[Sym], classes: set[str], lex: Lexicon) -> bool:
    """ "keep your left hand on the wall", "follow the wall on your right": the side is the
    wall's, to feel along, not a turn; the hall's end wall ("turn right at the wall") is not.
    A block that also picks an opening is a step of its own."""
    texts = {s.text for s in block}
    if not texts & _WALLS or classes & _PICKS:
        return False
    return bool(texts & lex.wall_guides)


def _approaching_end(block: list[Sym], lex: Lexicon) -> bool:
    """ "go almost to the end", "until nearly the final": the end is near where the next
    opening is, not where the robot turns."""
    for s in block:
        if s.cls == "END":
            return False
        if s.text in lex.approach_words:
            return True
    return False
