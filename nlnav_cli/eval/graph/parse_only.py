"""``nlnav eval FILE --parse-only``: parse every case and judge its RCL on the route graph.

No physics: the queue runs on the symbolic executor (``symbolic.py``) and the
case is judged by the same rules as the physics study (``judge.py``: the chat
would not have asked first, the goal region, the exact path, ended Ready).
Parsing is batched (``parse_many``: one spaCy pass over all texts) and split
over ``--jobs`` worker processes, each warmed up before the clock starts.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from collections.abc import Sequence
from dataclasses import dataclass

from nlnav_cli.eval.cases.corpus import Case
from nlnav_cli.eval.cases.judge import question_for, verdict
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.eval.graph.symbolic import expected_outcome
from nlnav_cli.messages import say


@dataclass(frozen=True)
class Throughput:
    cases: int
    wall_s: float  # parse + judge, workers already warm
    parse_s: float  # summed over workers
    judge_s: float
    cpu_s: float = 0.0  # CPU seconds the workers spent (the machine may be shared)

    @property
    def per_cpu_s(self) -> float:
        """Sentences per CPU second: what one free core does, whatever else runs."""
        return self.cases / self.cpu_s if self.cpu_s > 0 else 0.0

    @property
    def sentences_per_s(self) -> float:
        return self.cases / self.wall_s if self.wall_s > 0 else 0.0

    def to_json(self) -> dict[str, float]:
        return {
            "cases": self.cases,
            "wall_s": round(self.wall_s, 4),
            "parse_s": round(self.parse_s, 4),
            "judge_s": round(self.judge_s, 4),
            "sentences_per_s": round(self.sentences_per_s, 1),
            "cpu_s": round(self.cpu_s, 4),
            "sentences_per_cpu_s": round(self.per_cpu_s, 1),
        }


def judge_on_graph(
    case: Case, parsed_json: dict, robot: str = "waffle_pi", today: bool = False
) -> CaseResult:
    """One case judged on the graph from its parse (``ParseResult.to_json()``)."""
    t0 = time.perf_counter()
    rcl = tuple(tuple(c) for c in parsed_json["rcl"])
    frames = tuple(parsed_json["frames"])
    question = question_for(parsed_json["understood"], parsed_json["unknown"], parsed_json["rcl"])
    base = {"id": case.id, "group": case.group, "text": case.text, "rcl": rcl, "frames": frames}
    if question is not None:
        return CaseResult(
            **base, ok=False, reason=question, final_region=None, regions=(), status="Question",
            collisions=0, sim_time_s=0.0, wall_time_s=time.perf_counter() - t0,
        )  # fmt: skip
    try:
        out = expected_outcome(case.world, case.start, rcl, robot=robot, today=today)
    except Exception as exc:  # a graph bug must not end the study; it shows as a crash
        why = say("eval.crashed", error=f"{type(exc).__name__}: {exc}")
        return CaseResult(
            **base, ok=False, reason=why, final_region=None, regions=(), status="Crash",
            collisions=0, sim_time_s=0.0, wall_time_s=time.perf_counter() - t0,
        )  # fmt: skip
    reason = verdict(
        goal=case.goal,
        path=case.path,
        final_region=out.final_region,
        regions=out.regions,
        ready=out.ok,
        failure_message=out.failure.text() if out.failure else None,
        collisions=0,
    )
    return CaseResult(
        **base, ok=reason is None, reason=reason, final_region=out.final_region,
        regions=out.regions, status=str(out.status), collisions=0, sim_time_s=0.0,
        wall_time_s=time.perf_counter() - t0,
    )  # fmt: skip


Chunk = tuple[list[CaseResult], float, float, float]  # results, parse s, judge s, CPU s


def _chunk(cases: Sequence[Case], robot: str, today: bool) -> Chunk:
    from nlnav_cli.language.parser import parse_many

    c0 = time.process_time()
    t0 = time.perf_counter()
    parsed = [p.to_json() for p in parse_many([c.text for c in cases])]
    t1 = time.perf_counter()
    results = [judge_on_graph(c, p, robot, today) for c, p in zip(cases, parsed, strict=True)]
    return results, t1 - t0, time.perf_counter() - t1, time.process_time() - c0


def _warm(robot: str) -> None:
    from nlnav_cli.language.parser import parse_many
    from nlnav_cli.language.text.nlp import warm_up
    from nlnav_cli.sim.world import shipped_worlds

    warm_up()
    parse_many(["go forward and take the second left"])
    for w in shipped_worlds():
        expected_outcome(w, "start", [["go_down_hall"]], robot=robot)


def _ping(_: int) -> None:
    time.sleep(0.3)  # long enough that each worker takes one: all are warm after the map


def _work(item: tuple[list[Case], str, bool]) -> Chunk:
    return _chunk(*item)


def run_parse_only(
    cases: Sequence[Case], *, robot: str = "waffle_pi", jobs: int = 1, today: bool = False
) -> tuple[list[CaseResult], Throughput]:
    """Results in input order, and how fast they came (after the workers' start-up)."""
    jobs = max(1, min(jobs, len(cases) // 200 + 1))
    if jobs == 1:
        _warm(robot)
        t0 = time.perf_counter()
        results, parse_s, judge_s, cpu_s = _chunk(cases, robot, today)
        return results, Throughput(len(cases), time.perf_counter() - t0, parse_s, judge_s, cpu_s)
    size = (len(cases) + jobs - 1) // jobs
    parts = [(list(cases[i : i + size]), robot, today) for i in range(0, len(cases), size)]
    ctx = mp.get_context("spawn")
    with ctx.Pool(jobs, initializer=_warm, initargs=(robot,)) as pool:
        pool.map(_ping, range(jobs), chunksize=1)
        t0 = time.perf_counter()
        got = pool.map(_work, parts, chunksize=1)
        wall = time.perf_counter() - t0
    results = [r for part, *_ in got for r in part]
    parse_s, judge_s, cpu_s = (sum(g[k] for g in got) for k in (1, 2, 3))
    return results, Throughput(len(cases), wall, parse_s, judge_s, cpu_s)
