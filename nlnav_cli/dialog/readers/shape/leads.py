"""A lead word that starts a line and is no step of it: "Right, this is the den.",
"right mate, straight up the hall ...", "Right then. Out you go ...", "right so go up the
hall ...". A person who opens with "right" is getting on with it; the parser would read
a turn to the right. The word is set aside when it comes first, is closed off (a comma,
a stop, or a word that goes with it: "right then", "right mate"), and what follows does
not carry on a list of sides ("Right, left, then right." keeps it).
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nlnav_cli.dialog.wordsets import GoingWords
from nlnav_cli.language.parse_result import ParseResult

_WORD = re.compile(r"[\w']+")
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")


def without_first_lead(text: str, gw: GoingWords, parse_one: Callable[[str], ParseResult]) -> str:
    """``text`` without the lead word of its first sentence that says anything to do,
    when only greetings or chat come before it ("Bore da! Right then, up the passage ...");
    after a step ("Go to the end. Right, ...") "right" may be a turn, and stays."""
    led = without_line_lead(text, gw)
    sentences = _SENTENCE_END.split(text.strip())
    if led != text or len(sentences) < 2:
        return led
    for k in range(1, len(sentences)):
        if parse_one(" ".join(sentences[:k])).rcl:
            return text  # a step said before it: "right" may be a turn
        led = without_line_lead(sentences[k], gw)
        if led != sentences[k]:
            return " ".join([*sentences[:k], led, *sentences[k + 1 :]])
    return text


def without_line_lead(text: str, gw: GoingWords) -> str:
    """``text`` without the lead word it opens with, if it opens with one."""
    words = list(_WORD.finditer(text))
    if len(words) < 3 or words[0].group().lower() not in gw.leads:
        return text
    end = words[0].end()
    k = 1
    joined = not text[end : words[1].start()].strip()  # "right then", not "right, then"
    tail = joined and words[1].group().lower() in gw.lead_tails
    if tail:
        end, k = words[1].end(), 2
    between = text[end : words[k].start()]
    closed = any(ch in ",.!:;" for ch in between)
    if not (closed or tail):
        return text  # "right at the end": a turn
    if words[k].group().lower() in gw.side_words:
        return text  # "Right, left, right.": a list of turns
    return text[words[k].start() :]
