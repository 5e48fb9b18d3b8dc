"""Blocks with no step of their own: where an opening is, its name, a description.

"..., opposite the lobby", "Staff room.", "you will see a plant", "go to room B, it's
the second door": what such a block says about the route, and which of its words
are worth a question when nothing could be made of it.
"""

from __future__ import annotations

from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.clauses.frame import Frame
from nlnav_cli.language.discourse.roles import ROUTE_ACTIONS, ROUTE_CLASSES
from nlnav_cli.language.names import LEAD_FILLERS, place_name
from nlnav_cli.language.text.lexicon import Lexicon
from nlnav_cli.language.text.nlp import Tok
from nlnav_cli.language.text.normalize import SENTENCE_ENDS

# spaCy tags of words that carry meaning; anything else (determiners,
# prepositions, pronouns, particles, punctuation) is never "not understood".
CONTENT_POS = frozenset({"NOUN", "PROPN", "VERB", "ADJ", "ADV", "NUM", "X", "INTJ", ""})
_PLACEABLE = frozenset({"VERB", "SIDE", "ENTR", "PATH", "ORD", "CARD", "END", "LAST", "NEXT"})
SENTENCE_JOINS = SENTENCE_ENDS  # a block after one of these starts a new sentence
_LOCATIVE = frozenset({"opposite", "across", "beside", "next", "near", "facing", "by"})
_LOCATIVE |= {"forward", "ahead", "front"}
_DECIDES = frozenset({"VERB", "SIDE", "ORD", "NEXT", "LAST"})


def points_at_it(block: list[Sym], lex: Lexicon) -> bool:
    """The whole block is a confirmation formula ("that's it", "that's the one"), perhaps
    with a particle or a term of address after it ("that one lah", "that's it, bab") or with
    its subject said before it ("the next door on the left ... is the one")."""
    said = [s for s in block if s.text not in LEAD_FILLERS and s.cls != "SEP"]
    while said and (said[-1].cls == "OTHER" or said[-1].text in lex.courtesy_words):
        said.pop()
    while said and said[0].cls == "OTHER" and said[0].value in ("ADP", "INTJ", "PART"):
        said.pop(0)  # "na dat one": a pidgin's copula, a particle, before the formula
    words = tuple(s.text for s in said)
    if words[:1] == ("is",):
        words = ("that", *words)
    return any(words == p for p in lex.confirm_phrases)


_ROUGHLY = frozenset({"little", "bit", "few", "couple", "halfway", "midway", "way", "about"})


def how_far(block: list[Sym]) -> bool:
    """ "..., just a little way up", "about halfway along": how far along the opening just
    chosen is, said after it, with no verb, side or count of its own."""
    if any(s.cls in _DECIDES or s.cls in ("ENTR", "PATH", "END", "UNIT") for s in block):
        return False
    return bool(_ROUGHLY & {s.text for s in block})


def locates(block: list[Sym]) -> bool:
    """ "..., opposite the big double doors", "across from the lobby": where the opening just
    chosen is, said after it; with no verb, side or count of its own it decides nothing."""
    words = [s for s in block if s.text not in LEAD_FILLERS and s.cls != "FILL" or s.cls == "DIR"]
    return bool(words) and words[0].text in _LOCATIVE and not any(s.cls in _DECIDES for s in block)


_AT_PLACE = frozenset({"at", "up", "near", "by", "before", "towards", "toward"})
_BY_A_BEND = frozenset({"BEND", "PAST", "AFTER"})


def at_a_place(block: list[Sym], lex: Lexicon) -> bool:
    """ "..., at the top before the wall", "right at the start of the passage": where along
    the hall the opening just chosen is, with no verb, side or count of its own."""
    words = [s for s in block if s.text not in LEAD_FILLERS and s.cls != "FILL" or s.cls == "DIR"]
    if words and words[-1].cls == "BEND" and all(
        s.cls in _BY_A_BEND or s.text in _AT_PLACE for s in words
    ):
        return True  # "..., right after the corner", "immediately at the corner": where it is
    if not words or words[0].text not in _AT_PLACE or any(s.cls in _DECIDES for s in block):
        return False
    texts = {s.text for s in block}
    if texts & {"to", "till", "until"}:
        return False  # "up to the top": a drive
    return "END" in {s.cls for s in block} or bool(lex.position_nouns & texts)


def apposition(block: list[Sym]) -> bool:
    """ "..., the big double door", "..., that room": the opening just chosen, named again."""
    if not any(s.cls == "ENTR" for s in block):
        return False
    return all(s.cls in ("FILL", "ENTR", "SEP") or s.value == "ADJ" for s in block)


def label_said(block: list[Sym], lex: Lexicon) -> str | None:
    """ "... first door on the right. Staff room.": a bare name said after the way there
    names where it ends (a room noun allowed: "staff room", "exam 2")."""
    if any(s.cls not in ("OTHER", "ENTR", "FILL", "CARD", "SEP") for s in block):
        return None
    if any(s.cls == "OTHER" and s.value not in ("NOUN", "PROPN") for s in block):
        return None  # "opposite the art room", "hmm", "let me check"
    nouns = [s for s in block if s.cls == "OTHER"]
    if not nouns or len(nouns) < 2 and not any(s.cls in ("ENTR", "CARD") for s in block):
        return None  # one bare word ("ugh", "argh") is not surely a name
    return place_name([s for s in block if s.cls != "SEP"], lex, lex.place_nouns)


