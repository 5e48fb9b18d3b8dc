"""Place names in arrival ("this is the kitchen"), go-to ("take me to room 101") and
purpose ("to get to room B, ...") clauses: the lexicon's prefixes, then the name with
articles and fillers stripped, numbers and letters kept ("room 101", "room b")."""

from __future__ import annotations

from collections.abc import Iterable

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.text.lexicon import Lexicon, Phrase
from nlnav_cli.language.text.phrase_index import by_first_word

_NOT_NAMES = frozenset({"ADJ", "ADV", "VERB", "AUX", "PRON", "INTJ", "CCONJ", "SCONJ", "PART"})
_KINDS = frozenset({"ENTR", "PATH", "FILL", "CTX", "JUNC", "BEND"})  # "the crossing": no name
_PRONOUNS = frozenset({"how", "what", "why", "when", "you", "we", "i", "he", "she", "they"})
_ALL_PRONOUNS = _PRONOUNS | {"me", "him", "her", "us", "them", "it", "its", "mine", "yours"}
_ALL_PRONOUNS |= {"his", "hers", "ours", "theirs", "myself", "yourself", "someone", "anyone"}
_NAME_ADJECTIVES = frozenset({"front", "back", "side", "main", "little", "big"})
_STARTED = frozenset({"started", "began", "begun", "start", "starting"})  # "starting point"
_ALSO = frozenset({"too", "also", "again", "aswell"})  # said after a name, not part of it
IT = frozenset({"it", "that", "them", "this", "those"})
LEAD_FILLERS = frozenset({"okay", "so", "now", "then", "finally", "please", "just", "and", "well"})


def _strip(words: list[str], drop: frozenset[str]) -> list[str]:
    while words and words[0] in drop:
        words = words[1:]
    while words and words[-1] in drop:
        words = words[:-1]
    return words


def match_prefix(words: list[str], prefixes: Iterable[Phrase]) -> tuple[Phrase, list[str]] | None:
    """The first of ``prefixes`` that ``words`` starts with, and the words after it."""
    index = by_first_word(prefixes)
    if index is not None:
        prefixes = index.get(words[0], ()) if words else ()
    for p in prefixes:
        if tuple(words[: len(p)]) == p:
            return p, words[len(p) :]
    return None


def place_name(
    rest: list[Sym],
    lex: Lexicon,
    place_nouns: frozenset[str] = frozenset(),
    any_tag: bool = False,
) -> str | None:
    """The place named by ``rest`` ("the kitchen" -> "kitchen", "room 101"), or None.

    Nouns in ``place_nouns`` ("the entrance", "the hall") are a name too. ``any_tag``: the
    slot itself says a name comes ("bring this to Jin"), so the tagger's guess for a word it
    sees in lower case ("jin" a verb) does not unname it."""
    said = [s.text for s in rest]
    while len(said) > 1 and (said[-1] in lex.courtesy_words or said[-1] in _ALSO):
        said = said[:-1]  # "this is my room lol", "the kitchen thanks", "to Mr. Okafor too"
    if len(said) > 2 and said[-2] == "for" and said[-1] in _ALL_PRONOUNS:
        said = said[:-2]  # "to the staff room for me": for whom, not where
    words = _strip(said, lex.name_stopwords | LEAD_FILLERS)
    if not words or len(words) > 5:
        return None
    if _STARTED & set(words) and not any(s.cls in ("SIDE", "ORD", "NEXT") for s in rest):
        return "start"  # "the room you started in", "where you start"
    owned = _owned(said, words, rest)
    if owned is not None:
        return owned  # "my room", "our office": a person's place, named by whose it is
    if len(words) <= 2 and all(w in place_nouns for w in words):
        return " ".join(words)  # "the entrance hall"
    syms = [s for s in rest if s.text in words]
    bad = {"SIDE", "ORD", "NEXT", "LAST", "END", "BADNUM", "VERB", "INDEF", "PAST", "UNIT", "DIR"}
    bad |= {"AFTER", "MULT"}
    adjective = {k for k, s in enumerate(syms[:-1]) if s.text in _NAME_ADJECTIVES}
    if any(s.cls in bad and k not in adjective for k, s in enumerate(syms)):
        return None  # "the front door", "the back office" are names; "front" alone is not
    if _PRONOUNS & set(words):
        return None  # "here's how you get there": a way of speaking, not a place
    if any(w in IT for w in words) or all(s.cls in _KINDS for s in syms):
        return None  # "the room", "the hallway": a description, not a name
    others = [s for s in syms if s.cls == "OTHER"]
    tagged = [s for s in others if not (s.value == "PRON" and s.text not in _ALL_PRONOUNS)]
    not_names = tagged and all(str(s.value) in _NOT_NAMES for s in tagged)
    if not_names and len(syms) == len(others) and not any_tag:
        return None  # "this is weird": an adjective, not a place ("HR" tagged a pronoun is one)
    if words[0] in lex.start_names or words == ["start"] or _STARTED & set(words):
        return "start"  # "the room where you started", "the place you began"
    return " ".join(words)


