"""Record, then compare, what the parser gives on the corpora: a guard for speed work.

A change to how the pipeline is built, cached or imported must not change one parse.
``record OUT`` writes, for every item of the corpora below, the RCL that
``nlnav eval FILE --parse-only --json`` reports (run as a separate process, as a user
would) and the whole ``parse(text).to_json()`` (notes, unknown words, frames, persons);
``compare OUT`` does the same on the current tree and lists every item that differs.

    python eval/parse_identity.py record /tmp/before.json   # on the old tree
    python eval/parse_identity.py compare /tmp/before.json  # on the new tree: exit 1 on a change

Sealed rounds (eval/independent/round4) are never read.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Run as ``python eval/parse_identity.py``, Python puts eval/ first on the path and the
# in-process parses would be of whatever ``nlnav_cli`` is installed (an editable install of
# another checkout, say) while the ``nlnav eval`` children, run with ``cwd=ROOT``, are of
# this tree: this tree's own package goes first, so both halves check the same code.
sys.path.insert(0, str(ROOT))
CORPORA = (
    "eval/independent/directions_dev.jsonl",
    "eval/independent/round3/directions_test.jsonl",
    "eval/house_paths.jsonl",
    "eval/office.jsonl",
    "eval/voices.jsonl",
    "eval/holdout.jsonl",
)
EXTRA_TEXTS = ("tests/corpus/directions.jsonl",)  # parsed in process only (no goal/path)


def _texts(path: Path) -> list[str]:
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if line and not line.startswith("//"):
            out.append(json.loads(line)["text"])
    return out


def snapshot() -> dict[str, object]:
    from nlnav_cli.language.parser import parse

    evals: dict[str, dict[str, object]] = {}
    for rel in CORPORA:
        proc = subprocess.run(
            [sys.executable, "-m", "nlnav_cli", "eval", rel, "--parse-only", "--json"],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        )
        report = json.loads(proc.stdout)
        evals[rel] = {it["id"]: {"rcl": it["rcl"], "ok": it["ok"]} for it in report["items"]}
    parses: dict[str, object] = {}
    for rel in CORPORA + EXTRA_TEXTS:
        for text in _texts(ROOT / rel):
            parses[text] = parse(text).to_json()
    return {"eval": evals, "parse": parses}


def compare(before: dict[str, object], after: dict[str, object]) -> list[str]:
    diffs: list[str] = []
    for rel, items in before["eval"].items():  # type: ignore[union-attr]
        got = after["eval"].get(rel, {})  # type: ignore[union-attr]
        for item_id, want in items.items():
            if got.get(item_id) != want:
                diffs.append(f"eval {rel} {item_id}: {want} -> {got.get(item_id)}")
    for text, want in before["parse"].items():  # type: ignore[union-attr]
        have = after["parse"].get(text)  # type: ignore[union-attr]
        if have != want:
            diffs.append(f"parse {text!r}: differs")
    return diffs


def main(argv: list[str]) -> int:
    if len(argv) != 2 or argv[0] not in ("record", "compare"):
        print(__doc__)
        return 2
    out = Path(argv[1])
    now = snapshot()
    if argv[0] == "record":
        out.write_text(json.dumps(now, sort_keys=True), encoding="utf-8")
        n_eval = sum(len(v) for v in now["eval"].values())  # type: ignore[union-attr]
        print(f"recorded {n_eval} eval items and {len(now['parse'])} texts to {out}")
        return 0
    diffs = compare(json.loads(out.read_text(encoding="utf-8")), now)
    for d in diffs:
        print(d)
    n_eval = sum(len(v) for v in now["eval"].values())  # type: ignore[union-attr]
    print(f"{len(diffs)} differences over {n_eval} eval items and {len(now['parse'])} texts")
    return 1 if diffs else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
