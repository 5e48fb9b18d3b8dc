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

from nlnav_cli.dialog.readers.naming import lead_off, says_a_step
from nlnav_cli.dialog.readers.sentences import symbols_of
from nlnav_cli.dialog.wordsets import NamingWords
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import Lexicon

_SENTENCES = re.compile(r"(?<=[.!?])\s+")
_PLACES = ("go_to_location", "save_location")


def without_asides(
    text: str,
    parsed: ParseResult,
    lex: Lexicon,
    nw: NamingWords,
    reparse: Callable[[str], ParseResult],
) -> tuple[ParseResult, str] | None:
    """(the parse, the text) of the line without its step-free sentences that hold the
    words it did not understand, or None when nothing is set aside."""
    if not parsed.rcl or not parsed.unknown:
        return None
    sentences = [s for s in _SENTENCES.split(text.strip()) if s.strip()]
    if len(sentences) < 2:
        return None
    unknown = {w for said in parsed.unknown for w in said.split()}
    kept: list[str] = []
    aside = False
    for sentence in sentences:
        syms = symbols_of(sentence, lex)
        holds_unknown = any(s.text in unknown for s in syms)
        if holds_unknown and not says_a_step(lead_off(syms, lex, nw)):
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


def _places(parsed: ParseResult) -> list[tuple[str, str]]:
    return [(c.name, str(c.arg)) for c in parsed.rcl if c.name in _PLACES]
