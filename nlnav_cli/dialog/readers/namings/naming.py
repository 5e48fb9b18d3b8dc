"""A line that only names the place the robot is in, however it is said.

"this room's the study", "this one's the laundry", "This'll be the lounge", "call it the
radiator room", "log this as server room", "name: server room", "this place I call the
corner", "my office. remember.", "Right, you're in the office. Remember that." A person
naming the room they stand in says nothing of a route, so the other sentences of such a
line are asides ("That's where I keep my pipe", "don't tell anyone", "commit it to
memory"): they never move the robot. A line with a route in any sentence is the parser's
("go in the first door on the left, that's the mailroom").

Each sentence is read by its shape, not by its words: something pointing at the place
(this, that, here, it, "this room", "this one") and a link ("is", a dropped "'s", "will
be"); a naming verb with what it names ("call this spot", "log this as"); or "you are in"
a place. What follows is the name; ", the bedroom" after it is the same place in other
words, ", not the kitchen" a name taken back.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from nlnav_cli.dialog.readers.shape.route_free import (
    is_route_free,
    lead_off,
    only_memory,
    says_a_step,
)
from nlnav_cli.dialog.readers.shape.sentences import (
    name_symbols_of,
    sentences_of,
    split_clauses,
    symbols_of,
    typed_symbols_of,
)
from nlnav_cli.dialog.wordsets import NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import place_name
from nlnav_cli.language.text.lexicon import Lexicon


@dataclass(frozen=True)
class Naming:
    """What a naming line says: the place's names (the first is the main one)."""

    names: tuple[str, ...]


def _name(rest: list[Sym], lex: Lexicon, nw: NamingWords, explicit: bool) -> str | None:
    """The name in ``rest``; ``explicit``: a naming verb says a name comes, any words."""
    while len(rest) > 1 and rest[0].text in nw.hedges:
        rest = rest[1:]  # "this is like the study": the hedge is no part of the name
    cut = next((j for j, s in enumerate(rest) if j > 0 and s.text in nw.negations), None)
    if cut is not None and rest[cut - 1].text == "do":
        cut -= 1
    if cut is not None:
        rest = rest[:cut]  # "this is my room dont touch anything": an order after it
    if not rest or rest[0].text in nw.not_a_name:
        return None
    rest = _without_time(rest, nw)  # "the den at the moment": when it is so, not the name
    while len(rest) > 1 and (rest[-1].text in nw.hedges or rest[-1].text in _NO_NAME_ENDS):
        rest = rest[:-1]  # "the loading office like", "the snug for": no part of the name
    name = place_name(rest, lex, lex.place_nouns, any_tag=explicit)  # "this is weird": none
    if name is None:
        name = _ranked_name(rest, lex)  # "the second bedroom": an ordinal in a name
    if name is None and explicit:
        words = [s.text for s in rest if s.text not in ("the", "a", "an", "as")]
        name = " ".join(words) if 0 < len(words) <= 4 else None
    return None if name == "start" else name


_TIME_MAX = 3  # "at the moment", "for the moment"
# A name never ends in a preposition: a word cut off ("the snug for") or a slang "fr"
_NO_NAME_ENDS = frozenset({"for", "of", "to", "from", "with", "about", "at", "by"})


def _without_time(rest: list[Sym], nw: NamingWords) -> list[Sym]:
    """The name's words without a phrase of when after them: "you're in the den right
    now", "you are in the lab at the moment", "ur in the kids room rn"."""
    said = [s.text for s in rest]
    for n in range(_TIME_MAX, 0, -1):
        if len(said) > n and " ".join(said[-n:]) in nw.time_after:
            return rest[:-n]
    return rest


_RANK_BLOCKERS = frozenset(
    {"SIDE", "NEXT", "LAST", "END", "CARD", "NUM", "MULT", "VERB", "DIR", "UNIT", "BADNUM"}
)


