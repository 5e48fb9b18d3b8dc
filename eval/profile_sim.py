"""Profile the simulation loop: the three study paths under cProfile, as ``nlnav bench`` runs them.

    python eval/profile_sim.py                 # top 25 by own time, no mapping
    python eval/profile_sim.py --mapping       # with the mapping tracker (pose correction)
    python eval/profile_sim.py --sort cumulative --top 40

Prints the wall and CPU time of the run, sim_rtf beside its floor (bare pybullet steps of
the house, as bench measures it), and the top of the profile. Profiling costs time itself,
so the rtf printed here is lower than bench's; the shares are what matter.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pstats
import sys
import time
from pathlib import Path

# Run as ``python eval/profile_sim.py``, Python puts eval/ first on the path and ``nlnav_cli``
# would be whatever is installed (an editable install of another checkout, say): this
# tree's own package goes first, so the figures are of the code beside the script.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from nlnav_cli.eval.bench_cmd import measure_sim, measure_sim_floor  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mapping", action="store_true", help="run with the mapping tracker")
    ap.add_argument("--top", type=int, default=25, help="rows of the profile to print")
    ap.add_argument("--sort", default="tottime", help="pstats sort key (tottime, cumulative)")
    ap.add_argument("--no-floor", action="store_true", help="skip the floor measurement")
    args = ap.parse_args(argv)
    if not args.no_floor:
        print(f"floor: bare pybullet steps of the house: {measure_sim_floor(5.0, 2):.0f}x")
    rtf, rtf_cpu, ratios = measure_sim(mapping=args.mapping)  # unprofiled, for the figures
    print(
        f"sim_rtf {rtf:.1f}x wall, {rtf_cpu:.1f}x CPU; "
        + ", ".join(f"{k} {v:.3f}" for k, v in ratios.items())
    )
    prof = cProfile.Profile()
    t0, c0 = time.perf_counter(), time.process_time()
    prof.runcall(measure_sim, mapping=args.mapping)
    wall_s, cpu_s = time.perf_counter() - t0, time.process_time() - c0
    print(f"profiled run: {wall_s:.1f} s wall, {cpu_s:.1f} s CPU")
    buf = io.StringIO()
    pstats.Stats(prof, stream=buf).sort_stats(args.sort).print_stats(args.top)
    sys.stdout.write(buf.getvalue())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
