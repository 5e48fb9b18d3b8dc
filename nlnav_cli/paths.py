"""Where nlnav finds its shipped data and keeps the user's files."""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
DATA_DIR = PACKAGE_DIR / "data"


def worlds_dir() -> Path:
    """The folder of shipped worlds: the package copy when installed, else the checkout's.

    pyproject maps the top-level ``worlds/`` into the wheel as ``nlnav_cli/worlds``;
    in a checkout (or an editable install) it sits beside the package.
    """
    installed = PACKAGE_DIR / "worlds"
    return installed if installed.is_dir() else PACKAGE_DIR.parent / "worlds"


def user_data_dir() -> Path:
    """XDG data dir for history and knowledge bases (not created here)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "nlnav"
