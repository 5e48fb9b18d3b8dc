"""An errand said without its verb, or with a carried thing the parser reads as a step.

"another one for Dr. Osei", "Another box, this one's for Tom", "Got another one for Tom
Reyes", "And bring this last one to Priya too", "fetch this crate up to the shed", "the
blue folder goes to Ines", "bring this 2 sam" (to as texted). A person hears "take this
to" a name: the thing carried ("another one", "this last one", "the next box") says
nothing of the route. The line qualifies when one clause starts with an errand verb or a
word that points at what is carried, and "for" or "to" then names a place or a person,
and no other word of the line is a step. It is read again as "take this to NAME", so the
parser's own errand reading (a place to go, or a person to ask about) decides the rest.
"""

from __future__ import annotations

import re

from nlnav_cli.dialog.readers.shape.route_free import is_route_free, says_a_step
from nlnav_cli.dialog.readers.shape.sentences import clauses_of
from nlnav_cli.dialog.wordsets import ErrandWords, NamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import place_name
from nlnav_cli.language.text.lexicon import Lexicon

# Words of the carried thing that the parser would read as a step ("this last one").
_THING_CLASSES = frozenset({"LAST", "NEXT", "ORD", "OTHER", "FILL", "CARD", "NUM", "INDEF", "ENTR"})


def errand_line(text: str, lex: Lexicon, ew: ErrandWords, nw: NamingWords) -> str | None:
    """ "take this to NAME" for an errand said another way, else None."""
    found = None
    cased = {w.lower(): w for w in re.findall(r"[\w']+", text)[::-1]}  # first said wins
    clauses = clauses_of(text, lex)
    back = False
    going = False  # "go, and see my uncle Piotr": the person in the next clause
    for k, clause in enumerate(clauses):
        after = clauses[k + 1] if k + 1 < len(clauses) else []
        target = _target(clause, lex, ew, nw, cased) or _handed_to(clause, lex, ew, nw, cased)
        if target == _SAID_BEFORE or _handed(clause, lex, ew, nw):
            back = True
            continue  # "can you take it to her", "give him this": the person named here
        if found is not None and _carried_there(clause, lex, ew, nw):
            continue  # "a hamper for the pantry, can you take it there?": the same errand
        person = _person_sought(clause, after, lex, ew, nw, cased, going)
        going = found is None and _only_going(clause, ew, nw)
        if target is not None and found is None:
            found = _person_named(target, after, lex, cased) or target
        elif found is None and person is not None:
            found = person  # "go and find my cousin Ana": a person, by who they are and name
        elif going:
            continue
        elif not is_route_free(clause, lex, nw):
            return None  # a route beside it: the parser reads the line
    if found is None and back:
        found = _titled_person(text, lex)  # "I'm here to see Dr Osei. Can you go to her?"
    return f"take this to {found}" if found else None


def _past_leads(said: list[str], nw: NamingWords) -> int:
    """Where a clause's own words start, after its lead-ins and asking words ("ok so
    could you ...")."""
    k = 0
    while k < len(said) and (said[k] in nw.lead or said[k] in nw.asks):
        k += 1
    return k


def _carries(word: str, lex: Lexicon, ew: ErrandWords) -> bool:
    """An errand's verb: bring, take, carry, deliver ..."""
    return word in lex.errand_verbs or word in ew.carry_verbs


def _handed(clause: list[Sym], lex: Lexicon, ew: ErrandWords, nw: NamingWords) -> bool:
    """ "give him this pear", "bring her the flowers": a thing handed to a person said
    with a pronoun; the person is the one the line names, and nothing in it is a step."""
    said = [s.text for s in clause]
    k = _past_leads(said, nw)
    handing = said[k : k + 1] and _carries(said[k], lex, ew)
    return bool(handing) and said[k + 1 : k + 2] != [] and said[k + 1] in ew.pronouns


_WHOSE = frozenset({"my", "our", "your", "his", "her", "their"})
_NAME_TAGS = frozenset({"NOUN", "PROPN"})


