"""``sumo-erss study report DIR``: report.md and figures from a study folder alone."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.studies.table import STUDY_JSON, read_runs

_FORMATS = ("png", "pdf", "svg")


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.3g}"
    return str(v)


def _study_meta(out: Path) -> dict[str, Any]:
    path = out / STUDY_JSON
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"{path}: not a study folder (no study.json)") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: unreadable ({exc})") from None
    if not isinstance(meta, dict):
        raise InputError(f"{path}: expected an object")
    return meta


def write_report(out: Path, formats: Sequence[str] = ("png",)) -> list[Path]:
    """Write ``report.md`` and its figures into the study folder ``out``."""
    from sumo_erss.studies.summary import summarise
    from sumo_erss.viz.study_figures import box_plots, completion_plot

    bad = [f for f in formats if f not in _FORMATS]
    if bad:
        raise InputError(f"--format: {bad[0]!r}; allowed: {', '.join(_FORMATS)}")
    out = Path(out)
    meta = _study_meta(out)
    runs = read_runs(out)
    params = [k for k in meta.get("grid", {}) if k in runs.columns]
    summary = summarise(runs, params)
    figures: list[Path] = []
    scenarios = [str(s) for s in pd.unique(runs["scenario"])]
    # one set of figures per scenario when a study has several (their KPIs do not mix)
    for scenario in scenarios:
        sub = runs[runs["scenario"] == scenario] if len(scenarios) > 1 else runs
        tag = scenario if len(scenarios) > 1 else ""
        figures += box_plots(sub, None, out, formats, tag)
        for key in params:
            figures += box_plots(sub, key, out, formats, tag)
            figures += completion_plot(sub, key, out, formats, tag)
    lines = [
        f"# Study {meta.get('name', out.name)}",
        "",
        str(meta.get("description", "")),
        "",
        f"{len(runs)} runs: scenarios {', '.join(meta.get('scenarios', []))}; planners "
        f"{', '.join(meta.get('planners', []))}; {len(meta.get('seeds', []))} seeds"
        + "".join(f"; {k} in {v}" for k, v in meta.get("grid", {}).items()),
        "",
        "Status counts: " + ", ".join(f"{k} {v}" for k, v in runs["status"].value_counts().items()),
        "",
        "## Summary (means over the runs where a KPI applies; CI: 95 % of the mean)",
        "",
    ]
    cols = [
        "scenario",
        "planner",
        *params,
        "n",
        "completed_share",
        "runs_with_collision",
        "rss_violation_share",
        "merge_length_m_mean",
        "merge_length_m_ci95_lo",
        "merge_length_m_ci95_hi",
        "merge_time_s_mean",
        "merge_time_s_ci95_lo",
        "merge_time_s_ci95_hi",
        "min_rss_margin_m_median",
        "platoon_max_speed_drop_mps_mean",
        "ego_responsible_s_mean",
        "others_responsible_s_mean",
    ]
    lines.append("| " + " | ".join(cols) + " |")
    lines.append("|" + "---|" * len(cols))
    for _, r in summary.iterrows():
        lines.append("| " + " | ".join(_fmt(r[c]) for c in cols) + " |")
    lines += ["", "## Figures", ""]
    lines += [f"![{p.stem}]({p.name})" for p in figures if p.suffix == f".{formats[0]}"]
    report = out / "report.md"
    report.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return [report, *figures]
