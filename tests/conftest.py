"""Shared pytest set-up: `pytest --update-golden` rewrites the golden transcripts.

Property tests draw from a fixed seed (hypothesis' ``derandomize``), so the same tree
gives the same run: every random draw comes from one seed, in the tests too."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest
from graph_sessions import open_session
from hypothesis import settings

from nlnav_cli.dialog.session import Session

settings.register_profile("nlnav", derandomize=True, database=None)
settings.load_profile("nlnav")


_PYCACHE_ENV = ("PYTHONPYCACHEPREFIX", "PYTHONDONTWRITEBYTECODE")
_saved_env: dict[str, str | None] = {}


def pytest_configure(config: pytest.Config) -> None:
    """Give the ``nlnav`` processes that tests start one bytecode cache for the whole run.

    The environment may set PYTHONDONTWRITEBYTECODE (the worktrees have no __pycache__),
    and then every child compiled every module it imports again: tenths of a CPU second
    for each of the dozens of launches. The cache lives in a temporary folder outside the
    tree and goes at the end of the run; the xdist workers inherit it from the controller.
    Nothing a test checks depends on it: only how long a launch takes to import."""
    if os.environ.get("PYTEST_XDIST_WORKER") or "PYTHONPYCACHEPREFIX" in _saved_env:
        return
    _saved_env.update({k: os.environ.get(k) for k in _PYCACHE_ENV})
    os.environ["PYTHONPYCACHEPREFIX"] = tempfile.mkdtemp(prefix="nlnav-test-pycache-")
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)


def pytest_unconfigure(config: pytest.Config) -> None:
    if not _saved_env:
        return
    shutil.rmtree(os.environ["PYTHONPYCACHEPREFIX"], ignore_errors=True)
    for key, value in _saved_env.items():
        if value is None:
            os.environ.pop(key, None)
        else:
            os.environ[key] = value
    _saved_env.clear()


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


@pytest.fixture
def office_chat() -> Iterator[Session]:
    """A chat in the office world at its start, on the route-graph rig (``graph_sessions``),
    closed after the test: the dialog tests' shared office session."""
    with open_session("office") as s:
        yield s


@pytest.fixture
def house_chat() -> Iterator[Session]:
    """A chat in the house at its start, on the route-graph rig: the dialog tests' shared
    house session."""
    with open_session("house") as s:
        yield s