def _ranked_name(rest: list[Sym], lex: Lexicon) -> str | None:
    """ "the second bedroom", "the first aid room": an ordinal that leads a noun no
    opening is (not "the second door") and says no side or count is part of the name."""
    if any(s.cls in _RANK_BLOCKERS for s in rest):
        return None
    ranked = [k for k, s in enumerate(rest) if s.cls == "ORD"]
    if not ranked:
        return None
    for k in ranked:
        nxt = rest[k + 1] if k + 1 < len(rest) else None
        if nxt is None or not (nxt.cls == "OTHER" and nxt.value in ("NOUN", "PROPN")):
            return None
    plain = [Sym("OTHER", "ADJ", s.text, s.index) if s.cls == "ORD" else s for s in rest]
    return place_name(plain, lex, lex.place_nouns)


def _you_are_in(clause: list[Sym], nw: NamingWords) -> int | None:
    """ "the room you're in is the den", "the gallery you are standing in is ...": the
    place said as the one the robot is in, then a link; where the link starts, else None."""
    words = [s.text for s in clause]
    k = 1 if words[:1] and (words[0] in nw.whose or words[0] in nw.pointers) else 0
    j = k
    while j < len(clause) and j - k < 3 and (
        clause[j].cls in ("ENTR", "PATH")
        or (clause[j].cls == "OTHER" and clause[j].value in ("NOUN", "ADJ"))
        or words[j] in nw.pointed_kinds
    ):
        j += 1
    if j == k or words[j : j + 2] not in (["you", "are"], ["we", "are"]):
        return None
    j += 2
    if j < len(clause) and clause[j].cls in ("OTHER", "VERB") and words[j] not in _IN:
        j += 1  # "standing", "sitting"
    if j + 1 < len(words) and words[j] in _IN and words[j + 1] in nw.links:
        return j + 1
    return None


_IN = frozenset({"in", "at", "inside"})


def _pointed(clause: list[Sym], lex: Lexicon, nw: NamingWords) -> str | None:
    """ "this room is the study", "this one the laundry", "this'll be the lounge", "it is
    the storage room", "this place I call the corner", "you are in the office"."""
    words = [s.text for s in clause]
    k = 0
    room_in = _you_are_in(clause, nw)
    if room_in is not None:
        k = room_in  # "the room you're in is the den"
    elif words[:1] == ["this'll"]:
        k = 1
    elif words[:1] and words[0] in nw.pointers:
        k = 1
        k = _past_describing(clause, k, nw)  # "this gorgeous room is", "this lovely one"
        if _kind_said(clause, k, nw, nw.links | nw.places_by | nw.name_participles | {"the"}):
            k += 1  # "this room", "this one", "this compartment is"
            k = _past_where(clause, k, nw)  # "this spot by the front door is"
        for j in (k, k + 1):  # "this place I call the corner", "this nook we call the den"
            if words[j : j + 2] in (["i", "call"], ["we", "call"]):
                return _name(clause[j + 2 :], lex, nw, True)
    elif words[:2] in (["you", "are"], ["we", "are"]) or (
        words[:1] == ["your"] and words[1:2] and words[1] in _IN
    ):  # "your in the den": "you're" typed as "your" (no owner is followed by "in")
        k = 1 if words[0] == "your" else 2
        while k < len(words) and (
            words[k] == "now" or (clause[k].cls == "OTHER" and clause[k].value == "ADV")
        ):
            k += 1  # "you are presently in", "you're currently in"
        if k < len(words) and words[k] in _IN:
            return _name(clause[k + 1 :], lex, nw, False)
        return None
    elif words[:1] == ["is"]:  # "Is library.", not "is the cat asleep"
        return _name(clause[1:], lex, nw, False) if len(clause) <= 4 and _nouny(clause) else None
    else:
        return None
    weak = words[0] in ("that", "it")  # "that's plenty for today": not every "that is" names
    linked = False
    while k < len(words) and (
        words[k] in nw.links or (linked and words[k : k + 2] == ["to", "be"])
    ):
        k, linked = k + 1, True
    if (linked or k > 1) and k < len(words) and words[k] in nw.name_participles:
        # "is to be known as", or a kind said and its "'s" dropped: "this stop's called"
        k += 2 if words[k + 1 : k + 2] == ["as"] else 1  # "is to be known as the chambers"
        return _name(clause[k:], lex, nw, True)
    if not linked and words[k : k + 1] != ["the"]:
        return None  # "this room the study" (a dropped "'s") but not "this way"
    if weak and not (words[k : k + 1] and words[k] in nw.whose or _nouny(clause[k:])):
        return None
    if _is_phrase(words[k:], nw):
        return None
    return _name(clause[k:], lex, nw, False)