_POSSESSIVES = frozenset({"my", "our", "his", "her", "their"})


def _owned(said: list[str], words: list[str], rest: list[Sym]) -> str | None:
    """ "my room": a kind noun alone is no name, but whose it is makes it one."""
    lead = [w for w in said if w not in ("the", "a", "an")]
    if not lead or lead[0] not in _POSSESSIVES or len(words) > 2:
        return None
    kinds = [s for s in rest if s.text in words]
    if kinds and all(s.cls in ("ENTR", "PATH") for s in kinds):
        return " ".join([lead[0], *words])
    return None


_THIS = frozenset({"this", "place", "room", "spot"})


def _without_here(body: list[Sym]) -> list[Sym]:
    """ "this place here is the entrance", "this room right here is": pointing again at
    the place pointed at is no part of naming it."""
    for k, s in enumerate(body[1:4], start=1):
        if s.text == "here" and body[k - 1].text in _THIS | {"right"}:
            cut = k - 1 if body[k - 1].text == "right" else k
            return [*body[:cut], *body[k + 1 :]]
    return body


_HEDGES = frozenset({"now", "maybe", "perhaps", "possibly", "kindly", "please"})
_ASKING = frozenset({"you", "u", "can", "could", "would", "will", "pls", "plz"})  # "can u go"


def named_frame(block: list[Sym], lex: Lexicon, known: frozenset[str]) -> Frame | None:
    """Arrival ("this is the kitchen"), go-to ("take me to room 101") and purpose clauses."""
    lead = 0
    while lead < len(block) and (  # "kindly take this to Priya", "yes this is the laundry"
        block[lead].text in LEAD_FILLERS
        or block[lead].text in lex.courtesy_words
        or block[lead].text in lex.affirmations
    ):
        lead += 1
    body = [s for s in block[lead:] if s.text not in _HEDGES]  # "could you maybe go to"
    body = _without_here(body)
    words = [s.text for s in body]
    used = frozenset(s.index for s in block)
    texts = tuple(s.text for s in block)
    m = match_prefix(words, lex.purpose_prefixes)
    if m is not None:
        name = place_name(body[len(m[0]) :], lex)
        if name:
            return Frame("note", destination=name, words=texts, used=used)
    m = match_prefix(words, lex.arrival_prefixes) or _this_kind_is(body)
    if m is not None:
        name = place_name(body[len(m[0]) :], lex, lex.place_nouns)
        if name and name != "start":
            return Frame("save", destination=name, words=texts, used=used)
    asked = body
    while len(asked) > 2 and asked[0].text in _ASKING:
        asked = asked[1:]  # "please you go to kitchen", "can u go to my room"
    m = match_prefix([s.text for s in asked], lex.goto_prefixes)
    if m is not None:
        rest = asked[len(m[0]) :]
        name = place_name(rest, lex, lex.goto_place_nouns)
        if name and not any(s.cls == "PATH" for s in rest):  # "the far side of the hall"
            opening = m[0] in lex.goto_open_prefixes  # "enter room C", "go into the kitchen"
            name, person = _titled(name, lex)
            return Frame(
                "goto", destination=name, words=texts, used=used, loose=opening, kind=person
            )
    errand = _errand(body, lex)
    if errand is not None:
        name, person = errand
        return Frame("goto", destination=name, words=texts, used=used, kind=person)
    goes = body[:1] and body[0].cls == "VERB" and body[0].value == "go"
    rest = body[1:] if goes else body
    while rest and rest[0].text in ("to", "back", "towards"):
        rest = rest[1:]  # "now to the bedroom again", "retreat to your starting position"
    bare = place_name(rest, lex)
    if bare is not None and bare in known and bare != "start":
        return Frame("goto", destination=bare, words=texts, used=used)  # "(go) kitchen again"
    return None


