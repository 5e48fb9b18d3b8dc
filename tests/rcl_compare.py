"""Comparing RCL queues across the opening kinds (issue 14, 'the third door' counts doors).

The thesis's tables and the first corpus were written before counts had kinds:
["count_doors_right", 3] is their ["count_right", 3] told to count doors only. These
helpers let those tests pin which opening, side and count a sentence names, while
tests/test_language_roles.py pins the kinds themselves."""

from __future__ import annotations


def kind_blind(queue: list) -> list:
    out = []
    for cmd in queue:
        name = cmd[0]
        for kind in ("count_doors_", "count_halls_", "count_wide_"):
            name = name.replace(kind, "count_")
        out.append([name, *cmd[1:]])
    return out
