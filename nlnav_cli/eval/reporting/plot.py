"""The thesis's Figure 4.1: successes versus failures per path, as stacked percentage bars.

matplotlib is the optional ``[plot]`` extra, imported only when a chart is asked for.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

from nlnav_cli.eval.reporting.report import Summary


def plotting_available() -> bool:
    return importlib.util.find_spec("matplotlib") is not None


def plot_groups(summary: Summary, path: Path, *, title: str = "") -> None:
    """Write a PNG (or any format matplotlib knows from the suffix) to ``path``."""
    import matplotlib

    matplotlib.use("Agg")  # headless: never needs a display
    import matplotlib.pyplot as plt

    names = list(summary.groups)
    ok_pct = [100.0 * summary.groups[g].rate for g in names]
    fail_pct = [100.0 - p for p in ok_pct]
    fig, ax = plt.subplots(figsize=(max(4.0, 1.4 * len(names) + 2.0), 4.0))
    try:
        ax.bar(names, ok_pct, width=0.6, color="#4c9a2a", label="success")
        ax.bar(names, fail_pct, width=0.6, bottom=ok_pct, color="#c8553d", label="fail")
        for i, g in enumerate(names):
            t = summary.groups[g]
            ax.text(i, ok_pct[i] / 2, f"{t.ok}/{t.n}", ha="center", va="center", color="white")
        ax.set_ylim(0, 100)
        ax.set_ylabel("% of cases")
        ax.set_title(title or "Successes vs fails per group")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, frameon=False)
        fig.tight_layout()
        fig.savefig(path, dpi=120)
    finally:
        plt.close(fig)