def _personal_place(words: list[str], lex: Lexicon) -> bool:
    """ "grandma bedroom", "doctor patel office": a person's place, not the person."""
    return len(words) > 1 and words[-1] in lex.personal_places and words[-1] not in lex.person_words


def _this_kind_is(body: list[Sym]) -> tuple[Phrase, list[str]] | None:
    """ "this corridor is the gallery", "this one is the guest bedroom": pointing at the
    place by its kind and naming it, as "this room is" does."""
    words = [s.text for s in body]
    pointed = len(body) > 3 and words[0] == "this" and words[2] == "is"
    if pointed and (body[1].cls in ("ENTR", "PATH") or words[1] == "one"):
        return tuple(words[:3]), words[3:]
    return None


def _titled(name: str, lex: Lexicon) -> tuple[str, str | None]:
    """ "go to Frau Schmidt": a title before a name is a person, known by the name alone,
    as an errand to her was ("take this to Frau Schmidt" asks "Where is Schmidt?")."""
    words = name.split()
    if len(words) > 1 and words[0] in lex.person_words and not _personal_place(words, lex):
        return " ".join(words[1:]), "person"
    return name, None


_ROUTE = frozenset({"SIDE", "DIR", "ORD", "ENTR", "PATH", "END", "JUNC", "BEND", "NEXT", "LAST"})


_CARRIED = frozenset({"back", "over", "along"})  # "take it back to", "pop this over to Dave"
_PREAMBLE_MAX = 8  # "would you be so kind as to", "your mission is to", "please help me"


def _from_the_errand_verb(body: list[Sym], lex: Lexicon) -> list[Sym]:
    """The block from its errand verb on: what comes before it ("please help me take ...",
    "your mission is to deliver ...") frames the errand when it says nothing of a route."""
    for k, s in enumerate(body[: _PREAMBLE_MAX + 1]):
        if s.text in lex.errand_verbs and (s.cls == "VERB" or s.value == "VERB" or k == 0):
            return body[k:]  # "get me the paper from ...": the tagger's "get" a filler
        if s.cls in _ROUTE or s.cls == "VERB":
            return []
    return []


def _errand(body: list[Sym], lex: Lexicon) -> tuple[str, str | None] | None:
    """ "bring this cup to the kitchen", "take these glasses to my husband Frank", "fetch the
    paper from the front door": an errand verb, a thing with nothing of a route in it,
    "to" or "from", then a place or a person. The
    errand is going there; a person ("kind" "person") is asked about, not driven to."""
    body = _from_the_errand_verb(body, lex)
    if not body:
        return None
    to = next((k for k, s in enumerate(body) if s.text in ("to", "from")), None)
    carried = [s for s in body[1:to] if s.text not in _CARRIED] if to is not None else []
    if to is None or to < 2 or any(s.cls in _ROUTE for s in carried):
        return None
    rest = body[to + 1 :]
    words = [s.text for s in rest]
    person = any(w in lex.person_words for w in words) and not _personal_place(words, lex)
    if person:
        names = [w for w in words if w not in lex.person_words and w not in lex.name_stopwords]
        rest = [s for s in rest if s.text in names] or rest
    at = next((k for k, s in enumerate(rest) if k > 0 and s.text in _LOCATED), None)
    if at is not None:  # "to Mr Brown in classroom 2": the errand goes to where he is
        there = place_name(rest[at + 1 :], lex, lex.goto_place_nouns)
        if there and there != "start":
            return there, None
    name = place_name(rest, lex, any_tag=True)
    return (name, "person" if person else None) if name else None


_LOCATED = frozenset({"in", "at", "inside"})
