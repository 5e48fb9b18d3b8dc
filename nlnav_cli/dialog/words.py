"""The chat's own small vocabulary (yes/no answers, stop words, limits), read from data/dialog.toml.

Directions are the parser's job; these are the few words the dialog listens for
itself, kept as data so they can grow without touching code.
"""

from __future__ import annotations

import re
import tomllib
import unicodedata
from dataclasses import dataclass
from enum import StrEnum
from functools import lru_cache
from pathlib import Path
from typing import Any

from nlnav_cli.dialog.wordsets import (
    AliasWords,
    AsideWords,
    ChatWords,
    ErrandWords,
    GoingWords,
    NamingWords,
    PersonWords,
    RenamingWords,
    from_section,
)
from nlnav_cli.language.text.lexicon import load_lexicon
from nlnav_cli.messages import say
from nlnav_cli.paths import DATA_DIR

# Control and format characters (zero-width spaces, bidi marks, escapes) are dropped.
_INVISIBLE = {"Cc", "Cf", "Cs", "Co", "Cn"}
_PUNCT = re.compile(r"[^\w\s']+")


class Answer(StrEnum):
    YES = "yes"
    NO = "no"


@dataclass(frozen=True)
class DialogWords:
    yes: frozenset[str]
    no: frozenset[str]
    filler: frozenset[str]
    stop: frozenset[str]
    no_article_prefixes: tuple[str, ...]
    no_article_names: frozenset[str]
    max_line_chars: int
    max_quoted_words: int
    max_quoted_chars: int
    near_place_m: float
    at_place_m: float
    meta_phrases: dict[str, str]  # whole line -> meta-command name ("where am i" -> "where")
    naming: NamingWords  # how a line that names the place here is read (naming.py)
    going: GoingWords  # a line that only sends the robot to a known place (going.py)
    renaming: RenamingWords  # a known place given another name (renaming.py)
    aliases: AliasWords  # a name said another way (aliases.py)
    asides: AsideWords  # "where are you now, agent?"
    errands: ErrandWords  # "another one for Dr. Osei" (errands.py)
    persons: PersonWords  # "She's in the second exam room. Turn around, ..." (persons.py)
    chat: ChatWords  # "Thank you. Most efficient." (chat.py)
    opening_nouns: tuple[str, ...] = ()  # "door", "room": how the person named an opening
    help_examples: tuple[tuple[str, tuple[str, ...]], ...] = ()  # (kind, sentences) for :help


def load_words(path: Path | None = None) -> DialogWords:
    with open(path or DATA_DIR / "dialog.toml", "rb") as fh:
        raw = tomllib.load(fh)
    answers, places, limits = raw["answers"], raw["places"], raw["limits"]
    return DialogWords(
        yes=frozenset(answers["yes"]),
        no=frozenset(answers["no"]),
        filler=frozenset(answers["filler"]),
        stop=frozenset(raw["stop"]["words"]),
        no_article_prefixes=tuple(places["no_article_prefixes"]),
        no_article_names=frozenset(places["no_article_names"]),
        max_line_chars=int(limits["max_line_chars"]),
        max_quoted_words=int(limits["max_quoted_words"]),
        max_quoted_chars=int(limits["max_quoted_chars"]),
        near_place_m=float(limits["near_place_m"]),
        at_place_m=float(limits["at_place_m"]),
        meta_phrases={
            phrase: name for name, phrases in raw["meta_phrases"].items() for phrase in phrases
        },
        naming=from_section(NamingWords, raw["naming"]),
        going=from_section(GoingWords, raw["going"]),
        renaming=from_section(RenamingWords, raw["renaming"]),
        aliases=from_section(AliasWords, raw["aliases"]),
        asides=from_section(AsideWords, raw["asides"]),
        errands=from_section(ErrandWords, raw["errands"]),
        persons=from_section(PersonWords, raw["persons"]),
        chat=from_section(ChatWords, raw["chat"]),
        opening_nouns=tuple(raw["failures"]["opening_nouns"]),
        help_examples=tuple(
            (str(kind), tuple(str(x) for x in sentences))
            for kind, sentences in raw.get("help_examples", {}).items()
        ),
    )


def opening_noun(text: str, words: DialogWords, default: str = "opening") -> str:
    """The word the person used for an opening ("door" in 'enter the 4th door'), else default."""
    said = set(_PUNCT.sub(" ", text.lower()).split())
    said |= {w[:-1] for w in said if w.endswith("s")}  # "doors", "rooms"
    return next((noun for noun in words.opening_nouns if noun in said), default)


@lru_cache(maxsize=1)
def default_words() -> DialogWords:
    return load_words()