_DESCRIBING_MAX = 2  # "this lovely big room"


def _past_describing(clause: list[Sym], k: int, nw: NamingWords) -> int:
    """Past the words that describe the place pointed at before its kind ("this gorgeous
    room", "this lovely little one"): adjectives (or the lexicon's fillers, "lovely",
    "big"), when a kind of place follows them."""
    grammar = nw.links | nw.whose | nw.places_by | nw.pointers
    j = k
    while j < len(clause) and j - k < _DESCRIBING_MAX and (
        (clause[j].cls == "OTHER" and clause[j].value == "ADJ")
        or (clause[j].cls == "FILL" and clause[j].text not in grammar)
    ):
        j += 1
    if j == k or j >= len(clause):
        return k
    return j if clause[j].cls in ("ENTR", "PATH") or clause[j].value == "NOUN" else k


def _kind_said(clause: list[Sym], k: int, nw: NamingWords, before: frozenset[str]) -> bool:
    """ "this room", "this one", "this compartment is": the kind of place pointed at. Any
    noun may be one ("compartment", "cabin") where what follows it carries on the naming
    (a link, "as", where it is); "call this kitchen" is a name, not a kind."""
    if k >= len(clause):
        return False
    if clause[k].cls in ("ENTR", "PATH") or clause[k].text in nw.pointed_kinds:
        return True
    nxt = clause[k + 1].text if k + 1 < len(clause) else ""
    return clause[k].cls == "OTHER" and clause[k].value == "NOUN" and nxt in before


_WHERE_MAX = 6  # "by the door at the end of the hall"


def _past_where(clause: list[Sym], k: int, nw: NamingWords) -> int:
    """Past a phrase that says where the place pointed at is, when a link follows it:
    "this spot by the front door is", "this room at the end is". No step may be in it."""
    if k >= len(clause) or clause[k].text not in nw.places_by:
        return k
    for j in range(k + 1, min(len(clause), k + 1 + _WHERE_MAX)):
        if clause[j].cls == "VERB":
            return k
        if clause[j].text in nw.links:
            return j
    return k


def _framed(clause: list[Sym], lex: Lexicon, nw: NamingWords) -> str | None:
    """ "let the record show that this room is the chambers", "I think that this is the
    den": a framing that ends in "that" before what points at the place, with nothing of
    a route in it, leaves the naming after it."""
    words = [s.text for s in clause]
    for j in range(1, len(words) - 1):
        if words[j] in nw.framing_ends and words[j + 1] in nw.pointers:
            if is_route_free(clause[:j], lex, nw):
                return _pointed(clause[j + 1 :], lex, nw)
            return None
    return None


def _called_later(clause: list[Sym], lex: Lexicon, nw: NamingWords) -> str | None:
    """ "this is like the den lol call it the den", "honestly we could call it the snug":
    a run-on clause, typed without a stop, whose naming verb comes after other words and
    points at the place ("call it", "name this"). The words before it say nothing of a
    route, so they are an aside, and the name is the one the naming verb gives."""
    words = [s.text for s in clause]
    for j in range(1, len(words) - 2):
        if words[j] not in nw.naming_verbs or words[j + 1] not in nw.pointers:
            continue
        start = j
        while start > 0 and words[start - 1] in nw.asks:
            start -= 1  # "we could call it": the request's own words go with the verb
        if start == 0 or not is_route_free(clause[:start], lex, nw):
            return None
        return _verbed(clause[start:], lex, nw)
    return None


def _is_phrase(said: list[str], nw: NamingWords) -> bool:
    """ "plenty for today", "me sorted for the morning": what follows "that's" is a phrase,
    not a name, when it holds a preposition or a pronoun and no article or owner leads it
    ("the office for my team" is a name)."""
    return bool(said) and said[0] not in nw.whose and any(w in nw.phrase_words for w in said)


