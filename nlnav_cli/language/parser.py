"""English directions to frames and an RCL queue: the language layer's one entry point.

Pipeline: normalise (``normalize``), tag with spaCy (``nlp``), give each token
its lexicon role and split into command blocks (``blocks``), one or two
frames per block (``frames``), and the route rules that turn frames into RCL
(``to_rcl``). ``parse`` never raises: any text gives a ``ParseResult``, with
``understood`` false and the words it could not use in ``unknown`` when it
cannot act on them.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, replace
from typing import Any

from nlnav_cli.language.blocks import Sym, split_blocks_with_joins, symbolize
from nlnav_cli.language.frames import Frame, block_frames, furniture_passed, said_wide
from nlnav_cli.language.joins import PASS, continues_skip, merge_blocks
from nlnav_cli.language.landmarks import landmark_places, landmarks_in, weigh_landmarks
from nlnav_cli.language.lexicon import Lexicon, load_lexicon
from nlnav_cli.language.names import LEAD_FILLERS, place_name
from nlnav_cli.language.nlp import Tok, analyse, real_words, stop_words
from nlnav_cli.language.normalize import normalize
from nlnav_cli.language.roles import (
    DECISIONS,
    ROUTE_ACTIONS,
    ROUTE_CLASSES,
    corrected_side,
    drop_guards,
    is_courtesy,
    opens_restatement,
    tidy_route,
)
from nlnav_cli.language.route_tidy import (
    door_to_leave_by,
    enter_named_rooms,
    entered_list_end,
    labels_at_the_end,
    name_where_it_ends,
    overview_first,
    share_list_side,
)
from nlnav_cli.language.to_rcl import frames_to_rcl
from nlnav_cli.messages import ordinal, say
from nlnav_cli.rcl import SIDES, Command, queue_to_json

# spaCy tags of words that carry meaning; anything else (determiners,
# prepositions, pronouns, particles, punctuation) is never "not understood".
CONTENT_POS = frozenset({"NOUN", "PROPN", "VERB", "ADJ", "ADV", "NUM", "X", "INTJ", ""})
_PLACEABLE = frozenset({"VERB", "SIDE", "ENTR", "PATH", "ORD", "CARD", "END", "LAST", "NEXT"})


@dataclass(frozen=True)
class ParseResult:
    """What a sentence meant: its frames, the queue, and what could not be used."""

    text: str
    normalized: str
    frames: tuple[Frame, ...]
    rcl: tuple[Command, ...]
    understood: bool
    unknown: tuple[str, ...]
    notes: tuple[str, ...] = ()
    courtesy: bool = False  # only thanks, greetings, sign-offs: nothing to do, nothing to ask
    persons: tuple[str, ...] = ()  # go-to destinations that are people ("Where is Miguel?")
    landmarks: tuple[str, ...] = ()  # unknown landmarks the route does not need: said back
    small_talk: bool = False  # "how is your day going?": a question with nothing of a route

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "normalized": self.normalized,
            "frames": [f.to_json() for f in self.frames],
            "rcl": queue_to_json(self.rcl),
            "understood": self.understood,
            "unknown": list(self.unknown),
            "notes": list(self.notes),
            "courtesy": self.courtesy,
            "persons": list(self.persons),
            "landmarks": list(self.landmarks),
            "small_talk": self.small_talk,
        }


def parse(
    text: str, *, known_places: Iterable[str] = (), lexicon: Lexicon | None = None
) -> ParseResult:
    """Parse one line of directions. Never raises; bounded by the lexicon's ``max_chars``."""
    lex = lexicon or load_lexicon()
    text = text if isinstance(text, str) else str(text)
    norm = normalize(text, lex, stop_words(), real_words())
    toks = analyse(norm.words)
    return parse_tokens(text, toks, lex, frozenset(p.lower() for p in known_places), norm.truncated)


def parse_many(
    texts: Iterable[str],
    *,
    known_places: Iterable[str] = (),
    lexicon: Lexicon | None = None,
    batch_size: int = 256,
) -> list[ParseResult]:
    """``parse`` for many lines at once: one batched spaCy pass (``nlp.pipe``), then the
    same per-sentence code. Same results as calling ``parse`` on each, several times faster."""
    from spacy.tokens import Doc

    from nlnav_cli.language.nlp import get_nlp

    lex = lexicon or load_lexicon()
    known = frozenset(p.lower() for p in known_places)
    raw = [t if isinstance(t, str) else str(t) for t in texts]
    norms = [normalize(t, lex, stop_words(), real_words()) for t in raw]
    nlp = get_nlp()
    docs = (Doc(nlp.vocab, words=list(n.words)) for n in norms if n.words)
    tagged = iter(nlp.pipe(docs, batch_size=batch_size))
    out = []
    for text, norm in zip(raw, norms, strict=True):
        doc = next(tagged) if norm.words else ()
        toks = tuple(Tok(t.text, t.lemma_.lower(), t.pos_, t.dep_, t.head.i) for t in doc)
        out.append(parse_tokens(text, toks, lex, known, norm.truncated))
    return out


