"""The corpus lines whose parse-only queue uses an RCL command, as one corpus to drive.

Usage: ``python eval/lines_using.py COMMAND_PREFIX OUT.jsonl RUN.json CORPUS [RUN.json
CORPUS ...]``, where each RUN.json is ``nlnav eval CORPUS --parse-only --json``. Then
``nlnav eval OUT.jsonl --json`` drives them in physics and ``nlnav eval OUT.jsonl
--parse-only --json`` judges them on the graph, so a new command's oracle can be checked
against the robot on the lines that use it. Ids get the corpus's folder name in front
(several rounds reuse ids). Prints only how many lines were written.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main(prefix: str, out: str, pairs: list[str]) -> int:
    written = 0
    with Path(out).open("w", encoding="utf-8") as f:
        for run, corpus in zip(pairs[::2], pairs[1::2], strict=True):
            used = {
                item["id"]
                for item in json.loads(Path(run).read_text(encoding="utf-8"))["items"]
                if any(str(cmd[0]).startswith(prefix) for cmd in item["rcl"])
            }
            tag = Path(corpus).parent.name
            for line in Path(corpus).read_text(encoding="utf-8").splitlines():
                row = json.loads(line) if line.strip() else None
                if row is not None and row["id"] in used:
                    f.write(json.dumps({**row, "id": f"{tag}-{row['id']}"}) + "\n")
                    written += 1
    print(f"{written} lines")
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 5 or len(sys.argv) % 2 == 0:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3:]))