def taken_back_of(text: str, lex: Lexicon, nw: NamingWords) -> tuple[str, ...]:
    """The names a line of asides takes back from the place here: "sorry, that's not the
    kitchen, it's the pantry", "this is the pantry, not the kitchen", "no, it isn't the den".
    A line with a route in it takes back nothing ("go to the pantry, not the kitchen")."""
    sentences = sentences_of(symbols_of(text, lex))
    if not sentences:
        return ()
    if not all(is_route_free(body, lex, nw) for body, _ in sentences):
        return ()
    out: list[str] = []
    for body, _ in sentences:
        for clause in split_clauses(body):
            syms = lead_off(clause, lex, nw)
            said = [s.text for s in syms]
            k = 0
            if said[:1] and said[0] in nw.pointers:
                k = 1
                if k < len(said) and (
                    syms[k].cls in ("ENTR", "PATH") or said[k] in nw.pointed_kinds
                ):
                    k += 1  # "this room isn't the den"
                while k < len(said) and said[k] in nw.links:
                    k += 1
            if k < len(said) and said[k] in nw.negations:
                if k == 0 and not (said[k + 1 : k + 2] and said[k + 1] in nw.whose):
                    continue  # ", not the kitchen" says a name; "(you can)not hear me" none
                name = _name(syms[k + 1 :], lex, nw, False)
                if name:
                    out.append(name)
    return tuple(dict.fromkeys(out))


def is_closing(text: str, lex: Lexicon, nw: NamingWords) -> bool:
    """ "That's plenty for today.", "Thanks. That's me sorted for the morning.": a line of
    asides in which "that's" says how things stand, not what the place is called."""
    sentences = sentences_of(symbols_of(text, lex))
    if not sentences:
        return False
    if not sentences or not all(is_route_free(body, lex, nw) for body, _ in sentences):
        return False
    for body, _ in sentences:
        for clause in split_clauses(body):
            said = [s.text for s in lead_off(clause, lex, nw)]
            if said[:1] and said[0] in nw.pointers:
                k = 1
                while k < len(said) and said[k] in nw.links:
                    k += 1
                if k > 1 and _is_phrase(said[k:], nw):
                    return True
    return False


def _nouny(syms: list[Sym]) -> bool:
    """Ends in a noun, as a place's name does ("library", "Anna's office")."""
    last = syms[-1] if syms else None
    return last is not None and (
        last.cls in ("ENTR", "PATH") or (last.cls == "OTHER" and last.value in ("NOUN", "PROPN"))
    )


def _verbed(clause: list[Sym], lex: Lexicon, nw: NamingWords) -> str | None:
    """ "call this spot reception", "we'll call it the den", "log this as server room"."""
    words = [s.text for s in clause]
    k = 0
    while k < len(words) - 1 and words[k] in nw.asks:
        k += 1
    k = _past_polite_frame(clause, k, nw)  # "be so good as to remember this as ..."
    verb = words[k] if k < len(words) else ""
    if verb not in nw.naming_verbs and verb not in nw.memory_verbs:
        return None
    k += 1
    if k < len(words) and words[k] in nw.pointers:
        k += 1
        if _kind_said(clause, k, nw, frozenset({"as", "the", "a"})):
            k += 1  # "log this compartment as the torpedo room"
    elif verb in nw.memory_verbs:
        return None
    if k < len(words) and words[k] == "as":
        k += 1
    elif verb in nw.memory_verbs:
        return None  # "remember that", "commit it to memory": no name
    return _name(clause[k:], lex, nw, True)


_FRAME_MAX = 6  # "would you be so kind as to"


def _past_polite_frame(clause: list[Sym], k: int, nw: NamingWords) -> int:
    """Where the naming verb is when a polite frame comes first ("be so good as to call
    this ...", "would you be kind enough to log this as ..."): a few words with no step,
    ending in "to" right before the verb; else ``k``."""
    verbs = nw.naming_verbs | nw.memory_verbs
    for j in range(k + 1, min(len(clause), k + _FRAME_MAX + 1)):
        if clause[j].text in verbs and clause[j - 1].text == "to":
            plain = not says_a_step(clause[k : j - 1])
            return j if plain else k
    return k


def _owner_named(name: str, after: list[Sym], nw: NamingWords) -> bool:
    """ "the room of my son, Diego", "my boss's office, Señora Rivera": after a name that
    says whose the place is, a short name alone is that person's, so the place is theirs."""
    owned = any(w in nw.whose - {"the"} for w in name.split())
    return (
        owned
        and 0 < len(after) <= 3
        and after[0].text not in nw.whose
        and all(s.cls == "OTHER" and s.value in ("PROPN", "NOUN") for s in after)
    )


