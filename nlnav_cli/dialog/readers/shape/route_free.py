"""Whether words say anything of a route: the test every reader of a line's shape shares.

A naming ("this room's the study"), a line of thanks, an aside beside the way, an errand:
each reader asks first whether a sentence could change the route. A sentence says nothing
of one when, past its lead ("oh, right, now ...", "hang on, ..."), it holds no movement,
side, count or end (a place's noun is no step), is a statement with a subject ("that's
where I keep my pipe"), or only asks the robot to remember. It lives apart from the
readers so that each of them depends on it, and none on another reader.
"""

from __future__ import annotations

from nlnav_cli.dialog.readers.shape.sentences import split_clauses
from nlnav_cli.dialog.wordsets import NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.discourse.roles import ROUTE_CLASSES
from nlnav_cli.language.names import LEAD_FILLERS
from nlnav_cli.language.text.lexicon import Lexicon

# What makes a sentence a step: a movement, a side, a count, an end; not a place's noun.
_ROUTE_WORDS = ROUTE_CLASSES - {"ENTR", "PATH", "START", "BEND", "JUNC"}


def lead_off(syms: list[Sym], lex: Lexicon, nw: NamingWords) -> list[Sym]:
    """The words after the lead: single words ("oh", "right", "now") and phrases that put
    the talk on hold ("hang on, ...", "by the way, ..."), with the comma after a phrase."""
    k = 0
    while k < len(syms):
        if (
            syms[k].text in nw.lead
            or syms[k].text in LEAD_FILLERS
            or syms[k].text in lex.courtesy_words
            or syms[k].text in lex.affirmations
            or (syms[k].cls == "OTHER" and syms[k].value == "INTJ")  # "ooh", "aye"
            or (k > 0 and syms[k].cls == "SEP" and syms[k].text == ",")  # "hi robot, ..."
        ):
            k += 1
            continue
        held = _held(syms, k, nw)
        if not held:
            break
        k += held
        while k < len(syms) and syms[k].cls == "SEP" and syms[k].text == ",":
            k += 1
    return syms[k:]


def _held(syms: list[Sym], k: int, nw: NamingWords) -> int:
    """How many words from ``k`` are a phrase of the lead ("hang on", "hold on"), or 0."""
    for phrase in nw.lead_phrases:
        words = phrase.split()
        if [s.text for s in syms[k : k + len(words)]] == words:
            return len(words)
    return 0


def says_a_step(syms: list[Sym]) -> bool:
    """A movement, a side, a count or an end in these words: a place's noun is no step."""
    return any(s.cls in _ROUTE_WORDS for s in syms)


def is_route_free(sentence: list[Sym], lex: Lexicon, nw: NamingWords) -> bool:
    """A sentence that says nothing of a route: no route word at all, a statement with a
    subject ("that's where I keep my pipe", "you're at the start of the corridor"), or a
    request to remember."""
    body = unlike_steps(lead_off(sentence, lex, nw), nw)
    if not body:
        return True
    if only_memory(body, nw):
        return True
    if not any(s.cls in _ROUTE_WORDS for s in body):
        return True  # "a lovely room", "kids room": a noun of a place is no step
    if handles_a_thing(body, nw):
        return True  # "Keep it cool!", "keep the noise down": a thing kept so, no step
    said = [s.text for s in body]
    if said[0] == "you":  # "you are at the start of it" says where; "you go left" is a route
        return len(said) > 1 and said[1] in nw.states
    return said[0] in nw.subjects


def handles_a_thing(body: list[Sym], nw: NamingWords) -> bool:
    """ "keep it cool", "keep your voice down", "leave the lights on": a verb, a thing as
    its object (a pronoun, or an article or owner and a noun no door or hallway is) and
    one word of how the thing is left. A step's verb takes a way, a door or a place as
    its object, or none; a verb that handles a thing drives nowhere. After a pronoun,
    "down" or "up" may say the way the pronoun is ("follow it down"), so only a word of
    state counts there."""
    said = [s for s in body if s.cls != "SEP"]
    if len(said) < 3 or said[0].cls != "VERB":
        return False
    if said[1].text in nw.things:
        k, pronoun = 2, True
    elif said[1].text in nw.whose:
        k, pronoun = 2, False
        while k < len(said) - 1 and k < 4 and said[k].cls == "OTHER" and said[k].value == "NOUN":
            k += 1
        if k == 2:
            return False  # "the other way", "the door": no thing's noun after the article
    else:
        return False
    if k != len(said) - 1:
        return False
    last = said[k]
    state = last.text in nw.thing_states or (last.cls == "OTHER" and last.value == "ADJ")
    return state or (not pronoun and last.cls == "DIR" and last.value in ("up", "down"))


def unlike_steps(body: list[Sym], nw: NamingWords) -> list[Sym]:
    """The words without what only looks like a step, for every reader that asks whether
    words say one. Without "next" or "last" said of a time ("knock next time", "as I said
    last week"): when, not the next or last door; and without "one" said for a thing
    ("quick one for you", "the other one was ..."): a word before it that is no verb,
    nothing of a route after it, so no count of doors."""
    out = []
    for k, s in enumerate(body):
        after = body[k + 1] if k + 1 < len(body) else None
        if s.cls in ("NEXT", "LAST") and after is not None and after.text in nw.times:
            continue
        if _a_thing(s, body[k - 1] if k > 0 else None, after, nw):
            continue
        out.append(s)
    return out


def _a_thing(s: Sym, before: Sym | None, after: Sym | None, nw: NamingWords) -> bool:
    """ "one" that stands for a thing: a word before it that is no verb, nothing after it
    that a count of doors would have."""
    if s.cls != "CARD" or s.text not in nw.pronoun_counts or before is None:
        return False
    if not (before.cls == "FILL" or (before.cls == "OTHER" and before.value == "ADJ")):
        return False  # "pass one door", "take one left": a count after a verb
    return after is None or after.cls in ("FILL", "SEP") or (
        after.cls == "OTHER" and after.value == "AUX"
    )


def only_memory(body: list[Sym], nw: NamingWords) -> bool:
    """Every clause only asks the robot to remember ("remember it, please")."""
    clauses = split_clauses(body)
    return bool(clauses) and all(_is_memory_request(c, nw) for c in clauses)


def _is_memory_request(clause: list[Sym], nw: NamingWords) -> bool:
    """ "remember.", "remember it please", "commit it to memory", "store this name"."""
    words = [s.text for s in clause if s.text not in nw.memory_fillers]
    for n in (2, 1):  # "make a note of it": the verb said as a noun
        if len(words) > n and " ".join(words[:n]) in nw.memory_leads:
            if words[n] in nw.memory_verbs:
                words = words[n:]
            break
    if not words or words[0] not in nw.memory_verbs:
        return False
    return set(words[1:]) <= nw.memory_objects
