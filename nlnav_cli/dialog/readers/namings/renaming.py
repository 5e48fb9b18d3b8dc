"""A known place given another name, wherever the robot is: "The den is going to be the
music room now.", "And the lab is now the workshop.", "rename the study to the library".

The person changes what they call a place the robot already knows; the robot is not sent
there and the place it is in is not named. A sentence says it by its shape: a known place
as the subject, a link, a word that says the name changes ("now", "going to be", "from
now on", "instead", "called"), then a name; or a naming verb with the known place as its
object ("rename the study the library"). "call it the music room instead" after such a
sentence gives the same place that name too. The old name is kept: nothing taught is
lost, and either name then reaches the place. A name that says a route ("the lab is now
the second door on the left") is none.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nlnav_cli.dialog.readers.shape.route_free import lead_off, says_a_step
from nlnav_cli.dialog.readers.shape.sentences import sentences_of, split_clauses, symbols_of
from nlnav_cli.dialog.wordsets import NamingWords, RenamingWords
from nlnav_cli.language.clauses.blocks import Sym
from nlnav_cli.language.names import place_name
from nlnav_cli.language.text.lexicon import Lexicon

_MAX_NAME = 4  # words in a place's name, besides its article


def renamings_of(
    sentence: list[Sym],
    lex: Lexicon,
    nw: NamingWords,
    rw: RenamingWords,
    resolve: Callable[[str], str | None],
) -> list[tuple[str, str]]:
    """(known place, new name) for each clause of one sentence that renames a known place;
    a "call it ..." clause after one renames the same place."""
    out: list[tuple[str, str]] = []
    for clause in split_clauses(sentence):
        body = lead_off(clause, lex, nw)
        words = [s.text for s in body]
        found = _subject_renamed(body, words, lex, rw, resolve) or _verb_renamed(
            body, words, lex, rw, resolve
        )
        if found is None and out and words[:1] and words[0] in rw.verbs:
            k = 1 if words[1:2] and words[1] in rw.back_refs else 0
            if k:  # "so call it the nursery instead": the place just renamed
                name = _new_name(body[2:], lex, rw)
                found = (out[-1][0], name) if name else None
        if found is not None and found[1] != found[0]:
            out.append(found)
    return out


def _known_run(
    words: list[str], resolve: Callable[[str], str | None], rw: RenamingWords
) -> tuple[str, int] | None:
    """The known place said first in ``words`` and where it ends: "the guest room is"."""
    k = 1 if words[:1] and words[0] in rw.articles else 0
    for n in range(_MAX_NAME, 0, -1):
        said = words[k : k + n]
        if len(said) == n and said[-1] not in rw.articles:
            known = resolve(" ".join(said))
            if known is not None and known != "start":
                return known, k + n
    return None


def _subject_renamed(
    body: list[Sym],
    words: list[str],
    lex: Lexicon,
    rw: RenamingWords,
    resolve: Callable[[str], str | None],
) -> tuple[str, str] | None:
    """ "the guest room is going to be the nursery now", "the lab is now the workshop"."""
    found = _known_run(words, resolve, rw)
    if found is None:
        return None
    known, k = found
    j = k
    while j < len(words) and words[j] in rw.links:
        j += 1
    if j == k and words[k : k + 1] != ["the"]:
        return None  # no link ("the lab door"), nor a dropped "'s" ("the lab's the gym")
    linked = words[k:j]
    changed = bool(set(linked) & rw.changes)
    while j < len(words) and words[j] in rw.changes | rw.called:
        changed = True
        j += 1
    name = _new_name(body[j:], lex, rw)
    tail = set(words[j:]) & rw.changes
    if name is None or not (changed or tail):
        return None
    return known, name


def _verb_renamed(
    body: list[Sym],
    words: list[str],
    lex: Lexicon,
    rw: RenamingWords,
    resolve: Callable[[str], str | None],
) -> tuple[str, str] | None:
    """ "rename the study to the library", "call the den the music room from now on"."""
    if not words or words[0] not in rw.verbs:
        return None
    found = _known_run(words[1:], resolve, rw)
    if found is None:
        return None
    known, k = found
    j = k + 1
    if j < len(words) and words[j] in rw.into:
        j += 1
    name = _new_name(body[j:], lex, rw)
    return (known, name) if name else None


def _new_name(rest: list[Sym], lex: Lexicon, rw: RenamingWords) -> str | None:
    """The name in ``rest`` without the words that say it changes ("now", "instead"); none
    where a step is said ("the second door on the left")."""
    kept = [s for s in rest if s.text not in rw.changes and s.text not in rw.after_name]
    if not kept or says_a_step(kept) or len(kept) > _MAX_NAME + 1:
        return None
    name = place_name(kept, lex, lex.place_nouns, any_tag=True)
    return None if name is None or name == "start" else name


def renamed_in(
    text: str,
    lex: Lexicon,
    nw: NamingWords,
    rw: RenamingWords,
    resolve: Callable[[str], str | None],
) -> tuple[list[tuple[str, str]], str]:
    """Every renaming in the line, and the line without the sentences that rename (what
    else it says is read as usual: "And the lab is now the workshop. Go to the workshop.")."""
    found: list[tuple[str, str]] = []
    rest: list[str] = []
    for sentence in (s for s in _SENTENCES.split(text.strip()) if s.strip()):
        said = [
            r
            for body, _ in sentences_of(symbols_of(sentence, lex))
            for r in renamings_of(body, lex, nw, rw, resolve)
        ]
        if said:
            found.extend(r for r in said if r not in found)
        else:
            rest.append(sentence)
    return found, " ".join(rest)


_SENTENCES = re.compile(r"(?<=[.!?;])\s+")