def _verb_alone(body: list[Sym], nw: NamingWords) -> bool:
    """ "name", "label this room", "call this one": a naming verb and what it names, with
    the name in the clause after it ("label this room: lab 1")."""
    k = 0
    while k < len(body) - 1 and body[k].text in nw.asks:
        k += 1
    if k >= len(body) or body[k].text not in nw.naming_verbs:
        return False
    k += 1
    if k < len(body) and body[k].text in nw.pointers:
        k += 1
        if k < len(body) and (body[k].cls in ("ENTR", "PATH") or body[k].text in nw.pointed_kinds):
            k += 1
    return k == len(body)


_HERE = frozenset({"this", "here", "it"})


def _points_back(body: list[Sym], nw: NamingWords) -> bool:
    """ "that's this one", "this is it", "that's the one", "this is here": a clause that
    points at the place here and names nothing, beside a name said alone; "that one",
    "this spot" point without a link ("Box room, this one.")."""
    said = [s.text for s in body]
    if len(said) == 2 and said[0] in nw.pointers and said[1] in nw.pointed_kinds:
        return True
    if len(said) < 3 or said[0] not in nw.pointers or said[1] not in nw.links:
        return False
    rest = said[2:]
    while rest and rest[0] in nw.links:
        rest = rest[1:]
    if rest[:1] == ["the"] and rest[1:] == ["one"]:
        return True
    return bool(rest) and rest[0] in _HERE and all(w in nw.pointed_kinds for w in rest[1:])


def _names_in(sentence: list[Sym], lex: Lexicon, nw: NamingWords) -> tuple[str, ...] | None:
    """The names one sentence gives the place here, or None when it names nothing: the
    first clause that names (asides before it: "oops, I mixed it up: this room is ..."),
    then ", the bedroom" clauses after it, the same place in other words."""
    clauses = split_clauses(sentence)
    if len(clauses) >= 2 and _verb_alone(lead_off(clauses[0], lex, nw), nw):
        # "name: server room", "name this: design room", "label this room: lab 1"
        named = _name(clauses[1], lex, nw, True)
        return (named,) if named else None
    back = [k for k, c in enumerate(clauses) if _points_back(lead_off(c, lex, nw), nw)]
    if len(clauses) == 2 and len(back) == 1:  # "the den, that's this one"
        body = lead_off(clauses[1 - back[0]], lex, nw)
        alone = 0 < len(body) <= 4 and not says_a_step(body)
        named = place_name(body, lex, lex.place_nouns) if alone else None
        return (named,) if named and named != "start" else None
    for k, clause in enumerate(clauses):
        body = lead_off(clause, lex, nw)
        if not body:
            continue
        name = (
            _called_later(body, lex, nw)
            or _pointed(body, lex, nw)
            or _verbed(body, lex, nw)
            or _framed(body, lex, nw)
        )
        if name is None:
            if is_route_free(body, lex, nw):
                continue
            return None
        names = [name]
        for after in clauses[k + 1 :]:
            said = [s.text for s in after]
            if said[:1] == ["the"] and 1 < len(said) <= 4:  # ", the bedroom": the same place
                other = place_name(after, lex, lex.place_nouns)
                if other and other != "start":
                    names.append(other)
            elif _owner_named(name, after, nw):  # "the room of my son, Diego": Diego's too
                names.append(" ".join(said))
        return tuple(dict.fromkeys(names))
    return None


def _named_back(body: list[Sym], nw: NamingWords) -> bool:
    """ "That's what we call this", "that is what it's called": a sentence that says the
    name said alone beside it is the place's, with "what" where the name would be and a
    naming verb after it; it names nothing itself."""
    said = [s.text for s in body]
    if "what" not in said or said[0] not in nw.pointers:
        return False
    after = said[said.index("what") + 1 :]
    return any(w in nw.naming_verbs or w in nw.name_participles for w in after[:4])


