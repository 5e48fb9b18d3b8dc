"""Loading study corpora and judging cases: fast, no simulation."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from nlnav_cli.eval.cases.corpus import WorldFacts, default_group, load_corpus, parse_corpus
from nlnav_cli.eval.cases.judge import collapse, question_for, verdict
from nlnav_cli.eval.cases.result import CaseResult
from nlnav_cli.eval.physics.runner import case_seed
from nlnav_cli.eval.reporting.report import below, summarize

ROOT = Path(__file__).resolve().parents[1]
HOUSE = WorldFacts(
    poses=frozenset({"start", "in_B", "in_C"}),
    regions=frozenset({"entrance", "hall1", "A", "B", "hall2", "C"}),
)


def facts(name: str) -> WorldFacts:
    if name == "house":
        return HOUSE
    raise ValueError(f"There is no world called '{name}'")


def line(**over: object) -> str:
    case = {
        "id": "house-p1-001",
        "world": "house",
        "start": "start",
        "text": "take the second left",
        "goal": "B",
        "path": ["entrance", "hall1", "B"],
    }
    case.update(over)
    return json.dumps({k: v for k, v in case.items() if v is not None})


def test_good_lines_become_cases_with_groups_and_line_numbers() -> None:
    lines = [line(), "", line(id="house-p1-002", group="mine")]
    cases, errors = parse_corpus(lines, facts)
    assert errors == []
    assert [(c.id, c.group, c.line, c.index) for c in cases] == [
        ("house-p1-001", "house-p1", 1, 0),
        ("house-p1-002", "mine", 3, 1),
    ]
    assert cases[0].path == ("entrance", "hall1", "B")


@pytest.mark.parametrize(
    "raw, why",
    [
        ("{not json", "not JSON"),
        ("[1, 2]", "JSON object"),
        (line(goal=None), "missing field(s): goal"),
        (line(text=""), "'text' must be a non-empty string"),
        (line(path="B"), "'path' must be a non-empty list"),
        (line(world="castle"), "unknown world 'castle'"),
        (line(start="garden"), "has no pose 'garden'"),
        (line(goal="kitchen", path=["entrance", "kitchen"]), "has no region 'kitchen'"),
        (line(goal="A"), "the path ends in 'B' but the goal is 'A'"),
    ],
)
def test_each_bad_line_is_reported_with_its_number_and_the_rest_still_loads(
    raw: str, why: str
) -> None:
    cases, errors = parse_corpus([line(), raw, line(id="house-p1-003")], facts)
    assert [c.id for c in cases] == ["house-p1-001", "house-p1-003"]
    assert len(errors) == 1 and errors[0].line == 2
    assert why in errors[0].message


def test_duplicate_ids_are_errors() -> None:
    _, errors = parse_corpus([line(), line()], facts)
    assert [(e.line, e.message) for e in errors] == [
        (2, "id 'house-p1-001' was already used on line 1")
    ]


def test_default_group_is_the_id_up_to_its_last_dash() -> None:
    assert default_group("house-p2-017") == "house-p2"
    assert default_group("office-3") == "office"
    assert default_group("lonely") == "lonely"


def test_questions_the_chat_would_ask() -> None:
    assert question_for(True, (), [["count_left", 2]]) is None
    assert "moonwalk" in (question_for(False, ("moonwalk",), []) or "")
    assert question_for(False, (), []) is not None
    partly = question_for(True, ("ignore",), [["count_left", 2]]) or ""
    assert partly == (
        "I understood: take the 2nd left. I didn't understand 'ignore'. Shall I go ahead?"
    )
    assert "kitchen" in (question_for(True, (), [["go_to_location", "kitchen"]]) or "")
    assert question_for(True, (), [["go_to_location", "Kitchen"]], ["kitchen"]) is None
    understood_some = question_for(False, (), [["count_left", 1]]) or ""
    assert understood_some == "I understood: take the first left. Shall I go ahead?"


def test_collapse_skips_outside_and_repeats() -> None:
    got = collapse(["entrance", None, "entrance", "hall1", "hall1", None, "B"])
    assert got == ("entrance", "hall1", "B")


def test_verdict_needs_room_route_ready_and_no_contact() -> None:
    ok = dict(
        goal="B",
        path=("entrance", "hall1", "B"),
        final_region="B",
        regions=("entrance", "hall1", "B"),
        ready=True,
        failure_message=None,
        collisions=0,
    )
    assert verdict(**ok) is None
    assert "ended in A" in (verdict(**{**ok, "final_region": "A"}) or "")
    assert "outside" in (verdict(**{**ok, "final_region": None}) or "")
    detour = ("entrance", "hall1", "A", "hall1", "B")
    assert "hall1 > A" in (verdict(**{**ok, "regions": detour}) or "")
    assert "1 contact" in (verdict(**{**ok, "collisions": 1}) or "")
    err = verdict(**{**ok, "ready": False, "failure_message": "I could not find it."}) or ""
    assert "I could not find it." in err


def _res(group: str, ok: bool) -> CaseResult:
    return CaseResult(
        id="x", group=group, text="t", ok=ok, reason=None, final_region=None, regions=(),
        status="Ready", rcl=(), frames=(), collisions=0, sim_time_s=0.0, wall_time_s=0.0,
    )  # fmt: skip


def test_summary_counts_per_group_in_corpus_order() -> None:
    rs = [_res("b", True), _res("a", False), _res("b", False), _res("b", True)]
    s = summarize(rs)
    assert list(s.groups) == ["b", "a"]
    assert (s.groups["b"].n, s.groups["b"].ok) == (3, 2)
    assert s.groups["b"].rate == pytest.approx(2 / 3, abs=1e-12)
    assert (s.total.n, s.total.ok) == (4, 2)
    assert below(s, 0.5) == [("a", 0.0)]


def test_case_seeds_depend_only_on_run_seed_and_index() -> None:
    assert case_seed(0, 5) == case_seed(0, 5)
    assert len({case_seed(0, i) for i in range(50)} | {case_seed(1, 0)}) == 51


@pytest.mark.parametrize("name", ["house_paths.jsonl", "office.jsonl"])
def test_project_corpus_is_valid_and_large_enough(name: str) -> None:
    cases, errors = load_corpus(ROOT / "eval" / name)
    assert [e.text(name) for e in errors] == []
    groups: dict[str, int] = {}
    for c in cases:
        groups[c.group] = groups.get(c.group, 0) + 1
    expected = ("house-p1", "house-p2", "house-p3") if name.startswith("house") else ("office",)
    assert set(groups) == set(expected)
    assert all(n >= 60 for n in groups.values()), groups
    assert len({c.text.lower() for c in cases}) == len(cases), "a sentence appears twice"


def test_corpus_paths_match_the_study_routes() -> None:
    cases, _ = load_corpus(ROOT / "eval" / "house_paths.jsonl")
    routes = {
        "house-p1": ("start", ("entrance", "hall1", "B")),
        "house-p2": ("in_B", ("B", "hall1", "hall2", "C")),
        "house-p3": ("in_C", ("C", "hall2", "hall1", "entrance")),
    }
    for c in cases:
        assert (c.start, c.path) == routes[c.group], c.id


def test_thesis_failed_sentences_are_in_the_corpus() -> None:
    cases, _ = load_corpus(ROOT / "eval" / "house_paths.jsonl")
    by_text = {c.text.lower(): c.group for c in cases}
    p1 = "go forward, ignore a left and then enter the next room on the left"
    p3 = (
        "turn around and take a right, then take a left and go forward, "
        "before you enter the room turn left and go down the hallway"
    )
    assert by_text.get(p1) == "house-p1"
    assert by_text.get(p3) == "house-p3"


@pytest.mark.parametrize("path", sorted((ROOT / "eval").glob("*.jsonl")), ids=lambda p: p.name)
def test_every_corpus_file_loads_without_errors(path: Path) -> None:
    cases, errors = load_corpus(path)
    assert cases and [e.text(path.name) for e in errors] == []
