"""Sentences beside the route that say nothing of it: their unknown words are not asked about.

"Start of shift. Go up the corridor, enter the third door on the right.", "Now then, my
good robot. Go up the corridor ...": a sentence with no step in it (no movement, side,
count or end) frames the route, greets or remarks. An unknown word there could not change
the route, so a careful person would not ask "Shall I go ahead?" about it (issue 14: ask
about an unknown word only where it could change the route). The route is read again
without such sentences; it is used only when that reading understands everything, and
never where it would drop or change a place to go to or to name.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nlnav_cli.dialog.readers.shape.places import PLACE_COMMANDS, places_said
from nlnav_cli.dialog.readers.shape.route_free import is_route_free, lead_off, says_a_step
from nlnav_cli.dialog.readers.shape.sentences import clauses_of, symbols_of
from nlnav_cli.dialog.readers.talk.chat import states_a_fact
from nlnav_cli.dialog.wordsets import ChatWords, NamingWords
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import Lexicon

_SENTENCES = re.compile(r"(?<=[.!?])\s+")


def without_asides(
    text: str,
    parsed: ParseResult,
    lex: Lexicon,
    nw: NamingWords,
    reparse: Callable[[str], ParseResult],
    cw: ChatWords | None = None,
) -> tuple[ParseResult, str] | None:
    """(the parse, the text) of the line without its step-free sentences that hold the
    words it did not understand, or None when nothing is set aside. With ``cw``, a
    sentence that only states a fact is step-free too, whatever verb it has ("she used
    to be a baker": no "use" to take; chat.states_a_fact)."""
    if not parsed.rcl or not parsed.unknown:
        return None
    sentences = [s for s in _SENTENCES.split(text.strip()) if s.strip()]
    if len(sentences) < 2:
        return None
    unknown = {w for said in parsed.unknown for w in said.split()}
    _states = _stating(lex, nw, cw) if cw is not None else (lambda sentence: False)
    kept: list[str] = []
    aside = False
    for sentence in sentences:
        syms = symbols_of(sentence, lex)
        holds_unknown = any(s.text in unknown for s in syms)
        if holds_unknown and (
            not says_a_step(lead_off(syms, lex, nw)) or (cw is not None and _states(sentence))
        ):
            aside = True
        else:
            kept.append(sentence)
    if not aside or not kept:
        return None
    rest = " ".join(kept)
    again = reparse(rest)
    if not again.rcl or again.unknown or not again.understood:
        return None
    if _places(again) != _places(parsed):
        return None  # a place said in the set-aside sentence is never dropped
    return again, rest


def _stating(lex: Lexicon, nw: NamingWords, cw: ChatWords) -> Callable[[str], bool]:
    """Whether a sentence only states facts: a clause with a subject and a verb and no
    step, the others ("you know") saying nothing of a route either."""

    def states(sentence: str) -> bool:
        clauses = clauses_of(sentence, lex)
        facts = [states_a_fact(c, lex, cw, nw) for c in clauses]
        return any(facts) and all(
            fact or is_route_free(c, lex, nw) for c, fact in zip(clauses, facts, strict=True)
        )

    return states


def _places(parsed: ParseResult) -> list[tuple[str, str]]:
    return places_said(parsed.rcl)


_LINKS = frozenset({"is", "s", "'s", "are", "be"})


def without_place_said(
    text: str,
    parsed: ParseResult,
    place: str,
    lex: Lexicon,
    reparse: Callable[[str], ParseResult],
) -> tuple[ParseResult, str] | None:
    """The answer to "how do I get to the playroom?" without the sentence that says where
    the playroom is in words the route does not need ("The playroom is next door to this
    one. Turn around, go out, ..."): when the line as a whole is not understood but the
    way without that sentence is, the way is the answer."""
    if not parsed.rcl or (parsed.understood and not parsed.unknown and not parsed.notes):
        return None
    sentences = [s for s in _SENTENCES.split(text.strip()) if s.strip()]
    if len(sentences) < 2:
        return None
    name = place.lower().split()
    kept = [s for s in sentences if not _says_where(s, name, lex)]
    if len(kept) != len(sentences) - 1 or _says_where(sentences[-1], name, lex):
        return None  # only a first description, never the way's own end ("... is on the left")
    rest = " ".join(kept)
    again = reparse(rest)
    if not again.rcl or again.unknown or not again.understood or again.notes:
        return None
    if _places(again) != [p for p in _places(parsed) if p[0] == "go_to_location"]:
        return None
    return again, rest


def _says_where(sentence: str, name: list[str], lex: Lexicon) -> bool:
    """ "The playroom is next door to this one.": the place asked about, then a link."""
    words = _unbracketed([s.text for s in symbols_of(sentence, lex)])
    while words and words[0] in ("the", "a", "an"):
        words = words[1:]
    n = len(name)
    return words[:n] == name and len(words) > n and words[n] in _LINKS


def _unbracketed(words: list[str]) -> list[str]:
    """The words without a bracketed aside: "(dad here) The playroom is ..."."""
    out: list[str] = []
    depth = 0
    for w in words:
        if w == "(":
            depth += 1
        elif w == ")":
            depth = max(0, depth - 1)
        elif depth == 0:
            out.append(w)
    return out


# An answer's sentences, and a colon too: "He's just up the hall: leave, turn right, ..."
_PIECES = re.compile(r"(?<=[.!?;:])\s+")
# The commands that say which opening the way ends in: a way that says it is whole.
_ENTERS = frozenset(
    {
        "count_left",
        "count_right",
        "last_left",
        "last_right",
        "count_doors_left",
        "count_doors_right",
        "count_halls_left",
        "count_halls_right",
        "count_wide_left",
        "count_wide_right",
    }
)


def way_after_description(
    text: str,
    parsed: ParseResult,
    subject: str,
    lex: Lexicon,
    nw: NamingWords,
    reparse: Callable[[str], ParseResult],
) -> tuple[ParseResult, str] | None:
    """The way of an answer to "where is Dev?" or "how do I get to the lab?" that first
    says where, as statements, then gives the way as orders: "He's just up from here:
    leave this room, turn right, and it's the next door on your right.", "Bone dry in
    here. She says it's the next one up. Out the door, turn left, next door on the left."
    A statement ("he's ...", "it's ...", "the lab is ...", or one with no step at all)
    describes the place the way then reaches; read together, the parser may merge the two
    ("just up" and "leave, turn right" as "go up the hall and turn right"). The way alone
    is the answer when it is understood in full and says which opening it ends in; a
    description stays where no way follows it ("She's in the third room on the left.")."""
    pieces = [p for p in _PIECES.split(text.strip()) if p.strip()]
    if len(pieces) < 2 or not parsed.rcl:
        return None
    k = 0
    while k < len(pieces) - 1 and _describes(pieces[k], subject, lex, nw, reparse):
        k += 1
    if k == 0:
        return None
    if _describes(pieces[k], subject, lex, nw, reparse):
        return None  # the way must start with an order: "leave", "out the door"
    rest = " ".join(pieces[k:])
    again = reparse(rest)
    if not again.rcl or again.unknown or not again.understood or again.notes:
        return None
    if not any(c.name in _ENTERS for c in again.rcl):
        return None
    if [c for c in again.rcl if c.name in PLACE_COMMANDS] != [
        c for c in parsed.rcl if c.name in PLACE_COMMANDS
    ]:
        return None  # a place said in the description is never dropped
    if tuple(again.rcl) == tuple(parsed.rcl):
        return None
    return again, rest


def _describes(
    piece: str,
    subject: str,
    lex: Lexicon,
    nw: NamingWords,
    reparse: Callable[[str], ParseResult],
) -> bool:
    """A statement about where: its first clause is led by a subject ("he's", "it's",
    "she says"), or by the name asked about ("Chloe's in the bridal suite"), or no clause
    of it says a step and the parser finds nothing to do in it ("Bone dry in here.", but
    not "Out." nor "out the door...")."""
    clauses = clauses_of(piece, lex)
    if not clauses:
        return True
    if not any(says_a_step(lead_off(c, lex, nw)) for c in clauses):
        return not reparse(piece).rcl
    body = lead_off(clauses[0], lex, nw)
    if not body:
        return False
    said = [s.text for s in body]
    while len(said) > 1 and said[0] in nw.whose:
        said = said[1:]  # "the lab is just up the hall"
    name = subject.lower().split()
    if name and said[: len(name)] == name and len(said) > len(name):
        linked = said[len(name)] in ("is", "s", "'s", "are", "was")
        return linked or f"{' '.join(name)}'s " in piece.lower().replace("\u2019", "'")
    return said[0] in nw.subjects and said[0] != "you" and is_route_free(body, lex, nw)


# A count said in a sentence of its own; what makes such a sentence part of the route.
_COUNTS = frozenset({"ORD", "CARD", "NUM", "NEXT", "LAST"})
_ROUTE_SAID = frozenset(
    {"SIDE", "ENTR", "PATH", "VERB", "DIR", "END", "UNIT", "BEND", "JUNC", "START", "PAST"}
)
_PRONOUNS = frozenset({"one", "ones"})


def without_count_asides(
    text: str,
    parsed: ParseResult,
    lex: Lexicon,
    nw: NamingWords,
    reparse: Callable[[str], ParseResult],
) -> tuple[ParseResult, str] | None:
    """(the parse, the text) of a line without the sentences whose only route word is a
    count of something that is no opening: "Alright, first badge task!", "First day
    here.", "Third time lucky." The parser asks which side the count is on; a careful
    person hears no count of openings. A count said of "one" or of nothing ("my bad,
    it's the first one.") restates the count of the way that follows, so it is set aside
    only where that way enters the same count. The rest is the line's when it is
    understood in full and keeps every place."""
    if parsed.unknown or (parsed.understood and not parsed.notes):
        return None
    sentences = [s for s in _SENTENCES.split(text.strip()) if s.strip()]
    if len(sentences) < 2:
        return None
    kept: list[str] = []
    restated: list[int] = []
    for sentence in sentences:
        counts = _count_aside(sentence, lex, nw, reparse)
        if counts is None:
            kept.append(sentence)
        else:
            restated.extend(counts)
    if len(kept) in (0, len(sentences)):
        return None
    rest = " ".join(kept)
    again = reparse(rest)
    if not again.rcl or again.unknown or not again.understood or again.notes:
        return None
    if _places(again) != _places(parsed):
        return None
    entered = {c.arg for c in again.rcl if c.name in _ENTERS}
    if any(n not in entered for n in restated):
        return None  # "it's the second one" with no second opening in the way: a count
    return again, rest


def _count_aside(
    sentence: str, lex: Lexicon, nw: NamingWords, reparse: Callable[[str], ParseResult]
) -> list[int] | None:
    """None when ``sentence`` is not a count aside, else the counts it says of "one" or of
    nothing (a restatement the way must hold)."""
    body = [s for s in lead_off(symbols_of(sentence, lex), lex, nw) if s.cls != "SEP"]
    counts = [k for k, s in enumerate(body) if s.cls in _COUNTS]
    if not counts:
        return None
    if any(s.cls in _ROUTE_SAID and s.text not in _PRONOUNS for s in body):
        return None
    if reparse(sentence).rcl:
        return None  # something to do in it after all
    restated = []
    for k in counts:
        after = body[k + 1].text if k + 1 < len(body) else ""
        if after in _PRONOUNS or not after:
            value = str(body[k].value)
            restated.append(1 if body[k].cls == "NEXT" else int(value) if value.isdigit() else 0)
    return restated
