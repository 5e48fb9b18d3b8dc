"""Tokens to symbols, and symbols to command blocks.

A symbol is a token with the role the lexicon gives it (a verb kind, a side,
an ordinal, an entrance noun, ...), decided with a little context: "turn"
after "the"/"a"/an ordinal is an entrance noun ("the next turn"), not a verb;
"first" or "next" opening a sentence before a verb is a sequence word
("first, turn around"); "left" after "you have" is the verb leave. spaCy's
lemma makes "turning", "took" and "doors" the same as "turn", "take", "door",
and its tag of "left" as the verb *leave* confirms the last rule.

Blocks are split at separators (punctuation, "and", "then"), at a new verb
once the current block already says something (so run-on sentences like
"turn around take the second right" split even where the parser joins them),
and at a second side ("2nd left 1st right"). The model's own clause
structure is not trusted to split: on "take the first right, then the first
left and first left again" it makes "left" the ROOT.
"""

from __future__ import annotations

from dataclasses import dataclass

from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok
from nlnav_cli.language.text.normalizing.tokens import SENTENCE_ENDS

COUNT_CLASSES = frozenset({"ORD", "CARD", "INDEF", "NEXT", "LAST", "NUM", "BADNUM"})
CONTENT_CLASSES = frozenset(
    {"SIDE", "DIR", "ORD", "CARD", "INDEF", "NEXT", "LAST", "ENTR", "PATH", "END", "NUM", "BADNUM"}
)
_BEFORE_NOUN = frozenset({"the", "a", "an", "another", "this", "that", "next", "last", "sharp"})
_BEFORE_NOUN |= {"your", "ur", "my", "our"}  # "the first door on your left is your exit"
_LEAVE_BEFORE = frozenset({"have", "has", "had", "you", "we", "i", "once", "after", "just"})
_LEAVE_AFTER = frozenset({"the", "this", "that", "it", "room", "here", "there"})
_TURNING = frozenset({"turn", "go", "take", "keep", "bear", "veer"})
_SIDE_BEFORE = frozenset({"on", "to", "at", "your", "ur", "the", "my", "his", "her", "its"})
_PRONOUNS = frozenset({"you", "we", "i", "please", ","})
_ORDINAL_SUFFIX = ("st", "nd", "rd", "th")


@dataclass(frozen=True)
class Sym:
    """A token with its role: ``cls`` is the word class, ``value`` its meaning."""

    cls: str
    value: object
    text: str
    index: int
    plural: bool = False


def number_sym(text: str, index: int) -> Sym | None:
    """2, 2nd, 2.5, -1 as symbols; None when the token is not a number."""
    body = text
    is_ordinal = False
    if body[-2:] in _ORDINAL_SUFFIX and body[:-2].lstrip("-").replace(".", "", 1).isdigit():
        body, is_ordinal = body[:-2], True
    if not body.lstrip("-").replace(".", "", 1).isdigit():
        return None
    if body.startswith("-"):
        return Sym("BADNUM", text, text, index)
    if "." in body:
        value = float(body)
        if is_ordinal or not value.is_integer():
            return Sym("NUM", value, text, index)
        return Sym("NUM", value, text, index)
    n = int(body[:7]) if len(body) <= 7 else 10**7
    return Sym("ORD" if is_ordinal else "CARD", n, text, index)


