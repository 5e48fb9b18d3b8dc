"""A pause said with dots inside a sentence: "can you... go to the... bathroom".

A person who trails off and goes on ("now go back... to where you started... please")
has not ended the sentence: the words after the dots, in lower case, carry on from the
words before them. The parser reads "..." as the end of a sentence, so the going and its
place fall into different sentences. The dialog hears the line with such a pause read as
a space; dots before a capital ("I think... Go left.") still end the sentence.

A pause may also be a real break ("it's the 4th door... wait no, the 3rd", "she's in HR,
which is... out of this room, turn left"), so the line is heard with its pauses joined
only where that reading says more: it goes to a place the dotted one does not, or the
dotted one finds nothing to do at all.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from nlnav_cli.language.parse_result import ParseResult

# dots (three or more, or the ellipsis character) between a word and a lower-case word,
# or an aside in brackets ("(sniff)") that follows them
_PAUSE = re.compile(r"(?<=[\w)])\s*(?:\.{3,}|\u2026)\s*(?=[a-z(])")


def without_pauses(text: str) -> str:
    """``text`` with each pause inside a sentence read as a space."""
    return _PAUSE.sub(" ", text)


def heard(text: str, reparse: Callable[[str], ParseResult]) -> str:
    """The line as the dialog reads it: with its pauses joined where that says more."""
    joined = without_pauses(text)
    if joined == text:
        return text
    dotted, whole = reparse(text), reparse(joined)
    if not dotted.rcl:
        return joined
    goes = {str(c.arg) for c in whole.rcl if c.name == "go_to_location"}
    went = {str(c.arg) for c in dotted.rcl if c.name == "go_to_location"}
    return joined if goes - went else text
