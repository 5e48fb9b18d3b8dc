"""Where a parse's work goes, in instructions (callgrind): a count the load does not move.

On the shared 2-core machine two runs of ``nlnav bench`` a minute apart differ by more
than a 10% change in parse time, so a change to the Python around spaCy cannot be shown
by timing. This runs two children under ``valgrind --tool=callgrind`` and counts only
inside their timed loop (``--toggle-collect`` on the C function that drives it), so the
imports and the model's load are not counted:

- ``parse``: ``parse(text)`` on bench's sentences (``measure_language``: every corpus
  text of eval/, after the same five warm-up parses);
- ``model``: ``analyse(words)`` alone on the same sentences' normalised words (the tagger,
  the attribute ruler, the lemmatizer, the token records).

The rest (normalising, frames, RCL) is the difference: for the Python around the model,
the count is what to compare, before and after, on the same texts. For the model's own
matrix products it is a poorer guide (they are SIMD, and their time is mostly per call:
on branch speed12, halving the rows the four encoder products get, by remembering rows
per stretch of words, cut 2% of the instructions and a fifth of the products' time, and
the bookkeeping took that back).

    python eval/parse_cost.py            # needs valgrind; about 15 CPU minutes
    python eval/parse_cost.py --stride 3 # every third sentence: about 7 CPU minutes

On 084e1ab (2026-12-17, load-free): 150 sentences (--stride 3), 11.89 M instructions a
parse, the model 7.36 M of them (62%), the rest 4.53 M.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# Run as ``python eval/parse_cost.py``, Python puts eval/ first on the path and ``nlnav_cli``
# would be whatever is installed (an editable install of another checkout, say): this
# tree's own package goes first, so the counts are of the code beside the script.
sys.path.insert(0, str(ROOT))

WARM_UP = 5  # as measure_language


def texts() -> list[str]:
    from nlnav_cli.eval.bench_cmd import corpus_cases

    return [c.text for c in corpus_cases(ROOT / "eval")]


def _child(part: str, stride: int) -> None:
    """The counted loop runs inside ``itertools.starmap``: callgrind collects in it only."""
    import itertools

    from nlnav_cli.language.parser import parse
    from nlnav_cli.language.text.lexicon import load_lexicon
    from nlnav_cli.language.text.nlp import analyse, get_nlp, real_words, stop_words
    from nlnav_cli.language.text.normalize import normalize

    lines = texts()
    get_nlp()
    for t in lines[:WARM_UP]:
        parse(t)
    chosen = lines[::stride]
    if part == "parse":
        args = [(t,) for t in chosen]
        work = parse
    else:
        lex = load_lexicon()
        args = [(normalize(t, lex, stop_words(), real_words()).words,) for t in chosen]
        work = analyse  # type: ignore[assignment]
    for _ in itertools.starmap(work, args):
        pass


def _count(part: str, stride: int) -> subprocess.Popen[str]:
    cmd = [
        "valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
        "--collect-atstart=no", "--toggle-collect=starmap_next",
        sys.executable, str(Path(__file__).resolve()), "--child", part, "--stride", str(stride),
    ]  # fmt: skip
    return subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)


def collected(stderr: str) -> int:
    """The instructions callgrind collected (``Collected : N`` in its summary)."""
    m = re.findall(r"Collected :\s*([\d,]+)", stderr)
    if not m:
        raise ValueError("no instruction count in valgrind's output")
    return int(m[-1].replace(",", ""))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stride", type=int, default=1, help="every Nth sentence (default: all)")
    ap.add_argument("--child", choices=("parse", "model"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        _child(args.child, args.stride)
        return 0
    if shutil.which("valgrind") is None:
        print("valgrind is not installed", file=sys.stderr)
        return 2
    n = len(texts()[:: args.stride])
    procs = {part: _count(part, args.stride) for part in ("parse", "model")}  # side by side
    counts = {part: collected(p.communicate()[1]) for part, p in procs.items()}
    per = {part: c / n / 1e6 for part, c in counts.items()}
    rest = per["parse"] - per["model"]
    print(f"{n} sentences, instructions per sentence:")
    print(f"  parse  {per['parse']:6.2f} M")
    print(f"  model  {per['model']:6.2f} M ({per['model'] / per['parse']:.0%})")
    print(f"  rest   {rest:6.2f} M ({rest / per['parse']:.0%}): normalising, frames, RCL")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