def _word_sym(tok: Tok, lex: Lexicon, index: int) -> Sym:
    w, lemma = tok.text, tok.base
    plural = w != lemma or w in lex.plural_sides
    if w in lex.directions:
        d = lex.directions[w]
        cls = "SIDE" if d in ("left", "right") else "DIR"
        return Sym(cls, d, w, index, plural=w in lex.plural_sides)
    if w in lex.ordinals:
        return Sym("ORD", lex.ordinals[w], w, index)
    if w in lex.cardinals:
        return Sym("CARD", lex.cardinals[w], w, index)
    if w in lex.indefinite:
        return Sym("INDEF", 1, w, index)
    if w in lex.next_words:
        return Sym("NEXT", 1, w, index)
    if w in lex.last_words:
        return Sym("LAST", 1, w, index)
    if w in lex.multipliers:
        return Sym("MULT", lex.multipliers[w], w, index)
    if w in lex.bend_nouns or (lemma in lex.bend_nouns and tok.pos != "VERB"):
        return Sym("BEND", None, w, index, plural=w != lemma)
    if w in lex.junction_nouns or lemma in lex.junction_nouns:
        return Sym("JUNC", w, w, index, plural=w != lemma)
    if lemma in lex.bend_verbs and tok.pos in ("VERB", ""):
        return Sym("BEND", "verb", w, index)  # "it bends to the left"
    for word in (w, lemma):
        if word in lex.entrance_nouns and word not in lex.verbs:
            return Sym("ENTR", word, w, index, plural=w.endswith("s") and w != "access")
        if word in lex.path_nouns:
            return Sym("PATH", word, w, index, plural=plural)
    if w in lex.end_words:
        return Sym("END", w, w, index)
    if w in lex.compass_words:
        return Sym("COMPASS", w, w, index)
    if w in lex.units:
        return Sym("UNIT", lex.units[w], w, index)
    if w == "past":
        return Sym("PAST", w, w, index)
    if w in lex.after_words:
        return Sym("AFTER", w, w, index)
    if w in lex.repeat_words:
        return Sym("REPEAT", w, w, index)
    if w in lex.start_names:
        return Sym("START", w, w, index)
    for word in (w, lemma):
        if word in lex.verbs:
            return Sym("VERB", lex.verbs[word], w, index)
    if w in lex.separators:
        return Sym("SEP", w, w, index)
    if w in lex.context_words:
        return Sym("CTX", w, w, index)
    if w in lex.fillers:
        return Sym("FILL", w, w, index)
    return Sym("OTHER", tok.pos, w, index)


