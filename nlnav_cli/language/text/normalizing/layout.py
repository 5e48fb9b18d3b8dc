"""The marks of a written list: checkboxes, outline numbers, letter labels, table cells
and footnotes.

People who write directions down lay them out: "[ ] turn around [ ] out of the lab",
"1.1 The robot shall ... 1.2 ...", "A) out B) left", "Step | Do | Side". Each mark opens
a new item, so to the reader it is a sentence break; the mark itself says nothing about
the route, and read as words it is a count ("1.1") or an article ("a)"). A gloss in
brackets before a heading's colon ("Step 2 (hall):") names the item, no step.

Footnotes ("turn right (1) ... (1) your right, not mine") explain what the text said:
the references go, and the notes after the text, which restate and describe, are asides.
"""

from __future__ import annotations

import re

from nlnav_cli.language.text.normalizing.tokens import SENTENCE_ENDS

_BREAK = "."
_OUTLINE = re.compile(r"\d+\.\d+")  # "1.1", "2.3": a clause's number
_CHECK_MARKS = frozenset({"x", "v", "*", "-", "+", "o"})  # "[x]", "[v]": a box ticked
_CELL = "|"
_LABEL = re.compile(r"[a-h]")  # "A) ...", "(b) ...": an item's letter
_ITEM_START = SENTENCE_ENDS | {":", _CELL}
_CHECKBOXES = "\u2610\u2611\u2612\u2705\u2714\u2713\u274e\u25a1\u25a2"  # ☐ ☑ ☒ ✅ ✔ ✓ ❎ □ ▢


def laid_out_text(text: str) -> str:
    """The text with its layout read before the characters are cleaned.

    Checkbox characters and table rules are symbols the cleaner drops; kept as breaks they
    still part the items ("☐ left ☐ second door", "turn | left"). Steps written as calls
    ("exit(); door(2, right);") are their words ("exit ; door 2 right ;"), and a time that
    opens a line of a timeline ("00:10 turn left") is no count."""
    for ch in _CHECKBOXES:
        text = text.replace(ch, " . ")
    text = _CALL.sub(lambda m: f" {m[1]} {_ARGUMENT_NAME.sub(' ', m[2]).replace(',', ' ')} ", text)
    text = _TIMESTAMP.sub(lambda m: f"{m[1]} . ", text)
    return _without_header(text).replace(_CELL, " . ")


# "door(2, right)", "exit()", "enter(door_ahead)": a call, with no space before its
# brackets; one plain word in them ("toilet(left)") is a side in brackets (brackets.py)
_CALL = re.compile(r"(\w+)\(((?:[^()\n]{0,40}[,=_][^()\n]{0,40})?)\)")
_ARGUMENT_NAME = re.compile(r"\b[a-z_]+\s*=")  # "side=left": the value is what is said
_TIMESTAMP = re.compile(r"(^|[.;\n]\s*|\[)\d{1,2}:\d{2}(?::\d{2})?\]?(?=\s)")  # "00:10"


def _without_header(text: str) -> str:
    """A table's first row names its columns ("Step | Do | Side") when the rows after it
    are numbered and it is not: read as words, "step" would be a step."""
    rows = text.split("\n")
    table = [k for k, row in enumerate(rows) if _CELL in row]
    if len(table) < 3:
        return text
    first, rest = rows[table[0]], [rows[k] for k in table[1:]]
    numbered = all(row.split(_CELL)[0].strip().rstrip(".").isdigit() for row in rest)
    if numbered and not first.split(_CELL)[0].strip().rstrip(".").isdigit():
        return "\n".join(rows[: table[0]] + rows[table[0] + 1 :])
    return text


def list_marks(words: list[str], units: frozenset[str]) -> list[str]:
    """The tokens with each list mark made a sentence break."""
    words = _without_footnotes(words)
    out: list[str] = []
    k = 0
    while k < len(words):
        w = words[k]
        nxt = words[k + 1] if k + 1 < len(words) else ""
        at_start = not out or out[-1] in _ITEM_START
        if w == "(" and _after_a_label(out) and (end := _gloss_end(words, k)) is not None:
            k = end  # "Step 1 (leaving): ...": the heading's gloss, no step
            continue
        if w == "[" and (end := _box_end(words, k)) is not None:
            out.append(_BREAK)
            k = end
            continue
        if _OUTLINE.fullmatch(w) and at_start and nxt not in units and _in_outline(words, w):
            out.append(_BREAK)  # "1.2 The robot shall ...": the clause's number
            k += 1
            continue
        if _LABEL.fullmatch(w) and nxt == ")" and (at_start or _labels_follow(words, k)):
            if out and out[-1] == "(":
                out.pop()  # "(a) turn left"
            out.append(_BREAK)
            k += 2
            continue
        out.append(w)
        k += 1
    return out


def _in_outline(words: list[str], number: str) -> bool:
    """A clause number has a sibling in the text ("1.1" with "1.2"): "approx. 2.5 m" alone,
    even after a full stop, is a distance."""
    major, _ = number.split(".")
    return any(w != number and _OUTLINE.fullmatch(w) and w.split(".")[0] == major for w in words)


def _after_a_label(out: list[str]) -> bool:
    """A heading's label is said before its gloss: a number, or one word opening an item
    ("Step 2 (hall):", "Hallway (main):"; not "if door_on(left):")."""
    if not out:
        return False
    return out[-1].isdigit() or len(out) == 1 or out[-2] in _ITEM_START


def _gloss_end(words: list[str], k: int) -> int | None:
    """The index of the colon after a short gloss in brackets closing a heading."""
    for end in range(k + 2, min(k + 6, len(words) - 1)):
        if words[end] == ")":
            return end + 1 if words[end + 1] == ":" else None
    return None


def _box_end(words: list[str], k: int) -> int | None:
    """The index after a checkbox opening at ``k``: "[ ]" or "[x]"."""
    if k + 1 < len(words) and words[k + 1] == "]":
        return k + 2
    if k + 2 < len(words) and words[k + 2] == "]" and words[k + 1] in _CHECK_MARKS:
        return k + 3
    return None


def _labels_follow(words: list[str], k: int) -> bool:
    """A letter and ")" mid-text is a label when the next letter labels an item later
    ("turn left B) take the second door C) go in" after "A)")."""
    following = chr(ord(words[k]) + 1)
    before = chr(ord(words[k]) - 1)
    rest = words[k + 2 :]
    earlier = words[:k]
    has = any(a == following and b == ")" for a, b in zip(rest, rest[1:], strict=False))
    had = any(a == before and b == ")" for a, b in zip(earlier, earlier[1:], strict=False))
    return has or had


def _without_footnotes(words: list[str]) -> list[str]:
    """The text without its footnote references and without the notes after it.

    A note is "(n)" opening an item after the same "(n)" was said in the text; from the
    first note on, everything is the notes'."""
    refs: dict[str, int] = {}
    for k in range(len(words) - 2):
        if words[k] == "(" and words[k + 1].isdigit() and words[k + 2] == ")":
            ref = words[k + 1]
            opens_item = k == 0 or words[k - 1] in _ITEM_START
            if ref in refs and opens_item:
                kept = words[:k]
                return [w for j, w in enumerate(kept) if not _in_reference(kept, j)]
            refs.setdefault(ref, k)
    return words


def _in_reference(words: list[str], j: int) -> bool:
    """Whether ``words[j]`` is part of a "(n)" reference."""
    for start in (j, j - 1, j - 2):
        if start >= 0 and start + 2 < len(words):
            a, b, c = words[start : start + 3]
            if a == "(" and b.isdigit() and c == ")":
                return True
    return False
