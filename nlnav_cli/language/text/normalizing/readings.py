"""Words read by the words beside them: "an" said for "and", a title before a name, "that"
for "the", a verb where its noun goes, "you" for "your", "open" for an opening, the verb
a politeness formula asks for, and "Right," that opens the directions.

None corrects a spelling (``spelling``) or reads a negation (``negation``); those share
the closed word sets here (``DETERMINERS``, ``JOINING``).
"""

from __future__ import annotations

from nlnav_cli.language.text.inflect import verb_forms
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.normalizing.tokens import SENTENCE_ENDS

DETERMINERS = frozenset({"the", "a", "an", "my", "your", "our", "his", "her", "their"})
_ARRIVING_AT = frozenset({"to", "till", "til", "until", "untill", "at", "reach"})
_OBJECTS = frozenset({"it", "this", "that", "over", "through", "straight", "into", "across"})


JOINING = frozenset({"and", "but", "then", "just"})


def an_for_and(words: list[str]) -> list[str]:
    """ "tun roun an go out", "an tek di second": "an" before a consonant is "and" said
    short, never the article, which comes before a vowel sound ("an hour", "an opening")."""
    out = list(words)
    for k in range(len(out) - 1):
        nxt = out[k + 1]
        if out[k] == "an" and nxt.isalpha() and nxt[0] not in "aeiouh" and len(nxt) > 1:
            out[k] = "and"
    return out


def right_to_begin(words: list[str]) -> list[str]:
    """ "Right, so first turn around", "Right then, up the hall we go", "Right, troop, on my
    mark": "right" that opens the directions, set off by its comma, is the speaker getting
    started, not a side. Not when a side follows at once ("Right, left, then the second
    door": a string of turns) or "then" does ("Right, then the first left")."""
    k = 0
    while k < len(words) and words[k] in _LEAD_INS:
        k += 1
    if words[k : k + 1] != ["right"]:
        return words
    after = words[k + 1 : k + 3]
    if after[:1] == [","]:  # ("right. wide gap." is a telegram's turn)
        cut = k + 2
    elif after in (["then", ","], ["then", "."], ["now", ","], ["so", ","]) or after[:1] == ["so"]:
        cut = k + (3 if after[1:] in ([","], ["."]) else 2)
    else:
        return words
    rest = words[cut : cut + 3]
    if rest[:1] == ["then"] or {"left", "right"} & set(rest):
        return words
    return words[:k] + words[cut:]


_LEAD_INS = frozenset({"ok", "okay", "alright", "well", ","})


def titles(words: list[str], lex: Lexicon) -> list[str]:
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
    return (
        any(
            w in nouns
            for nouns in (lex.bend_nouns, lex.junction_nouns, lex.entrance_nouns, lex.path_nouns)
        )
        or w in lex.furniture_nouns
    )


def demonstratives(words: list[str], lex: Lexicon) -> list[str]:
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


def verbs_as_nouns(words: list[str], lex: Lexicon) -> list[str]:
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
        led = k > 0 and (words[k - 1] in DETERMINERS or words[k - 1] in _ARRIVING_AT)
        takes = nxt in DETERMINERS or nxt in _OBJECTS or nxt in lex.path_nouns
        out.append(noun if noun and led and not takes else w)
        k += 1
    return out


_PLACING = frozenset({"on", "to", "at", "by", "in"})


def your_side(words: list[str]) -> list[str]:
    """ "on ya right", "to yu left": "ya"/"yu"/"u" read as "you" is "your" before a side."""
    out = list(words)
    for k in range(1, len(out) - 1):
        if out[k] == "you" and out[k - 1] in _PLACING and out[k + 1] in ("left", "right"):
            out[k] = "your"
    return out


_COPULAS = frozenset({"is", "are", "was", "were", "be", "been", "stands", "stays"})


def open_as_a_noun(words: list[str], lex: Lexicon, stop_words: frozenset[str]) -> list[str]:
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


def gerund_asked_for(words: list[str], lex: Lexicon) -> list[str]:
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
        more = asked and (before in JOINING or before == ",")  # "... and taking the next"
        if out[k] in bases and (first or more):
            out[k], pending, asked = bases[out[k]], False, True
        elif out[k] in SENTENCE_ENDS:
            pending = asked = False
    return out


_BESIDE = frozenset({"is", "are", "was", "just", "right", "room", "one", "office"})
_SIDES = frozenset({"left", "right", "l", "r"})


def next_door_as_near(words: list[str]) -> list[str]:
    """ "the room next door", "it's just next door to the kitchen": the neighbour, said as a
    whole, is "beside this one" (or "beside" the place named); read as its words, "next
    door" counts an opening with no side and asks for one. Only after a noun or "is", with
    no side said after it: "the very next door on your right" stays a count."""
    out: list[str] = []
    k = 0
    while k < len(words):
        neighbour = words[k : k + 2] == ["next", "door"] and bool(out) and out[-1] in _BESIDE
        neighbour = neighbour and not _SIDES & set(words[k + 2 : k + 6])
        if not neighbour:
            out.append(words[k])
            k += 1
        elif words[k + 2 : k + 3] == ["to"]:  # "next door to the kitchen": beside the kitchen
            out.append("beside")
            k += 3
        else:  # "the room next door": beside this one
            out.extend(("beside", "this", "one"))
            k += 2
    return out
