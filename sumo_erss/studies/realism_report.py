"""The study report's "Merges against exiD" section (docs/realism.md): per cell, the
median over its runs of the per-run merge medians, beside exiD's range, metric by metric;
the ego's merge metrics beside them (nothing is tuned for it)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import pandas as pd

from sumo_erss.metrics.merges import EXID_RANGES

_EGO = ("merge_ego_lc_share", "merge_ego_speed_mps", "merge_ego_time_on_lane_s",
        "merge_ego_lat_speed_mps")  # fmt: skip


def _cell(value: float, rng: tuple[float, float] | None) -> str:
    if not math.isfinite(value):
        return ""
    text = f"{value:.3g}"
    if rng is None:
        return text
    return text if rng[0] <= value <= rng[1] else f"**{text}**"


def exid_section(runs: pd.DataFrame, params: Sequence[str]) -> list[str]:
    """Markdown lines (none when the study has no merge metrics)."""
    cols = [c for c in (*EXID_RANGES, *_EGO) if c in runs.columns]
    if not cols or runs[cols].notna().to_numpy().sum() == 0:
        return []
    keys = ["scenario", "planner", *params]
    head = [*keys, *(c.removeprefix("merge_") for c in cols)]
    lines = [
        "## Merges against exiD",
        "",
        "Per cell, the median over its runs of each run's median (merges.csv); in bold "
        "where outside exiD's range (Li et al., arXiv 2303.11531; docs/realism.md).",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
        "| exiD" + " |" * len(keys)
        + "".join(f" {EXID_RANGES[c][0]:g}-{EXID_RANGES[c][1]:g} |" if c in EXID_RANGES
                  else " |" for c in cols),
    ]  # fmt: skip
    for key, group in runs.groupby(keys, dropna=False, sort=False):
        values = key if isinstance(key, tuple) else (key,)
        med = [float(pd.to_numeric(group[c], errors="coerce").median()) for c in cols]
        cells = [_cell(v, EXID_RANGES.get(c)) for v, c in zip(med, cols, strict=True)]
        lines.append("| " + " | ".join([*(str(v) for v in values), *cells]) + " |")
    return lines
