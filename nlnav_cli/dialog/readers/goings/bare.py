"""A place said alone as where to go: "Conference room. Now.", "The greenhouse, please."

The parser finds no step in a name said alone, and the robot would ask the person to say
it another way. A person hears an order with its verb left out: go there. The line
qualifies when one sentence is only a name with the shape of one (an article or owner, a
kind of place, a number: "the snug", "my office", "room 4"; or a name the robot knows),
and every other sentence is only words of hurry or courtesy: no step, no verb, no other
name. A name said alone on arriving names the place instead (namings/naming.py); this
reader is asked only when nothing else read the line.
"""

from __future__ import annotations

from collections.abc import Callable

from nlnav_cli.dialog.readers.shape.route_free import is_route_free, lead_off
from nlnav_cli.dialog.readers.shape.sentences import sentences_of, split_clauses, symbols_of
from nlnav_cli.dialog.wordsets import NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import place_name
from nlnav_cli.language.text.lexicon import Lexicon

_MAX_WORDS = 4  # "the big meeting room"
_NAME_TAGS = frozenset({"NOUN", "PROPN", "VERB", "ADJ", "AUX"})  # what hurry never holds


def _shaped(body: list[Sym], nw: NamingWords) -> bool:
    """ "the snug", "my office", "conference room", "room 4": the shape of a name."""
    return body[0].text in nw.whose or any(
        s.cls in ("ENTR", "PATH") or any(c.isdigit() for c in s.text) for s in body
    )


def _clausal(s: Sym, nw: NamingWords) -> bool:
    """A mark, a link or a verb: the words around it are a clause, not a name alone
    ("the kitchen is dark")."""
    return s.cls == "SEP" or s.text in nw.links or (s.cls == "OTHER" and s.value in _VERBS)


_VERBS = frozenset({"VERB", "AUX"})


def _only_hurry(body: list[Sym], lex: Lexicon, nw: NamingWords) -> bool:
    """ "Now.", "Quickly please.", "Ugh.": no step, no verb, nothing that may be a name."""
    return is_route_free(body, lex, nw) and not any(
        s.cls in ("ENTR", "PATH", "START", "VERB") or (s.cls == "OTHER" and s.value in _NAME_TAGS)
        for s in body
    )


def bare_going(
    text: str, lex: Lexicon, nw: NamingWords, is_known: Callable[[str], bool]
) -> str | None:
    """The place a line says alone as where to go, else None."""
    found: str | None = None
    for sentence, end in sentences_of(symbols_of(text, lex)):
        if end == "?":
            return None  # "the snug?": asked, not sent
        for clause in split_clauses(sentence):
            body = lead_off(clause, lex, nw)
            if not body:
                continue
            alone = len(body) <= _MAX_WORDS and not any(_clausal(s, nw) for s in body)
            named = place_name(body, lex, lex.place_nouns) if alone and found is None else None
            if named and named != "start" and (_shaped(body, nw) or is_known(named)):
                found = named
            elif not _only_hurry(body, lex, nw):
                return None
    return found
