"""Instructions the three study paths take, with and without mapping: a count load cannot move.

On a busy machine two runs of ``nlnav bench`` a minute apart differ by a third in
``sim_rtf_mapping``, more than most speed changes. This runs three children under
``valgrind --tool=callgrind`` (with ``PYTHONHASHSEED=0``) and prints their instruction
counts:

- ``setup``: imports and one Simulator of the house, then nothing;
- ``paths``: the same, then the three study paths as ``nlnav bench`` runs them
  (``measure_sim(mapping=False)``);
- ``mapping``: the same with the mapping tracker (``measure_sim(mapping=True)``).

``paths - setup`` and ``mapping - setup`` are the runs' own instructions; their
difference is what mapping and pose correction cost. Run it on the old tree and the new
one and compare. Counts do not see memory stalls (a change that only saves cache misses
shows in time, not here).

    python eval/sim_instructions.py          # needs valgrind; about 5 CPU minutes
    python eval/sim_instructions.py --only mapping
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# The children put this tree's package first on the path, so the counts are of the code
# beside the script, not of whatever ``nlnav_cli`` is installed.
CHILD = """import sys
sys.path.insert(0, {root!r})
from nlnav_cli.eval.bench_cmd import measure_sim
from nlnav_cli.eval.study import study_paths
from nlnav_cli.sim.simulator import Simulator
import nlnav_cli.control.mapping.slam
sp = study_paths()[0]
Simulator(sp.world, start=sp.start).close()
what = {what!r}
if what != "setup":
    measure_sim(mapping=what == "mapping")
"""
RUNS = ("setup", "paths", "mapping")


def count(what: str) -> int:
    """Instructions of one child under callgrind."""
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    cmd = [
        "valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
        sys.executable, "-c", CHILD.format(root=str(ROOT), what=what),
    ]  # fmt: skip
    return parse_collected(subprocess.run(cmd, capture_output=True, text=True, env=env).stderr)


def parse_collected(text: str) -> int:
    """The instruction count of callgrind's summary ("Collected : 6,129,051,252")."""
    found = re.findall(r"Collected : ([\d,]+)", text)
    if not found:
        raise ValueError("no instruction count in valgrind's output")
    return int(found[-1].replace(",", ""))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=RUNS[1:], help="count setup and this run only")
    args = ap.parse_args(argv)
    if shutil.which("valgrind") is None:
        print("sim_instructions needs valgrind (apt-get install valgrind)", file=sys.stderr)
        return 2
    runs = ("setup", args.only) if args.only else RUNS
    got = {what: count(what) for what in runs}
    setup = got["setup"]
    print(f"setup    {setup / 1e6:10.1f} M instructions")
    for what in runs[1:]:
        print(f"{what:8s} {(got[what] - setup) / 1e6:10.1f} M instructions (less setup)")
    if "paths" in got and "mapping" in got:
        print(f"mapping costs {(got['mapping'] - got['paths']) / 1e6:.1f} M instructions")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
