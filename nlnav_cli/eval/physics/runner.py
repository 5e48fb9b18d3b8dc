"""Running study cases: parse the direction, drive the simulated robot, judge the truth.

Each worker process loads spaCy and pybullet once and reuses one simulator per world
through ``reset``. Every case is seeded from (run seed, case index), so a result does
not depend on which worker ran it or in what order.
"""

from __future__ import annotations

import contextlib
import inspect
import multiprocessing as mp
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from nlnav_cli.eval.cases.corpus import Case
from nlnav_cli.eval.cases.judge import collapse, question_for, verdict
from nlnav_cli.eval.cases.places import MemoryPlaces
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.messages import say
from nlnav_cli.sim.faults import Faults


@dataclass(frozen=True)
class RunConfig:
    robot: str = "waffle_pi"
    seed: int = 0
    faults: Faults = field(default_factory=Faults)
    max_sim_s: float = 900.0  # a case still driving after this long is stopped and failed


def case_seed(run_seed: int, index: int) -> int:
    """A per-case seed that depends only on the run's seed and the case's position."""
    return int(np.random.SeedSequence([run_seed, index]).generate_state(1)[0])


class CaseRunner:
    """Runs cases one after another in this process, reusing a simulator per world."""

    def __init__(self, config: RunConfig) -> None:
        self._config = config
        self._sims: dict[str, Any] = {}
        self._worlds: dict[str, Any] = {}

    def warm_up(self) -> None:
        from nlnav_cli.language.text.nlp import warm_up

        warm_up()

    def _simulator(self, world: str, start: str, seed: int) -> Any:
        """A simulator at ``start`` with fresh odometry, seeded for this case.

        One simulator per world is reused through ``reset``. Without faults a run draws no
        random numbers; with faults, ``reset(seed=...)`` redraws the noise stream and the
        clutter layout from the case's own seed (a simulator that cannot reseed is rebuilt).
        """
        from nlnav_cli.sim.simulator import Simulator
        from nlnav_cli.sim.world import load_world

        sim = self._sims.get(world)
        if sim is not None and self._config.faults == Faults():
            sim.reset(start)
            return sim
        if sim is not None and "seed" in inspect.signature(sim.reset).parameters:
            sim.reset(start, seed=seed)
            return sim
        self._discard(world)
        if world not in self._worlds:
            self._worlds[world] = load_world(world)
        sim = Simulator(
            self._worlds[world],
            start=start,
            robot=self._config.robot,
            seed=seed,
            faults=self._config.faults,
        )
        self._sims[world] = sim
        return sim

    def run(self, case: Case) -> CaseResult:
        wall0 = time.perf_counter()
        try:
            return self._run(case, wall0)
        except Exception as exc:  # one broken case must not end the study
            tb = traceback.format_exception_only(type(exc), exc)[-1].strip()
            self._discard(case.world)
            return _result(case, wall0, reason=say("eval.crashed", error=tb), status="Crash")

    def _run(self, case: Case, wall0: float) -> CaseResult:
        from nlnav_cli.control.executor import Executor
        from nlnav_cli.language.parser import parse

        parsed = parse(case.text, known_places=())
        pj = parsed.to_json()
        rcl = tuple(tuple(c) for c in pj["rcl"])
        frames = tuple(pj["frames"])
        question = question_for(parsed.understood, parsed.unknown, pj["rcl"])
        if question is not None:
            return _result(case, wall0, reason=question, status="Question", rcl=rcl, frames=frames)

        sim = self._simulator(case.world, case.start, case_seed(self._config.seed, case.index))
        t0 = sim.time_s()
        limit_s = self._config.max_sim_s

        def should_stop() -> bool:
            return sim.time_s() - t0 > limit_s

        executor = Executor(sim, places=MemoryPlaces())
        result = executor.run(parsed.rcl, should_stop=should_stop)
        sim_time_s = sim.time_s() - t0
        regions = collapse(sim.regions_visited())
        final = sim.region()
        ready = str(result.status) == "Ready" and not result.cancelled
        if result.cancelled:
            failure = say("eval.too_long", limit_s=limit_s)
        else:
            failure = result.failure.text() if result.failure else None
        reason = verdict(
            goal=case.goal,
            path=case.path,
            final_region=final,
            regions=regions,
            ready=ready,
            failure_message=failure,
            collisions=int(sim.collisions),
        )
        return CaseResult(
            id=case.id,
            group=case.group,
            text=case.text,
            ok=reason is None,
            reason=reason,
            final_region=final,
            regions=regions,
            status="Error" if result.cancelled else str(result.status),
            rcl=rcl,
            frames=frames,
            collisions=int(sim.collisions),
            sim_time_s=sim_time_s,
            wall_time_s=time.perf_counter() - wall0,
        )

    def _discard(self, world: str) -> None:
        sim = self._sims.pop(world, None)
        if sim is not None:
            with contextlib.suppress(Exception):  # a broken simulator may not close cleanly
                sim.close()

    def close(self) -> None:
        for sim in self._sims.values():
            sim.close()
        self._sims.clear()


def _result(
    case: Case,
    wall0: float,
    *,
    reason: str,
    status: str,
    rcl: tuple[tuple[Any, ...], ...] = (),
    frames: tuple[dict[str, Any], ...] = (),
) -> CaseResult:
    return CaseResult(
        id=case.id,
        group=case.group,
        text=case.text,
        ok=False,
        reason=reason,
        final_region=None,
        regions=(),
        status=status,
        rcl=rcl,
        frames=frames,
        collisions=0,
        sim_time_s=0.0,
        wall_time_s=time.perf_counter() - wall0,
    )


# One runner per worker process, built by the pool initializer (pybullet connects there,
# after the process started, never inherited across a fork).
_worker_runner: CaseRunner | None = None


def _init_worker(config: RunConfig) -> None:
    global _worker_runner
    _worker_runner = CaseRunner(config)
    _worker_runner.warm_up()


def _work(item: tuple[int, Case]) -> tuple[int, CaseResult]:
    assert _worker_runner is not None, "worker used before its initializer ran"
    pos, case = item
    return pos, _worker_runner.run(case)


ResultFn = Callable[[CaseResult], None]


def run_cases(
    cases: Sequence[Case],
    config: RunConfig,
    *,
    jobs: int = 1,
    on_result: ResultFn | None = None,
) -> list[CaseResult]:
    """Results in input order. ``jobs`` <= 1 runs here; otherwise in spawned workers."""
    jobs = max(1, min(jobs, len(cases)))
    results: list[CaseResult | None] = [None] * len(cases)
    if jobs == 1:
        runner = CaseRunner(config)
        try:
            for pos, case in enumerate(cases):
                results[pos] = runner.run(case)
                if on_result:
                    on_result(results[pos])
        finally:
            runner.close()
    else:
        ctx = mp.get_context("spawn")
        with ctx.Pool(jobs, initializer=_init_worker, initargs=(config,)) as pool:
            for pos, res in pool.imap_unordered(_work, list(enumerate(cases)), chunksize=1):
                results[pos] = res
                if on_result:
                    on_result(res)
    return [r for r in results if r is not None]