def clean_line(line: str) -> str:
    """Drop control and zero-width characters, turn tabs and odd spaces into one space."""
    out = []
    for ch in line:
        if ch in "\t\n\r\v\f" or unicodedata.category(ch) == "Zs":
            out.append(" ")
        elif unicodedata.category(ch) not in _INVISIBLE:
            out.append(ch)
    return " ".join("".join(out).split())


def _key(text: str) -> str:
    text = unicodedata.normalize("NFKC", text).lower().replace("\u2019", "'")
    return " ".join(_PUNCT.sub(" ", text).split())


def _covers(tokens: list[str], phrases: frozenset[str]) -> bool:
    """True when the tokens are a run of phrases ("sure go ahead" = "sure" + "go ahead")."""
    ok = [True] + [False] * len(tokens)
    for end in range(1, len(tokens) + 1):
        ok[end] = any(ok[s] and " ".join(tokens[s:end]) in phrases for s in range(end))
    return ok[-1]


def answer_of(line: str, words: DialogWords) -> Answer | None:
    """yes/no when the whole line is an answer ("yes please", "sure, go ahead"), else None."""
    tokens = [w for w in _key(line).split() if w not in words.filler][:12]
    if not tokens:
        tokens = _key(line).split()[:12]  # "ok then" -> filler only; fall back to all words
    if not tokens:
        return None
    if _covers(tokens, words.yes):
        return Answer.YES
    if _covers(tokens, words.no):
        return Answer.NO
    return None


_PIECES = re.compile(r"[,;.!?]+")


def meta_of(line: str, words: DialogWords) -> str | None:
    """The meta-command a whole line means ("where are you?" -> "where"), else None.

    A line of a few pieces means "where" too when one piece asks it and every other is a
    short aside ("where are you now, agent?"); a longer piece may be directions."""
    said = _meta_phrase(_key(line), words)
    if said is not None:
        return said
    pieces = [(key, _meta_phrase(key, words)) for key in map(_key, _PIECES.split(line)) if key]
    found = [m for _, m in pieces if m is not None]
    short = all(_is_aside(key, words.asides) for key, m in pieces if m is None)
    if len(set(found)) == 1 and found[0] in words.asides.meta_with_asides and short:
        return found[0]
    return _beside_remarks(line, words) or _asked_inside(line, words)


def _asked_inside(line: str, words: DialogWords) -> str | None:
    """ "Could you tell me where you are right now?", "For the record, can you confirm
    where you are at present?": one question, with a phrase of a meta-command that may
    take asides ("where you are") inside it, and no step in any of its words."""
    if not line.rstrip().endswith("?") or len(_SENTENCES.split(line.strip())) != 1:
        return None
    said = _key(line).split()
    found = {
        words.meta_phrases[" ".join(said[i:j])]
        for i in range(len(said))
        for j in range(i + 2, len(said) + 1)
        if " ".join(said[i:j]) in words.meta_phrases
    }
    if len(found) != 1 or not found <= words.asides.meta_with_asides:
        return None
    from nlnav_cli.dialog.readers.shape.route_free import is_route_free  # reads the line's shape
    from nlnav_cli.dialog.readers.shape.sentences import clauses_of

    lex = load_lexicon()
    places = lex.place_nouns | lex.goto_place_nouns
    for clause in clauses_of(line, lex):
        if not is_route_free(clause, lex, words.naming) or _sends_to(clause):
            return None
        if any(s.cls in _STEPS or s.text in places for s in clause):
            return None  # "where you are in the kitchen?", "where are you, left or right?"
    return found.pop()


_SENTENCES = re.compile(r"(?<=[.!?:])\s+")


def _beside_remarks(line: str, words: DialogWords) -> str | None:
    """ "Where are you now? Need it for the app.", "Where've you ended up? I can't see you
    from here.": one sentence asks, every other one is a remark that says no step (a
    statement with a subject may name a corner: "I can't see round corners")."""
    from nlnav_cli.dialog.readers.shape.route_free import (  # reads the line's shape
        is_route_free,
        unlike_steps,
    )
    from nlnav_cli.dialog.readers.shape.sentences import clauses_of

    sentences = [s for s in _SENTENCES.split(line.strip()) if _key(s)]
    if len(sentences) < 2:
        return None
    asked = [meta_of(s, words) for s in sentences]
    found = {m for m in asked if m is not None}
    if len(found) != 1 or not found <= words.asides.meta_with_asides:
        return None
    lex = load_lexicon()
    places = lex.place_nouns | lex.goto_place_nouns
    others = [s for s, m in zip(sentences, asked, strict=True) if m is None]
    for clause in (c for s in others for c in _unstated(clauses_of(s, lex))):
        if (
            not is_route_free(clause, lex, words.naming)
            or (
                clause[0].text not in words.naming.subjects  # "I can't see round corners"
                and any(
                    s.cls in _STEPS or s.text in places
                    for s in unlike_steps(clause, words.naming)  # "quick one for you"
                )
            )
            or _sends_to(clause)
        ):
            return None  # "Where are you? Go left.", "... I need you in the kitchen"
    return found.pop()


