"""Completion in the chat: only real things. Lexicon words and known places for directions,
meta-commands after ':', world names after ':world', paths after ':load' and ':save'."""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

from prompt_toolkit.completion import Completer, Completion, PathCompleter
from prompt_toolkit.document import Document

from nlnav_cli.dialog import meta
from nlnav_cli.sim.world import shipped_worlds

if TYPE_CHECKING:
    from nlnav_cli.dialog.session import Session

# The lexicon's word classes worth offering: real words a person types in directions.
# Fillers, contractions and the typo/abbreviation tables are left out on purpose.
_COMPLETION_CLASSES = (
    "verbs",
    "directions",
    "entrance_nouns",
    "path_nouns",
    "end_words",
    "units",
    "ordinals",
    "cardinals",
    "next_words",
    "last_words",
    "multipliers",
    "start_names",
    "place_nouns",
    "typo_targets",
)


def lexicon_words(lexicon: Any = None) -> list[str]:
    """Single real words of the parser's lexicon, for completion: never a typo the parser
    corrects ('hallwy'), a contraction ('hafta') or filler ('kinda')."""
    from nlnav_cli.language.text.lexicon import load_lexicon

    lex = lexicon or load_lexicon()
    not_words: set[str] = set(getattr(lex, "abbreviations", {})) | set(
        getattr(lex, "contractions", {})
    )
    for src, _ in getattr(lex, "rewrites", ()):
        if len(src) == 1:  # a one-word rewrite is a spelling the parser corrects
            not_words.update(src)
    found: set[str] = set()
    for cls in _COMPLETION_CLASSES:
        for phrase in getattr(lex, cls, ()):
            for word in str(phrase).lower().split():
                if word.isalpha() and 2 < len(word) <= 20 and word not in not_words:
                    found.add(word)
    return sorted(found)


class ChatCompleter(Completer):
    """Meta-commands after ':'; world names after ':world'; paths after ':load'/':save';
    else lexicon words and the places the robot knows."""

    def __init__(self, session: Session, words: Iterable[str]) -> None:
        self.session = session
        self.words = sorted(set(words))
        self.paths = PathCompleter(expanduser=True)

    def get_completions(self, document: Document, complete_event: Any) -> Iterable[Completion]:
        text = document.text_before_cursor
        if text.startswith(":") and " " not in text:
            for cmd in meta.COMMANDS:
                if f":{cmd.name}".startswith(text):
                    yield Completion(f":{cmd.name}", -len(text), display_meta=cmd.description)
            return
        if text.startswith(":"):
            name, _, arg = text[1:].partition(" ")
            name = meta.canonical(name) or ""
            if name == "world":
                for world in shipped_worlds():
                    if world.startswith(arg.strip()):
                        yield Completion(world, -len(arg.lstrip()), display_meta="world")
            elif name in ("load", "save"):
                yield from self.paths.get_completions(
                    Document(arg.lstrip(), len(arg.lstrip())), complete_event
                )
            elif name == "confirm":
                for value in ("on", "off"):
                    if value.startswith(arg.strip()):
                        yield Completion(value, -len(arg.lstrip()))
            return
        word = document.get_word_before_cursor(WORD=True).lower()
        if not word:
            return
        for name in self.session.kb.names():
            if name.lower().startswith(word) and name.lower() != word:
                yield Completion(name, -len(word), display_meta="place")
        for w in self.words:
            if w.startswith(word) and w != word:
                yield Completion(w, -len(word))