def only_nouns(block: list[Sym], toks: tuple[Tok, ...]) -> bool:
    kinds = [s.cls == "FILL" or toks[s.index].pos in ("NOUN", "PROPN", "DET") for s in block]
    return bool(block) and all(kinds) and any(s.cls == "OTHER" for s in block)


def names_it(block: list[Sym], lex: Lexicon) -> bool:
    """ "remember it", "save this": naming with the name said just before."""
    words = [s.text for s in block if s.text not in LEAD_FILLERS and s.cls != "SEP"]
    return tuple(words) in set(lex.arrival_prefixes) and words[-1] in ("it", "this", "here")


def bare_name_said(block: list[Sym], got: list[Frame], lex: Lexicon) -> str | None:
    if got or not block or any(s.cls in ROUTE_CLASSES for s in block):
        return None
    return place_name(list(block), lex, lex.place_nouns)


_OBJECTS = frozenset({"you", "me", "us", "him", "her", "them", "it", "yourself"})


def unknown_verb(join: str, block: list[Sym], toks: tuple[Tok, ...], lex: Lexicon) -> bool:
    """An unknown word where a step's verb goes ("go forward and moonwalk", "then sprint")
    may be a way to move: worth a question. The small model tags such words anyhow, so
    the slot decides: first in a block joined by "and"/"then". "bless you", "excuse me"
    take a person as their object and are courtesy."""
    if join not in ("and", "then"):
        return False
    words = [s for s in block if s.text not in lex.fillers and s.text not in LEAD_FILLERS]
    if not words or words[0].cls != "OTHER" or toks[words[0].index].pos not in CONTENT_POS:
        return False
    k = block[0].index - 2  # the word before the join
    if k >= 0 and toks[k].pos == "ADJ" and toks[words[0].index].pos == "ADJ":
        return False  # "nice and close": one description, not a way to move
    nxt = words[0].index + 1
    return not (nxt < len(toks) and toks[nxt].text in _OBJECTS)


_STEERS = frozenset({"VERB", "SIDE", "ORD", "NEXT", "LAST", "CARD"})


def unplaced_words(
    block: list[Sym], toks: tuple[Tok, ...], lex: Lexicon, stops: frozenset[str]
) -> list[str]:
    """Words of a block that gave no frame and that carry meaning (not fillers)."""
    out = []
    for k, s in enumerate(block):
        if s.text in stops or s.text in lex.fillers or not any(c.isalnum() for c in s.text):
            continue
        nxt = [t.cls for t in block[k + 1 : k + 3]]
        names_a_door = nxt[:1] == ["ENTR"] or nxt == ["OTHER", "ENTR"]
        if s.cls == "OTHER" and names_a_door:
            continue  # "not the kitchen door at the corner": which door, by its room's name
        if s.cls == "ENTR" and not _steering(block):
            continue  # "either door, doesn't matter", "(the south door)": a door described
        if s.cls in _PLACEABLE or (s.cls == "OTHER" and toks[s.index].pos in CONTENT_POS):
            out.append(s.text)
    return out


def _steering(block: list[Sym]) -> set[str]:
    """The classes in a block that steer; how many doors there are ("either of the two
    doors would do", "both doors") only describes them."""
    doors_counted = {
        j
        for j, t in enumerate(block[:-1])
        if t.cls == "CARD" and block[j + 1].cls == "ENTR" and block[j + 1].plural
    }
    return {t.cls for j, t in enumerate(block) if j not in doors_counted} & _STEERS


def is_narration(block: list[Sym], lex: Lexicon) -> bool:
    """ "you will see a plant", "there is a lamp": a description, nothing to do or ask."""
    words = tuple(s.text for s in block)
    if {"is", "are"} & set(words) and not any(s.cls == "VERB" for s in block):
        return True  # "the room is right there"
    return any(words[: len(p)] == p for p in lex.narration_prefixes)


_DESCRIBING = frozenset({",", ":", ";", "-", "by", ""})


def explains_goto(
    join: str, block: list[Sym], prev: Frame, known: frozenset[str], got: list[Frame]
) -> bool:
    """ "go to room B, it's the second door on the left": the route says how to get there.

    Only for a place not known yet, or the start said in a sentence of its own; "go to the
    kitchen and then take a left" keeps both.
    """
    if prev.action != "goto" or not any(f.action in ROUTE_ACTIONS for f in got):
        return False
    if prev.destination == "start":
        return join in SENTENCE_JOINS  # "Let's go home! Turn around and ...": how to get there
    if prev.destination in known:
        return False
    if join in SENTENCE_JOINS and prev.loose is False and _asked_as_a_favour(prev):
        return True  # "Could you go to the storage room? Go straight and ...": the way there
    return join in _DESCRIBING or (bool(block) and block[0].text in ("it", "which", "by"))


_FAVOUR = frozenset({"please", "could", "would", "can", "kindly", "excuse"})


def _asked_as_a_favour(goto: Frame) -> bool:
    """ "excuse me, please go to the master bedroom": a request that the route after it
    explains, not a trip to a place the robot should already know."""
    return bool(_FAVOUR & set(goto.words))