def parse_tokens(
    text: str,
    toks: tuple[Tok, ...],
    lex: Lexicon,
    known: frozenset[str] = frozenset(),
    truncated: bool = False,
) -> ParseResult:
    """The part after the model, on plain tokens (tests build these by hand)."""
    all_syms = symbolize(toks, lex)
    syms = drop_guards(all_syms, lex)
    frames: list[Frame] = []
    unknown: list[str] = []
    stops = stop_words()
    blocks = merge_blocks(split_blocks_with_joins(syms))
    starts: list[int] = []  # where each block's frames began, for corrections
    correcting = False
    sentence_start = 0  # index in ``frames`` where the current sentence began
    sentence = 0
    where: list[tuple[int, str]] = []  # per frame: its sentence and the join before its block
    negated_before = False
    dangling = False  # the block before ended in its negation ("at the end do not")
    bare_name: str | None = None  # "Kitchen." before "Remember it."
    marks: list[tuple[int, str, list[Frame]]] = []  # landmarks nobody taught: (frame, words)
    marked = False  # the block before named one
    continued: set[int] = set()  # frames passed only because a list of passes went on
    fixed_before: str | None = None  # the side of a decision the block before corrected
    for k, (join, block) in enumerate(blocks):
        if join in SENTENCE_JOINS:
            sentence_start = len(frames)
            sentence += 1
        side_hint = next((f.direction for f in reversed(frames) if f.direction in SIDES), None)
        body = [PASS, *block] if continues_skip(join, block, frames) else block
        if body is not block:
            continued.add(len(frames))
        thing = "ENTR" not in {s.cls for s in block} and furniture_passed([PASS, *block], lex)
        if body is not block and thing:
            body = block  # "past office 2's door and the plant": a landmark of the list, no pass
        negated = bool(_NOT & {s.text for s in block})
        carried = join in ("and", "or") or dangling and join == ""  # "at the end don't | go in"
        if negated_before and carried and not negated and not _INSTEAD & {s.text for s in block}:
            body, negated = [*body, _NOT_SYM], True  # "don't go to the end and turn left"
        negated_before = negated
        dangling = bool(block) and block[-1].text in _NOT
        got = block_frames(body, lex, known, side_hint=side_hint)
        where_it_is = _locates(block) or _how_far(block)
        if (
            got
            and where_it_is
            and all(f.action in ("move", "down_hall") for f in got)
            and any(f.action in DECISIONS for f in frames[sentence_start:])
        ):
            got = [replace(f, action="note") for f in got]  # "first door on the right, just ahead"
        if not got and _points_at_it(block, lex) and frames and frames[-1].action == "mention":
            # "there's a door on your right. That's it.": the one just described
            frames[-1] = replace(frames[-1], action="count", count=None, relative=True)
        wide_said = not got and bool(frames) and said_wide(block, lex)
        if wide_said:  # "then a big opening on the left, without door": that one is wide
            counts = [j for j, f in enumerate(frames) if f.action in DECISIONS | {"mention"}]
            if counts and frames[counts[-1]].action in ("count", "mention"):
                frames[counts[-1]] = replace(frames[counts[-1]], kind="wide")
            elif frames[-1].action == "turn" and frames[-1].direction in SIDES:
                turn = frames[-1]  # "Left. Big opening.": the turn is into the wide one
                frames[-1] = replace(turn, action="count", count=1, relative=True, kind="wide")
        label = None if got else _label(block, lex)
        if label is not None:  # the goal's name: at the end it names where the route ends
            said = tuple(s.text for s in block)
            ends = any(f.action in DECISIONS for f in frames)
            got = [Frame("save" if ends else "note", destination=label, kind="label", words=said)]
        naming = any(f.action in ("save", "goto") for f in got)
        decided = [f for f in frames[sentence_start:] if f.action in DECISIONS and not naming]
        earlier = [f for f in frames if f.action in DECISIONS and not naming]
        counted = [f for f in earlier if f.action == "count"]
        joins_hall = _joins_the_hall(frames, decided[-1]) if decided else False
        fixing = correcting or _corrects(block, lex)  # "no, sorry, it's the first door": a fix
        asks_nothing = wide_said
        fixed_side = fixed_before if got and not fixing else None
        fixed_before = None
        dash_fix = join in _DASHES and bool(frames) and corrected_side(frames[-1:], got) is not None
        if dash_fix and frames[-1].direction != got[0].direction:
            frames[-1] = corrected_side(frames[-1:], got)[0]  # "third door on the right - left!"
            got, asks_nothing = [], True
        elif got and fixing and decided and _differs(got, decided[-1]):
            got = _one_before(block, got, decided[-1])  # "the last door - no, the one before it"
            fixed_before = next((f.direction for f in got if f.action in DECISIONS), None)
        elif got and fixed_side and join in SENTENCE_JOINS and _confirms(block, got, fixed_side):
            got = [replace(f, action="note") for f in got]  # "... the one before it. Fourth door."
        elif got and decided and not joins_hall and join != "then" and _restates(
            block, got, decided[-1], lex
        ):  # "then" says the next step ("take the turning, then it's the door on the left")
            got = [replace(f, action="note") for f in got]  # "..., which is the last one"
        elif (
            got
            and earlier
            and not joins_hall
            and join != "then"
            and earlier[-1].action in ("count", "last")
            and (
                _restates(
                    block, got, earlier[-1], lex, True
                )  # "... door. The one before the last."
            )
        ):
            got = [replace(f, action="note") for f in got]
        elif got and counted and _names_the_other(block, got, counted[-1]):
            got = [replace(f, action="note") for f in got]  # "..., the left one is music"
        elif got and earlier and _contrasts(block, got):
            got = [replace(f, action="note") for f in got]  # "the fourth door, not the last one"
        elif got and _describes(block, got):
            got = [replace(f, action="note") for f in got]  # "it's a dead end", "it's long"
        steps = [f for f in frames if f.action not in ("note", "mention")]
        if got and steps and steps[-1].action == "goto" and _goes_there(block, got):
            got = [replace(f, action="note") for f in got]  # "... the doctor's room. Go there."
        named = _names_it(block, lex)
        if named and bare_name is not None:
            got = [Frame("save", destination=bare_name, words=tuple(s.text for s in block))]
        bare_name = _bare_name(block, got, lex)
        moved = [f for f in steps if not (f.action == "skip" and not f.count)]
        if got and got[0].destination == "after" and _crossed_since_turn(moved):
            got = got[1:] or [replace(got[0], action="note")]  # "... across it. After the crossing"
        if got and got[0].action == "bend" and steps and _same_corner(block, got[0], steps[-1]):
            last = steps[-1]  # "to the next corner, and round it to the right": its side
            if last.action == "bend" and last.direction is None and got[0].direction:
                k = max(j for j, f in enumerate(frames) if f is last)
                frames[k] = replace(last, direction=got[0].direction)
            got = got[1:] or [replace(got[0], action="note")]  # "after the bend": the same one
        if got and frames and negated and _not_that_one(got, frames[-1]):
            last = frames[-1]  # "a little corridor on the right, don't go down it": passed
            frames[-1] = (
                replace(last, action="cross", direction="forward")
                if last.kind == "hall"
                else replace(last, action="skip", relative=True)
            )
            got = [replace(f, action="note") for f in got]
        if got and frames and _places_the_last(block, got, frames[-1], where[-1][0] == sentence):
            got = [replace(f, action="note") for f in got]  # "..., in the corner where it turns"
        if (
            got
            and got[0].action == "turn_around"
            and frames
            and _back_after_turn(block, join, frames[-1], where[-1][0] == sentence)
        ):
            got = got[1:] or [replace(got[0], action="note")]  # "turn right, back towards X"
        if got and steps and steps[-1].action == "bend" and _turns_with_it(got):
            got = [replace(f, action="note", problem=None) for f in got]  # "turn with it"
        if frames and got and _explains_goto(join, block, frames[-1], known, got):
            frames[-1] = replace(frames[-1], action="note", kind="way_there")  # the way follows
        correcting = fixing
        if got and correcting and got[0].kind == "label":
            got = []  # "... down to spawn, I mean the front door": the place, not a new step
        if got and correcting and starts:
            start = starts.pop()
            got = _corrected(frames[start:], got)
            frames, where = frames[:start], where[:start]  # "back out, I mean turn around"
        if got and frames and _same_turn(join, block, frames[-1], got[0]):
            frames.pop()  # "turn right at the second right": one command
            where.pop()
        if got and got[0].kind != "label":  # a name said between is not what a correction fixes
            correcting = False
            starts.append(len(frames))
        frames.extend(got)
        where.extend((sentence, join) for _ in got)
        labels_next = k + 1 < len(blocks) and blocks[k + 1][0] in (":", "-")
        asks = not is_courtesy(block) or _unknown_verb(join, block, toks, lex)
        steered = DECISIONS | {"bend", "cross", "down_hall"}  # "take the bend, not the door"
        asks = asks and not (negated and any(f.action in steered for f in frames))
        placed = _locates(block) or _apposition(block)  # where or what the opening just chosen is
        listed = marked and join == "and" and not got and _only_nouns(block, toks)
        if listed:  # "past the kitchen and the bathroom": a second landmark of the same kind
            marks.append((marks[-1][0], " ".join(s.text for s in block), marks[-1][2]))
        elif (
            not got
            and asks
            and not asks_nothing
            and not labels_next
            and not (
                _narration(block, lex) or placed and any(f.action in DECISIONS for f in frames)
            )
        ):
            unknown.extend(_unplaced(block, toks, lex, stops))
        marked = listed
        if got:  # "the first left after the bathroom"
            found = landmarks_in(body, toks, known, lex)  # with the "pass" a list item carries on
            marks.extend((len(frames) - len(got), m, got) for m in found)
            marked = bool(found)
    frames = entered_list_end(frames, continued)
    frames = door_to_leave_by(frames)
    frames = share_list_side(frames, where)
    frames = overview_first(frames, where)
    marks = [(at, words, frames[at : at + len(got)]) for at, words, got in marks]
    frames = tidy_route(frames, where)
    frames = labels_at_the_end(frames)
    frames = name_where_it_ends(frames)
    asked, checks = weigh_landmarks(marks, frames, where, lex)
    unknown.extend(asked)
    frames = enter_named_rooms(frames, known)
    frames = landmark_places(frames, known, lex)
    rcl = frames_to_rcl(frames, lex.max_commands, lex.route_rules)
    if not rcl:  # a name said with no way there is not a label of anything
        frames = [f for f in frames if not (f.kind == "label" and f.action == "note")]
    small_talk = _small_talk(all_syms, frames, lex)
    if small_talk:  # never drive on "how is your day going?"
        rcl, frames, unknown = (), [], []
    courtesy = not rcl and _all_courtesy(all_syms, toks, lex)
    if not rcl and not unknown and not courtesy:  # nothing understood: say which words
        unknown = [
            w for b in split_blocks_with_joins(all_syms) for w in _unplaced(b[1], toks, lex, stops)
        ]
    notes = [say("parse.truncated", n=lex.max_chars)] if truncated else []
    for f in frames:
        if f.problem:
            notes.append(_problem_note(f))
    problems = any(f.problem for f in frames)
    understood = bool(rcl) and not problems
    return ParseResult(
        text=text,
        normalized=" ".join(t.text for t in toks),
        frames=tuple(frames),
        rcl=rcl,
        understood=understood,
        unknown=tuple(dict.fromkeys(unknown)),
        notes=tuple(notes),
        courtesy=courtesy,
        persons=_persons(frames, text, known),
        landmarks=tuple(dict.fromkeys(checks)),
        small_talk=small_talk,
    )


