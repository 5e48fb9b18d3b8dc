"""Clause roles: what each sentence of a set of directions *does*, before its words are read.

People do more than instruct. They frame ("here's how you get there:"), are polite
("cheers, much appreciated"), describe ("there are three doors on the right"),
restate ("take the second right, which is the one at the end"), warn ("if you get to
the stairs you've gone too far") and name places ("this is the front door"). Only
instructions, and descriptions that decide something, become RCL; the rest must
neither move the robot nor start a question. The roles are read from word classes
(the lexicon's) and the sentence's shape, never from whole memorised sentences:

* ``guard``: a condition whose consequence is a warning or a recovery ("if you reach
  the stairs you have gone too far", "if you hit a dead end, come back"). A careful
  person does not act on it; dropped whole.
* ``courtesy``: a block with nothing about the route in it (greetings, thanks,
  framing, sign-offs). It gives no frame and is never asked about.
* ``restatement``: a block that opens with a restating marker ("which is", "the one",
  "that is") right after a decision in the same sentence. It describes that decision;
  it adds no second count (see ``restates``).
"""

from __future__ import annotations

from dataclasses import replace

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.names import LEAD_FILLERS
from nlnav_cli.language.text.lexicon import Lexicon, Phrase
from nlnav_cli.language.text.nlp import Tok
from nlnav_cli.language.text.normalize import SENTENCE_ENDS
from nlnav_cli.language.text.phrase_index import by_first_word

# Word classes that say something about the route: a sentence without any is courtesy.
ROUTE_CLASSES = frozenset(
    {"SIDE", "DIR", "ORD", "ENTR", "PATH", "END", "NEXT", "LAST", "VERB", "UNIT", "NUM"}
    | {"BADNUM", "START", "PAST", "REPEAT", "MULT", "BEND", "JUNC"}
)
DECISIONS = frozenset({"count", "end_turn", "last", "turn"})
ROUTE_ACTIONS = frozenset(
    {"count", "turn", "end_turn", "last", "down_hall", "skip", "mention", "turn_around", "move"}
)  # what steers the robot along a route
_NOT = frozenset({"not", "dont", "never"})


def sentences(syms: tuple[Sym, ...]) -> list[list[Sym]]:
    """The symbol stream cut after each sentence end, the end mark kept with its sentence."""
    out: list[list[Sym]] = [[]]
    for s in syms:
        out[-1].append(s)
        if s.cls == "SEP" and s.text in SENTENCE_ENDS:
            out.append([])
    return [s for s in out if s]


def _contains(words: list[str], phrases: tuple[Phrase, ...]) -> bool:
    index = by_first_word(phrases)
    if index is not None:
        return any(
            tuple(words[k : k + len(p)]) == p for k, w in enumerate(words) for p in index.get(w, ())
        )
    for p in phrases:
        n = len(p)
        if any(tuple(words[k : k + n]) == p for k in range(len(words) - n + 1)):
            return True
    return False


def _lead(words: list[str]) -> list[str]:
    k = 0
    while k < len(words) and (words[k] in LEAD_FILLERS or not words[k].isalnum()):
        k += 1
    return words[k:]


def _clauses(sentence: list[Sym]) -> list[list[Sym]]:
    """A sentence cut at its commas (the comma kept with the clause before it)."""
    out: list[list[Sym]] = [[]]
    for s in sentence:
        out[-1].append(s)
        if s.cls == "SEP" and s.text == ",":
            out.append([])
    return [c for c in out if c]


def is_conditional(sentence: list[Sym], lex: Lexicon) -> bool:
    lead = _lead([s.text for s in sentence])
    return any(tuple(lead[: len(p)]) == p for p in lex.condition_openers)


def is_guard(sentence: list[Sym], lex: Lexicon) -> bool:
    """A condition whose consequence is a warning or a recovery, not a step of the route."""
    words = [s.text for s in sentence]
    warns = _contains(words, lex.guard_phrases) or _contains(words, lex.recovery_phrases)
    return warns and is_conditional(sentence, lex)


def is_courtesy(block: list[Sym]) -> bool:
    """Nothing about the route (greetings, thanks, framing, sign-offs): never asked about."""
    return not any(s.cls in ROUTE_CLASSES for s in block)


