"""Print the mapping figures for the README: `python tests/map_figures.py [SEEDS]`.

The three study paths in one house session with encoder noise 0.02, per seed:
the pose estimate's and raw odometry's error against the true pose, map
coverage of the walls near the trail, free cells outside the house, and the
simulated-to-CPU time ratio with mapping on.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from map_measure import map_coverage, pose_error  # noqa: E402

from nlnav_cli.control.executor import Executor  # noqa: E402
from nlnav_cli.control.mapping.slam import MappingTracker  # noqa: E402
from nlnav_cli.control.navigation.navigate import PlannerNavigator  # noqa: E402
from nlnav_cli.eval.study import study_paths  # noqa: E402
from nlnav_cli.sim.faults import Faults  # noqa: E402
from nlnav_cli.sim.simulator import Simulator  # noqa: E402
from nlnav_cli.sim.world import load_world  # noqa: E402


def main(seeds: int) -> None:
    queues = [sp.rcl for sp in study_paths()]
    print("seed  estimate m  deg | odometry m  deg | walls near  seen | free outside | sim/CPU")
    for seed in range(seeds):
        sim = Simulator(load_world("house"), start="start", seed=seed,
                        faults=Faults(odom_noise=0.02))  # fmt: skip
        tracker = MappingTracker(sim.limits)
        ex = Executor(sim, tracker=tracker, navigator=PlannerNavigator())
        cpu = time.process_time()
        for queue in queues:
            ex.run(queue)
        cpu = time.process_time() - cpu
        e_m, e_deg = pose_error(tracker.pose, sim.true_pose(), sim.start_pose)
        o_m, o_deg = pose_error(sim.odometry().pose, sim.true_pose(), sim.start_pose)
        cov = map_coverage(tracker.grid, sim.world, sim.start_pose, sim.true_trail)
        where = f"({sim.region()}, {sim.collisions} collisions)"
        print(f"{seed:>4}  {e_m:10.3f} {e_deg:4.2f} | {o_m:10.3f} {o_deg:4.2f} | "
              f"{cov['near']:10.3f} {cov['seen']:5.3f} | {cov['free_outside']:12.0f} | "
              f"{sim.time_s() / cpu:6.1f}x  {where}")  # fmt: skip
        sim.close()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
