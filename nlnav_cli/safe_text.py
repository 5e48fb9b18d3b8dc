"""The one sanitiser for text that came from a file or a person, before it reaches a terminal.

A world name, a region, a place, a corpus id or a line quoted from a file may
hold escape sequences (ESC, the 8-bit CSI 0x9b, OSC...) that would set the
window title or clear the screen. ``clean`` shows every control character as a
visible escape (``\\x1b``), so the text still says what the file held.
"""

from __future__ import annotations

import unicodedata

# Escaped: C0/C1 controls, lone surrogates (undecodable bytes), format characters such as
# the bidirectional overrides, and the Unicode line/paragraph separators.
_UNSAFE = frozenset(("Cc", "Cs", "Cf", "Zl", "Zp"))
_KEEP = frozenset("\t\u200d")  # a tab; the zero-width joiner inside emoji


def _escape(ch: str) -> str:
    code = ord(ch)
    if code <= 0xFF:
        return f"\\x{code:02x}"
    return f"\\u{code:04x}" if code <= 0xFFFF else f"\\U{code:08x}"


def clean(text: object, *, newlines: bool = False, limit: int | None = None) -> str:
    """``text`` safe to print: controls escaped; with ``newlines``, '\\n' is kept as a line break.

    With ``limit``, a longer result is cut and says how long the original was.
    """
    s = str(text)
    out = []
    for ch in s:
        kept = ch in _KEEP or (newlines and ch == "\n") or ch == " "
        if kept or (ch.isprintable() and ch != "\x7f") or unicodedata.category(ch) not in _UNSAFE:
            out.append(ch)
        else:
            out.append(_escape(ch))
    shown = "".join(out)
    if limit is not None and len(shown) > limit:
        shown = f"{shown[:limit]}... ({len(s)} characters)"
    return shown


def clean_lines(lines: list[str]) -> list[str]:
    return [clean(line) for line in lines]