def symbolize(toks: tuple[Tok, ...], lex: Lexicon) -> tuple[Sym, ...]:
    out: list[Sym] = []
    let_by: set[int] = set()  # the "pass" of "let the first door pass": said by "let"
    labelled: set[int] = set()  # the "1" of "Step 1 (orientation):": the item's number
    narrated = _narrates_the_robot(toks, lex)  # "The robot leaves and then it turns left"
    for i, tok in enumerate(toks):
        sym = number_sym(tok.text, i) or _word_sym(tok, lex, i)
        if tok.text in lex.let_pass and (k := _passed_later(toks, i, lex)) is not None:
            sym, _ = Sym("VERB", "skip", tok.text, i), let_by.add(k)  # "let X go by": pass X
        elif i in let_by or i in labelled:
            sym = Sym("FILL", tok.text, tok.text, i)
        if sym.cls == "CARD" and out and out[-1].text == "number":
            sym = Sym("ORD", sym.value, tok.text, i)  # "door number four": the fourth
        elif sym.cls == "CARD" and _list_marker(out, toks, i, lex):
            sym = Sym("FILL", tok.text, tok.text, i)  # "1. turn around 2. take the ..."
        elif sym.cls == "CARD" and _counting_aloud(out, sym):
            sym = Sym("FILL", tok.text, tok.text, i)  # "one, two, three, four!"
            for k in range(len(out) - 1, max(-1, len(out) - 4), -1):
                if out[k].cls == "CARD":
                    out[k] = Sym("FILL", out[k].text, out[k].text, out[k].index)  # its "one"
                    break
        prev = out[-1] if out else None
        nxt = toks[i + 1].text if i + 1 < len(toks) else ""
        w = tok.text
        if w in ("turn", "turns", "exit", "exits") and prev is not None:
            if prev.text in _BEFORE_NOUN or prev.cls in ("ORD", "CARD", "SIDE", "NEXT", "LAST"):
                sym = Sym("ENTR", w, w, i, plural=w.endswith("s"))
            elif w in ("turns", "exits") and narrated and _of_the_robot(prev):
                sym = Sym("VERB", lex.verbs[w[:-1]], w, i)  # "the robot ... and turns left"
            if w == "turn" and prev.cls == "SIDE" and _said_alone(out[:-1]):
                sym = Sym("FILL", w, w, i)  # "Left turn.": the side alone says it, as "Left."
        elif w in ("turn", "exit"):
            sym = Sym("VERB", lex.verbs[w], w, i)
        if w == "left" and nxt in _LEAVE_AFTER:
            said_leave = tok.lemma == "leave" and tok.pos == "VERB"
            turning = prev is not None and prev.cls == "VERB" and prev.value in _TURNING
            turning = turning or prev is not None and prev.cls == "BEND"  # "where it turns left"
            turning = turning or prev is not None and prev.text in _SIDE_BEFORE  # "on left that's"
            if not turning and (
                (prev is not None and prev.text in _LEAVE_BEFORE) or said_leave and prev is not None
            ):  # "once you have left the room"; "turn left there" keeps its side
                sym = Sym("VERB", "exit", w, i)
        if (
            w == "one"
            and prev is not None
            and (
                prev.cls in ("ORD", "NEXT", "LAST", "INDEF") or prev.text in ("the", "this", "that")
            )
        ):
            sym = Sym("ENTR", "one", w, i)
        discourse = w == "right" and _is_discourse_right(out, toks, i, lex)
        into_hall = _into_a_hallway(toks, i, lex)  # "R in hall", "right into the corridor"
        if discourse or (w == "right" and not into_hall and _is_intensifier(out, toks, i)):
            sym = Sym("FILL", w, w, i)
        if sym.cls == "VERB" and sym.value == "exit" and _leaves_a_counted_door(toks, i, lex):
            sym = Sym("VERB", "skip", w, i)  # "leave the first door on the left": pass it by
        if w in ("hang", "hold") and nxt in ("on", "about"):
            sym = Sym("FILL", w, w, i)  # "no, hang on, not that one": a pause, no "hang a left"
        elif w == "hold" and (lex.directions.get(nxt) in ("left", "right") or nxt in _HELD):
            sym = Sym("VERB", lex.verbs["keep"], w, i)  # "hold left", "hold your course": keep
        if w == "also" and prev is not None and prev.cls == "VERB":
            sym = Sym("FILL", w, w, i)  # "there turn also right": a learner's adverb, no join
        if sym.cls == "MULT" and (nxt in lex.entrance_nouns or nxt in lex.door_nouns):
            sym = Sym("FILL", w, w, i)  # "the double doors": one wide door
        crossing_one = prev is not None and (prev.cls == "PATH" or prev.text in ("one", "ones"))
        relative = prev is not None and prev.text in ("that", "which") and len(out) > 1
        crossing_one = crossing_one or relative and out[-2].cls == "PATH"  # "a hall that crosses"
        if w in ("cross", "crosses", "meet", "meets") and crossing_one:
            sym = Sym("JUNC", w, w, i)  # "where the corridors cross": the crossing itself
        if w == "cross" and nxt in lex.path_nouns:
            sym = Sym("FILL", w, w, i)  # "the cross hallway": a hallway across, not a crossing
        placed = w == "turn" and any(t.text in _PLACED_IN for t in toks[max(0, i - 3) : i - 1])
        subject = prev is not None and prev.text in _BEND_SUBJECTS
        if subject and narrated and prev.text in _ROBOT_PRONOUNS and not _hall_just_said(out):
            subject = False  # "then it turns left": the robot, told of in the third person
        if sym.cls == "END" and w in ("wall", "walls") and _a_side_wall(out, toks, i, lex):
            sym = Sym("FILL", w, w, i)  # "the door in the left wall": a wall beside, no end
        if w in ("stops", "ends", "finishes") and subject:
            sym = Sym("END", "end", w, i)  # "where the hall stops at a wall": its end
        if w in ("turns", "turn") and subject and not placed:
            sym = Sym("BEND", "verb", w, i)  # "the hall turns left", "where it turns"
        pronoun = prev is not None and prev.text in _IT_SUBJECTS
        if w in _GOES and subject and (pronoun or w != "go") and _side_soon(toks, i + 1):
            sym = Sym("BEND", "verb", w, i)  # "follow the hall, it goes to the left"
        if sym.cls == "VERB" and sym.value == "stop" and prev is not None and prev.text in _DET:
            sym = Sym("OTHER", "NOUN", w, i)  # "the rest of the flat", "a park": a noun
        if sym.cls == "VERB" and w.endswith("ing") and _names_the_subject(out, toks, i):
            sym = Sym("OTHER", "NOUN", w, i)  # "waiting area is the big opening": a name
        if sym.cls == "VERB" and w.endswith("ing") and _modifies_a_noun(out, toks, i):
            sym = Sym("OTHER", "NOUN", w, i)  # "the waiting area", "your dining room": a name
        after_door = prev is not None and prev.cls == "ENTR" and prev.text in lex.door_nouns
        each_other = nxt in ("each", "one")  # "two doors facing each other": two doors
        if sym.cls == "VERB" and w.endswith("ing") and after_door and not each_other:
            sym = Sym("FILL", w, w, i)  # "the door facing you": the door's place, no new step
        if w == "step" and _list_marker(out, toks, i + 1, lex):
            sym = Sym("FILL", w, w, i)  # "step 2: take the ..."
        elif w in lex.item_labels and _labels_an_item(out, toks, i, lex):
            sym = Sym("FILL", w, w, i)  # "Step 1 (orientation): ...", "Phase 2 - ..."
            labelled.add(i + 1)  # and its number
        sequence = w in ("first", "next") and _is_sequence_word(out, toks, i, lex)
        if sym.cls in ("ORD", "NEXT") and sequence:
            sym = Sym("FILL", w, w, i)
        if sym.cls == "ORD" and sym.value == 2 and _names_the_other_hall(toks, i, lex):
            sym = Sym("FILL", w, w, i)  # "turn right into the second hallway": the other one
        out.append(sym)
    return tuple(out)