def drop_guards(syms: tuple[Sym, ...], lex: Lexicon) -> tuple[Sym, ...]:
    """The symbols without the guards.

    A conditional warning is dropped whole; outside a condition only the clause that
    warns ("don't go too far, take the first left") goes, and a check with its condition
    ("if you see the plant, you're on track")."""
    kept: list[Sym] = []
    for sentence in sentences(syms):
        if is_guard(sentence, lex):
            kept.extend(s for s in sentence[-1:] if s.cls == "SEP")  # keep the sentence break
            continue
        clauses = _clauses(sentence)
        checked = _check_clauses(clauses, lex)
        for k, clause in enumerate(clauses):
            if k in checked or _contains([s.text for s in clause], lex.guard_phrases):
                kept.extend(s for s in clause[-1:] if s.cls == "SEP")
            else:
                kept.extend(clause)
    return tuple(kept)


_NAMING = frozenset({"this", "that", "it", "called", "named"})  # "once in, this is the den"


_CHECK_CONDITIONS = frozenset({"if", "when", "once", "while", "whenever"})


def _check_clauses(clauses: list[list[Sym]], lex: Lexicon) -> range:
    """The clauses of a check: the one saying it holds ("you're on track", "you're right")
    and its condition, and what lies between ("if you see the plant, you're on track,
    take the next left" keeps only the last). Said as words, "right" in "you're right if
    you've passed one door" turns the robot."""
    words = [[s.text for s in c] for c in clauses]
    says = next((k for k, w in enumerate(words) if _contains(w, lex.check_phrases)), None)
    when = next((k for k, w in enumerate(words) if _CHECK_CONDITIONS & set(w)), None)
    if says is None or when is None:
        return range(0)
    return range(min(says, when), max(says, when) + 1)


def drop_arrival_views(syms: tuple[Sym, ...], lex: Lexicon) -> tuple[Sym, ...]:
    """The symbols without what the robot will find once inside the room it was sent to.

    "First door on the right. Once you're in, the corridor is behind you": after a door was
    entered, a sentence that opens by being inside, with no verb of its own and no name,
    describes the arrival; read as words, "the corridor is behind you" turns the robot."""
    kept: list[Sym] = []
    entered = False
    for sentence in sentences(syms):
        lead = _lead([s.text for s in sentence])
        views = entered and any(tuple(lead[: len(p)]) == p for p in lex.arrival_view_openers)
        acts = any(s.cls == "VERB" for s in sentence) or _NAMING & set(lead)
        if views and not acts:
            kept.extend(s for s in sentence[-1:] if s.cls == "SEP")  # keep the sentence break
            continue
        kept.extend(sentence)
        entered = entered or any(s.cls == "ENTR" for s in sentence)
    return tuple(kept)


_THIS_HERE = frozenset({"this", "that", "these", "those", "here", "there", "it", "its"})
_TO_BE = frozenset({"be", "lie", "sit", "locate", "situate"})  # "is", "lies", "is located"
_FACING = frozenset({"around", "forward", "back"})  # "the door is behind you": the start
_HAS = frozenset({"have", "contain", "hold"})  # "the hall has three doors on the left"
_NOUN_PHRASE = frozenset({"DET", "NOUN", "PROPN", "ADJ"})
_PICKS = frozenset({"SIDE", "ORD", "LAST", "NEXT", "END", "NUM"})  # which opening, or where


def _describes_a_place(sentence: list[Sym], toks: tuple[Tok, ...], lex: Lexicon) -> bool:
    """ "The staff room is the small room at the very end of the hall, on the left": a
    sentence whose subject is a place (not the robot, not "this", not an opening picked by
    side or count: "last door on the right is the lab" decides) and whose verb is "to be"
    or "to lie", or whose subject is the hall and whose verb is "to have" ("this corridor
    has five rooms on each side"), with no verb of moving and nothing of the start pose."""
    if any(s.cls in ("VERB", "START") or s.cls == "DIR" and s.value in _FACING for s in sentence):
        return False
    words = [s.text for s in sentence]
    lead = [s for s in sentence[len(words) - len(_lead(words)) :] if s.text.isalnum()]
    if not lead or toks[lead[0].index].pos not in _NOUN_PHRASE:
        return False
    second = toks[lead[1].index].pos if len(lead) > 1 else ""
    if lead[0].text in _THIS_HERE and second != "NOUN":
        return False  # "this is the kitchen" names; "this corridor has ..." describes
    be = next((j for j, s in enumerate(lead) if _is_or_has(toks[s.index])), None)
    if not be or any(s.cls in _PICKS for s in lead[:be]):
        return False
    nouns = [s.text for s in lead[:be] if toks[s.index].pos in ("NOUN", "PROPN")]
    if not nouns:
        return False
    if nouns[0] in lex.path_nouns:  # "this corridor has five rooms on each side"
        return toks[lead[be].index].lemma in _HAS
    return toks[lead[be].index].lemma in _TO_BE


