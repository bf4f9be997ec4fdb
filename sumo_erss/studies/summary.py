"""``summary.csv``: one row per scenario x planner x swept-parameter cell of a study.

For each cell: the number of runs and their shares by status (with Wilson 95 % intervals
of the completed and collision shares), the collision counts (both kinds, summed over the
runs, and the share of runs with any), the share of runs with RSS violation time, and
mean, std, median and a 95 % bootstrap percentile interval of the mean (``_boot95_lo`` /
``_boot95_hi``; :mod:`sumo_erss.studies.intervals`: it stays in the KPI's domain) of the
main KPIs. A KPI is summarised over the runs where it applies (it
is empty otherwise, e.g. ML of a run that never merged); an infinite min TTC (nobody
approaching) is left out of the TTC statistics and counted apart. docs/studies.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

from sumo_erss.sim.step import Status
from sumo_erss.studies.intervals import bootstrap_mean_ci, wilson_ci

#: KPIs summarised with mean / std / median / CI.
SUMMARY_KPIS: tuple[str, ...] = (
    "merge_length_m",
    "merge_time_s",
    "avg_merge_speed_mps",
    "min_rss_margin_m",
    "min_ttc_s",
    "platoon_max_speed_drop_mps",
    "rss_dangerous_s",
    "ego_responsible_s",
    "others_responsible_s",
    "bg_time_loss_s_mean",
    "merge_throughput_vph",
    # [automation] (docs/automation.md)
    "automated_n",
    "automated_merged_share",
    "automated_responsible_s",
    "ramp_time_loss_s_mean",
    "main_time_loss_s_mean",
    "bottleneck_speed_mps",
)


def _stats(values: pd.Series, name: str) -> dict[str, Any]:
    x = pd.to_numeric(values, errors="coerce").to_numpy(dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    out: dict[str, Any] = {f"{name}_n": n}
    mean = float(np.mean(x)) if n else math.nan
    std = float(np.std(x, ddof=1)) if n > 1 else math.nan
    lo, hi = bootstrap_mean_ci(x)
    out[f"{name}_mean"] = mean
    out[f"{name}_std"] = std
    out[f"{name}_median"] = float(np.median(x)) if n else math.nan
    out[f"{name}_boot95_lo"] = lo
    out[f"{name}_boot95_hi"] = hi
    return out


def _shares(status: pd.Series) -> dict[str, float]:
    """The share of runs in each status, and Wilson intervals of the completed and
    collision shares."""
    n = len(status)
    out: dict[str, float] = {f"{s.value}_share": float((status == s.value).mean()) for s in Status}
    for s in (Status.COMPLETED, Status.COLLISION):
        lo, hi = wilson_ci(int((status == s.value).sum()), n)
        out[f"{s.value}_share_wilson95_lo"], out[f"{s.value}_share_wilson95_hi"] = lo, hi
    return out


def _column(g: pd.DataFrame, name: str) -> pd.Series:
    """A column as numbers (NaN where absent: a table written before it existed)."""
    if name not in g:
        return pd.Series(np.nan, index=g.index)
    return pd.to_numeric(g[name], errors="coerce")


def summarise(runs: pd.DataFrame, param_columns: Sequence[str]) -> pd.DataFrame:
    """The summary table of a study's runs (one row per scenario x planner x params)."""
    keys = ["scenario", "planner", *param_columns]
    rows = []
    for values, g in runs.groupby(keys, sort=False, dropna=False):
        vals = values if isinstance(values, tuple) else (values,)
        status = g["status"].astype(str)
        n = len(g)
        geom = _column(g, "collisions_geom").fillna(0)
        sumo = _column(g, "collisions_sumo").fillna(0)
        viol = _column(g, "rss_violation_s").fillna(0)
        row: dict[str, Any] = dict(zip(keys, vals, strict=True))
        row["n"] = n
        row.update(_shares(status))
        row.update(
            collisions_geom=int(geom.sum()),
            collisions_sumo=int(sumo.sum()),
            runs_with_collision=int(((geom > 0) | (sumo > 0)).sum()),
            rss_violation_share=float((viol > 0).mean()),
            min_ttc_inf_runs=int(np.isinf(_column(g, "min_ttc_s")).sum()),
        )
        for k in SUMMARY_KPIS:
            # (a table written before a KPI existed lacks its column: NaN statistics)
            row.update(_stats(_column(g, k), k))
        rows.append(row)
    return pd.DataFrame(rows)
