"""The README's fault table: how often the study still succeeds under each simulated fault.

For every fault level: the three RCL study paths over several seeds, and a fixed slice of
the eval corpus (each case seeded from its index, so each sees its own noise and clutter).
Prints a markdown table. Takes minutes, so it is a command (``nlnav faults``), not a test.
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import os
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from nlnav_cli.eval.cases.corpus import Case, load_corpus
from nlnav_cli.eval.physics.runner import CaseRunner, RunConfig
from nlnav_cli.paths import PACKAGE_DIR
from nlnav_cli.sim.faults import Faults


@dataclass(frozen=True)
class Level:
    fault: str
    level: str
    faults: Faults


LEVELS: tuple[Level, ...] = (
    Level("none", "-", Faults()),
    Level("lidar noise (m)", "0.01", Faults(lidar_noise_m=0.01)),
    Level("lidar noise (m)", "0.02", Faults(lidar_noise_m=0.02)),
    Level("lidar noise (m)", "0.05", Faults(lidar_noise_m=0.05)),
    Level("lidar dropout", "0.05", Faults(lidar_dropout=0.05)),
    Level("lidar dropout", "0.1", Faults(lidar_dropout=0.1)),
    Level("odometry noise", "0.01", Faults(odom_noise=0.01)),
    Level("odometry noise", "0.02", Faults(odom_noise=0.02)),
    Level("odometry bias and wheel slip", "0.02", Faults(odom_bias=0.02, wheel_slip=0.02)),
    Level(
        "real odometry (noise, bias, slip) and lidar noise",
        "0.02 / 0.01",
        Faults(lidar_noise_m=0.01, odom_noise=0.02, odom_bias=0.02, wheel_slip=0.02),
    ),
    Level("clutter (obstacles)", "3", Faults(clutter=3)),
    Level("clutter (obstacles)", "6", Faults(clutter=6)),
)


def _rcl_runs(li: int, seed: int) -> tuple[int, int]:
    """(successes, runs) of the three study paths at fault level ``li`` with one seed."""
    from nlnav_cli.eval.study import run_path, study_paths
    from nlnav_cli.sim.simulator import Simulator

    paths = study_paths()
    sim = Simulator(paths[0].world, start=paths[0].start, seed=seed, faults=LEVELS[li].faults)
    try:
        return sum(run_path(sim, sp).ok for sp in paths), len(paths)
    finally:
        sim.close()


# Per worker process: one case runner per fault level (built on first use).
_runners: dict[int, CaseRunner] = {}


def _init_worker() -> None:
    from nlnav_cli.language.text.nlp import warm_up

    warm_up()


def _task(item: tuple[str, int, Any]) -> tuple[str, int, int, int, str]:
    """("rcl", level, seed) or ("case", level, Case) -> (kind, level, successes, runs, why)."""
    kind, li, payload = item
    if kind == "rcl":
        ok, n = _rcl_runs(li, payload)
        return kind, li, ok, n, "" if ok == n else f"seed {payload}: {n - ok} path(s) failed"
    if li not in _runners:
        _runners[li] = CaseRunner(RunConfig(faults=LEVELS[li].faults))
    res = _runners[li].run(payload)
    return kind, li, int(res.ok), 1, "" if res.ok else f"{res.id}: {res.reason}"


def measure(cases: list[Case], seeds: int, jobs: int) -> dict[tuple[str, int], tuple[int, int]]:
    """Successes and runs per (kind, level), all levels through one pool of workers."""
    tasks: list[tuple[str, int, Any]] = [
        ("rcl", li, s) for li in range(len(LEVELS)) for s in range(seeds)
    ]
    tasks += [("case", li, c) for li in range(len(LEVELS)) for c in cases]
    out: dict[tuple[str, int], tuple[int, int]] = {}
    ctx = mp.get_context("spawn")
    with ctx.Pool(max(1, min(jobs, len(tasks))), initializer=_init_worker) as pool:
        for done, (kind, li, ok, n, why) in enumerate(pool.imap_unordered(_task, tasks), 1):
            a, b = out.get((kind, li), (0, 0))
            out[(kind, li)] = (a + ok, b + n)
            if why:  # failures go to stderr, so the table on stdout stays clean
                lv = LEVELS[li]
                print(f"failed [{lv.fault} {lv.level}] {why}", file=sys.stderr, flush=True)
            if done % 25 == 0:
                print(f"{done}/{len(tasks)} runs", file=sys.stderr, flush=True)
    return out


def corpus_slice(folder: Path, stride: int) -> list[Case]:
    cases: list[Case] = []
    for f in sorted(folder.glob("*.jsonl")):
        got, _ = load_corpus(f)
        cases.extend(got[::stride])
    return [replace(c, index=i) for i, c in enumerate(cases)]


def _cell(ok: int, n: int) -> str:
    return f"{ok}/{n} ({100.0 * ok / n:.0f}%)" if n else "-"


def markdown(rows: list[tuple[Level, tuple[int, int], tuple[int, int]]], note: str) -> str:
    lines = [
        "| fault | level | RCL study paths | eval corpus slice |",
        "|---|---|---|---|",
    ]
    for lv, rcl, corp in rows:
        lines.append(f"| {lv.fault} | {lv.level} | {_cell(*rcl)} | {_cell(*corp)} |")
    return "\n".join(lines) + f"\n\n{note}\n"


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "faults",
        help="success of the study paths and the eval corpus under each simulated fault "
        "(--random N: generated worlds against the oracle)",
    )
    add_arguments(p)
    p.set_defaults(func=run)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--seeds", type=int, default=5, help="seeds per fault level for the RCL paths")
    p.add_argument("--stride", type=int, default=8, help="every Nth corpus case (1 = all)")
    p.add_argument("--corpus", type=Path, default=PACKAGE_DIR.parent / "eval")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--no-corpus", action="store_true", help="only the RCL study paths")
    from nlnav_cli.eval.physics import random_table

    random_table.add_arguments(p)


def run(args: argparse.Namespace) -> int:
    if args.random is not None or args.load is not None:
        from nlnav_cli.eval.physics import random_table

        return random_table.run(args)
    if args.seeds < 1 or args.stride < 1 or args.jobs < 1:
        print("--seeds, --stride and --jobs must be 1 or more", file=sys.stderr)
        return 2
    cases = [] if args.no_corpus else corpus_slice(args.corpus, args.stride)
    t0 = time.perf_counter()
    got = measure(cases, args.seeds, args.jobs)
    rows = [
        (lv, got.get(("rcl", li), (0, 0)), got.get(("case", li), (0, 0)))
        for li, lv in enumerate(LEVELS)
    ]
    if args.no_corpus:
        note = (
            f"RCL paths: the three study queues x {args.seeds} seeds; no corpus. Measured in "
            f"{time.perf_counter() - t0:.0f} s with {args.jobs} jobs; reproduce with "
            f"`nlnav faults --seeds {args.seeds} --no-corpus`."
        )
        sys.stdout.write(markdown(rows, note))
        return 0
    note = (
        f"RCL paths: the three study queues x {args.seeds} seeds. Corpus: every "
        f"{args.stride}th case of {args.corpus.name}/*.jsonl ({len(cases)} cases), each seeded "
        f"by its index. Measured in {time.perf_counter() - t0:.0f} s with {args.jobs} jobs; "
        f"reproduce with `nlnav faults --seeds {args.seeds} --stride {args.stride}`."
    )
    sys.stdout.write(markdown(rows, note))
    return 0


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m nlnav_cli.eval.physics.faults_table")
    add_arguments(p)
    return run(p.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