_ROUTE_CLASSES = frozenset({"SIDE", "ORD", "NEXT", "LAST", "ENTR", "PATH", "END", "JUNC"})
_ROUTE_CLASSES |= {"BEND", "UNIT", "CARD", "START"}


def _small_talk(syms: tuple[Sym, ...], frames: list[Frame], lex: Lexicon) -> bool:
    """One question opened by a word of small talk ("how", "what", "who") with no side,
    opening, hallway, number or place in it: asked of the robot, not a route."""
    words = [s for s in syms if s.cls != "SEP" and s.text not in lex.courtesy_words]
    ends = [s.text for s in syms if s.cls == "SEP"]
    if not words or words[0].text not in lex.small_talk_openers or ends[-1:] != ["?"]:
        return False
    if sum(1 for t in ends if t in (".", "!", "?")) > 1:
        return False  # "what now? go to the kitchen": more than the question
    if any(f.action in ("goto", "save") or f.destination for f in frames):
        return False  # "how do I get to the kitchen?", "what is this room? the lab"
    return not any(s.cls in _ROUTE_CLASSES for s in syms)


_SUBJECTS = frozenset({"he", "she", "they", "it", "him", "her", "them"})
_COPULA = frozenset({"is", "are", "was", "be", "should", "will", "probably", "usually"})
_AT = frozenset({"in", "at", "inside", "by", "near", "over", "the", "a", "an"})


