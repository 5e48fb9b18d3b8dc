"""The whole route once every block is read: its passes, its RCL and what is left to ask.

The passes over the whole frame list (a watched side, a list's end, one reversal, the
landmarks weighed...) need every block's frames; then the route is turned into RCL and the
result says which words to ask about, or that it was small talk or courtesy.
"""

from __future__ import annotations

from nlnav_cli.language.block_loop import BlocksRead
from nlnav_cli.language.clauses.blocks import Sym, split_blocks_with_joins
from nlnav_cli.language.discourse.asides import unplaced_words
from nlnav_cli.language.discourse.branches import turned_into_the_branch
from nlnav_cli.language.discourse.denied import denied_across_a_relative
from nlnav_cli.language.discourse.excluded import not_counting_the_wide, not_the_one_at_the_corner
from nlnav_cli.language.discourse.landmarks import landmark_places, weigh_landmarks
from nlnav_cli.language.discourse.roles import tidy_route
from nlnav_cli.language.discourse.rooms import one_room_at_a_time
from nlnav_cli.language.discourse.sightings import counted_aloud
from nlnav_cli.language.parse_result import (
    ParseResult,
    all_confirming,
    all_courtesy,
    is_small_talk,
    persons_named,
    problem_note,
)
from nlnav_cli.language.passing_things import passes_by_things
from nlnav_cli.language.route_tidy import (
    door_to_leave_by,
    enter_named_rooms,
    entered_list_end,
    into_the_hall_left_into,
    labels_at_the_end,
    name_where_it_ends,
    named_mention_is_the_goal,
    one_reversal,
    overview_first,
    share_list_side,
    turn_at_the_crossing,
    watched_side,
)
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok, stop_words
from nlnav_cli.language.to_rcl import frames_to_rcl
from nlnav_cli.messages import say


def whole_route(
    text: str,
    toks: tuple[Tok, ...],
    all_syms: tuple[Sym, ...],
    read: BlocksRead,
    lex: Lexicon,
    known: frozenset[str],
    truncated: bool,
) -> ParseResult:
    """The passes over the whole route, its RCL and the ``ParseResult``."""
    frames, where, marks, unknown = read.frames, read.where, read.marks, read.unknown
    continued = read.continued
    stops = stop_words()
    frames = watched_side(frames, lex.watch_words)
    frames = denied_across_a_relative(frames, where)
    frames = counted_aloud(frames)
    frames = turned_into_the_branch(frames, lex.branch_words)
    frames = into_the_hall_left_into(frames, lex.path_nouns)
    frames = entered_list_end(frames, continued)
    frames = door_to_leave_by(frames)
    frames = share_list_side(frames, where)
    frames = overview_first(frames, where)
    marks = [(at, words, frames[at : at + len(got)]) for at, words, got in marks]
    frames = tidy_route(frames, where)
    frames = turn_at_the_crossing(frames)
    frames = labels_at_the_end(frames)
    frames = named_mention_is_the_goal(frames)
    frames = one_reversal(frames)
    frames = name_where_it_ends(frames)
    asked, checks = weigh_landmarks(marks, frames, where, lex)
    frames = one_room_at_a_time(frames, [s for s, _ in where])
    texts = [t.text for t in toks]
    frames = not_counting_the_wide(frames, texts, lex)
    unknown.extend(asked)
    frames = enter_named_rooms(frames, known)
    frames = landmark_places(frames, known, lex)
    frames = passes_by_things(frames)
    rcl = frames_to_rcl(frames, lex.max_commands, lex.route_rules)
    rcl = not_the_one_at_the_corner(frames, rcl, texts)
    if not rcl:  # a name said with no way there is not a label of anything
        frames = [f for f in frames if not (f.kind == "label" and f.action == "note")]
    small_talk = is_small_talk(all_syms, frames, lex)
    if small_talk:  # never drive on "how is your day going?"
        rcl, frames, unknown = (), [], []
    courtesy = not rcl and (
        all_courtesy(all_syms, toks, lex)
        or all_confirming(split_blocks_with_joins(all_syms), toks, lex)
    )
    asked_side = any(f.problem for f in frames)  # "take the second door": the side is asked
    if not rcl and not unknown and not courtesy and not asked_side:  # say which words
        unknown = [
            w
            for b in split_blocks_with_joins(all_syms)
            for w in unplaced_words(b[1], toks, lex, stops)
        ]
    notes = [say("parse.truncated", n=lex.max_chars)] if truncated else []
    for f in frames:
        if f.problem:
            notes.append(problem_note(f))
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
        persons=persons_named(frames, text, known, lex),
        landmarks=tuple(dict.fromkeys(checks)),
        small_talk=small_talk,
    )
