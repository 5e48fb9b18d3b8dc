"""Shared pytest set-up: `pytest --update-golden` rewrites the golden transcripts.

Property tests draw from a fixed seed (hypothesis' ``derandomize``), so the same tree
gives the same run: every random draw comes from one seed, in the tests too."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import settings

settings.register_profile("nlnav", derandomize=True, database=None)
settings.load_profile("nlnav")


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--update-golden",
        action="store_true",
        default=False,
        help="rewrite transcripts/*.txt with the output of this run instead of comparing",
    )


@pytest.fixture
def update_golden(request: pytest.FixtureRequest) -> bool:
    return bool(request.config.getoption("--update-golden"))


@pytest.fixture(autouse=True)
def _private_data_dir(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch
) -> Iterator[Path]:
    """No test reads or writes the person's own history and places (XDG data dir)."""
    home = tmp_path_factory.mktemp("xdg")
    monkeypatch.setenv("XDG_DATA_HOME", str(home))
    yield home