def _unstated(clauses: list[list[Any]]) -> list[list[Any]]:
    """The clauses of one sentence that are not a statement of how things are: "the motor
    sound is far away now, sort of round a corner", "just to be sure we are in the right
    place". A clause with a subject and its link ("sound is", "we are") and no verb says
    how things are, and so does a verbless clause after it ("sort of round a corner");
    the robot is told nothing to do in them."""
    out: list[list[Any]] = []
    stated = False
    for clause in clauses:
        verbless = not any(s.cls == "VERB" for s in clause)
        if verbless and (stated or _states(clause)):
            stated = True
            continue
        stated = False
        out.append(clause)
    return out


_STATE_LINKS = frozenset({"is", "are", "am", "was", "were"})
_STATE_SUBJECTS = frozenset({"i", "we", "it", "that", "this", "everything", "everyone"})


def _states(clause: list[Any]) -> bool:
    """ "the motor sound is far away", "we are in the right place": who or what, then a link."""
    for a, b in zip(clause, clause[1:], strict=False):
        if b.text in _STATE_LINKS and (
            a.text in _STATE_SUBJECTS or (a.cls == "OTHER" and a.value in ("NOUN", "PROPN"))
        ):
            return True
    return False


def _sends_to(clause: list[Any]) -> bool:
    """ "in the kitchen", "to Anna's office": a place said with where to be in it."""
    for k, s in enumerate(clause[:-1]):
        if s.text in _TO_PLACE:
            after = [t for t in clause[k + 1 : k + 4] if t.text not in ("the", "a", "my", "your")]
            if after and after[0].cls == "OTHER" and after[0].value in ("NOUN", "PROPN"):
                return True
    return False


_TO_PLACE = frozenset({"in", "into", "to", "at", "inside"})


# What a remark beside "where are you?" never holds: a step, or a place to be sent to.
_STEPS = frozenset({"VERB", "SIDE", "ORD", "NEXT", "LAST", "END", "DIR", "UNIT", "CARD", "NUM"})


def _is_aside(key: str, asides: AsideWords) -> bool:
    """A short piece beside a question that moves nothing: "may I ask", "are you lost",
    "agent"; a piece with a step word in it ("then go left") is no aside."""
    said = key.split()
    if len(said) > asides.max_words:
        return False
    lex = load_lexicon()
    steps = set(lex.verbs) | set(lex.directions) | set(lex.ordinals) | set(lex.cardinals)
    return not any(w in steps for w in said)


def _meta_phrase(key: str, words: DialogWords) -> str | None:
    said = key.split()
    while said and said[0] in words.filler:
        said = said[1:]  # "and where are you now": "you" is filler too, only the lead goes
    return (
        words.meta_phrases.get(key)
        or words.meta_phrases.get(" ".join(said))
        or words.meta_phrases.get(" ".join(w for w in said if w not in words.filler))
    )


def is_stop(line: str, words: DialogWords) -> bool:
    """True when the whole line asks the robot to stop ("stop", "halt!", "please stop")."""
    return _key(line) in words.stop


def place_phrase(name: str, words: DialogWords) -> str:
    """How a place is named in a sentence: 'the kitchen', but 'room 101' and 'my office'."""
    name = " ".join(name.split())
    low = name.lower()
    if (
        any(ch.isdigit() for ch in low)
        or low in words.no_article_names
        or low.startswith(("the ", "a ", "an "))
        or low.startswith(words.no_article_prefixes)
        or "'s " in low
        or low.endswith("'s")
    ):
        return name
    return f"the {name}"


def quote_words(unknown: tuple[str, ...] | list[str], words: DialogWords) -> str:
    """'moonwalk' or 'moonwalk', 'backflip': short, few, and safe to print."""
    shown = []
    for w in unknown[: words.max_quoted_words]:
        w = clean_line(w)
        if len(w) > words.max_quoted_chars:
            w = w[: words.max_quoted_chars] + "..."
        if w:
            shown.append(f"'{w}'")
    if len(unknown) > words.max_quoted_words:
        shown.append("...")
    return say("chat.words_join").join(shown)
