"""What "no" and "not" say: a question tag, a choice asked, "no" said for "do not", "with
not door" for "with no door", and "no door" said of the opening before it.

Read after spelling, so a dialect's "nae" is already "not".
"""

from __future__ import annotations

from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.normalizing.readings import JOINING
from nlnav_cli.language.text.normalizing.tokens import SENTENCE_ENDS


def tag_questions(words: list[str]) -> list[str]:
    """ "go out from the room, no?", "turn left at the end, right?": a question tag asks
    the listener to agree; it neither negates the clause nor turns right. "Right?" is a
    tag only after a clause that already has its side ("go to the end, right?" may ask
    which way), or one that says how things are ("you're facing the door, right?"), or
    said on its own and agreed to ("... the front. Right? ok.")."""
    out: list[str] = []
    for k, w in enumerate(words):
        tag = w in ("no", "right") and words[k + 1 : k + 2] == ["?"] and bool(out)
        tag = tag and out[-1] not in SENTENCE_ENDS
        if tag and w == "right":  # said apart: "... on the right?" asks about that side
            start = max((j + 1 for j, t in enumerate(out) if t in SENTENCE_ENDS), default=0)
            sided = bool({"left", "right"} & set(out[start:]))
            tag = out[-1] == "," and (sided or out[start] in _SAYING_HOW_IT_IS)
            tag = tag or out[-1] in _EASY  # "that's the living room, easy right?"
        if w == "right" and words[k + 1 : k + 2] == ["?"] and (not out or out[-1] in SENTENCE_ENDS):
            tag = words[k + 2 : k + 3] in (["ok"], ["okay"], ["good"])  # "... Right? ok. Go"
        if tag:
            if out and out[-1] == ",":  # ("Right? ok." may open the text)
                out.pop()
            continue
        out.append(w)
    return out


# a clause that says how things are, not where to go: "you are facing the door, right?"
_SAYING_HOW_IT_IS = frozenset({"you", "we", "it", "that", "this", "i", "there"})
_EASY = frozenset({"easy", "simple", "ok", "okay"})


def choices_asked(words: list[str]) -> list[str]:
    """ "Left or right? Left.": a question that offers both sides, with its answer after it,
    is no step of its own; only the answer turns."""
    out: list[str] = []
    k = 0
    while k < len(words):
        pair = words[k : k + 4]
        asked = len(pair) == 4 and pair[1] == "or" and pair[3] == "?"
        if asked and {pair[0], pair[2]} == {"left", "right"} and k + 4 < len(words):
            k += 4
            continue
        out.append(words[k])
        k += 1
    return out


def no_before_a_noun(words: list[str], lex: Lexicon) -> list[str]:
    """ "wi nae door", "with not door": "not" between "with" and a door noun is "no" (Scots
    "nae" is both); "not door on left" (a learner's article dropped) stays a negation."""
    out = list(words)
    for k in range(1, len(out) - 1):
        if out[k] == "not" and out[k - 1] in _WITH and out[k + 1] in lex.door_nouns:
            out[k] = "no"
    return out


def no_door_said_apart(words: list[str], lex: Lexicon) -> list[str]:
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


def no_before_a_verb(words: list[str], lex: Lexicon) -> list[str]:
    """ "no go the right one", "no take the first": a learner's and a pidgin's "do not";
    "no, go left" (a comma between) is an answer, not this."""
    out: list[str] = []
    for k, w in enumerate(words):
        nxt = words[k + 1] if k + 1 < len(words) else ""
        starts = not out or not out[-1].isalpha() or out[-1] in JOINING
        if w == "no" and nxt in lex.verbs and starts:
            out.extend(("do", "not"))
        else:
            out.append(w)
    return out
