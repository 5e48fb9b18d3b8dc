"""The per-block loop: each command block's frames, read against the frames before it.

A block's frames may fix, restate, place or count what was said before, so the loop keeps
the state of the sentence so far (the decision being corrected, a count said aloud, a
negation carried over) and asks the discourse checks of each block; the words no step
used are kept to ask about. The passes over the whole route come after (``whole_route``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from nlnav_cli.language.clauses.blocks import Sym, split_blocks_with_joins
from nlnav_cli.language.clauses.frames import Frame, block_frames
from nlnav_cli.language.clauses.joins import PASS, continues_skip, merge_blocks
from nlnav_cli.language.clauses.opening_kinds import (
    furniture_named,
    furniture_passed,
    opening_kind,
    said_wide,
)
from nlnav_cli.language.discourse.asides import (
    SENTENCE_JOINS,
    apposition,
    at_a_place,
    bare_name_said,
    explains_goto,
    is_narration,
    label_said,
    locates,
    names_it,
    only_nouns,
    points_at_it,
    unknown_verb,
    unplaced_words,
)
from nlnav_cli.language.discourse.corrections import (
    NEGATIONS,
    confirms,
    contrasts,
    corrected,
    corrects,
    differs,
    names_the_other,
    not_that_one,
    one_before,
    passes_it,
    rejects_it,
)
from nlnav_cli.language.discourse.headings import is_heading
from nlnav_cli.language.discourse.landmarks import landmarks_in
from nlnav_cli.language.discourse.placing import only_places, places_the_door
from nlnav_cli.language.discourse.restating import (
    back_after_turn,
    crossed_since_turn,
    describes,
    driven_since,
    goes_there,
    joins_the_hall,
    names_its_number,
    places_past_crossing,
    places_the_last,
    restates,
    same_corner,
    same_turn,
    takes_the_bend_reached,
    turns_with_it,
)
from nlnav_cli.language.discourse.roles import (
    DECISIONS,
    corrected_side,
    is_courtesy,
)
from nlnav_cli.language.discourse.sightings import (
    SIGHTED,
    another_near_the_end,
    counting_said,
    rejects_mention,
    said_while_counting,
    sights_another,
)
from nlnav_cli.language.passing_things import thing_passed
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok, stop_words
from nlnav_cli.rcl import SIDES


@dataclass
class BlocksRead:
    """What the loop leaves for the whole route: the frames, per frame its sentence and
    join, the landmarks said, the frames passed only as a list went on, the unknown words."""

    frames: list[Frame]
    where: list[tuple[int, str]]
    marks: list[tuple[int, str, list[Frame]]]
    continued: set[int]
    unknown: list[str]


def read_blocks(
    syms: tuple[Sym, ...], toks: tuple[Tok, ...], lex: Lexicon, known: frozenset[str]
) -> BlocksRead:
    """Every block's frames in order, each read against the frames before it."""
    frames: list[Frame] = []
    unknown: list[str] = []
    signed_off: list[tuple[int, list[str]]] = []  # words asked after the robot went in
    stops = stop_words()
    blocks = merge_blocks(split_blocks_with_joins(syms))
    starts: list[int] = []  # where each block's frames began, for corrections
    correcting = False
    counting: tuple[str, str] | None = None  # "count the doors on your left": side, kind
    sentence_start = 0  # index in ``frames`` where the current sentence began
    sentence = 0
    where: list[tuple[int, str]] = []  # per frame: its sentence and the join before its block
    negated_before = False
    thing_before = False  # the block before passed a thing by the wall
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
        listing = bool(where) and where[-1][0] == sentence  # a list of passes ends with it
        body = [PASS, *block] if listing and continues_skip(join, block, frames) else block
        if body is not block:
            continued.add(len(frames))
        thing = "ENTR" not in {s.cls for s in block} and furniture_passed([PASS, *block], lex)
        listed_thing = body is not block and thing
        if listed_thing:
            body = block  # "past office 2's door and the plant": a landmark of the list, no pass
        negated = bool(NEGATIONS & {s.text for s in block})
        carried = join in ("and", "or") or dangling and join == ""  # "at the end don't | go in"
        if negated_before and carried and not negated and not _INSTEAD & {s.text for s in block}:
            body, negated = [*body, _NOT_SYM], True  # "don't go to the end and turn left"
        negated_before = negated
        dangling = bool(block) and block[-1].text in NEGATIONS
        got = block_frames(body, lex, known, side_hint=side_hint)
        after = blocks[k + 1] if k + 1 < len(blocks) else None
        if got and is_heading(join, block, after, first=k == 0):
            got = [replace(f, action="note") for f in got]  # "Hallway: turn left"
        placing = at_a_place(block, lex) and places_the_door(frames, blocks, k)
        if got and only_places(blocks, k, got, frames, sentence_start, placing, toks):
            got = [replace(f, action="note") for f in got]  # "first door on the right, just ahead"
        if counting is not None:  # "count the doors on your left: ..., go in at three"
            got = said_while_counting(got, block, *counting)
            if any(f.action in DECISIONS for f in got):
                counting = None
        counting = counting_said(block, got, lex) or counting
        seen = frames[-1] if frames and frames[-1].action == "mention" else None
        if seen is not None and rejects_mention(block):  # "a door on your left - not ours"
            frames[-1] = replace(seen, action="skip", relative=True)
            got = [Frame("note", words=tuple(s.text for s in block))]
        elif frames and another_near_the_end(block, got, frames):  # "... another door near"
            got = [Frame("mention", got[0].direction, 1, kind="door", words=got[0].words)]
        elif frames and sights_another(block, got, frames):  # "... - not it. Then a door."
            side = next(f.direction for f in reversed(frames) if f.action in SIGHTED)
            got = [Frame("mention", side, 1, kind=opening_kind(block, lex), words=got[0].words)]
        if points_at_it(block, lex) and frames and frames[-1].action == "mention":
            # "there's a door on your right. That's it.": the one just described
            frames[-1] = replace(frames[-1], action="count", count=None, relative=True)
            got = [Frame("note", words=tuple(s.text for s in block))]  # "the one": no count
        wide_said = not got and bool(frames) and said_wide(block, lex)
        if wide_said:  # "then a big opening on the left, without door": that one is wide
            counts = [j for j, f in enumerate(frames) if f.action in DECISIONS | {"mention"}]
            if counts and frames[counts[-1]].action in ("count", "mention"):
                frames[counts[-1]] = replace(frames[counts[-1]], kind="wide")
            elif frames[-1].action == "turn" and frames[-1].direction in SIDES:
                turn = frames[-1]  # "Left. Big opening.": the turn is into the wide one
                frames[-1] = replace(turn, action="count", count=1, relative=True, kind="wide")
        label = None if got else label_said(block, lex)
        if label is not None:  # the goal's name: at the end it names where the route ends
            said = tuple(s.text for s in block)
            ends = any(f.action in DECISIONS for f in frames)
            got = [Frame("save" if ends else "note", destination=label, kind="label", words=said)]
        naming = any(f.action in ("save", "goto") for f in got)
        decided = [f for f in frames[sentence_start:] if f.action in DECISIONS and not naming]
        earlier = [f for f in frames if f.action in DECISIONS and not naming]
        counted = [f for f in earlier if f.action == "count"]
        joins_hall = joins_the_hall(frames, decided[-1]) if decided else False
        fixing = correcting or corrects(block, lex)  # "no, sorry, it's the first door": a fix
        asks_nothing = wide_said
        fixed_side = fixed_before if got and not fixing else None
        fixed_before = None
        dash_fix = join in _DASHES and bool(frames) and corrected_side(frames[-1:], got) is not None
        if dash_fix and frames[-1].direction != got[0].direction:
            frames[-1] = corrected_side(frames[-1:], got)[0]  # "third door on the right - left!"
            got, asks_nothing = [], True
        elif got and fixing and decided and differs(got, decided[-1]):
            got = one_before(block, got, decided[-1])  # "the last door - no, the one before it"
            fixed_before = next((f.direction for f in got if f.action in DECISIONS), None)
        elif got and fixed_side and join in SENTENCE_JOINS and confirms(block, got, fixed_side):
            got = [replace(f, action="note") for f in got]  # "... the one before it. Fourth door."
        elif (
            got
            and decided
            and join == ","
            and [f for f in frames if f.action != "note"][-1] is decided[-1]
            and names_its_number(got, decided[-1])
        ):
            k = max(j for j, f in enumerate(frames) if f is decided[-1])  # "..., the second one"
            frames[k] = replace(decided[-1], count=got[0].count, loose=False, relative=False,
                                kind=decided[-1].kind or got[0].kind)  # fmt: skip
            got = [replace(f, action="note") for f in got]
        elif got and decided and join != "then" and points_at_it(block, lex):
            got = [replace(f, action="note") for f in got]  # "..., that one lah": the one said
        elif (
            got
            and decided
            and not joins_hall
            and join != "then"
            and restates(block, got, decided[-1], lex)
        ):  # "then" says the next step ("take the turning, then it's the door on the left")
            got = [replace(f, action="note") for f in got]  # "..., which is the last one"
        elif (
            got
            and earlier
            and not joins_hall
            and join != "then"
            and earlier[-1].action in ("count", "last")
            and not driven_since(frames, earlier[-1])  # "... go all the way down and it's ..."
            and (
                restates(block, got, earlier[-1], lex, True)  # "... door. The one before the last."
            )
        ):
            got = [replace(f, action="note") for f in got]
        elif got and counted and names_the_other(block, got, counted[-1]):
            got = [replace(f, action="note") for f in got]  # "..., the left one is music"
        elif got and earlier and contrasts(block, got):
            got = [replace(f, action="note") for f in got]  # "the fourth door, not the last one"
        elif got and describes(block, got):
            got = [replace(f, action="note") for f in got]  # "it's a dead end", "it's long"
        steps = [f for f in frames if f.action not in ("note", "mention")]
        if got and steps and steps[-1].action == "goto" and goes_there(block, got):
            got = [replace(f, action="note") for f in got]  # "... the doctor's room. Go there."
        named = names_it(block, lex)
        if named and bare_name is not None:
            got = [Frame("save", destination=bare_name, words=tuple(s.text for s in block))]
        bare_name = bare_name_said(block, got, lex)
        moved = [f for f in steps if not (f.action == "skip" and not f.count)]
        if got and got[0].destination == "after" and crossed_since_turn(moved):
            got = got[1:] or [replace(got[0], action="note")]  # "... across it. After the crossing"
        crossing = bool(got) and got[0].action == "cross"
        if crossing and places_past_crossing(frames, where, moved, sentence):
            got = [replace(f, action="note") for f in got]  # "the door on the left, past it"
        before_last = steps[-2] if len(steps) > 1 else None
        if (
            got
            and got[0].action == "bend"
            and steps
            and same_corner(block, got[0], steps[-1], before_last, _after_said(block, toks))
        ):
            last = steps[-1]  # "to the next corner, and round it to the right": its side
            if last.action == "bend" and last.direction is None and got[0].direction:
                k = max(j for j, f in enumerate(frames) if f is last)
                frames[k] = replace(last, direction=got[0].direction)
            got = got[1:] or [replace(got[0], action="note")]  # "after the bend": the same one
        if not got and negated and frames and rejects_it(block):
            got = [Frame("note", words=tuple(s.text for s in block))]  # "that's not it"
        if got and frames and negated and not_that_one(got, frames[-1]):
            last = frames[-1]  # "a little corridor on the right, don't go down it": passed
            chosen = [f for f in frames[:-1] if f.action in ("count", "last") and f.count]
            if chosen and chosen[-1].kind == "door" and last.kind != "hall":
                frames[-1] = replace(last, action="note")  # "..., go in. The right one, don't."
            else:
                frames[-1] = (
                    replace(last, action="cross", direction="forward")
                    if last.kind == "hall"
                    else replace(last, action="skip", relative=True)
                )
            got = [replace(f, action="note") for f in got]
        if got and frames and not negated and passes_it(block, frames[-1]):
            last = frames[-1]  # "the first door on your left, leave it": passed, not taken
            frames[-1] = replace(last, action="skip")
            got = [replace(f, action="note") for f in got]
        if got and frames and places_the_last(block, got, frames[-1], where[-1][0] == sentence):
            got = [replace(f, action="note") for f in got]  # "..., in the corner where it turns"
        if (
            got
            and got[0].action == "turn_around"
            and frames
            and back_after_turn(block, join, frames[-1], where[-1][0] == sentence)
        ):
            got = got[1:] or [replace(got[0], action="note")]  # "turn right, back towards X"
        bend_before = frames[-1] if frames and join != "then" else None  # the bend just said
        if got and steps and steps[-1].action == "bend" and turns_with_it(got, bend_before):
            got = [replace(f, action="note", problem=None) for f in got]  # "turn with it"
        elif got and frames and takes_the_bend_reached(got, frames[-1]):
            got = [replace(f, action="note") for f in got]  # "till it turns right, then right"
        if frames and got and explains_goto(join, block, frames[-1], known, got):
            frames[-1] = replace(frames[-1], action="note", kind="way_there")  # the way follows
        correcting = fixing
        if got and correcting and got[0].kind == "label":
            got = []  # "... down to spawn, I mean the front door": the place, not a new step
        if got and correcting and starts:
            start = starts.pop()
            got = corrected(frames[start:], got)
            frames, where = frames[:start], where[:start]  # "back out, I mean turn around"
        if got and frames and same_turn(join, block, frames[-1], got[0]):
            frames.pop()  # "turn right at the second right": one command
            where.pop()
        # "past the first sofa, then the second sofa": the list of things passed goes on
        goes_on = thing_before and join not in SENTENCE_JOINS
        goes_on = goes_on and not {"VERB", "ENTR", "PATH"} & {s.cls for s in block}
        passed_thing = thing_passed([PASS, *block] if listed_thing or goes_on else block, toks, lex)
        if passed_thing is not None:  # "after the plant, ...": a thing by the wall, passed
            got = [passed_thing, *got]
        thing_before = passed_thing is not None
        if got and got[0].kind != "label":  # a name said between is not what a correction fixes
            correcting = False
            starts.append(len(frames))
        frames.extend(got)
        where.extend((sentence, join) for _ in got)
        labels_next = k + 1 < len(blocks) and blocks[k + 1][0] in (":", "-")
        asks = not is_courtesy(block) or unknown_verb(join, block, toks, lex)
        steered = DECISIONS | {"bend", "cross", "down_hall"}  # "take the bend, not the door"
        asks = asks and not (negated and any(f.action in steered for f in frames))
        placed = locates(block) or apposition(block) or placing  # where or what the opening is
        listed = marked and join == "and" and not got and only_nouns(block, toks)
        thing_too = not got and only_nouns(block, toks) and furniture_named(block, lex)
        if listed:  # "past the kitchen and the bathroom": a second landmark of the same kind
            marks.append((marks[-1][0], " ".join(s.text for s in block), marks[-1][2]))
        elif thing_too:  # "pass the first door on the right and the plant": seen, no step
            marks.append((len(frames), " ".join(s.text for s in block), []))
        elif (
            not got
            and asks
            and not asks_nothing
            and not labels_next
            and not (
                is_narration(block, lex) or placed and any(f.action in DECISIONS for f in frames)
            )
        ):
            asked = unplaced_words(block, toks, lex, stops)
            # after going in, a clause with no side, count or way in it signs off ("make
            # yourself comfortable"): asked about only if the route goes on after it; a word
            # said alone after "and" ("and moonwalk") may be a way to move, and is asked
            moves = len(block) == 1 and (join == "and" or toks[block[0].index].pos == "VERB")
            after = _went_in(frames) and not moves
            if asked and after and not _STEERS_AFTER & {s.cls for s in block}:
                signed_off.append((len(frames), asked))
            else:
                unknown.extend(asked)
        marked = listed
        if got:  # "the first left after the bathroom"
            found = landmarks_in(body, toks, known, lex)  # with the "pass" a list item carries on
            marks.extend((len(frames) - len(got), m, got) for m in found)
            marked = bool(found)
    unknown.extend(w for n, asked in signed_off if len(frames) > n for w in asked)
    return BlocksRead(frames, where, marks, continued, unknown)


