"""Golden transcripts: inputs ('> line') interleaved with the exact piped output expected.

A first line '# nlnav --world house --seed 0' gives the session's options; other
'#' lines before the first input are comments. A file with no '> ' lines is a
plain script: every non-empty line that is not a comment is an input.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from nlnav_cli.files import MAX_TRANSCRIPT_BYTES, read_text

HEADER = "# nlnav"
NEW_SESSION = "# new session"  # between inputs: the rest runs in a fresh session, same options
# What legitimately varies between runs and machines: wall-clock timings.
_WALL = re.compile(r"\b\d+(?:\.\d+)?\s*(?:ms|s) wall\b")


@dataclass(frozen=True)
class Transcript:
    path: Path
    options: tuple[str, ...]  # from the '# nlnav ...' header line
    preamble: tuple[str, ...]  # header and comment lines, kept when rewriting
    inputs: tuple[str | None, ...]  # None marks a new session
    text: str  # the whole file


def is_input(line: str) -> bool:
    return line == ">" or line.startswith("> ")


def read_transcript(path: Path) -> Transcript:
    text = read_text(path, max_bytes=MAX_TRANSCRIPT_BYTES)
    lines = text.splitlines()
    golden = any(is_input(ln) for ln in lines)
    preamble: list[str] = []
    inputs: list[str | None] = []
    for ln in lines:
        if inputs and ln.strip() == NEW_SESSION:
            inputs.append(None)
        elif golden:
            if is_input(ln):
                inputs.append(ln[2:])
            elif not inputs and ln.startswith("#"):
                preamble.append(ln)
        elif ln.startswith("#"):
            if not inputs:
                preamble.append(ln)
        elif ln.strip():
            inputs.append(ln)
    options: tuple[str, ...] = ()
    if preamble and (preamble[0] == HEADER or preamble[0].startswith(HEADER + " ")):
        options = tuple(preamble[0][len(HEADER) :].split())
    return Transcript(path, options, tuple(preamble), tuple(inputs), text)


def normalise(text: str) -> str:
    """Leave out what varies (wall-clock timings) and trailing spaces."""
    lines = [_WALL.sub("<wall>", ln).rstrip() for ln in text.splitlines()]
    while lines and not lines[-1]:
        lines.pop()
    return "\n".join(lines) + "\n"


def compose(preamble: tuple[str, ...], blocks: list[list[str]]) -> str:
    out = list(preamble)
    for block in blocks:
        out.extend(block)
    return "\n".join(out) + "\n"
