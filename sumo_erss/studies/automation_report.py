"""``study report``'s curves against the automated share, for a study that sweeps
``automation.ramp_share`` or ``automation.main_share`` (docs/automation.md)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from sumo_erss.studies.intervals import bootstrap_mean_ci
from sumo_erss.viz.automation_figures import SHARE_KEYS, share_curves


def automation_figures(
    runs: pd.DataFrame, params: Sequence[str], out: Path, formats: Sequence[str]
) -> tuple[list[Path], list[str]]:
    """The curves' figures and their caption lines (none without a share swept)."""
    figures: list[Path] = []
    captions: list[str] = []
    for share in (k for k in SHARE_KEYS if k in params):
        paths = share_curves(runs, share, params, out, formats, bootstrap_mean_ci)
        if not paths:
            continue
        figures += paths
        first = paths[0]
        captions += [f"![{first.stem}]({first.name})", "", f"*{first.stem}: throughput, "
                     f"delay, capacity and responsible time against {share}, one line per "
                     "scenario x planner x the other swept keys.*", ""]  # fmt: skip
    return figures, captions
