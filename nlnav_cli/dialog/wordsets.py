"""The word lists the dialog's readers (readers/) and aliases (places/aliases.py) use, as data.

Each section of data/dialog.toml becomes one frozen value with a frozenset per list; the
session loads them once (words.default_words) and hands them to each reader, so a test
can pass its own and nothing reads a module global.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, TypeVar

T = TypeVar("T")


def from_section(cls: type[T], raw: dict[str, Any]) -> T:
    """``cls`` filled from one toml section: every list a frozenset, other values as they are."""
    values = {}
    for f in fields(cls):  # type: ignore[arg-type]
        value = raw[f.name]
        values[f.name] = frozenset(str(w) for w in value) if isinstance(value, list) else value
    return cls(**values)


@dataclass(frozen=True)
class NamingWords:
    """The roles of a naming line's words (see the [naming] section of dialog.toml)."""

    pointers: frozenset[str]
    pointed_kinds: frozenset[str]
    links: frozenset[str]
    naming_verbs: frozenset[str]
    memory_verbs: frozenset[str]
    memory_objects: frozenset[str]
    memory_fillers: frozenset[str]
    memory_leads: frozenset[str]  # "make a note of it": before a memory verb said as a noun
    subjects: frozenset[str]
    states: frozenset[str]
    lead: frozenset[str]
    asks: frozenset[str]
    onward: frozenset[str]
    taken_back: frozenset[str]
    whose: frozenset[str]
    phrase_words: frozenset[str]
    negations: frozenset[str]
    not_a_name: frozenset[str]
    name_participles: frozenset[str]
    places_by: frozenset[str]
    framing_ends: frozenset[str]
    lead_phrases: frozenset[str]
    hedges: frozenset[str]  # "this is like the study": said before a name, not in it
    time_after: frozenset[str]  # "you're in the den at the moment": when, not the name
    times: frozenset[str]  # "knock next time": "next" of a time, no step
    pronoun_counts: frozenset[str]  # "the other one was ...": a thing, no count
    things: frozenset[str]  # "keep it cool": what a verb may handle, not a way
    thing_states: frozenset[str]  # "turn the music off": how the thing is left


@dataclass(frozen=True)
class RenamingWords:
    """A known place given another name ([renaming])."""

    articles: frozenset[str]
    links: frozenset[str]
    changes: frozenset[str]
    called: frozenset[str]
    verbs: frozenset[str]
    into: frozenset[str]
    back_refs: frozenset[str]
    after_name: frozenset[str]


@dataclass(frozen=True)
class GoingWords:
    """What a line of going may hold besides the place ([going])."""

    articles: frozenset[str]
    back_to: frozenset[str]
    began: frozenset[str]
    toward: frozenset[str]  # "now to the lab": the going said without its verb
    goal_words: frozenset[str]  # "steer for the den": with ``toward``, where unheard verbs go
    there: frozenset[str]  # "... the blue room. Head over there.": the place said before
    sending: frozenset[str]  # the parser's verbs that send the robot to a place
    negations: frozenset[str]  # "don't slow down" beside a going: how, not a step
    tellers: frozenset[str]  # "I left my keys there": a statement beside the going
    addressed: frozenset[str]  # "I want you to turn left" speaks to the robot
    reasons: frozenset[str]  # "before the landlord sees you": when or why, not a step
    leads: frozenset[str]  # "Right. Back where you started.": a lead, no turn
    lead_tails: frozenset[str]  # "right then, ...": closes the lead off (leads.py)
    side_words: frozenset[str]  # "Right, left, right.": the lead is a turn after all
    arrivals: frozenset[str]  # robot commands a way ends on at a place (way_given.py)


@dataclass(frozen=True)
class AliasWords:
    """What may be left over when a name is said another way ([aliases])."""

    kind_words: frozenset[str]
    ignored: frozenset[str]
    number_words: frozenset[str]
    start_words: frozenset[str]  # "your point of departure" is the start
    start_names: frozenset[str]  # "base", "square one"
    honorifics: frozenset[str]  # said after a name: "tanaka san", "raj ji"


@dataclass(frozen=True)
class AsideWords:
    """How long an aside beside "where are you" may be ([asides])."""

    max_words: int
    meta_with_asides: frozenset[str]


@dataclass(frozen=True)
class ErrandWords:
    """An errand said without its verb ([errands])."""

    carry_words: frozenset[str]
    carry_verbs: frozenset[str]  # verbs of carrying the parser may not know ("fetch")
    markers: frozenset[str]
    texted_markers: frozenset[str]  # "bring this 2 sam": "to" as texted
    thing_goes: frozenset[str]  # "the blue folder goes to Ines"
    pronouns: frozenset[str]
    said_after: frozenset[str]  # "take it to him too": after the person, not a name
    go_verbs: frozenset[str]
    visit_verbs: frozenset[str]
    seek_verbs: frozenset[str]  # "go and find her scarf in the attic"
    sought_in: frozenset[str]  # the place it is looked for in follows these
    holders: frozenset[str]  # "I left my scarf in ...": who or what is there
    fetch_words: frozenset[str]  # "could you fetch it?": asks for the thing
    left_behind: frozenset[str]  # "I left it in the attic": leaving, no turn
    whose_person: frozenset[str]  # "go to my nephew Tomasz": whose the person is
    determiners: frozenset[str]


@dataclass(frozen=True)
class PersonWords:
    """Where a person is, said before the way there ([persons])."""

    subjects: frozenset[str]
    links: frozenset[str]
    at: frozenset[str]
    lead: frozenset[str]  # said before where the person is ("sorry, he's in ...")


@dataclass(frozen=True)
class ChatWords:
    """Thanks and sign-offs ([chat])."""

    thanks_words: frozenset[str]
    leaving_leads: frozenset[str]  # "gotta dash", "must run": the speaker leaves
    leaving_fillers: frozenset[str]
    sign_offs: frozenset[str]  # "standing by", "job done": a clause that ends the work
    statement_heads: frozenset[str]  # "all tests passed": how it went, beside thanks
    addressed: frozenset[str]  # "you go ahead": said to the robot, an order
