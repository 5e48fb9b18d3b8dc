"""Reading the user's files safely: a size cap, and regular files only.

Every file nlnav reads that a person names (places, world, transcript, corpus,
an RCL queue) goes through ``read_bytes``/``read_text``, so ``/dev/zero`` cannot
fill the memory, a FIFO cannot hang the start-up and a directory gets a clear
message. The refusal is an ``OSError`` whose ``str()`` is for a person, so the
callers' existing ``except OSError`` handlers word it.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from nlnav_cli.messages import say

MB = 1024 * 1024
# Caps on what a person may hand us; each is many times the largest real file.
MAX_PLACES_BYTES = 16 * MB  # a places file with a saved map of the largest world is ~1 MB
MAX_WORLD_BYTES = 1 * MB  # the shipped house is ~3 KB
MAX_TRANSCRIPT_BYTES = 8 * MB
MAX_CORPUS_BYTES = 16 * MB
MAX_QUEUE_BYTES = 1 * MB


class FileRefused(OSError):
    """A file nlnav will not read (not a regular file, too big, a bad name)."""

    def __init__(self, why: str) -> None:
        super().__init__(why)
        self.strerror = why


def kind_of(mode: int) -> str:
    """'a folder', 'a device', ... for a file that is not a regular one."""
    if stat.S_ISDIR(mode):
        return say("files.kind_dir")
    if stat.S_ISFIFO(mode):
        return say("files.kind_fifo")
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return say("files.kind_device")
    if stat.S_ISSOCK(mode):
        return say("files.kind_socket")
    return say("files.kind_other")


def _size(n: int) -> str:
    return f"{n // MB} MB" if n >= MB else f"{n // 1024} KB"


def read_bytes(path: str | Path, *, max_bytes: int) -> bytes:
    """The file's bytes; raises FileRefused (or another OSError such as FileNotFoundError).

    Opened non-blocking so a FIFO does not wait for a writer; checked on the open
    descriptor, so a file swapped in after a check cannot slip through.
    """
    flags = os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except ValueError:  # a NUL in the name
        raise FileRefused(say("files.bad_name")) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise FileRefused(say("files.not_regular", kind=kind_of(st.st_mode)))
        too_big = FileRefused(say("files.too_big", limit=_size(max_bytes)))
        if st.st_size > max_bytes:
            raise too_big
        chunks: list[bytes] = []
        total = 0
        while True:  # the size may lie (a file still growing): never read past the cap
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > max_bytes:
                raise too_big
        return b"".join(chunks)
    finally:
        os.close(fd)


def read_text(path: str | Path, *, max_bytes: int, encoding: str = "utf-8") -> str:
    """``read_bytes`` decoded; raises UnicodeDecodeError for bytes that are not ``encoding``."""
    return read_bytes(path, max_bytes=max_bytes).decode(encoding)
