"""A "there" that points back to the place said in the sentences before it.

"The box went to the attic. Go there.", "We meet in the blue room. Could you head over
there?", "The last one is for reception, where you started. Go back there." The parser
reads each sentence alone, so the going with "there" is a step forward or a turn around,
and the place is lost. A person hears one going, to the place just said. The line
qualifies when its last sentence is only a verb of going and "there" (with "back",
courtesy, fillers), and the sentences before it do nothing by themselves: they say what
or where, they do not drive. The place is a known one they mention, else the start
("where you started"), else the last name they give a place; a name the robot does not
know is asked about, as "go to the attic" would be.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nlnav_cli.dialog.readers.goings.going import mentions_of, says_started
from nlnav_cli.dialog.readers.shape.sentences import symbols_of
from nlnav_cli.dialog.wordsets import GoingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import place_name
from nlnav_cli.language.parse_result import ParseResult
from nlnav_cli.language.text.lexicon import Lexicon

_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")
_BREAKS = frozenset({"SEP", "FILL", "CTX", "VERB"})  # what ends a name: "at noon", "for me"


def going_back_there(
    text: str,
    lex: Lexicon,
    gw: GoingWords,
    resolve: Callable[[str], str | None],
    parse_one: Callable[[str], ParseResult],
) -> str | None:
    """The place (a known name, "start", or a name not known yet) a last sentence of only
    "go there" points back to, else None."""
    sentences = [s for s in _SENTENCE_END.split(text.strip()) if s.strip()]
    if len(sentences) < 2 or not _only_going_there(symbols_of(sentences[-1], lex), gw):
        return None
    before = " ".join(sentences[:-1])
    if parse_one(before).rcl:
        return None  # "Turn left. Go there.": the sentences before drive; nothing to point to
    syms = symbols_of(before, lex)
    known = mentions_of(syms, resolve, gw)
    if known:
        return known[-1][2]
    if any(says_started(s, gw) for s in syms):
        return "start"
    return _last_named(syms, lex, gw)


def only_going_there(text: str, lex: Lexicon, gw: GoingWords) -> bool:
    """ "go back there", "could you head over there": the text only sends the robot to a
    "there" said before it, and says no way."""
    return _only_going_there(symbols_of(text, lex), gw)


def _only_going_there(syms: list[Sym], gw: GoingWords) -> bool:
    """ "Go there.", "Can you go back there?", "head over there now please": a verb that
    sends, "there", and nothing else but fillers and courtesy."""
    if not any(s.text in gw.there for s in syms):
        return False
    verbs = [s for s in syms if s.cls == "VERB"]
    if not verbs or any(str(s.value) not in gw.sending for s in verbs):
        return False  # "wait there", "turn there": not a going
    return all(
        s.cls in ("VERB", "FILL", "SEP") or (s.cls == "DIR" and s.value == "back") for s in syms
    )


def _last_named(syms: list[Sym], lex: Lexicon, gw: GoingWords) -> str | None:
    """The last place a name is given to: "in the uh... the seminar room" -> "seminar
    room". Each article starts a candidate that runs up to the next filler, preposition or
    mark: "the seminar room at noon" names the room, "at noon" says when."""
    found = None
    for k, s in enumerate(syms):
        if s.text not in gw.articles:
            continue
        end = k + 1
        while end < len(syms) and syms[end].cls not in _BREAKS:
            end += 1
        name = place_name(syms[k:end], lex, lex.place_nouns)
        if name is not None and name != "start":
            found = name
    return found
