from __future__ import annotations

from nlnav_cli.cli import run

raise SystemExit(run())
