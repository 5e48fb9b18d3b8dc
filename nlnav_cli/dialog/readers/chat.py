"""Lines that are only chat, read as a person hears them.

"Thank you. Most efficient.", "Quiet night. Thanks, partner.", "Night night.": thanks or a
sign-off, and nothing of a route in any clause, is courtesy, whatever other words it holds
that the robot does not know. Asking "could you say it another way?" would be odd.
"""

from __future__ import annotations

from nlnav_cli.dialog.readers.naming import is_route_free
from nlnav_cli.dialog.readers.sentences import clauses_of
from nlnav_cli.dialog.wordsets import ChatWords, NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.text.lexicon import Lexicon


def is_thanks(text: str, lex: Lexicon, cw: ChatWords, nw: NamingWords) -> bool:
    """Thanks or a sign-off, with no clause that says a step."""
    clauses = clauses_of(text, lex)
    if not clauses or not all(is_route_free(c, lex, nw) for c in clauses):
        return False
    thanked = [any(s.text in cw.thanks_words for s in c) for c in clauses]
    return any(thanked) and not any(
        _asks_to_do(c, nw) for c, thanks in zip(clauses, thanked, strict=True) if not thanks
    )


def _asks_to_do(clause: list[Sym], nw: NamingWords) -> bool:
    """ "now moonwalk", "dance": a step the robot does not know, not a remark."""
    first = clause[0]
    return first.text in nw.onward or (first.cls == "OTHER" and first.value == "VERB")