def _handed_to(
    clause: list[Sym], lex: Lexicon, ew: ErrandWords, nw: NamingWords, cased: dict[str, str]
) -> str | None:
    """ "bring Dad this soap", "give my aunt the parcel": a thing handed to a person said
    by name before it (the verb, the person, then what is carried); the person, as said,
    when nothing after the thing is a step, else None."""
    said = [s.text for s in clause]
    k = _past_leads(said, nw)
    if not said[k : k + 1] or not _carries(said[k], lex, ew):
        return None
    j = k + 1
    whose = said[j : j + 1] != [] and said[j] in _WHOSE
    j += 1 if whose else 0
    start = j
    while (
        j < len(clause)
        and j - start < 2
        and clause[j].cls == "OTHER"
        and (clause[j].value in _NAME_TAGS and said[j] not in ew.pronouns)
    ):
        j += 1
    if j == start or j >= len(clause) or said[j] not in ew.carry_words | nw.pointers:
        return None
    if says_a_step(clause[j + 1 :]):
        return None
    return " ".join(cased.get(w, w) for w in said[k + 1 : j])


def _person_sought(
    clause: list[Sym],
    after: list[Sym],
    lex: Lexicon,
    ew: ErrandWords,
    nw: NamingWords,
    cased: dict[str, str],
    going: bool,
) -> str | None:
    """The person a going is to, said by who they are and their name: "go to my uncle
    Piotr", "go and find my cousin Ana", "pop over to my tutor, Dr Lee". A place is never
    one: the name needs whose and who they are before it (``_person_named``). ``going``:
    the clause before was only the going ("go, and see ...")."""
    said = [s.text for s in clause]
    k = _past_leads(said, nw)
    if not going and (said[k : k + 1] == [] or said[k] not in ew.go_verbs):
        return None
    j = k if going else k + 1
    while j < len(said) and (said[j] == "and" or clause[j].cls == "DIR"):
        j += 1  # "go and find", "pop over to"
    if j < len(said) and said[j] in ew.markers | ew.seek_verbs | ew.visit_verbs:
        j += 1
    target = [cased.get(w, w) for w in said[j:]]
    if not target or any(s.cls not in ("OTHER", "FILL") for s in clause[j:]):
        return None
    if said[j] not in ew.whose_person:
        return None  # "go to the pantry, Tomasz": a place, then who is spoken to
    return _person_named(" ".join(target), after, lex, cased)


def _only_going(clause: list[Sym], ew: ErrandWords, nw: NamingWords) -> bool:
    """ "go", "now go": only the going, its purpose in the next clause."""
    said = [s.text for s in clause if s.text not in nw.lead and s.text not in nw.asks]
    return len(said) == 1 and said[0] in ew.go_verbs


_TITLED = re.compile(r"\b([A-Za-z]+)\.?\s+(?=([A-Z][\w'-]*))")


def _titled_person(text: str, lex: Lexicon) -> str | None:
    """The one person a line names with a title and a capital ("Mr Tanaka", "Dr. Osei"),
    whom a "him" or "her" later in the line means; None when it names none or several."""
    said = {
        f"{m.group(1)} {m.group(2)}"
        for m in _TITLED.finditer(text)
        if m.group(1).lower() in lex.person_words and m.group(2).lower() not in lex.person_words
    }
    return said.pop() if len(said) == 1 else None


_NAME_MAX = 3  # "Lieutenant Sam Okafor"


def _person_named(target: str, after: list[Sym], lex: Lexicon, cased: dict[str, str]) -> str | None:
    """The person an errand goes to when the target says who they are and then their name:
    "my buddy Dwayne", "my student, Hugo", "the clerk, Mrs. Abernathy". The name is said
    with capitals after a noun that is no place's ("the kitchen, Tom" is no apposition)."""
    words = target.split()
    j = len(words)
    while j > 0 and words[j - 1][:1].isupper():
        j -= 1
    if 0 < j < len(words) and len(words) - j <= _NAME_MAX and _role(words[j - 1], lex):
        return " ".join(words[j:])  # "my buddy Dwayne"
    said = [s.text for s in after]
    if not said or len(said) > _NAME_MAX or not _role(words[-1].lower(), lex):
        return None
    if not _capital(said[-1], cased) or not all(
        _capital(w, cased) or w in lex.person_words for w in said
    ):
        return None
    return " ".join(cased.get(w, w) for w in said)  # "to my student, Hugo"