def place_answer(text: str, *, person: str = "", lexicon: Lexicon | None = None) -> str | None:
    """The place a short answer names: "the kitchen", "he's in the kitchen", "Miguel is at
    the reception" -> "kitchen" / "reception"; None when the line says more than a place."""
    lex = lexicon or load_lexicon()
    words = list(normalize(text, lex, stop_words(), real_words()).words)
    words = [w for w in words if w not in (".", "!", ",") and w not in LEAD_FILLERS]
    names = set(person.split()) | _SUBJECTS
    while words and (words[0] in names or words[0] in _COPULA or words[0] in _AT):
        words = words[1:]
    if not words or len(words) > 4:
        return None
    syms = symbolize(analyse(tuple(words)), lex)
    if any(s.cls in ROUTE_CLASSES or s.cls == "INDEF" for s in syms):
        return None
    return place_name(list(syms), lex, lex.place_nouns)


def _all_courtesy(syms: tuple[Sym, ...], toks: tuple[Tok, ...], lex: Lexicon) -> bool:
    """ "Thank you very much.", "cheers pal", "thanks, sweetheart": nothing to do and
    nothing to ask; a word the lexicon does not know is allowed only as a vocative noun."""
    stops = stop_words()
    if any(s.cls in ROUTE_CLASSES for s in syms) or not any(
        s.text in lex.courtesy_words
        for s in syms  # "thanks", not "do a little dance"
    ):
        return False
    return all(
        s.cls != "OTHER"
        or s.text in stops
        or s.text in lex.courtesy_words  # "thank you love": tagged a verb, said as a vocative
        or toks[s.index].pos in ("NOUN", "PROPN", "INTJ")
        for s in syms
    )