_STEERS_AFTER = frozenset({"SIDE", "ORD", "NEXT", "LAST", "CARD", "DIR", "END", "BEND", "JUNC"})
_GOES_IN = frozenset({"count", "last", "enter", "stop", "goto"})


def _went_in(frames: list[Frame]) -> bool:
    """The route so far ends by going in ("... the last door on the left"), so what is said
    after it ("Make yourself comfortable!", "thank you for choosing us") changes no step."""
    steps = [f for f in frames if f.action not in ("note", "save")]
    return bool(steps) and steps[-1].action in _GOES_IN


_DASHES = frozenset({"-", "\u2014", "\u2013"})  # a dash before a bare side: a side corrected
_NOT_SYM = Sym("OTHER", "PART", "not", -1)
_INSTEAD = frozenset({"instead", "rather", "but"})


def _after_said(block: list[Sym], toks: tuple[Tok, ...]) -> bool:
    """The block's "after"/"past" was taken off it (``joins._leading_after``): ", just after
    the corner, ..." reads "just the corner"."""
    kept = {s.index for s in block if s.index >= 0}  # (not the made-up PASS, index -1)
    if not kept:
        return False
    span = range(max(min(kept) - 1, 0), max(kept))
    return any(k not in kept and toks[k].text in ("after", "past", "beyond") for k in span)
