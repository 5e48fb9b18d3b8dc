"""Where the study paths' time goes, in instructions (callgrind): a count the load does not move.

On a shared machine ``sim_rtf`` moves by 40% between runs a minute apart, so a 5% change
cannot be shown by timing. Instruction counts move by well under 1%. This runs four
child processes under ``valgrind --tool=callgrind`` and subtracts:

- ``setup``: imports and one Simulator of the house (subtracted from the others);
- ``floor``: bare ``stepSimulation`` calls, as many as the paths took;
- ``replay``: the simulator alone: the paths' velocity commands, recorded first, sent to
  a fresh Simulator (physics, odometry, lidar, truth), no controller; it must end where
  the paths ended (checked);
- ``paths``: the three study paths as ``nlnav bench`` runs them (``measure_sim``).

So paths = physics + the rest of the simulator + the controller, each in instructions,
per physics step, per control tick and per sweep. The last line projects ``sim_rtf`` from
a floor (bare steps, ``sim_floor_rtf`` of a bench run) as floor x physics / paths: that
assumes the same instructions per second for physics and Python, which is only roughly
so; the shares are the point.

    python eval/sim_cost.py                  # needs valgrind; about 10 CPU minutes
    python eval/sim_cost.py --mapping        # with the mapping tracker
    python eval/sim_cost.py --floor-rtf 265  # project sim_rtf from this floor
"""

from __future__ import annotations

import argparse
import os
import pickle
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

# Run as ``python eval/sim_cost.py``, Python puts eval/ first on the path and ``nlnav_cli``
# would be whatever is installed (an editable install of another checkout, say): this
# tree's own package goes first, so the counts are of the code beside the script.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


@dataclass(frozen=True)
class Split:
    """Instructions of each part of the study paths (the set-up subtracted)."""

    physics: int
    simulator: int  # the simulator's own work outside pybullet's step: sensors, truth, motors
    controller: int  # everything the controller and executor do
    steps: int
    ticks: int
    sweeps: int

    @property
    def total(self) -> int:
        return self.physics + self.simulator + self.controller

    def rows(self, floor_rtf: float | None = None) -> list[str]:
        t = self.total
        out = [
            f"{name:10s} {n / 1e6:9.1f} M instr  {100 * n / t:5.1f}%  {per}"
            for name, n, per in (
                ("physics", self.physics, f"{self.physics / self.steps / 1e3:.0f}k a step"),
                ("simulator", self.simulator, f"{self.simulator / self.ticks / 1e3:.1f}k a tick"),
                (
                    "controller",
                    self.controller,
                    f"{self.controller / self.sweeps / 1e3:.0f}k a sweep",
                ),  # noqa: E501
            )
        ]
        out.append(f"{'total':10s} {t / 1e6:9.1f} M instr  ({self.steps} steps, "
                   f"{self.ticks} ticks, {self.sweeps} sweeps)")  # fmt: skip
        if floor_rtf:
            out.append(
                f"projected sim_rtf at a floor of {floor_rtf:.0f}x: "
                f"{floor_rtf * self.physics / t:.1f}x (physics alone would be the floor)"
            )
        return out


def split(setup: int, floor: int, replay: int, paths: int, counts: dict[str, int]) -> Split:
    """The parts from the four children's instruction counts."""
    physics = floor - setup
    simulator = replay - floor
    controller = paths - replay
    return Split(physics, simulator, controller, counts["steps"], counts["ticks"], counts["sweeps"])


def parse_refs(stderr: str) -> int:
    """The total instruction count from callgrind's summary (``Collected : N`` or ``I refs: N``)."""
    m = re.findall(r"(?:Collected :|I\s+refs:)\s*([\d,]+)", stderr)
    if not m:
        raise ValueError("no instruction count in valgrind's output")
    return int(m[-1].replace(",", ""))


# ---- the children ----------------------------------------------------------------------


