"""A block that fixes, confirms or contrasts the decision said before it.

"the third door - no, the one before it", "I mean right", "not the last one": the
parser's loop asks these so a correction replaces a step instead of adding one.
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.roles import DECISIONS, corrected_side
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.rcl import SIDES


def confirms(block: list[Sym], got: list[Frame], side: str) -> bool:
    """A verbless decision on the same side right after a correction says it again."""
    if any(s.cls == "VERB" for s in block) or not all(f.action in DECISIONS for f in got):
        return False
    return all(f.direction == side for f in got)


def differs(got: list[Frame], decision: Frame) -> bool:
    """A correction that names another opening than the decision it follows."""
    f = next((g for g in got if g.action in DECISIONS), None)
    if f is None:
        return False
    return (f.action, f.direction, f.count) != (decision.action, decision.direction, decision.count)


_REFERS = frozenset({"that", "it", "this", "last"})


def one_before(block: list[Sym], got: list[Frame], decision: Frame) -> list[Frame]:
    """ "the last door on the right - no, the one before that": one nearer than the
    decision corrected (the 2nd from the end; the 2nd door after "the third")."""
    words = [s.text for s in block]
    k = words.index("before") if "before" in words else -1
    if k < 0 or not _REFERS & set(words[k + 1 : k + 3]) or decision.direction not in SIDES:
        return got
    n = decision.count or 1
    said = tuple(words)
    if decision.action == "last":
        return [Frame("last", decision.direction, n + 1, words=said)]
    if decision.action == "count" and n > 1:
        return [replace(decision, count=n - 1, relative=False, words=said)]
    return got


NEGATIONS = frozenset({"not", "never", "dont"})  # a block with one of these is negated


def corrected(replaced: list[Frame], got: list[Frame]) -> list[Frame]:
    """ "the third door on the left, I mean right": a correction that gives only a side
    keeps the count it corrects. "The first door on the left - no, not that one": the door
    it rejects is passed, so "the next one" said after counts on from it."""
    fixed = corrected_side(replaced, got)
    if fixed is not None:
        return fixed
    chosen = [f for f in replaced if f.action in ("count", "skip") and f.direction and f.count]
    rejected = len(got) == 1 and got[0].action == "note" and _points(got[0])
    if chosen and rejected and not got[0].count:
        return [*got, replace(chosen[-1], action="skip", relative=False)]
    return got


def _points(f: Frame) -> bool:
    """The frame only points at the opening just said ("not that one", "not this")."""
    words = set(f.words)
    return bool(words & {"that", "this", "it"}) and bool(words & NEGATIONS)


def contrasts(block: list[Sym], got: list[Frame]) -> bool:
    """After a decision, a negated mention of another opening ("not the last one", "don't
    go to the last one on the left") says which one is *not* meant: no step of its own.
    Before any decision the same words pass openings ("don't take the first left, take
    the second")."""
    texts = {s.text for s in block}
    words = [s.text for s in block if s.cls != "SEP"]
    trailing_no = words[-1:] == ["no"]  # "the door at left no": a learner's "not the left one"
    other = bool(texts & {"is", "are"}) and bool(texts & _OTHER_ROOM)  # "... is a different room"
    if not texts & NEGATIONS and not trailing_no and not other:
        return False
    return all(f.action in ("skip", "last", "count", "note", "end_turn") for f in got)


_OTHER_ROOM = frozenset({"different", "wrong", "another"})


def names_the_other(block: list[Sym], got: list[Frame], decided: Frame) -> bool:
    """After a door on one side is chosen, "the left one is music" names the door across:
    which one it is *not*, no second step."""
    if len(got) != 1 or got[0].action != "count" or got[0].count not in (None, 1):
        return False
    other = got[0].direction not in (None, decided.direction) and decided.action == "count"
    texts = [s.text for s in block]
    named = "is" in texts and any(s.cls == "OTHER" for s in block[texts.index("is") + 1 :])
    across = "one" in texts[: texts.index("is")] if named else False  # "the left one", no noun
    return other and named and across and not any(s.cls == "VERB" for s in block)


_REJECTING = frozenset({"not", "nope", "no", "it", "that", "this", "is", "one", "s"})


def rejects_it(block: list[Sym]) -> bool:
    """ "that's not it", "nope, not this": the opening just said is not the one, in no more
    words than that (the block gives no frame of its own)."""
    texts = {s.text for s in block if s.cls != "SEP"}
    return bool(texts) and texts <= _REJECTING and bool(texts & {"it", "that", "this"})


_BARE_REFUSAL = NEGATIONS | {"do", "take", "enter", "go", "in", "inside", "into", "use", "choose"}


def not_that_one(got: list[Frame], prev: Frame) -> bool:
    """ "don't go down it", "don't take that one" right after an opening is placed: that
    opening is passed, not entered."""
    if prev.action != "count" or not prev.direction or prev.count not in (None, 1):
        return False
    words = set(got[0].words) if len(got) == 1 else set()
    pointed = bool(words & {"it", "that", "this", "there"})  # the opening just said, no other
    pointed = pointed and not words & {"all", "way", "end", "till", "miss", "door", "room"}
    pointed = pointed or bool(words) and words <= _BARE_REFUSAL  # "..., don't take."
    return (
        pointed
        and got[0].action in ("skip", "note")
        and not got[0].count
        and got[0].direction in (None, prev.direction)  # "nope, not that one" (its side known)
    )


_IT = frozenset({"it", "that", "this", "one", "by"})
_SOFTENING = frozenset({"just", "please", "you", "will", "can", "should", "simply", "then"})


def passes_it(block: list[Sym], prev: Frame) -> bool:
    """ "the first door on your left, leave it", "one door on the right, pass it!": a door
    just said and then let go by with a pronoun, or with a verb of passing alone ("...,
    skip."), is passed, the same as "don't take it"; said to the robot too ("..., you pass
    it", "you can ignore it")."""
    one = prev.kind is None and "one" in prev.words  # "the one on the right, ignore it"
    opening = prev.kind in ("door", "opening") or one
    if prev.action != "count" or not prev.direction or not opening:
        return False
    said = [s for s in block if s.cls not in ("SEP", "OTHER") and s.text not in _SOFTENING]
    if not said or said[0].cls != "VERB":
        return False
    rest = {s.text for s in said[1:]}
    if said[0].value == "skip" and not rest and not any(s.cls == "OTHER" for s in block):
        return True  # "the door on the left, ignore (you must)": the verb alone lets it go
    letting_go = said[0].value == "skip" or said[0].text == "leave"
    return letting_go and bool(rest) and rest <= _IT and bool(rest & {"it", "that", "this"})


def corrects(block: list[Sym], lex: Lexicon) -> bool:
    """ "I mean ...", "sorry, ...", "eh no sorry, ...": this block replaces the one before."""
    words = tuple(s.text for s in block)
    while words and words[0] in lex.hesitations:
        words = words[1:]
    return any(words[: len(p)] == p for p in lex.correction_prefixes)
