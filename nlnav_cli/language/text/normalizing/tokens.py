"""The token stream: characters cleaned, the text split into tokens, lexicon phrases rewritten.

These are the mechanical steps of ``normalize``: they know no word's meaning, only its
characters and the lexicon's phrase table.
"""

from __future__ import annotations

import re
import unicodedata

from nlnav_cli.language.text.lexicon import Phrase
from nlnav_cli.language.text.shouted import without_shouting

_TOKEN = re.compile(
    r"(?<![\w.])-\d+(?:\.\d+)?(?:st|nd|rd|th)?"  # a negative number
    r"|\d+(?:\.\d+)?(?:st|nd|rd|th)?(?![\w])"  # 2, 2.5, 2nd
    r"|\d+(?:\.\d+)?"  # 2 in "2m"
    r"|[^\W\d_][^\W_]*(?:'[^\W\d_]+)?"  # words in any script ("str8"), with an apostrophe
    r"|->|=>|[^\w\s]",  # arrows and single punctuation marks
)
_DROP_CATEGORIES = ("C", "S")  # control, format, private, unassigned; symbols and emoji
_KEEP_SYMBOLS = frozenset("&+>")


_WORD_HYPHEN = re.compile(r"(?<=[^\W\d_])-(?=[^\W\d_])")  # "second-to-last", "x-ray"


_TELEGRAM_STOP = re.compile(r"\bSTOP\b")
_LETTER = re.compile(r"[^\W\d_]")


def clean_characters(text: str) -> str:
    text = without_shouting(unicodedata.normalize("NFKC", text))
    rest = _TELEGRAM_STOP.sub("", text)  # "UP HALL STOP RIGHT STOP": a telegram's full stop;
    if len(_TELEGRAM_STOP.findall(text)) >= 2 and _LETTER.search(rest):  # "STOP! STOP!" stops
        text = _TELEGRAM_STOP.sub(" . ", text)
    text = _WORD_HYPHEN.sub(" ", text)  # a hyphen inside a word joins it; a dash between splits
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    out = []
    for ch in text:
        if ch in "\n\r\t":
            out.append(" . " if ch != "\t" else " ")
            continue
        cat = unicodedata.category(ch)
        if cat[0] in _DROP_CATEGORIES and ch not in _KEEP_SYMBOLS:
            out.append(" ")
        else:
            out.append(ch)
    return "".join(out).lower()


def tokenize(text: str) -> list[str]:
    return _TOKEN.findall(text)


def _by_first_word(
    rewrites: tuple[tuple[Phrase, Phrase], ...],
) -> dict[str, list[tuple[Phrase, Phrase]]]:
    index: dict[str, list[tuple[Phrase, Phrase]]] = {}
    for src, dst in rewrites:  # already longest first; kept in that order per word
        if src:
            index.setdefault(src[0], []).append((src, dst))
    return index


_INDEX: dict[int, tuple[tuple, dict[str, list[tuple[Phrase, Phrase]]]]] = {}


def apply_rewrites(words: list[str], rewrites: tuple[tuple[Phrase, Phrase], ...]) -> list[str]:
    """Replace lexicon phrases left to right, longest first at each position.

    The rewrites are looked up by their first word (hundreds of them, tried at every
    word, were most of a sentence's parse time)."""
    cached = _INDEX.get(id(rewrites))
    if cached is None or cached[0] is not rewrites:
        cached = (rewrites, _by_first_word(rewrites))
        _INDEX[id(rewrites)] = cached
    index = cached[1]
    out: list[str] = []
    i = 0
    while i < len(words):
        for src, dst in index.get(words[i], ()):
            n = len(src)
            if tuple(words[i : i + n]) == src:
                out.extend(dst)
                i += n
                break
        else:
            out.append(words[i])
            i += 1
    return out


SENTENCE_ENDS = frozenset({".", "!", "?", ";"})  # the marks a sentence ends with
