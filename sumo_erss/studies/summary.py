"""``summary.csv``: one row per scenario x planner x swept-parameter cell of a study.

For each cell: the number of runs and their shares by status, the collision counts (both
kinds, summed over the runs, and the share of runs with any), the share of runs with RSS
violation time, and mean, std, median and a 95 % confidence interval of the mean
(Student's t) of the main KPIs. A KPI is summarised over the runs where it applies (it
is empty otherwise, e.g. ML of a run that never merged); an infinite min TTC (nobody
approaching) is left out of the TTC statistics and counted apart. docs/studies.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import pandas as pd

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
)

# two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom
_T95 = (
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
    2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
    2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
)  # fmt: skip


def t95(dof: int) -> float:
    """Two-sided 95 % Student's t quantile (tabulated to 30 dof, then 2.021 / 2.000 / 1.980
    at 40 / 60 / 120 and 1.960 beyond: the CI is at most 0.5 % too narrow in between)."""
    if dof < 1:
        return math.nan
    if dof <= 30:
        return _T95[dof - 1]
    if dof <= 40:
        return 2.021
    if dof <= 60:
        return 2.000
    if dof <= 120:
        return 1.980
    return 1.960


def _stats(values: pd.Series, name: str) -> dict[str, Any]:
    x = pd.to_numeric(values, errors="coerce").to_numpy(dtype=float)
    x = x[np.isfinite(x)]
    n = len(x)
    out: dict[str, Any] = {f"{name}_n": n}
    mean = float(np.mean(x)) if n else math.nan
    std = float(np.std(x, ddof=1)) if n > 1 else math.nan
    half = t95(n - 1) * std / math.sqrt(n) if n > 1 else math.nan
    out[f"{name}_mean"] = mean
    out[f"{name}_std"] = std
    out[f"{name}_median"] = float(np.median(x)) if n else math.nan
    out[f"{name}_ci95_lo"] = mean - half
    out[f"{name}_ci95_hi"] = mean + half
    return out


def summarise(runs: pd.DataFrame, param_columns: Sequence[str]) -> pd.DataFrame:
    """The summary table of a study's runs (one row per scenario x planner x params)."""
    keys = ["scenario", "planner", *param_columns]
    rows = []
    for values, g in runs.groupby(keys, sort=False, dropna=False):
        vals = values if isinstance(values, tuple) else (values,)
        status = g["status"].astype(str)
        n = len(g)
        geom = pd.to_numeric(g["collisions_geom"], errors="coerce").fillna(0)
        sumo = pd.to_numeric(g["collisions_sumo"], errors="coerce").fillna(0)
        viol = pd.to_numeric(g["rss_violation_s"], errors="coerce").fillna(0)
        row: dict[str, Any] = dict(zip(keys, vals, strict=True))
        row.update(
            n=n,
            completed_share=float((status == "completed").mean()),
            collision_share=float((status == "collision").mean()),
            merge_failed_share=float((status == "merge_failed").mean()),
            timeout_share=float((status == "timeout").mean()),
            error_share=float((status == "error").mean()),
            collisions_geom=int(geom.sum()),
            collisions_sumo=int(sumo.sum()),
            runs_with_collision=int(((geom > 0) | (sumo > 0)).sum()),
            rss_violation_share=float((viol > 0).mean()),
            min_ttc_inf_runs=int(np.isinf(pd.to_numeric(g["min_ttc_s"], errors="coerce")).sum()),
        )
        for k in SUMMARY_KPIS:
            # (a table written before a KPI existed lacks its column: NaN statistics)
            row.update(_stats(g[k] if k in g else pd.Series(np.nan, index=g.index), k))
        rows.append(row)
    return pd.DataFrame(rows)