def _is_or_has(t: Tok) -> bool:
    return t.lemma in _TO_BE | _HAS and t.pos != "NOUN"


def _decides(sentence: list[Sym]) -> bool:
    """An instruction that chooses an opening: a verb, a side and which one (a count, or
    one door: "count the doors on the left" chooses none)."""
    classes = {s.cls for s in sentence}
    one_door = any(s.cls == "ENTR" and not s.plural for s in sentence)
    return {"VERB", "SIDE"} <= classes and (bool(classes & {"ORD", "LAST", "NEXT"}) or one_door)


def drop_goal_descriptions(
    syms: tuple[Sym, ...], toks: tuple[Tok, ...], lex: Lexicon
) -> tuple[Sym, ...]:
    """The symbols without the description of the goal that opens the directions.

    People who name the goal first say where it is before they say how to get there: "The
    staff room is the small room at the very end of the hall, on its left side. Drive out,
    turn right and take the last door on your left." Read as words, the first sentence is a
    second route ("the end ... left"). It is dropped only when the instructions after it
    choose an opening themselves; on its own, or before a way with no choice, it decides."""
    said = sentences(syms)
    first = next((k for k, s in enumerate(said) if any(x.cls == "VERB" for x in s)), len(said))
    described = [k for k in range(first) if _describes_a_place(said[k], toks, lex)]
    if not described or not any(_decides(s) for s in said[first:]):
        return syms
    kept: list[Sym] = []
    for k, sentence in enumerate(said):
        kept.extend([s for s in sentence[-1:] if s.cls == "SEP"] if k in described else sentence)
    return tuple(kept)


def opens_restatement(block: list[Sym], lex: Lexicon) -> bool:
    words = _lead([s.text for s in block])
    return any(tuple(words[: len(p)]) == p for p in lex.restatement_openers)


_STEPS = DECISIONS | {"skip", "mention", "bend", "cross", "down_hall", "move", "exit", "enter"}
_STEPS |= {"turn_around", "stop", "save", "goto"}


def corrected_side(replaced: list[Frame], got: list[Frame]) -> list[Frame] | None:
    """ "the third door on the left, I mean right": only a side, so the count it corrects
    stays and the side changes. None when the correction says more than a side."""
    if len(got) != 1 or got[0].action != "turn" or not got[0].bare:
        return None
    counted = [f for f in replaced if f.action in ("count", "last") and f.direction]
    if not counted:
        return None
    return [replace(counted[-1], direction=got[0].direction, words=got[0].words)]