def _role(word: str, lex: Lexicon) -> bool:
    """A word that may say who a person is ("buddy", "clerk", "owner"), not a place's noun
    or a word of the name's own."""
    places = lex.entrance_nouns | lex.path_nouns | lex.place_nouns | lex.goto_place_nouns
    places = places | lex.personal_places | lex.furniture_nouns
    return word.isalpha() and word.islower() and word not in places and word not in _NO_ROLE


_NO_ROLE = frozenset({"the", "a", "an", "my", "our", "your", "his", "her", "their", "to"})


_SAID_BEFORE = "\0"


def _target(
    clause: list[Sym], lex: Lexicon, ew: ErrandWords, nw: NamingWords, cased: dict[str, str]
) -> str | None:
    said = [s.text for s in clause]
    k = 0
    lead = nw.lead | nw.asks | lex.courtesy_words
    while k < len(said) and said[k] in lead:
        k += 1  # "now", "kindly", "please", "could you"
    if k >= len(said):
        return None
    k = _past_polite_frame(clause, k, lex, ew)  # "might I trouble you to take this ..."
    if said[k : k + 2] in (["have", "got"], ["has", "got"]):
        k += 1  # "I've got a parcel for Tom": what is carried, as "got another one for Tom"
    clause, said = _before_order(clause, k, nw)  # "..., can you take it there?": the order
    to = next((j for j in range(k + 1, len(said)) if said[j] in ew.markers), None)
    if to is None:  # "bring this 2 dev": "to" as texted, only where no "to" is said
        to = next((j for j in range(k + 1, len(said)) if said[j] in ew.texted_markers), None)
    if to is None or to + 1 >= len(said):
        return None
    tail = [  # "her please", "him too"
        w for w in said[to + 1 :] if w not in lex.courtesy_words | nw.asks | ew.said_after
    ]
    if tail and set(tail) <= ew.pronouns:
        said_to = lex.errand_verbs | ew.carry_words | nw.asks | ew.go_verbs  # "go to him"
        return _SAID_BEFORE if said[k] in said_to else None
    named = any(_capital(w, cased) or w in lex.person_words for w in said[to + 1 :])
    thing = clause[k].cls == "OTHER" and said[to] == "for" and named
    verb = _carries(said[k], lex, ew)
    if not (verb or said[k] in ew.carry_words or thing):
        return None  # "parcel for Priya": a thing for someone named
    if said[to + 1] in nw.phrase_words:
        return None  # "that's all for now", "this one is for me"
    if any(w in lex.place_nouns | lex.personal_places for w in said[k + 1 : to]):
        return None  # "the kitchen is next to the den": a place placed, nothing carried
    if any(
        s.cls not in _THING_CLASSES
        and not (s.cls == "VERB" and said[j - 1] in ew.determiners)
        and not _on_its_way(clause, j, to, ew)
        for j, s in enumerate(clause[k + 1 : to], start=k + 1)
    ):
        return None  # "go left to the kitchen": a step before "to"; "this pop" is a thing
    rest = clause[to + 1 :]
    name = place_name(rest, lex, any_tag=True)
    if name is None or name == "start":
        return None
    return " ".join(cased.get(s.text, s.text) for s in rest)  # "Tom" as said: a person


_IT = frozenset({"it", "this", "that", "them", "these", "those", "there"})


def _carried_there(clause: list[Sym], lex: Lexicon, ew: ErrandWords, nw: NamingWords) -> bool:
    """ "can you take it there", "bring them please": a carrying verb and what points
    back at the thing and the place just said, nothing else."""
    said = [s.text for s in clause]
    k = _past_leads(said, nw)
    if k >= len(said) or not _carries(said[k], lex, ew):
        return False
    rest = said[k + 1 :]
    return bool(rest) and all(
        w in _IT or w in lex.courtesy_words or w in ew.said_after for w in rest
    )


def _before_order(clause: list[Sym], k: int, nw: NamingWords) -> tuple[list[Sym], list[str]]:
    """The clause up to an order said after the thing and its person or place ("a
    bouquet for reception, please take it there": "please take" is the order, the
    errand is all before it)."""
    for j in range(k + 1, len(clause) - 1):
        if clause[j].text in nw.asks and clause[j + 1].cls == "VERB":
            clause = clause[:j]
            break
    return clause, [s.text for s in clause]