def _other_name(body: list[Sym], lex: Lexicon, nw: NamingWords) -> str | None:
    """The place's name said again in other words in a sentence after the naming, a
    name alone before a clause of no route ("Scullery, if you like", "Or the den, as the
    kids say"), else None."""
    clauses = split_clauses(body)
    first = clauses[0] if clauses else []
    if len(clauses) < 2 or not 0 < len(first) <= 3 or says_a_step(first):
        return None
    if not all(is_route_free(c, lex, nw) for c in clauses[1:]):
        return None
    named = place_name(first, lex, lex.place_nouns)
    return named if named and named != "start" else None


def _fuller(
    read: tuple[str, ...] | None, typed: tuple[str, ...] | None
) -> tuple[str, ...] | None:
    """The names read as corrected, unless the words as typed name the place and the
    corrected reading found none, or only some of its words ("kids" for "kids den")."""
    if not typed:
        return read
    if not read or set(read[0].split()) < set(typed[0].split()):
        return typed
    return read


def _looks_named(body: list[Sym], nw: NamingWords) -> bool:
    """ "my office", "the lab", "room 4": a name said alone has the shape of one ("moonwalk"
    said alone may be a step the robot does not know)."""
    return body[0].text in nw.whose or any(
        s.cls in ("ENTR", "PATH") or any(c.isdigit() for c in s.text) for s in body
    )


def naming_of(
    text: str,
    lex: Lexicon,
    nw: NamingWords,
    *,
    bare_name_ok: bool = False,
    is_known: Callable[[str], bool] = lambda name: False,
) -> Naming | None:
    """The names a line gives the robot's place when that is all it does, else None.

    ``bare_name_ok``: the robot has just arrived where the person sent it, so a line that
    is only a name ("My office.") names the place too, unless the name is one it knows
    (``is_known``: then it is where to go), is asked ("all quiet in there?") or comes
    after "now" or "next" ("Now the x-ray room": the next errand)."""
    syms = symbols_of(text, lex)
    if not syms:
        return None
    sentences = sentences_of(syms)
    typed = [body for body, _ in sentences_of(typed_symbols_of(text, lex))]
    if len(typed) != len(sentences):
        typed = [body for body, _ in sentences]
    as_named = [body for body, _ in sentences_of(name_symbols_of(text, lex))]
    if len(as_named) != len(sentences):
        as_named = typed
    names: list[str] = []
    bare: list[str] = []
    memory = False
    bare_shaped = False
    hurried = False  # "Conference room. Now.": the name is where to go next, not this place
    for (sentence, end), as_typed, named_as in zip(sentences, typed, as_named, strict=True):
        found = _names_in(sentence, lex, nw)
        if named_as != sentence:  # "the groom's room": no "room room"; "the kids' den"
            found = _fuller(found, _names_in(named_as, lex, nw))
        if found:
            lead = {s.text for s in sentence[: len(sentence) - len(lead_off(sentence, lex, nw))]}
            if names and lead & nw.taken_back:
                names = []  # "This room is the sauna. No, joke, it is the storage room."
            names.extend(found)
            continue
        body = lead_off(sentence, lex, nw)
        if sentence and all(s.text in nw.onward for s in sentence):
            hurried = True
            continue
        if body and (only_memory(body, nw) or _named_back(body, nw)):
            memory = True  # "remember it"; "Store room. That's what we call this."
            continue
        if end == "?" and not any(s.cls == "VERB" for s in sentence):
            continue  # "What did I call the first room?": asked aloud, no order in it
        if not is_route_free(sentence, lex, nw) and not is_route_free(as_typed, lex, nw):
            return None  # a route in it, as typed too ("the otters are fed" has no meters)
        alone = 0 < len(body) <= 4 and not any(s.cls == "SEP" for s in body)  # not "x, y"
        named = place_name(body, lex, lex.place_nouns) if alone else None
        onward = sentence[0].text in nw.onward
        if named and named != "start" and end != "?" and not onward and not is_known(named):
            bare.append(named)
            bare_shaped = _looks_named(body, nw)
        elif names and end != "?" and not onward:
            also = _other_name(body, lex, nw)  # "This is the galley. Scullery, if you like."
            if also is not None and not is_known(also):
                names.append(also)
    if not names and len(bare) == 1 and (memory or (bare_name_ok and bare_shaped and not hurried)):
        names = bare  # "kids room. remember.", "My office." on arrival
    return Naming(tuple(dict.fromkeys(names))) if names else None