def _record(mapping: bool, path: str) -> dict[str, int]:
    """Run the paths once (not counted), keeping every command and where each path ended."""
    from nlnav_cli.eval.bench_cmd import measure_sim
    from nlnav_cli.sim import simulator as simmod
    from nlnav_cli.sim.bullet import p

    runs: list[tuple[object, list[object]]] = []
    cls = simmod.Simulator
    real_step, real_reset, real_bullet = cls.step, cls.reset, p.stepSimulation
    n = {"steps": 0, "ticks": 0, "sweeps": 0}

    def step(self, cmd):  # type: ignore[no-untyped-def]
        runs[-1][1].append(cmd)
        n["ticks"] += 1
        stamp = self._scan.stamp_s
        real_step(self, cmd)
        n["sweeps"] += self._scan.stamp_s != stamp

    def reset(self, start="start", seed=None):  # type: ignore[no-untyped-def]
        runs.append((start, []))
        real_reset(self, start, seed)

    def bullet(*a, **k):  # type: ignore[no-untyped-def]
        n["steps"] += 1
        return real_bullet(*a, **k)

    cls.step, cls.reset = step, reset  # type: ignore[method-assign]
    ends: list[tuple[float, float, float]] = []
    real_close = cls.close

    def close(self):  # type: ignore[no-untyped-def]
        t = self.true_pose()
        ends.append((t.x_m, t.y_m, t.yaw_rad))
        real_close(self)

    cls.close = close  # type: ignore[method-assign]
    p.stepSimulation = bullet
    try:
        measure_sim(mapping=mapping)
    finally:
        cls.step, cls.reset, cls.close = real_step, real_reset, real_close  # type: ignore[method-assign]
        p.stepSimulation = real_bullet
    # every reset settles the robot on its wheels: the Simulator's own (in __init__, which
    # the set-up child pays too) and one per path, which the floor child steps as well
    n["steps"] -= simmod.SETTLE_STEPS * len(runs)
    settle = simmod.SETTLE_STEPS * (len(runs) - 1)
    runs = runs[1:]  # the first reset is the Simulator's own
    with open(path, "wb") as f:
        pickle.dump({"runs": runs, "end": ends[-1], "settle": settle, **n}, f)
    return n


def _child(part: str, mapping: bool, path: str) -> None:
    import nlnav_cli.control.executor  # noqa: F401  (every child pays the same imports)
    import nlnav_cli.control.mapping.slam  # noqa: F401
    from nlnav_cli.eval.bench_cmd import measure_sim
    from nlnav_cli.sim.bullet import p
    from nlnav_cli.sim.simulator import Simulator

    with open(path, "rb") as f:
        rec = pickle.load(f)
    if part == "paths":
        measure_sim(mapping=mapping)
        return
    from nlnav_cli.eval.study import study_paths

    with Simulator(study_paths()[0].world, start=rec["runs"][0][0]) as sim:
        if part == "floor":
            for _ in range(rec["steps"] + rec["settle"]):
                p.stepSimulation(physicsClientId=sim._client)
        elif part == "replay":
            for start, cmds in rec["runs"]:
                sim.reset(start)
                for cmd in cmds:
                    sim.step(cmd)
            t = sim.true_pose()
            if (t.x_m, t.y_m, t.yaw_rad) != tuple(rec["end"]):
                raise SystemExit("the replay did not end where the paths did")


def _count(part: str, mapping: bool, path: str) -> int:
    argv = [
        "valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null",
        sys.executable, __file__, "--child", part, "--record", path,
    ] + (["--mapping"] if mapping else [])  # fmt: skip
    done = subprocess.run(argv, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise SystemExit(f"{part}: {done.stderr[-2000:]}")
    return parse_refs(done.stderr)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mapping", action="store_true", help="with the mapping tracker")
    ap.add_argument("--floor-rtf", type=float, help="project sim_rtf from this floor")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    ap.add_argument("--record", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        _child(args.child, args.mapping, args.record)
        return 0
    if shutil.which("valgrind") is None:
        print("sim_cost needs valgrind (apt-get install valgrind)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "record.pkl")
        counts = _record(args.mapping, path)
        parts = ("setup", "floor", "replay", "paths")
        refs = {part: _count(part, args.mapping, path) for part in parts}
    for part, n in refs.items():
        print(f"{part:7s} {n:,} instructions")
    for row in split(counts=counts, **refs).rows(args.floor_rtf):
        print(row)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