def _persons(frames: list[Frame], text: str, known: frozenset[str]) -> tuple[str, ...]:
    """Go-to destinations that are people: said as one ("my husband Frank") or written
    with a capital and no article ("take this pen to Miguel")."""
    out = []
    for f in frames:
        name = f.destination
        if f.action != "goto" or not name or name in known or name == "start":
            continue
        capital = any(
            m.start() > 0 and not re.search(r"[.!?]\s*$", text[: m.start()])
            for m in re.finditer(rf"\b{re.escape(name.title())}\b", text)
        )  # capitalised, and not only because it starts a sentence
        article = re.search(rf"\bthe {re.escape(name)}\b", text, re.IGNORECASE) is not None
        if f.kind == "person" or (capital and " " not in name and not article):
            out.append(name)
    return tuple(dict.fromkeys(out))


SENTENCE_JOINS = frozenset({".", "!", "?", ";"})
_POSITION_ONLY = frozenset({"END", "FILL", "CTX", "SIDE", "PATH", "OTHER", "ENTR"})


def _confirms(block: list[Sym], got: list[Frame], side: str) -> bool:
    """A verbless decision on the same side right after a correction says it again."""
    if any(s.cls == "VERB" for s in block) or not all(f.action in DECISIONS for f in got):
        return False
    return all(f.direction == side for f in got)


def _differs(got: list[Frame], decision: Frame) -> bool:
    """A correction that names another opening than the decision it follows."""
    f = next((g for g in got if g.action in DECISIONS), None)
    if f is None:
        return False
    return (f.action, f.direction, f.count) != (decision.action, decision.direction, decision.count)


_REFERS = frozenset({"that", "it", "this", "last"})


def _one_before(block: list[Sym], got: list[Frame], decision: Frame) -> list[Frame]:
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


def _joins_the_hall(frames: list[Frame], decision: Frame) -> bool:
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


