"""Text clean-up before any parsing: the same words however they were typed.

Steps, in order: cap the length (the model's time grows with it), Unicode
NFKC, turn arrows and pictures that stand for words into them (``symbols``), drop
control/format/zero-width characters and other symbols such as emoji,
lowercase, split into word/number/punctuation tokens, expand contractions,
apply the lexicon's phrase rewrites, spell out texting abbreviations, correct
typos against the lexicon, then rewrite again (abbreviations can complete a
phrase). The result is a tuple of tokens; spaCy sees exactly these tokens.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from nlnav_cli.language.text.clock import clock_positions
from nlnav_cli.language.text.inflect import verb_forms
from nlnav_cli.language.text.lexicon import Lexicon, Phrase
from nlnav_cli.language.text.run_together import MIN_LETTERS, split_run_together
from nlnav_cli.language.text.shouted import without_shouting
from nlnav_cli.language.text.symbols import symbols_to_words
from nlnav_cli.language.text.typos import correct_word, r_less, slot_typo

_TOKEN = re.compile(
    r"(?<![\w.])-\d+(?:\.\d+)?(?:st|nd|rd|th)?"  # a negative number
    r"|\d+(?:\.\d+)?(?:st|nd|rd|th)?(?![\w])"  # 2, 2.5, 2nd
    r"|\d+(?:\.\d+)?"  # 2 in "2m"
    r"|[^\W\d_][^\W_]*(?:'[^\W\d_]+)?"  # words in any script ("str8"), with an apostrophe
    r"|->|=>|[^\w\s]",  # arrows and single punctuation marks
)
_DROP_CATEGORIES = ("C", "S")  # control, format, private, unassigned; symbols and emoji
_KEEP_SYMBOLS = frozenset("&+>")


@dataclass(frozen=True)
class Normalized:
    """The cleaned token stream; ``truncated`` says the input was cut at ``max_chars``."""

    words: tuple[str, ...]
    truncated: bool
    corrections: tuple[tuple[str, str], ...]

    @property
    def text(self) -> str:
        return " ".join(self.words)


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


_NUMBER_SIGNS = frozenset({"#", "number", "nr", "num"})  # "door #2", "room number 3"


def _an_for_and(words: list[str]) -> list[str]:
    """ "tun roun an go out", "an tek di second": "an" before a consonant is "and" said
    short, never the article, which comes before a vowel sound ("an hour", "an opening")."""
    out = list(words)
    for k in range(len(out) - 1):
        nxt = out[k + 1]
        if out[k] == "an" and nxt.isalpha() and nxt[0] not in "aeiouh" and len(nxt) > 1:
            out[k] = "and"
    return out


def _ordinal(n: int) -> str:
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def _numbers_said(words: list[str], lex: Lexicon) -> list[str]:
    """ "door #2" and "door 2" are the second door ("room number 3" stays a name);
    "thirteen and a half metres" is 13.5 metres."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        nxt = words[k + 1] if k + 1 < len(words) else ""
        counted = bool(out) and out[-1] in lex.door_nouns and not out[-1].startswith("room")
        if w in _NUMBER_SIGNS and nxt.isdigit() and 0 < int(nxt) < 100 and counted:
            out.append(_ordinal(int(nxt)))
            k += 2
            continue
        after = words[k + 1] if k + 1 < len(words) else ""
        unit = lex.abbreviations.get(after, after) in lex.units  # "the door 2 m ahead"
        unit = unit or after == "/"  # "out the door 2/3 right": a step's number
        if counted and w.isdigit() and 0 < int(w) <= lex.max_count and not unit:
            out.append(_ordinal(int(w)))  # "door 1 no, door 2 yes": counted, as "door #2"
            k += 1
            continue
        counting = len(out) > 1 and out[-2] in lex.door_nouns and out[-1][:-2].isdigit()
        if w == "," and counting and nxt == str(int(out[-1][:-2]) + 1):
            out.extend((",", out[-2], _ordinal(int(nxt))))  # "door 1, 2, 3": door 2, door 3
            k += 2
            continue
        digits = _digit_by_digit(words[k:], lex)
        if digits:
            out.append(str(int("".join(map(str, digits)))))  # "turn one-eight-zero": 180
            k += len(digits)
            continue
        value = float(w) if re.fullmatch(r"\d+(?:\.\d+)?", w) else lex.cardinals.get(w)
        if value is not None and words[k + 1 : k + 4] == ["and", "a", "half"]:
            out.append(f"{float(value) + 0.5:g}")
            k += 4
            continue
        out.append(w)
        k += 1
    return out


