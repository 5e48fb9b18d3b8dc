"""The line read again as the dialog hears it, before anything is done with its queue.

The parser reads directions; a person also hears what a line is: only a name for the place
here, a closing, thanks, a going back to the start or to a known place said with chatter,
a statement or a reason beside a going, an errand, a going said vaguely. Then what is no
part of the way is set aside (asides, counts said in passing, a place said with the way
to it), and a way said after a description or a going is read as that way. Each reader is
in ``readers/``; this module is the order they are tried in.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from nlnav_cli.dialog.pending import AwaitingPlace, pending_place
from nlnav_cli.dialog.readers.goings.errands import errand_line, visit_line
from nlnav_cli.dialog.readers.goings.fetching import fetch_line
from nlnav_cli.dialog.readers.goings.going import (
    going_sentence,
    going_to,
    without_reasons,
    without_statements,
)
from nlnav_cli.dialog.readers.goings.there import going_back_there
from nlnav_cli.dialog.readers.goings.vague import going_said_vaguely
from nlnav_cli.dialog.readers.goings.way_given import keeps_way, way_after_going
from nlnav_cli.dialog.readers.namings.naming import is_closing
from nlnav_cli.dialog.readers.reparse import (
    chat_parse,
    courtesy_parse,
    going_parse,
    naming_parse,
)
from nlnav_cli.dialog.readers.shape.places import PLACE_COMMANDS
from nlnav_cli.dialog.readers.talk.asides import (
    way_after_description,
    without_asides,
    without_count_asides,
    without_place_said,
)
from nlnav_cli.dialog.readers.talk.chat import is_thanks
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.parser import parse
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.rcl import Command

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session


def read_as_said(
    session: Session,
    text: str,
    parsed: ParseResult,
    naming: Any,
    resolve: Callable[[str], str | None],
    same: Callable[[str, str], bool],
) -> ParseResult:
    """The parse of ``text`` as a person hears the line: the first reader that says what
    the line is wins ("this room's the study" is only a name, whatever else it says)."""
    lex, words, kb = load_lexicon(), session.words, session.kb
    if naming is not None:  # "this room's the study": only a name, whatever else it says
        parsed = naming_parse(parsed, naming)
    elif is_closing(text, lex, words.naming):  # "That's plenty for today.": no place's name
        parsed = chat_parse(parsed)
    elif (
        _moves_only(parsed.rcl)
        and not _answers_way(session, parsed, words.going.arrivals)
        and is_thanks(text, lex, words.chat, words.naming)
    ):
        parsed = courtesy_parse(parsed)  # "Thank you, young fellow.": no "follow" in it
    elif _goes_and_steps(parsed.rcl, resolve) and (
        going_to(text, lex, words.going, resolve) == START
    ):  # "come back to where you started, by the front door": no step after the start
        parsed = going_parse(parsed, START)
    elif (
        stated := without_statements(
            text,
            parsed,
            lex,
            words.going,
            words.naming,
            resolve,
            lambda s: parse(s, known_places=kb.names()),
        )
    ) is not None:  # "back to the lab, I left my keys there": no "left" to take
        parsed = stated
    elif (
        why := without_reasons(
            text, parsed, lex, words.going, resolve, lambda s: parse(s, known_places=kb.names())
        )
    ) is not None:  # "back to my room before the landlord sees you": no "before" to ask
        parsed = why
    elif (known_goal := _known_going(parsed, resolve)) is not None and (
        going_to(text, lex, words.going, resolve) == known_goal
    ):  # "Back to the depot, please, mind the gap.": nothing of a route beside the going
        parsed = going_parse(parsed, known_goal)
    elif not any(c.name == "go_to_location" and resolve(str(c.arg)) for c in parsed.rcl):
        there = going_to(text, lex, words.going, resolve) or going_back_there(
            text, lex, words.going, resolve, lambda s: parse(s, known_places=kb.names())
        )  # "The box went to the attic. Go there.": the place the "there" points back to
        errand = errand_line(text, lex, words.errands, words.naming) if there is None else None
        if there is not None:  # "no, actually go to the front door again"
            parsed = going_parse(parsed, there)
        else:  # "another one for Dr. Osei": "take this to Dr. Osei"; "go check the lab"
            said = (
                errand
                or visit_line(text, lex, words.errands, words.naming)
                or fetch_line(text, lex, words.errands, words.naming)  # "it's in the attic"
            )
            again = parse(said, known_places=kb.names()) if said else None
            if (
                again is not None
                and [c.name for c in again.rcl] == ["go_to_location"]
                and not keeps_way(parsed, str(again.rcl[0].arg), same, words.going.arrivals)
            ):  # "take the file to accounts, it's the second door on the right": the way
                parsed = again
            elif not any(c.name == "go_to_location" for c in parsed.rcl):
                one = going_sentence(
                    text, lex, words.naming, lambda s: parse(s, known_places=kb.names())
                )
                if one is not None and not keeps_way(
                    parsed, str(one.rcl[0].arg), same, words.going.arrivals
                ):
                    parsed = one  # "Go to my room. Sorry to trouble you."
                elif (
                    vague := going_said_vaguely(
                        text,
                        parsed,
                        lex,
                        words.going,
                        words.naming,
                        lambda s: parse(s, known_places=kb.names()),
                    )
                ) is not None:  # "could you pop over to the laundry?": no step forward
                    parsed = vague
    return parsed


def without_asides_and_ways(
    session: Session,
    text: str,
    parsed: ParseResult,
    as_read: ParseResult,
    naming: Any,
    resolve: Callable[[str], str | None],
    same: Callable[[str, str], bool],
) -> tuple[ParseResult, str]:
    """The parse and text once what is no part of the way is set aside, and a way said
    after a description or a going is read as that way. ``as_read`` is the parse of the
    text before ``read_as_said`` (a line another reader read is not a way)."""
    lex, words, kb = load_lexicon(), session.words, session.kb
    trimmed = without_asides(
        text, parsed, lex, words.naming, lambda s: parse(s, known_places=kb.names()), words.chat
    )
    if trimmed is not None:  # "Start of shift. Go up the corridor, ...": no "shift?"
        parsed, text = trimmed
        as_read = parsed
    counted = without_count_asides(
        text, parsed, lex, words.naming, lambda s: parse(s, known_places=kb.names())
    )
    if counted is not None:  # "Alright, first badge task! Name this room ...": no side asked
        parsed, text = counted
        as_read = parsed
    asked_way = pending_place(session.pending) if naming is None else None
    placed = (
        without_place_said(
            text, parsed, asked_way, lex, lambda s: parse(s, known_places=kb.names())
        )
        if asked_way is not None
        else None
    )
    if placed is not None:  # "The playroom is next door to this one. Turn around, ..."
        parsed, text = placed
        as_read = parsed
    way = (
        way_after_description(
            text,
            parsed,
            asked_way or "",
            lex,
            words.naming,
            lambda s: parse(s, known_places=kb.names()),
        )
        if parsed is as_read  # a line another reader read (a going, a naming) is not a way
        else None
    )
    if way is not None:  # "He's just up from here: leave, turn right, next door on the right"
        parsed, text = way
    given = way_after_going(
        text,
        parsed,
        lambda name: resolve(name) is not None,
        same,
        words.going.arrivals,
        lambda s: parse(s, known_places=kb.names()),
    )
    if given is not None:  # "Go to the post room. Out, left, second door on the right."
        parsed, text = given
    return parsed, text


START = "start"


def _goes_and_steps(queue: tuple[Command, ...], resolve: Any) -> bool:
    """The start to go back to and steps beside it: the steps may be words that only say
    where the start is ("where you started, by the front door" read as a step forward);
    issue 14, class 9: the arrival phrase says where the route ends."""
    goes = any(c.name == "go_to_location" and resolve(str(c.arg)) == START for c in queue)
    return goes and any(c.name not in PLACE_COMMANDS for c in queue)


def _known_going(parsed: Any, resolve: Any) -> str | None:
    """The one known place the parse goes to, when it does more than go there or holds
    words it did not understand ("mind the gap" beside "back to the depot"), and names no
    place on the way; else None.
    going_to() then decides whether the rest of the line says anything of a route."""
    goes = [c for c in parsed.rcl if c.name == "go_to_location"]
    if len(goes) != 1 or (len(parsed.rcl) == 1 and parsed.understood and not parsed.unknown):
        return None
    if any(c.name == "save_location" for c in parsed.rcl):
        return None  # "That's the study. Back to the lounge.": the name is kept
    return resolve(str(goes[0].arg))


def _answers_way(session: Session, parsed: Any, arrivals: frozenset[str]) -> bool:
    """A way that ends at a place, said while the robot asks where a place or person is:
    "Thanks. He said his room is the second door on the left." answers the question (a
    statement of where it is, beside thanks), it is not only courtesy."""
    asked = isinstance(session.pending, AwaitingPlace)
    return asked and any(c.name in arrivals for c in parsed.rcl)


def _moves_only(queue: tuple[Command, ...]) -> bool:
    """A queue of steps only, no place to go to or to name: what a misread word of
    courtesy can become ("fellow" read as "follow"); a place said is never dropped."""
    return bool(queue) and not any(c.name in PLACE_COMMANDS for c in queue)
