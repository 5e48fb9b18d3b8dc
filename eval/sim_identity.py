"""A hash of everything the three study paths produce: a guard for simulator speed work.

A change meant to be bit-identical (numpy rearranged, a query skipped when it cannot
matter) must leave this hash as it was; a change to the physics will not, and then needs
the outcome runs (``nlnav faults``, ``nlnav faults --random 40``, ``nlnav eval``).

    python eval/sim_identity.py            # three fault sets, the study paths, a hash
    python eval/sim_identity.py --mapping  # with the mapping tracker: its pose, stats, grids too

Hashed per run: verdict, simulated time, collisions, regions, final odometry and true
pose, the whole true trail, and every scan the controller read.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from pathlib import Path

import numpy as np

# Run as ``python eval/sim_identity.py``, Python puts eval/ first on the path and ``nlnav_cli``
# would be whatever is installed (an editable install of another checkout, say): this
# tree's own package goes first, so the figures are of the code beside the script.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from nlnav_cli.eval.study import run_path, study_paths  # noqa: E402
from nlnav_cli.sim.faults import Faults  # noqa: E402
from nlnav_cli.sim.simulator import Simulator  # noqa: E402

CONFIGS = (
    Faults(),
    Faults(lidar_noise_m=0.02, lidar_dropout=0.05),
    Faults(lidar_noise_m=0.01, odom_noise=0.02, odom_bias=0.02, wheel_slip=0.02, clutter=4),
)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mapping", action="store_true", help="run with the mapping tracker")
    args = ap.parse_args(argv)
    h = hashlib.sha256()
    t0 = time.process_time()
    for k, faults in enumerate(CONFIGS):
        sim = Simulator("house", start="start", faults=faults, seed=7)
        scans = hashlib.sha256()
        read = sim.scan

        def scan(read=read, scans=scans):  # type: ignore[no-untyped-def]
            s = read()
            scans.update(np.ascontiguousarray(s.ranges_m).tobytes())
            scans.update(repr(s.stamp_s).encode())
            return s

        sim.scan = scan  # type: ignore[method-assign]
        for sp in study_paths():
            tracker = None
            if args.mapping:
                from nlnav_cli.control.mapping.slam import MappingTracker

                tracker = MappingTracker(sim.limits)
            run = run_path(sim, sp, tracker=tracker)
            o, t = sim.odometry().pose, sim.true_pose()
            line = f"{k} {sp.name} {run.reason} {run.sim_time_s!r} {sim.collisions} "
            h.update((line + f"{sim.regions_visited()} {o!r} {t!r}").encode())
            h.update(np.asarray(sim.true_trail).tobytes())
            if tracker is not None:
                h.update(repr((tracker.pose, tracker.stats, tracker._correction)).encode())
                for g in (tracker.grid, tracker._match_grid):
                    for v in vars(g).values():
                        if isinstance(v, np.ndarray):
                            h.update(v.tobytes())
            print(line + f"x={t.x_m:.6f} y={t.y_m:.6f}")
        h.update(scans.digest())
        sim.close()
    print(f"HASH {h.hexdigest()[:16]} ({time.process_time() - t0:.1f} s CPU)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