def _digit_by_digit(words: list[str], lex: Lexicon) -> list[int]:
    """The digits of a number said one by one, as pilots and radio operators say a heading
    ("one-eight-zero", "two seven zero"): three or more digit words in a row, the first not
    zero. Fewer is ordinary speech ("one or two doors"), and "one two three" is counting."""
    run: list[int] = []
    for w in words:
        value = lex.cardinals.get(w)
        if value is None or not 0 <= value <= 9 or value != int(value):
            break
        run.append(int(value))
    counting = all(b == a + 1 for a, b in zip(run, run[1:], strict=False))
    return run if len(run) >= 3 and run[0] != 0 and not counting else []


def _titles(words: list[str], lex: Lexicon) -> list[str]:
    """ "Dr. Okafor", "Mr. Wang": a title before a name is a person, and its full stop
    ends no sentence ("dr" alone stays the texter's "door": "2nd dr on the left")."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        step = 2 if words[k + 1 : k + 2] == ["."] else 1
        name = words[k + step] if k + step < len(words) else ""
        if w in lex.titles and name.isalpha() and not lex.known_word(name):
            out.append(lex.titles[w])
            k += step
            continue
        out.append(w)
        k += 1
    return out


_DEMONSTRATIVES = frozenset({"that", "this"})


def _a_place_noun(w: str, lex: Lexicon) -> bool:
    """A noun for a part of a building or a thing in it (looked up only when needed)."""
    return any(
        w in nouns
        for nouns in (lex.bend_nouns, lex.junction_nouns, lex.entrance_nouns, lex.path_nouns)
    ) or w in lex.furniture_nouns


def _demonstratives(words: list[str], lex: Lexicon) -> list[str]:
    """ "right after that corner": "that" before a place noun is "the", and after a door
    noun it is that door, so no rewrite reads "after that" as "then" there."""
    out = []
    for k, w in enumerate(words):
        after = w in _DEMONSTRATIVES and k and words[k - 1] in lex.after_words
        if after and k + 1 < len(words) and _a_place_noun(words[k + 1], lex):
            w = "the"
        elif after and k > 1 and words[k - 2] in lex.entrance_nouns:
            w = "it"  # "the next door after that is on your left": after that one
        out.append(w)
    return out


def _verbs_as_nouns(words: list[str], lex: Lexicon) -> list[str]:
    """ "go straight to the cross, turn left", "till cross": a verb where its noun goes
    (after an article or a word of arriving, with no object after it) is the noun; one
    typed apart from its ending ("the cross sing") is joined again."""
    out: list[str] = []
    k = 0
    while k < len(words):
        w, nxt = words[k], words[k + 1] if k + 1 < len(words) else ""
        noun = lex.noun_forms.get(w)
        if noun and nxt and noun in (w + nxt, w[:-1] + nxt):  # "cross ing", "cross sing"
            out.append(noun)
            k += 2
            continue
        led = k > 0 and (words[k - 1] in _DETERMINERS or words[k - 1] in _ARRIVING_AT)
        takes = nxt in _DETERMINERS or nxt in _OBJECTS or nxt in lex.path_nouns
        out.append(noun if noun and led and not takes else w)
        k += 1
    return out


def _run_together(
    w: str, lex: Lexicon, stop_words: frozenset[str], real_words: frozenset[str]
) -> list[str] | None:
    """ "goupthehall": the words of a token typed without its spaces (run_together)."""
    if len(w) < MIN_LETTERS or w in real_words or lex.known_word(w) or w in stop_words:
        return None
    # A lexicon word the model does not know ("fwd") is a short form, like "dont".
    return split_run_together(
        w,
        lambda p: p in stop_words or lex.known_word(p) and p in real_words,
        real_words,
        lambda p: p in lex.contractions or p in lex.abbreviations or lex.known_word(p),
        lambda p: lex.known_word(p) and p not in stop_words,
        stop_words,
    )


def normalize(
    text: str, lex: Lexicon, stop_words: frozenset[str], real_words: frozenset[str] = frozenset()
) -> Normalized:
    truncated = len(text) > lex.max_chars
    text = clean_characters(symbols_to_words(text[: lex.max_chars], lex.symbol_words))
    words: list[str] = []
    for w in tokenize(text):
        if w == "'" and words and words[-1] + w in lex.abbreviations:
            words[-1] += w  # "an'": "and"; "goin'" and "'ere" just lose the mark
            continue
        if w == "'" and words and words[-1] + w in lex.elided_articles:
            words[-1] = "the"  # "t' corridor": the elided article typed apart from its noun
            continue
        w = w.strip("'")
        if not w:
            continue
        article = next((a for a in lex.elided_articles if w.startswith(a)), "")
        if article and w[len(article) :].isalpha() and len(w) > len(article) + 1:
            words.append("the")  # "t'end", "th'corner": the article, elided
            w = w[len(article) :]
        words.extend(lex.contractions.get(w, w).split())
    words = [w[:-2] if w.endswith("'s") and len(w) > 2 else w for w in words]
    words = _an_for_and(words)
    words = clock_positions(_numbers_said(words, lex), lex)
    words = _demonstratives(words, lex)
    words = _titles(words, lex)
    words = _verbs_as_nouns(apply_rewrites(words, lex.rewrites), lex)
    corrections: list[tuple[str, str]] = []
    fixed: list[str] = []
    for k, w in enumerate(words):
        new = lex.abbreviations.get(w)
        if new is None and w in lex.dialect_ones and _takes_one(fixed[-1:], words[k + 1 :], lex):
            new = lex.dialect_ones[w]  # "the third een", "een o them"; "go een" is "in"
        if new is None and w in lex.dialect_spellings:
            new = lex.dialect_spellings[w]  # "den turn left", "the yin before"; "the den" is a room
            if fixed and fixed[-1] in _DETERMINERS and new in _NO_NOUNS:
                new = None
        if new is None:
            new = r_less(w, lex, real_words)
            if new == w:
                new = correct_word(w, lex, stop_words, real_words)
            if new == w:
                new = slot_typo(fixed[-1] if fixed else "", w, words[k + 1 : k + 2], lex)
            run = _run_together(w, lex, stop_words, real_words) if new == w else None
            if run is not None:  # "goupthehall": words typed without their spaces
                new = " ".join(lex.contractions.get(p, p) for p in run)
            if new != w:
                corrections.append((w, new))
        fixed.extend(new.split())
    words = _no_before_a_noun(_no_before_a_verb(_your_side(_tag_questions(fixed)), lex), lex)
    words = _no_door_said_apart(words, lex)
    words = _open_as_a_noun(words, lex, stop_words)
    words = apply_rewrites(words, lex.rewrites)
    words = _gerund_asked_for(words, lex)
    return Normalized(tuple(words), truncated, tuple(corrections))


_DETERMINERS = frozenset({"the", "a", "an", "my", "your", "our", "his", "her", "their"})
_ARRIVING_AT = frozenset({"to", "till", "til", "until", "untill", "at", "reach"})
_OBJECTS = frozenset({"it", "this", "that", "over", "through", "straight", "into", "across"})
_NO_NOUNS = _DETERMINERS | {"then", "there", "them", "that", "before", "you", "yourself"}
_JOINING = frozenset({"and", "but", "then", "just"})


_PLACING = frozenset({"on", "to", "at", "by", "in"})
_BEFORE_ONE = _DETERMINERS | {"this", "that", "next", "last", "other", "each", "only"}


def _takes_one(before: list[str], after: list[str], lex: Lexicon) -> bool:
    """ "the next ...", "the third ...", "... of them": where the pronoun "one" stands."""
    if after[:1] in (["o"], ["of"]):
        return True
    return bool(before) and (before[0] in _BEFORE_ONE or before[0] in lex.ordinals)


def _your_side(words: list[str]) -> list[str]:
    """ "on ya right", "to yu left": "ya"/"yu"/"u" read as "you" is "your" before a side."""
    out = list(words)
    for k in range(1, len(out) - 1):
        if out[k] == "you" and out[k - 1] in _PLACING and out[k + 1] in ("left", "right"):
            out[k] = "your"
    return out


_COPULAS = frozenset({"is", "are", "was", "were", "be", "been", "stands", "stays"})


def _open_as_a_noun(words: list[str], lex: Lexicon, stop_words: frozenset[str]) -> list[str]:
    """ "big open on left, no door", "right side big open, enter": "open" after a word of
    width, with no noun after it, is the opening itself. After a link it stays a state
    ("the door is wide open on your left"), and "the big open one" has its noun."""
    out = list(words)
    for k in range(1, len(out)):
        if out[k] != "open" or out[k - 1] not in lex.wide_words or out[k - 1] == "open":
            continue
        nxt = out[k + 1] if k + 1 < len(out) else ""
        bare = not nxt or not nxt.isalpha() or (nxt in stop_words and nxt not in _ONES)
        if bare and (k < 2 or out[k - 2] not in _COPULAS):
            out[k] = "opening"
    return out


_ONES = frozenset({"one", "ones"})


_GERUNDS: dict[int, tuple[dict, dict[str, str]]] = {}
SENTENCE_ENDS = frozenset({".", "!", "?", ";"})  # the marks a sentence ends with


def _gerund_asked_for(words: list[str], lex: Lexicon) -> list[str]:
    """ "would you mind going to the lab?", "do you mind heading back": a politeness formula
    (read as "please") asks for the verb after it, so its -ing form is the order."""
    if "please" not in words:
        return words
    cached = _GERUNDS.get(id(lex.verbs))
    if cached is None or cached[0] is not lex.verbs:
        ing = {f: v for v in lex.verbs for f in verb_forms(v, {}) if f.endswith("ing")}
        cached = _GERUNDS[id(lex.verbs)] = (lex.verbs, ing)
    bases, out, pending, asked = cached[1], list(words), False, False
    for k in range(1, len(out)):
        before = out[k - 1]
        pending = pending or before == "please"  # "please, if it's no trouble, going to ..."
        first = pending and before in ("please", ",")
        more = asked and (before in _JOINING or before == ",")  # "... and taking the next"
        if out[k] in bases and (first or more):
            out[k], pending, asked = bases[out[k]], False, True
        elif out[k] in SENTENCE_ENDS:
            pending = asked = False
    return out


def _tag_questions(words: list[str]) -> list[str]:
    """ "go out from the room, no?", "turn left at the end, right?": a question tag asks
    the listener to agree; it neither negates the clause nor turns right. "Right?" is a
    tag only after a clause that already has its side ("go to the end, right?" may ask
    which way)."""
    out: list[str] = []
    for k, w in enumerate(words):
        tag = w in ("no", "right") and words[k + 1 : k + 2] == ["?"] and bool(out)
        tag = tag and out[-1] not in SENTENCE_ENDS
        if tag and w == "right":  # said apart: "... on the right?" asks about that side
            tag = out[-1] == ","
            start = max((j + 1 for j, t in enumerate(out) if t in SENTENCE_ENDS), default=0)
            tag = tag and bool({"left", "right"} & set(out[start:]))
        if tag:
            if out[-1] == ",":
                out.pop()
            continue
        out.append(w)
    return out


def _no_before_a_noun(words: list[str], lex: Lexicon) -> list[str]:
    """ "wi nae door", "with not door": "not" between "with" and a door noun is "no" (Scots
    "nae" is both); "not door on left" (a learner's article dropped) stays a negation."""
    out = list(words)
    for k in range(1, len(out) - 1):
        if out[k] == "not" and out[k - 1] in _WITH and out[k + 1] in lex.door_nouns:
            out[k] = "no"
    return out


def _no_door_said_apart(words: list[str], lex: Lexicon) -> list[str]:
    """ "the big opening on your left, right away, no door": "no door" after a comma, and
    nothing after it but the clause's end, is said of the opening before it (as "the
    opening with no door" is), not a correction of it ("no, ...")."""
    out: list[str] = []
    for k, w in enumerate(words):
        if w == "," and words[k + 1 : k + 2] in (["no"], ["without"]):
            rest = words[k + 2 :]
            rest = rest[1:] if rest[:1] in (["a"], ["an"], ["any"]) else rest
            door = bool(rest) and rest[0] in lex.door_nouns and not rest[0].startswith("room")
            said = words[max(0, k - 8) : k]  # an opening said just before, in this sentence
            said = said[max((j + 1 for j, t in enumerate(said) if t in SENTENCE_ENDS), default=0) :]
            opening = any(t in lex.door_nouns or t in lex.opening_nouns for t in said)
            if door and opening and (rest[1:2] or ["."])[0] in _CLAUSE_END:
                continue
        out.append(w)
    return out


_CLAUSE_END = frozenset({".", ",", ";", "!", "?", "at", "in", "and", "then"})


_WITH = frozenset({"with", "wi"})


def _no_before_a_verb(words: list[str], lex: Lexicon) -> list[str]:
    """ "no go the right one", "no take the first": a learner's and a pidgin's "do not";
    "no, go left" (a comma between) is an answer, not this."""
    out: list[str] = []
    for k, w in enumerate(words):
        nxt = words[k + 1] if k + 1 < len(words) else ""
        starts = not out or not out[-1].isalpha() or out[-1] in _JOINING
        if w == "no" and nxt in lex.verbs and starts:
            out.extend(("do", "not"))
        else:
            out.append(w)
    return out