_FRAME_MAX = 6  # "would you be so kind as to", "might I trouble you to"


def _past_polite_frame(clause: list[Sym], k: int, lex: Lexicon, ew: ErrandWords) -> int:
    """Where the errand's verb is when a polite frame comes first ("might I trouble you to
    take ...", "would you be so kind as to bring ..."): a few words with no step, ending
    in "to" or "as to" right before the verb; else ``k``."""
    said = [s.text for s in clause]
    for j in range(k + 2, min(len(said), k + _FRAME_MAX + 2)):
        if _carries(said[j], lex, ew):
            framed = said[j - 1] == "to" and all(
                s.cls in ("OTHER", "FILL", "CTX") for s in clause[k : j - 1]
            )
            return j if framed else k
    return k


def _on_its_way(clause: list[Sym], j: int, to: int, ew: ErrandWords) -> bool:
    """The word just before "to" says how the thing goes there, not a step: "up to the
    store", "over to Tom" (a direction), "this box goes to Tom" (the thing's own going)."""
    if j != to - 1:
        return False
    s = clause[j]
    return (s.cls == "DIR" and s.value != "back") or s.text in ew.thing_goes


def _capital(word: str, cased: dict[str, str]) -> bool:
    said = cased.get(word, word)
    return said[:1].isupper()


def visit_line(text: str, lex: Lexicon, ew: ErrandWords, nw: NamingWords) -> str | None:
    """ "go check the lab" -> "go to the lab"; "go get me a drink from the kitchen" -> "get
    me a drink from the kitchen"; "go and find her scarf in the attic" -> "go to the attic"
    (the place a thing is looked for in): "go (and)" before a verb of looking or an errand is the
    purpose of going, not a step. Only when no other clause of the line says a step."""
    found = None
    going = False  # "go, and inspect the boiler room": the verb in the next clause
    for clause in clauses_of(text, lex):
        said = [s.text for s in clause]
        k = _past_leads(said, nw)
        k = _past_wish(clause, k, ew)  # "Lily wants you to go and find ..."
        if said[k:] in ([w] for w in ew.go_verbs):
            going = True
            continue
        if going or (k < len(said) and said[k] in ew.go_verbs):
            j = k if going else k + 1 + (said[k + 1 : k + 2] == ["and"])
            going = False
            verb = said[j] if j < len(said) else ""
            rest = clause[j + 1 :]
            if found is None and verb in ew.visit_verbs and rest:
                name = place_name(rest, lex, lex.goto_place_nouns)
                if name and name != "start":
                    found = "go to " + " ".join(s.text for s in rest)
                    continue
            where = _where_sought(rest, ew) if verb in ew.seek_verbs else []
            if found is None and where:  # "go and find her scarf in the attic": the attic
                name = place_name(where, lex, lex.goto_place_nouns)
                if name and name != "start":
                    found = "go to " + " ".join(s.text for s in where)
                    continue
            if found is None and verb in lex.errand_verbs and rest:
                found = " ".join(said[j:])
                continue
        if not is_route_free(clause, lex, nw):
            return None
    return None if going else found


def _past_wish(clause: list[Sym], k: int, ew: ErrandWords) -> int:
    """Where "go" is when someone's wish frames it ("Lily wants you to go and find ...",
    "my dad needs you to go check ..."): a few words with no step, then "to go"; else k."""
    said = [s.text for s in clause]
    for j in range(k + 2, min(len(said), k + _FRAME_MAX + 2)):
        if said[j] in ew.go_verbs and said[j - 1] == "to":
            plain = all(s.cls in ("OTHER", "FILL") for s in clause[k : j - 1])
            return j if plain else k
    return k


def _where_sought(rest: list[Sym], ew: ErrandWords) -> list[Sym]:
    """The place a thing is looked for in: "her scarf in the attic" -> "the attic"."""
    at = [j for j, s in enumerate(rest) if s.text in ew.sought_in]
    return rest[at[-1] + 1 :] if at else []