_DET = frozenset({"the", "a", "an", "your", "my", "our", "this", "that"})
_HELD = frozenset({"your", "the", "this", "course", "straight", "steady", "forward"})  # held: kept
_INTO = frozenset({"into", "onto", "along", "up", "down", "through"})


def _names_the_other_hall(toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """ "turn right into the second hallway", "along a second passage": a hallway gone into
    or along, with no side of its own, is the second of the building, not the second one on
    a side to count; "take the second corridor on the right" counts."""
    before = [t.text for t in toks[max(0, i - 2) : i]]
    if before[-1:] in (["the"], ["a"]):
        before = before[:-1]
    nxt = toks[i + 1].text if i + 1 < len(toks) else ""
    if not before or before[-1] not in _INTO or nxt not in lex.path_nouns or nxt.endswith("s"):
        return False
    return not any(t.text in ("left", "right") for t in toks[i + 2 : i + 5])


def _a_side_wall(before: list[Sym], toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """ "a door in your right-hand wall", "the left wall opens wide", "the wall on your
    right": a wall said with its side is the hall's side wall, not the wall that ends it.
    A wall kept to ("trail the right-hand wall") is the wall guides' to read."""
    if lex.wall_guides & {t.text for t in toks[max(0, i - 4) : i]} - {"side", "hand", "hands"}:
        return False
    near = [s for s in before[-2:] if s.text not in ("hand", "side")]
    if near and near[-1].cls == "SIDE" and near[-1].index >= i - 2:
        return True
    after = [t.text for t in toks[i + 1 : i + 4]]
    on = after[:1] == ["on"] and len(after) > 1
    return on and any(lex.directions.get(w) in ("left", "right") for w in after[1:])


def _leaves_a_counted_door(toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """ "leave the first door on left side, enter the second", "leave the first one, take
    the second": a learner's "leave" of a counted door, which is a door left behind;
    "leave the room" goes out of it."""
    nxt = [t.text for t in toks[i + 1 : i + 4]]
    if toks[i].text not in ("leave", "leaving") or nxt[:1] != ["the"] or len(nxt) < 3:
        return False
    counted = nxt[1] in lex.ordinals or nxt[1] in lex.next_words
    if counted and nxt[2] == "one":
        return True  # "the first one" is an opening counted; a room is never "one"
    door = counted and (nxt[2] in lex.entrance_nouns or nxt[2] in lex.door_nouns)
    return door and any(t.text in ("left", "right") for t in toks[i + 4 : i + 8])  # on a side


def _passed_later(toks: tuple[Tok, ...], i: int, lex: Lexicon) -> int | None:
    """The index of "pass" closing the clause "let" opens ("let the door go by"), if any."""
    for k in range(i + 1, min(len(toks), i + 8)):
        w = toks[k].text
        if w == "pass":
            return k if k + 1 >= len(toks) or toks[k + 1].text in lex.separators else None
        if w in lex.separators or w in lex.verbs:
            return None
    return None


def _said_alone(before: list[Sym]) -> bool:
    """Nothing that makes the side's turn an opening ("the", "second") just before it."""
    prev = before[-1] if before else None
    return prev is None or prev.cls == "SEP" or prev.text in ("then", "and")


_DETERMINERS = frozenset({"the", "a", "an", "your", "ur", "this", "that", "my", "our"})


def _names_the_subject(before: list[Sym], toks: tuple[Tok, ...], i: int) -> bool:
    """A clause opening with an -ing form, a noun and "is": "waiting area is on the right"."""
    opens = not before or before[-1].cls == "SEP"
    if not opens or i + 2 >= len(toks):
        return False
    return toks[i + 1].pos == "NOUN" and toks[i + 2].text in ("is", "are")


def _modifies_a_noun(before: list[Sym], toks: tuple[Tok, ...], i: int) -> bool:
    """A verb's -ing form between a determiner and a noun names a thing, not a movement."""
    if not before or before[-1].text not in _DETERMINERS or i + 1 >= len(toks):
        return False
    return toks[i + 1].pos in ("NOUN", "PROPN")


_PLACED_IN = frozenset({"in", "into", "at", "on"})  # "in the hall turn right": you turn there
_BEND_SUBJECTS = frozenset({"it", "hall", "hallway", "corridor", "passage", "which", "that"})
_BEND_SUBJECTS |= {"he", "she"}  # "the corridor, he turns left": a learner's gendered noun
_GOES = frozenset({"go", "goes", "went", "runs", "heads", "leads", "swings", "veers"})
_IT_SUBJECTS = frozenset({"it", "he", "she", "which", "that"})  # "in the hall go right" turns


_ROBOT_PRONOUNS = frozenset({"it", "he", "she"})
_MODALS = frozenset({"should", "will", "must", "shall", "can", "then", "now", "first", "just"})
_NOT_OF_THE_ROBOT = frozenset({"turn", "go", "run", "head", "lead", "swing", "veer", "bend"})


def _narrates_the_robot(toks: tuple[Tok, ...], lex: Lexicon) -> bool:
    """Directions told of the robot in the third person: "the robot" is said, or "it" /
    "he" / "she" does what only the robot does ("it leaves the room", "he should enter").
    Then "it turns left" is the robot's turn, not the hall's bend."""
    for k, t in enumerate(toks):
        if t.text == "robot" and k and toks[k - 1].text in ("the", "a", "our", "my", "little"):
            return True
        if t.text not in _ROBOT_PRONOUNS:
            continue
        j = k + 1
        while j < len(toks) and toks[j].text in _MODALS:
            j += 1
        bends = _NOT_OF_THE_ROBOT if t.text == "it" else _NOT_OF_THE_ROBOT - {"go"}
        if j < len(toks) and toks[j].base not in bends:  # "he goes out": the robot goes
            verb = toks[j].text in lex.verbs or toks[j].base in lex.verbs
            if verb and toks[j].pos in ("VERB", "AUX"):
                return True
    return False


def _of_the_robot(prev: Sym) -> bool:
    """ "and turns left", "she turns left": a verb after a join or the robot's pronoun."""
    return prev.cls in ("SEP", "FILL", "CTX") or prev.text in _ROBOT_PRONOUNS


def _hall_just_said(before: list[Sym]) -> bool:
    """ "the corridor, he turns left": a hallway named just before the pronoun is its
    subject (a learner's gendered noun)."""
    return any(s.cls == "PATH" for s in before[-4:-1])


def _side_soon(toks: tuple[Tok, ...], i: int) -> bool:
    """A side right after the verb ("it goes left", "it goes to the left"), nothing else."""
    rest = [t.text for t in toks[i : i + 4] if t.text not in ("to", "the", "round", "around")]
    return bool(rest) and rest[0] in ("left", "right")  # "goes off to the right": a branch
# After "right", these make it "all the way" / "just": "right at the end", "right there".
_INTENSIFIED = frozenset(
    {"there", "here", "near", "at", "by", "before", "after", "next", "across", "opposite"}
    | {"beside", "behind", "ahead", "away", "outside", "inside", "past", "now", "in", "up"}
    | {"round", "around", "through", "where", "beyond", "close", "infront", "then", "yonder"}
    | {"over"}
)
_ONLY_PLACES = frozenset({"in", "there", "here", "near", "next", "beside", "by", "opposite"})
_ONLY_PLACES |= {"yonder", "over"}  # "the big bedroom's right yonder at the end": just there
_ONLY_PLACES |= {"where", "across", "opposite"}  # "..., right where the hall turns": just where
_SIDE_BEFORE = frozenset({"a", "the", "your", "ur", "to", "on", "hand", "hard", "sharp", "of"})
_SIDE_BEFORE |= {"at", "in"}  # "turn at right", "the door at right after" (learners' English)
_SIDE_BEFORE |= {"first", "second", "third", "next", "last", "another", "turn", "go", "take"}
_SIDE_BEFORE |= {"make", "hang", "hook", "bear", "veer", "head", "its", "his", "her", "my"}


def _is_intensifier(before: list[Sym], toks: tuple[Tok, ...], i: int) -> bool:
    """ "it's right at the end", "the door right there", "go right up to the top": "right"
    means "just" / "all the way" when a place word follows and nothing before it asks
    for a side. "turn right at the end" keeps its side."""
    nxt = toks[i + 1].text if i + 1 < len(toks) else ""
    after = toks[i + 2].text if i + 2 < len(toks) else ""
    down_to = nxt == "down" and (after == "to" or _end_ahead(toks, i + 2))
    if nxt in ("this", "that") and after == "way":
        return not before or before[-1].cls == "SEP"  # "Right this way, sir:": just this way
    if nxt not in _INTENSIFIED and not (nxt == "to" and after in ("the", "end")) and not down_to:
        return False
    prev = before[-1] if before else None
    if prev is None and nxt == "up":
        return True  # "Right up the corridor to the end, ..."
    if prev is None or prev.cls == "SEP":
        far = nxt == "to" and i + 3 < len(toks) and toks[i + 3].text in ("top", "end", "bottom")
        if nxt in _JUST_AFTER and _side_said_later(toks, i + 2):
            return True  # "right after the crossing, the first door on your left": just after
        if nxt in ("at", "up", "before", "by") and _door_just_placed(before):
            return True  # "the second door on the left, right at the end": where that door is
        return nxt in _ONLY_PLACES or far  # "..., right to the top"; "right at the end": a side
    if nxt == "then":
        return False  # "turn right then left"
    if prev.text in _SIDE_BEFORE or prev.cls in ("VERB", "ORD", "NEXT", "INDEF", "CARD"):
        going = prev.cls == "VERB" and prev.value == "go"  # "go", "drive", "walk", "roll"
        if going and _just_out(before[:-1]):
            return False  # "leave, go right up the corridor": out of a door a way must be chosen
        # "go right up the hall", "drive right down to the end": all the way
        return going and (nxt in ("up", "to") or down_to)
    return True


_FAR_ENDS = frozenset({"end", "top", "bottom"})


def _end_ahead(toks: tuple[Tok, ...], k: int) -> bool:
    """ "go right down the hall to the very end": the clause goes on to the end, so
    "right down" is all the way down, not a turn."""
    for t in toks[k:]:
        if t.pos == "PUNCT" or t.text in ("and", "then"):
            return False
        if t.text in _FAR_ENDS:
            return True
    return False


def _door_just_placed(before: list[Sym]) -> bool:
    """The clause before the separator named a door on a side ("it's the second door on the
    left, ..."): what follows places that door; "up the hall, right at the end" turns."""
    k = len(before) - 1
    while k >= 0 and before[k].cls == "SEP":
        k -= 1
    clause: list[Sym] = []
    while k >= 0 and before[k].cls != "SEP":
        clause.append(before[k])
        k -= 1
    classes = {s.cls for s in clause}
    passed = "PAST" in classes or any(s.cls == "VERB" and s.value == "skip" for s in clause)
    counted = bool(classes & {"ORD", "LAST"}) and not passed  # "go in the second one, right at"
    return "ENTR" in classes and ("SIDE" in classes or counted)


def _just_out(before: list[Sym]) -> bool:
    """The last step said was leaving a room: nothing but separators and fillers since
    ("leave, go right up ..."), or the place left ("out of the kitchen, go right ...")."""
    for k in range(len(before) - 1, -1, -1):
        s = before[k]
        if s.cls == "VERB":
            return s.value == "exit"
        if s.cls in ("OTHER", "ENTR", "PATH") and _left_out_of(before[:k]):
            return True
        if s.cls not in ("SEP", "FILL"):
            return False
    return False


def _left_out_of(before: list[Sym]) -> bool:
    """ "out of the", "out into the", "leave the": the words just before a place name that
    is left."""
    said = [s for s in before[-4:] if s.cls != "FILL" or s.text in ("out", "of", "into")]
    if said and said[-1].cls == "VERB" and said[-1].value == "exit":
        return True  # "leave the room, head right up ...": a way out of the door
    texts = [s.text for s in before[-4:]]
    k = texts.index("out") if "out" in texts else -1
    return k >= 0 and texts[k + 1 : k + 2] in (["of"], ["into"])


_JUST_AFTER = frozenset({"after", "past", "beyond", "before"})


def _into_a_hallway(toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """ "..., right in hall", "right into the side corridor": a turn into a hallway (a place
    to stand is a room or a spot, "right in the corner"), said at the start of a clause."""
    if i > 0 and toks[i - 1].text not in (",", ".", ";", "then", "and"):
        return False
    words = [
        t.text
        for t in toks[i + 1 : i + 6]
        if t.text not in ("the", "a", "this", "that") and t.pos != "ADJ"  # "the big hall"
    ]
    return len(words) >= 2 and words[0] in ("in", "into") and words[1] in lex.path_nouns


def _side_said_later(toks: tuple[Tok, ...], start: int) -> bool:
    """A side word later in the same sentence."""
    for t in toks[start:]:
        if t.text in (".", "!", "?", ";"):
            return False
        if t.text in ("left", "right"):
            return True
    return False


def _counting_aloud(before: list[Sym], sym: Sym) -> bool:
    """A number right after the number before it, a comma or two apart: counting aloud."""
    prev = [s for s in before[-3:] if s.cls != "SEP"]
    if not prev:
        return False
    last = prev[-1]
    counted = last.cls in ("CARD", "FILL") and last.text != sym.text
    return counted and _NUMBER_WORDS.get(last.text, -9) == int(sym.value) - 1  # type: ignore[call-overload]


_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "1": 1, "2": 2}
_NUMBER_WORDS |= {"3": 3, "4": 4, "5": 5, "6": 6, "seven": 7, "eight": 8}


def _labels_an_item(before: list[Sym], toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """A label word and its number opening a sentence ("Step 1 (orientation): ..."): the
    number counts the steps, no doors; "step 2 metres" is a distance."""
    if before and not (before[-1].cls == "SEP" and before[-1].text in _ITEM_ENDS):
        return False
    nxt = toks[i + 1].text if i + 1 < len(toks) else ""
    after = toks[i + 2].text if i + 2 < len(toks) else ""
    number = nxt.isdigit() or nxt in lex.cardinals
    return number and after not in lex.units and after not in lex.entrance_nouns


_ITEM_ENDS = SENTENCE_ENDS | {":"}  # "Route: Step 1 ...": a heading's colon opens an item too


def _list_marker(before: list[Sym], toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """A step number: "2." or "2)" before the next instruction; after a door noun it is
    that door's count ("right door three.")."""
    nxt = toks[i + 1].text if i + 1 < len(toks) else ""
    if nxt not in (".", ")", ":"):
        return False
    if i and toks[i - 1].text in lex.entrance_nouns:
        return False  # "right door three.": the door's count, said last
    after = toks[i + 2].text if i + 2 < len(toks) else ""
    return after not in ("", ".", ",") and not after.isdigit()


_STEP_FILLERS = frozenset({"out", "in", "inside", "outside"})  # "Out, right, ...": a step
_AGREEING = frozenset({"is", "that"})  # "that is right.", besides the lexicon's affirmations


def _is_discourse_right(before: list[Sym], toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """ "Right, go forward and ...", "yeah right.": agreement, not a side. Only before any
    step: "Out, right, follow it" and "Exit room. Right. Follow hallway." turn right."""
    ends = i + 1 >= len(toks) or toks[i + 1].text in (".", "!", ",", "?")
    agrees = before and (before[-1].text in _AGREEING or before[-1].text in lex.affirmations)
    if agrees and before[-1].text != "right" and ends:
        return True
    if any(s.cls not in ("FILL", "SEP") or s.text in _STEP_FILLERS for s in before):
        return False
    if before and not (before[-1].cls == "SEP" or before[-1].text in ("okay", "so")):
        return False
    if i + 1 >= len(toks) or toks[i + 1].text not in (",", "so", "okay", "now", "then", "."):
        return False
    for tok in toks[i + 2 :]:
        if tok.text in lex.fillers or tok.text in lex.separators:
            if tok.text in lex.verbs:
                return True
            continue
        if tok.text in lex.courtesy_words or tok.text in lex.person_words:
            continue  # "Right, son, up the corridor": whom it is said to
        if lex.directions.get(tok.text) in ("left", "right"):
            return False  # "right, then left": two sides
        if tok.text in lex.verbs or tok.base in lex.verbs:
            return True
        # "Right, up the corridor ...", "Right, the door you want is ...": the message opens
        # with "right" as "okay" unless what follows is a count or an opening of its own
        comma = toks[i + 1].text == ","  # "Right. At the end, left.": a side of its own
        return comma and not before and not _counts_on(tok.text, lex)
    return False


def _counts_on(word: str, lex: Lexicon) -> bool:
    """A word that makes "Right, X" a side and its opening ("Right, second door")."""
    counts = lex.ordinals.keys() | lex.cardinals.keys() | lex.next_words | lex.last_words
    nouns = lex.door_nouns | lex.opening_nouns | lex.path_nouns | lex.junction_nouns
    nouns = nouns | lex.wide_words | lex.entrance_nouns | lex.end_words | lex.bend_nouns
    return word in counts or word in nouns or word.isdigit() or word in lex.repeat_words


def _is_sequence_word(before: list[Sym], toks: tuple[Tok, ...], i: int, lex: Lexicon) -> bool:
    """'first' / 'next' that order the steps ("first, turn around") rather than count."""
    at_start = not before or before[-1].cls == "SEP" or before[-1].text in ("okay", "so", "now")
    if not at_start:
        return False
    nxt = toks[i + 1].text if i + 1 < len(toks) else ""
    after = toks[i + 2].text if i + 2 < len(toks) else ""
    if nxt == "turn" and after in ("left", "right", "on", "to"):
        return False  # "first turn on the left" counts
    base = toks[i + 1].base if i + 1 < len(toks) else ""
    verb = nxt in lex.verbs or (nxt not in lex.directions and base in lex.verbs)
    return nxt in _PRONOUNS or nxt == "" or verb


def split_blocks(syms: tuple[Sym, ...]) -> list[list[Sym]]:
    """Command blocks of separator-free symbols, in order (see ``joined_by``)."""
    return [b for _, b in split_blocks_with_joins(syms)]


def split_blocks_with_joins(syms: tuple[Sym, ...]) -> list[tuple[str, list[Sym]]]:
    """Blocks with the separator before each ("and", ",", "then"; "" for none)."""
    blocks: list[tuple[str, list[Sym]]] = [("", [])]
    for s in syms:
        join, cur = blocks[-1]
        if s.cls == "SEP":
            if cur:
                blocks.append((s.text, []))
            elif s.text == "then":
                blocks[-1] = ("then", cur)
            continue
        infinitive = bool(cur) and cur[-1].text == "to"  # "where you want to go"
        landmark = _in_landmark(cur)  # "before you get to the room": one clause
        split = _says_something(cur) and cur[-1].cls != "VERB" and not infinitive
        if s.cls == "VERB" and split and not landmark:
            blocks.append(("", [s]))
            continue
        if s.cls == "SIDE" and cur and cur[-1].cls == "BEND" and _in_landmark(cur):
            cur.append(s)  # "the last door on the left before the hall turns right": its shape
            continue
        if s.cls == "SIDE" and any(x.cls == "SIDE" for x in cur):
            last_side = max(k for k, x in enumerate(cur) if x.cls == "SIDE")
            tail = [x for x in cur[last_side + 1 :] if x.cls in COUNT_CLASSES or x.cls == "FILL"]
            if tail and any(x.cls in COUNT_CLASSES for x in tail):
                start = cur.index(tail[0])
                blocks[-1] = (join, cur[:start])
                blocks.append(("", cur[start:] + [s]))
            else:
                blocks.append(("", [s]))
            continue
        cur.append(s)
    return [(j, b) for j, b in blocks if b]


def _in_landmark(block: list[Sym]) -> bool:
    """After "before" and before its clause's verb."""
    for k in range(len(block) - 1, -1, -1):
        if block[k].cls == "VERB":
            return False
        if block[k].text == "before":
            return True
    return False


def _says_something(block: list[Sym]) -> bool:
    return any(x.cls in CONTENT_CLASSES or x.cls == "VERB" for x in block)
