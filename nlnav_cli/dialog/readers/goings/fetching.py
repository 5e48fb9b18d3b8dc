"""A thing to fetch, and where it is said beside it: a going to that place.

"I think I left my scarf in the attic. Could you fetch it?", "get me my book its in the
lounge", "My keys are in the study, would you go and have a look?" A person hears one
errand: go where the thing is. The parser reads the statement word by word, and "left"
(of leaving a thing behind) is a turn. The line qualifies when one clause says where a
thing is (someone or something, then "in" and a place's name at its end), a clause asks
for it to be fetched or looked for, and nothing else in the line says a step. It is read
again as "go to" the place; a place the robot does not know is asked about.
"""

from __future__ import annotations

from nlnav_cli.dialog.readers.shape.sentences import clauses_of
from nlnav_cli.dialog.wordsets import ErrandWords, NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import place_name
from nlnav_cli.language.text.lexicon import Lexicon

# What says a step: no word of these classes may stand anywhere but in the place's name.
_STEPS = frozenset({"SIDE", "ORD", "NEXT", "LAST", "END", "UNIT", "NUM", "BADNUM", "PAST"})
_STEPS |= {"MULT", "JUNC", "BEND", "CARD", "DIR"}


def fetch_line(text: str, lex: Lexicon, ew: ErrandWords, nw: NamingWords) -> str | None:
    """ "go to PLACE" for a thing to fetch said with where it is, else None."""
    clauses = clauses_of(text, lex)
    where: tuple[int, int, str] | None = None  # (clause, where "in" is, the place's words)
    for k, clause in enumerate(clauses):
        found = _where_it_is(clause, lex, ew)
        if found is not None:
            where = (k, *found)
    if where is None:
        return None
    verbs = lex.errand_verbs | ew.carry_verbs | ew.go_verbs
    asked = False
    for k, clause in enumerate(clauses):
        said = clause[: where[1]] if k == where[0] else clause
        if any(s.text in ew.fetch_words for s in said):
            asked = True
        if k == where[0]:
            steps = [s for s in said if s.cls in _STEPS and s.text not in ew.left_behind]
        else:
            steps = [s for s in said if s.cls in _STEPS]
        if steps or any(s.cls == "VERB" and s.text not in verbs for s in said):
            return None  # "... in the attic, turn left": a route beside it
    return f"go to {where[2]}" if asked else None


def _where_it_is(clause: list[Sym], lex: Lexicon, ew: ErrandWords) -> tuple[int, str] | None:
    """(where "in" is, the place) when the clause says where a thing is: someone or
    something ("I", "it", "my keys") before the last "in", a place's name after it."""
    at = [j for j, s in enumerate(clause) if s.text in ew.sought_in]
    if not at:
        return None
    j = at[-1]
    rest = clause[j + 1 :]
    if not any(s.text in ew.holders for s in clause[:j]):
        return None  # "go in the lounge": no thing said to be there
    if any(s.cls in _STEPS and not (s.cls == "DIR" and s.value == "back") for s in rest):
        return None  # "in the second room": a route, not a name ("the back bedroom" is one)
    name = place_name(rest, lex, lex.goto_place_nouns)
    if name is None or name == "start":
        return None
    return j, " ".join(s.text for s in rest)
