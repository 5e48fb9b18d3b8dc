"""Which known place a name means when it is not said the same way twice.

People name a place once ("this is the kids playroom", "this is Anna's office") and ask
for it later in other words ("go to the playroom", "take this to Anna", "the room of
Diego"). The start has names of its own ("your point of departure", "base"). A name said
again resolves to the one known place whose words it shares: the
same words in another order ("the room of Diego" is "diego room"), a person's title
or honorific dropped ("Señora Rivera" is "rivera", "Tanaka-san room" is "room of Mr.
Tanaka"), or one name holding all the other's words when
what is left over is only a kind of place ("study room" is "study") or when just one
known name holds them ("playroom" is "kids playroom"). Numbers must agree ("office 2" is
never "office"), and when two known places fit, none is chosen: the robot asks.
"""

from __future__ import annotations

from collections.abc import Iterable

from nlnav_cli.dialog.places.kb import KnowledgeBase
from nlnav_cli.dialog.places.typed_names import same_heard
from nlnav_cli.dialog.wordsets import AliasWords
from nlnav_cli.rcl import Command


def _words(name: str, titles: frozenset[str], aw: AliasWords) -> tuple[str, ...]:
    """The words of a name, in order, without articles, "'s" or a person's title."""
    text = name.lower().replace("\u2019", "'").replace("'s", " ").replace("'", " ")
    words = [w for w in text.split() if w not in aw.ignored]
    while len(words) > 1 and words[0] in titles:
        words = words[1:]  # "senora rivera", "mama ngozi", "dr osei"
    named = [
        w
        for k, w in enumerate(words)
        if not (w in titles and k + 1 < len(words) and words[k + 1] not in aw.kind_words)
    ]  # "room of mr tanaka": a title before a name, wherever it is said
    named = [w for w in named if w not in aw.honorifics]  # "tanaka san room"
    return tuple(named) if named else tuple(words)


def name_words(name: str, titles: frozenset[str], aw: AliasWords) -> tuple[str, ...]:
    """The words two names are compared by: "Boss's lair" holds "boss"."""
    return _words(name, titles, aw)


def _numbers(words: Iterable[str], aw: AliasWords) -> frozenset[str]:
    return frozenset(w for w in words if any(c.isdigit() for c in w) or w in aw.number_words)


def resolve(
    name: str,
    known: Iterable[str],
    titles: frozenset[str],
    aw: AliasWords,
    *,
    loose: bool = False,
) -> str | None:
    """The known name ``name`` means, itself when it is known, or None (ask).

    ``loose``: the context already says it is the same place (the answer to "where is the
    front porch?" names "the porch"), so any leftover word is allowed."""
    names = list(known)
    low = {n.lower(): n for n in names}
    if name.lower() in low:
        return low[name.lower()]
    said = _words(name, titles, aw)
    if not said:
        return None
    if "start" in low and (set(said) & aw.start_words or " ".join(said) in aw.start_names):
        return low["start"]  # "your point of departure", "return to base"
    mine = set(said)
    if mine <= aw.kind_words and len(said) < 2:
        return None  # "the room", "that one": no name at all
    typed = same_heard(name, names)
    if typed is not None:
        return typed  # "the warm up track" is the "warm-up track" the person named
    if mine <= aw.kind_words:
        return None
    same = [n for n in names if set(_words(n, titles, aw)) == mine]
    if len(same) == 1:
        return same[0]  # "room of diego" / "diego room", "senora rivera" / "rivera"
    if same:
        return None
    holds = []
    for n in names:
        theirs = set(_words(n, titles, aw))
        if not theirs or _numbers(theirs, aw) != _numbers(mine, aw):
            continue
        if mine < theirs or (theirs < mine and (loose or mine - theirs <= aw.kind_words)):
            holds.append(n)
    if len(holds) == 1:
        return holds[0]
    return None


def known_names(
    queue: tuple[Command, ...], kb: KnowledgeBase, titles: frozenset[str], aw: AliasWords
) -> tuple[Command, ...]:
    """A go-to name said another way than it was saved ("the playroom" for "kids
    playroom", "Anna" for "Anna's office") goes to the one known place it means."""
    known = kb.names()
    out = []
    for c in queue:
        if c.name == "go_to_location" and str(c.arg) not in kb:
            hit = resolve(str(c.arg), known, titles, aw)
            c = Command("go_to_location", hit) if hit is not None else c
        out.append(c)
    return tuple(out)


def same_place(place: str, saved: list[str], titles: frozenset[str], aw: AliasWords) -> bool:
    """The answer named the place asked about in other words ("the entrance" for "the
    front entrance"): it answers the question too."""
    return any(resolve(place, [name], titles, aw, loose=True) for name in saved)