def tidy_route(frames: list[Frame], where: list[tuple[int, str]]) -> list[Frame]:
    """The route as one decision per opening: what is said again is said once.

    * A count with no side ("the closest one") whose sentence names the side elsewhere
      ("..., on the left-hand side") is not a question: the sided count carries it.
    * The same decision said again in a later block, not as a next step ("third door on
      the right. Yes, the third door on the right"), is one decision. A first opening said
      again counts once when it is said in a sentence of its own after a door (the robot
      is in the room then: a second door would need a way out first): "The first door on
      the right. First door, right side." ("First left. First left." is two turns.) A
      negated pass between them ("not the one on the right") is part of the description,
      and so is going in between ("the fourth one, go in there. Yeah, fourth.").
    * Passing or mentioning openings after the last decision, when nothing follows
      ("the first door on the right; you'll pass one on the left first, ignore it"),
      describes the way to it: no step of its own.
    """
    out = list(frames)
    for k, f in enumerate(out):  # "turn yourself and exit the room", "turn into it, left"
        after = [g for g in out[k + 1 :] if g.action != "note"]
        sideless = f.action == "turn" and f.problem == "missing_side"
        side_next = bool(after) and after[0].action == "turn" and after[0].bare
        side_next = side_next and after[0].direction in ("left", "right")  # "turn into it, left"
        if sideless and after and (after[0].action == "exit" or side_next):
            out[k] = replace(f, action="note", problem=None)
    chose = ("count", "last")
    sided = {where[k][0] for k, f in enumerate(out) if f.action in chose and f.direction}
    for k, f in enumerate(out):
        if f.problem == "missing_side" and where[k][0] in sided:
            out[k] = replace(f, action="note", problem=None)
        chosen = k > 0 and out[k - 1].action in ("count", "last") and out[k - 1].direction
        if f.problem == "missing_side" and f.action == "turn" and chosen:
            out[k] = replace(f, action="note", problem=None)  # "the last door on the left... turn!"
    last: tuple[int, Frame] | None = None
    summary = False
    for k, f in enumerate(out):
        if f.problem or f.action not in _STEPS or f.kind == "label":
            continue  # a room's name said between ("... on the right. Staff room. The right.")
        if f.action in ("count", "last") and last is not None and _same(last[1], f):
            joined = where[k][1] in ("then", "and") and not (summary and not f.bare)
            again = joined or "again" in f.words or f.repeat > 1
            later = where[k][0] > where[last[0]][0]  # in a sentence of its own
            into_room = last[1].kind == "door"  # a second door needs a way out first
            into_room = into_room and f.kind in (None, last[1].kind)  # not "right. The door on"
            if not again and ((f.count or 1) > 1 or f.action == "last" or later and into_room):
                if summary and not f.bare:
                    # "Second door on the right. Go up and take the second door": the summary
                    # said first is the note; the way there is said with the later one
                    out[last[0]] = replace(last[1], action="note")
                    last, summary = (k, f), False
                else:
                    out[k] = replace(f, action="note")  # said again, not a next step
                continue
        if f.action in ("count", "last") and last is not None and _two_names(last[1], f):
            again = where[k][1] in ("then", "and") or "again" in f.words
            if not again:  # "fourth door on the left. Second-last on that side.": one door
                keep_new = last[1].bare and not f.bare
                out[last[0] if keep_new else k] = replace(last[1] if keep_new else f, action="note")
                if keep_new:
                    last = (k, f)
                continue
        if f.action == "skip" and last is not None and _NOT & set(f.words):
            continue  # "first on the left. Not the one on the right. First on the left."
        if f.action == "enter" and last is not None:
            continue  # "the last door on the left. Enter. Yes, the very last one."
        entering = f.action == "count" and f.refers and f.count is None
        if entering and last is not None and f.direction in (None, last[1].direction):
            continue  # "the fourth one, go in there. Yeah, fourth.": into the one decided
        affirms = f.action == "turn" and f.bare and last is not None and where[k][1] != "then"
        if affirms and last[1].action in ("count", "last") and last[1].direction == f.direction:
            out[k] = replace(f, action="note")  # "first door on the right. Right side."
            continue
        drive = f.action in ("down_hall", "move") and f.destination in (None, "hallway")
        if last is not None and summary and drive:
            continue  # the summary said first, then "go up the corridor and take ..."
        summary = f.action in ("count", "last") and f.bare and not any(
            g.action in _STEPS for g in out[:k]
        )  # a bare decision said first, before any step: what the rest explains
        last = (k, f) if f.action in DECISIONS else None
    for k, f in enumerate(out):  # "that's the last room on the left. Go up and take the fifth"
        before = [j for j in range(k) if out[j].action in DECISIONS | _MOVES_ON]
        if f.action in ("count", "last") and not f.bare and before:
            j = before[-1]
            if out[j].bare and _two_names(out[j], f) and where[j][0] < where[k][0]:
                out[j] = replace(out[j], action="note")
    decisions = [k for k, f in enumerate(out) if f.action in DECISIONS and not f.problem]
    if decisions:
        for k in range(decisions[-1] + 1, len(out)):
            entered = any(g.action == "enter" or g.refers for g in out[k + 1 :])
            if out[k].action == "mention" and entered:
                continue  # "..., there is a big opening on the left. You enter.": that one
            if out[k].action in ("skip", "mention"):
                out[k] = replace(out[k], action="note")
    return out


_MOVES_ON = frozenset({"exit", "enter", "cross", "bend", "turn_around"})


def _two_names(a: Frame, b: Frame) -> bool:
    """One opening named two ways: by its count from here and by its place from the end
    ("the fourth door on your left, the one before the last"), on the same side."""
    if {a.action, b.action} != {"count", "last"} or b.direction not in (None, a.direction):
        return False
    counted = a if a.action == "count" else b
    return counted.count is not None and not counted.relative


def _same(a: Frame, b: Frame) -> bool:
    """The same opening named twice; a bare "next one" after it is the one after."""
    if (a.action, a.direction, a.count or 1) != (b.action, b.direction, b.count or 1):
        return False
    if "hall" in (a.kind, b.kind) and a.kind != b.kind:
        return False  # "the crossroads, left, door on your left": a hallway, then a door
    return not b.relative or b.loose
