"""A going to a named place that the parser read as a vague step: "I should be most
grateful if you would proceed to the library", "could you pop over to the laundry?",
"now the box room". A person hears where to go; a step forward or down the hall says
nothing of where it ends. The line is read again as "go to" the place when all the parser
found in it is such a step (a move forward, down the hall, a stop), no word of it says a
side, a count, an end or a distance, and "to" (or "now", "next" before an article) leads
words that name a place. "cheers. now the box room", where the parser finds nothing, is
the next place to go too.
"""

from __future__ import annotations

from collections.abc import Callable

from nlnav_cli.dialog.readers.shape.sentences import symbols_of
from nlnav_cli.dialog.wordsets import GoingWords, NamingWords
from nlnav_cli.language.names import place_name
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import Lexicon

# What a vague step is: it drives, but says nothing of where it ends.
_VAGUE = frozenset({"move_forward", "go_down_hall", "stop"})
# The classes of a word that says where a step ends (a side, a count, an end, a distance).
_ENDING = frozenset(
    {"SIDE", "ORD", "NEXT", "LAST", "END", "UNIT", "NUM", "BADNUM", "PAST", "MULT", "JUNC"}
)
_ENDING |= {"BEND", "CARD", "INDEF"}
_NAME_MAX = 5


def going_said_vaguely(
    text: str,
    parsed: ParseResult,
    lex: Lexicon,
    gw: GoingWords,
    nw: NamingWords,
    reparse: Callable[[str], ParseResult],
) -> ParseResult | None:
    """The parse of "go to PLACE" for a line whose only steps are vague (or, for "now the
    X", a line the parser found nothing in), else None."""
    steps = [c for c in parsed.rcl if c.name != "save_location"]
    if any(c.name not in _VAGUE for c in steps) or (parsed.rcl and not steps):
        return None
    syms = symbols_of(text, lex)
    if any(s.cls in _ENDING for s in syms):
        return None
    found = None
    for j, s in enumerate(syms):
        onward = s.text in nw.onward and j + 1 < len(syms) and syms[j + 1].text in gw.articles
        if not (onward or (steps and s.text in gw.toward)):
            continue  # nothing parsed at all: only "now the X" says where to go next
        tail = []
        for t in syms[j + 1 :]:
            if t.cls in ("SEP", "VERB") or t.text in gw.reasons:
                break  # "to the kitchen because mum wants it": the why is no name
            if t.text in nw.links:
                tail = []  # "now the kitchen is dark": a statement, no place to go
                break
            tail.append(t)
        if not tail or len(tail) > _NAME_MAX or tail[0].text not in gw.articles:
            continue  # "to the X": an article leads a place's name
        name = place_name(tail, lex, lex.place_nouns)
        if name is None or name == "start":
            continue
        if found is not None:
            return None  # two places said: the parser's reading stands
        found = " ".join(t.text for t in tail)
    if found is None:
        return None
    again = reparse(f"go to {found}")
    if [c.name for c in again.rcl] != ["go_to_location"]:
        return None
    saves = {str(c.arg) for c in parsed.rcl if c.name == "save_location"}
    if saves - {str(again.rcl[0].arg)}:
        return None  # another place named in the line
    return again