def _restates(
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
    return where_door and not drives and "END" in classes and classes <= _POSITION_ONLY


_NOT = frozenset({"not", "never", "dont"})
_DASHES = frozenset({"-", "\u2014", "\u2013"})  # a dash before a bare side: a side corrected
_NOT_SYM = Sym("OTHER", "PART", "not", -1)
_INSTEAD = frozenset({"instead", "rather", "but"})


def _corrected(replaced: list[Frame], got: list[Frame]) -> list[Frame]:
    """ "the third door on the left, I mean right": a correction that gives only a side
    keeps the count it corrects."""
    fixed = corrected_side(replaced, got)
    return fixed if fixed is not None else got


def _contrasts(block: list[Sym], got: list[Frame]) -> bool:
    """After a decision, a negated mention of another opening ("not the last one", "don't
    go to the last one on the left") says which one is *not* meant: no step of its own.
    Before any decision the same words pass openings ("don't take the first left, take
    the second")."""
    texts = {s.text for s in block}
    words = [s.text for s in block if s.cls != "SEP"]
    trailing_no = words[-1:] == ["no"]  # "the door at left no": a learner's "not the left one"
    other = bool(texts & {"is", "are"}) and bool(texts & _OTHER_ROOM)  # "... is a different room"
    if not texts & _NOT and not trailing_no and not other:
        return False
    return all(f.action in ("skip", "last", "count", "note", "end_turn") for f in got)


_OTHER_ROOM = frozenset({"different", "wrong", "another"})


def _names_the_other(block: list[Sym], got: list[Frame], decided: Frame) -> bool:
    """After a door on one side is chosen, "the left one is music" names the door across:
    which one it is *not*, no second step."""
    if len(got) != 1 or got[0].action != "count" or got[0].count not in (None, 1):
        return False
    other = got[0].direction not in (None, decided.direction) and decided.action == "count"
    texts = [s.text for s in block]
    named = "is" in texts and any(s.cls == "OTHER" for s in block[texts.index("is") + 1 :])
    across = "one" in texts[: texts.index("is")] if named else False  # "the left one", no noun
    return other and named and across and not any(s.cls == "VERB" for s in block)


def _not_that_one(got: list[Frame], prev: Frame) -> bool:
    """ "don't go down it", "don't take that one" right after an opening is placed: that
    opening is passed, not entered."""
    if prev.action != "count" or not prev.direction or prev.count not in (None, 1):
        return False
    words = set(got[0].words) if len(got) == 1 else set()
    pointed = bool(words & {"it", "that", "this", "there"})  # the opening just said, no other
    pointed = pointed and not words & {"all", "way", "end", "till", "miss", "door", "room"}
    return (
        pointed
        and got[0].action in ("skip", "note")
        and not got[0].count
        and (got[0].direction is None)
    )


def _places_the_last(block: list[Sym], got: list[Frame], prev: Frame, same: bool) -> bool:
    """ "the kitchen door is in front of you, in the corner where the corridor turns
    left": a clause that opens with "in"/"at" and says where the hall turns, right after
    the opening it places, describes that opening."""
    texts = [s.text for s in block if s.cls != "FILL" or s.text in ("in", "at")]
    if not same or not texts or texts[0] not in ("in", "at", "where") or "where" not in texts:
        return False  # "..., in the corner where it turns", "..., right where the hall turns"
    placed = prev.action in ("cross", "count", "last")
    return placed and all(f.action in ("bend", "end_turn") for f in got)


def _back_after_turn(block: list[Sym], join: str, prev: Frame, same_sentence: bool) -> bool:
    """ "turn right, back down the hall towards the front door", "go left, heading back
    to the entrance": after a turn to a side, "back" is where that way leads, no reversal."""
    texts = {s.text for s in block}
    if "back" not in texts or texts & {"around", "round", "turn", "about"}:
        return False
    sided = prev.action in ("turn", "count", "end_turn") and prev.direction in SIDES
    return sided and same_sentence and join in (",", "and", "")


_LOCATIVE = frozenset({"opposite", "across", "beside", "next", "near", "facing", "by"})
_LOCATIVE |= {"forward", "ahead", "front"}
_DECIDES = frozenset({"VERB", "SIDE", "ORD", "NEXT", "LAST"})


def _points_at_it(block: list[Sym], lex: Lexicon) -> bool:
    """The whole block is a confirmation formula ("that's it", "that's the one")."""
    words = tuple(s.text for s in block if s.text not in LEAD_FILLERS and s.cls != "SEP")
    return any(words == p for p in lex.confirm_phrases)


_ROUGHLY = frozenset({"little", "bit", "few", "couple", "halfway", "midway", "way", "about"})


def _how_far(block: list[Sym]) -> bool:
    """ "..., just a little way up", "about halfway along": how far along the opening just
    chosen is, said after it, with no verb, side or count of its own."""
    if any(s.cls in _DECIDES or s.cls in ("ENTR", "PATH", "END", "UNIT") for s in block):
        return False
    return bool(_ROUGHLY & {s.text for s in block})


def _locates(block: list[Sym]) -> bool:
    """ "..., opposite the big double doors", "across from the lobby": where the opening just
    chosen is, said after it; with no verb, side or count of its own it decides nothing."""
    words = [s for s in block if s.text not in LEAD_FILLERS and s.cls != "FILL" or s.cls == "DIR"]
    return bool(words) and words[0].text in _LOCATIVE and not any(s.cls in _DECIDES for s in block)


_AT_CORNER = frozenset({"after", "past", "beyond"})


def _same_corner(block: list[Sym], bend: Frame, prev: Frame) -> bool:
    """ "turn left at the end. The first door on your left after the corner": the corner
    named as a place ("after the corner", no side) is the one just turned, or the one the
    last count was counted round. "the next corner", "right again" is another one."""
    if "REPEAT" in {s.cls for s in block}:
        return False
    for k, s in enumerate(block[1:], 1):
        said = block[k - 1]  # the word before the corner: "the next corner", "the 2nd bend"
        if s.cls == "BEND" and (said.cls == "NEXT" or said.cls == "ORD" and said.value != 1):
            return False
    if prev.action == "bend":
        return True
    placed = bend.direction is None and bool(_AT_CORNER & {s.text for s in block})
    return placed and prev.action in ("end_turn", "count", "turn")


def _apposition(block: list[Sym]) -> bool:
    """ "..., the big double door", "..., that room": the opening just chosen, named again."""
    if not any(s.cls == "ENTR" for s in block):
        return False
    return all(s.cls in ("FILL", "ENTR", "SEP") or s.value == "ADJ" for s in block)


def _label(block: list[Sym], lex: Lexicon) -> str | None:
    """ "... first door on the right. Staff room.": a bare name said after the way there
    names where it ends (a room noun allowed: "staff room", "exam 2")."""
    if any(s.cls not in ("OTHER", "ENTR", "FILL", "CARD", "SEP") for s in block):
        return None
    if any(s.cls == "OTHER" and s.value not in ("NOUN", "PROPN") for s in block):
        return None  # "opposite the art room", "hmm", "let me check"
    nouns = [s for s in block if s.cls == "OTHER"]
    if not nouns or len(nouns) < 2 and not any(s.cls in ("ENTR", "CARD") for s in block):
        return None  # one bare word ("ugh", "argh") is not surely a name
    return place_name([s for s in block if s.cls != "SEP"], lex, lex.place_nouns)


def _only_nouns(block: list[Sym], toks: tuple[Tok, ...]) -> bool:
    kinds = [s.cls == "FILL" or toks[s.index].pos in ("NOUN", "PROPN", "DET") for s in block]
    return bool(block) and all(kinds) and any(s.cls == "OTHER" for s in block)


def _goes_there(block: list[Sym], got: list[Frame]) -> bool:
    texts = {s.text for s in block}
    return "there" in texts and all(f.action in ("move", "down_hall") for f in got)


def _names_it(block: list[Sym], lex: Lexicon) -> bool:
    """ "remember it", "save this": naming with the name said just before."""
    words = [s.text for s in block if s.text not in LEAD_FILLERS and s.cls != "SEP"]
    return tuple(words) in set(lex.arrival_prefixes) and words[-1] in ("it", "this", "here")


def _bare_name(block: list[Sym], got: list[Frame], lex: Lexicon) -> str | None:
    if got or not block or any(s.cls in ROUTE_CLASSES for s in block):
        return None
    return place_name(list(block), lex, lex.place_nouns)


_OBJECTS = frozenset({"you", "me", "us", "him", "her", "them", "it", "yourself"})


def _unknown_verb(join: str, block: list[Sym], toks: tuple[Tok, ...], lex: Lexicon) -> bool:
    """An unknown word where a step's verb goes ("go forward and moonwalk", "then sprint")
    may be a way to move: worth a question. The small model tags such words anyhow, so
    the slot decides: first in a block joined by "and"/"then". "bless you", "excuse me"
    take a person as their object and are courtesy."""
    if join not in ("and", "then"):
        return False
    words = [s for s in block if s.text not in lex.fillers and s.text not in LEAD_FILLERS]
    if not words or words[0].cls != "OTHER" or toks[words[0].index].pos not in CONTENT_POS:
        return False
    k = block[0].index - 2  # the word before the join
    if k >= 0 and toks[k].pos == "ADJ" and toks[words[0].index].pos == "ADJ":
        return False  # "nice and close": one description, not a way to move
    nxt = words[0].index + 1
    return not (nxt < len(toks) and toks[nxt].text in _OBJECTS)


_COPULA_SUBJECTS = frozenset({"it", "that", "this", "which", "there"})
_COPULAS = frozenset({"is", "was", "will", "be"})
_DECIDING = frozenset({"SIDE", "ORD", "NEXT", "LAST", "CARD", "VERB"})


def _crossed_since_turn(steps: list[Frame]) -> bool:
    """ "through the crossing, past two doors, the third door after the crossing": the
    crossing said again is the one already crossed while the robot has only driven on."""
    for f in reversed(steps):
        if f.action == "cross":
            return True
        if f.action not in ("skip", "move", "down_hall"):
            return False
    return False


def _describes(block: list[Sym], got: list[Frame]) -> bool:
    """ "it's a dead end", "that is a long hallway": a copula clause that says what a place
    is like, with no side or count of its own, describes; it is not a step."""
    words = [s.text for s in block if s.text not in ("okay", "so", "and", "but", "now")]
    if len(words) < 2 or words[0] not in _COPULA_SUBJECTS or words[1] not in _COPULAS:
        return False
    if any(f.action in ("save", "goto") or f.kind == "ahead" for f in got):
        return False  # "it's the door at the end": which door, not what it is like
    return not any(s.cls in _DECIDING for s in block[2:])


def _turns_with_it(got: list[Frame]) -> bool:
    """ "where the corridor turns, turn with it": a sideless turn right after a bend."""
    return all(f.problem == "missing_side" and f.action == "turn" for f in got)


_STEERS = frozenset({"VERB", "SIDE", "ORD", "NEXT", "LAST", "CARD"})


def _unplaced(
    block: list[Sym], toks: tuple[Tok, ...], lex: Lexicon, stops: frozenset[str]
) -> list[str]:
    """Words of a block that gave no frame and that carry meaning (not fillers)."""
    out = []
    for k, s in enumerate(block):
        if s.text in stops or s.text in lex.fillers or not any(c.isalnum() for c in s.text):
            continue
        nxt = [t.cls for t in block[k + 1 : k + 3]]
        names_a_door = nxt[:1] == ["ENTR"] or nxt == ["OTHER", "ENTR"]
        if s.cls == "OTHER" and names_a_door:
            continue  # "not the kitchen door at the corner": which door, by its room's name
        if s.cls == "ENTR" and not {t.cls for t in block} & _STEERS:
            continue  # "either door, doesn't matter", "(the south door)": a door described
        if s.cls in _PLACEABLE or (s.cls == "OTHER" and toks[s.index].pos in CONTENT_POS):
            out.append(s.text)
    return out


def _corrects(block: list[Sym], lex: Lexicon) -> bool:
    """ "I mean ...", "sorry, ...": this block replaces the one before."""
    words = tuple(s.text for s in block)
    return any(words[: len(p)] == p for p in lex.correction_prefixes)


def _narration(block: list[Sym], lex: Lexicon) -> bool:
    """ "you will see a plant", "there is a lamp": a description, nothing to do or ask."""
    words = tuple(s.text for s in block)
    if {"is", "are"} & set(words) and not any(s.cls == "VERB" for s in block):
        return True  # "the room is right there"
    return any(words[: len(p)] == p for p in lex.narration_prefixes)


_DESCRIBING = frozenset({",", ":", ";", "-", "by", ""})


def _explains_goto(
    join: str, block: list[Sym], prev: Frame, known: frozenset[str], got: list[Frame]
) -> bool:
    """ "go to room B, it's the second door on the left": the route says how to get there.

    Only for a place not known yet, or the start said in a sentence of its own; "go to the
    kitchen and then take a left" keeps both.
    """
    if prev.action != "goto" or not any(f.action in ROUTE_ACTIONS for f in got):
        return False
    if prev.destination == "start":
        return join in SENTENCE_JOINS  # "Let's go home! Turn around and ...": how to get there
    if prev.destination in known:
        return False
    if join in SENTENCE_JOINS and prev.loose is False and _asked_as_a_favour(prev):
        return True  # "Could you go to the storage room? Go straight and ...": the way there
    return join in _DESCRIBING or (bool(block) and block[0].text in ("it", "which", "by"))


_FAVOUR = frozenset({"please", "could", "would", "can", "kindly", "excuse"})


def _asked_as_a_favour(goto: Frame) -> bool:
    """ "excuse me, please go to the master bedroom": a request that the route after it
    explains, not a trip to a place the robot should already know."""
    return bool(_FAVOUR & set(goto.words))


_AT = frozenset({"at", "on", "into", "onto", "in"})


def _same_turn(join: str, block: list[Sym], prev: Frame, f: Frame) -> bool:
    """A turn ("turn right", "make a right") and then, in the same clause and without a
    verb of its own, the counted opening where it is made: "turn right at the second
    right turn" is one command. Without "at"/"on" ("turn right 2nd right") they are two."""
    if join != "" or any(s.cls == "VERB" for s in block) or not prev.words:
        return False
    turn = prev.action == "turn" or (prev.action == "count" and prev.loose and prev.count == 1)
    if not turn or not (prev.words[-1] in _AT or block[0].text in _AT):
        return False
    return f.action == "count" and f.direction == prev.direction and not f.relative


def _problem_note(f: Frame) -> str:
    words = " ".join(f.words)
    if f.problem == "too_many":
        return say("parse.too_many", words=words)
    if f.problem == "missing_side":
        n = f.count if f.count and f.count > 0 else None
        which = f"the {ordinal(n)} one" if n else "it"
        return say("parse.missing_side", words=words, which=which)
    if f.problem == "bad_distance":
        return say("parse.bad_distance", words=words)
    return say("parse.bad_count", words=words)
