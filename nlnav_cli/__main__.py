from __future__ import annotations

from nlnav_cli.cli import main

raise SystemExit(main())
