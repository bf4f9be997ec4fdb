"""``sumo-erss study report DIR``: report.md (always; plain text) and its figures (with the
viz extra; without it a note says they were skipped) from a study folder alone."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TextIO

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.studies.adherence import adherence_section
from sumo_erss.studies.automation_report import automation_figures
from sumo_erss.studies.frames import read_runs
from sumo_erss.studies.intervals import wilson_ci
from sumo_erss.studies.realism_report import exid_section
from sumo_erss.studies.summary import summarise
from sumo_erss.studies.table import STUDY_JSON
from sumo_erss.viz.study_figures import (
    box_plots,
    completion_plot,
    pooled_note,
    require_pyplot,
)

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


_NO_FIGURES = (
    "figures skipped: matplotlib is missing; install the viz extra "
    "(pip install 'sumo-erss[viz]') and run 'sumo-erss study report' again"
)


def _figures(
    runs: pd.DataFrame, params: Sequence[str], out: Path, formats: Sequence[str]
) -> tuple[list[Path], list[str]]:
    """The figures and one caption line each (what it pools); none without matplotlib."""
    require_pyplot()
    figures: list[Path] = []
    captions: list[str] = []
    scenarios = [str(s) for s in pd.unique(runs["scenario"])]
    # one set of figures per scenario when a study has several (their KPIs do not mix)
    for scenario in scenarios:
        sub = runs[runs["scenario"] == scenario] if len(scenarios) > 1 else runs
        tag = scenario if len(scenarios) > 1 else ""
        made: list[tuple[str | None, list[Path]]] = [
            (None, box_plots(sub, None, out, formats, tag, params))
        ]
        for key in params:
            made.append((key, box_plots(sub, key, out, formats, tag, params)))
            made.append(
                (key, completion_plot(sub, key, out, formats, tag, params, interval=wilson_ci))
            )
        for axis, paths in made:
            figures += paths
            first = next(p for p in paths if p.suffix == f".{formats[0]}")
            captions += [f"![{first.stem}]({first.name})", "", f"*{first.stem}: "
                         f"{pooled_note(axis, params)}.*", ""]  # fmt: skip
    curves, notes = automation_figures(runs, params, out, formats)  # (docs/automation.md)
    return figures + curves, captions + notes


_COLUMNS = (
    "n",
    "completed_share",
    "completed_share_wilson95_lo",
    "completed_share_wilson95_hi",
    "runs_with_collision",
    "rss_violation_share",
    "merge_length_m_n",
    "merge_length_m_mean",
    "merge_length_m_boot95_lo",
    "merge_length_m_boot95_hi",
    "merge_time_s_mean",
    "merge_time_s_boot95_lo",
    "merge_time_s_boot95_hi",
    "min_rss_margin_m_median",
    "platoon_max_speed_drop_mps_mean",
    "ego_responsible_s_mean",
    "others_responsible_s_mean",
)


def _table(summary: pd.DataFrame, params: Sequence[str]) -> list[str]:
    cols = ["scenario", "planner", *params, *_COLUMNS]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in summary.iterrows():
        lines.append("| " + " | ".join(_fmt(r[c]) for c in cols) + " |")
    return lines


def write_report(
    out: Path, formats: Sequence[str] = ("png",), stream: TextIO | None = None
) -> list[Path]:
    """Write ``report.md`` into the study folder ``out``, and its figures when matplotlib
    is there (a line on ``stream``, stderr by default, says when they were skipped)."""
    bad = [f for f in formats if f not in _FORMATS]
    if bad:
        raise InputError(f"--format: {bad[0]!r}; allowed: {', '.join(_FORMATS)}")
    out = Path(out)
    meta = _study_meta(out)
    runs = read_runs(out)
    swept = meta.get("params", list(meta.get("grid", {})))  # "params": all parts' keys
    params = [k for k in swept if k in runs.columns]
    summary = summarise(runs, params)
    try:
        figures, captions = _figures(runs, params, out, formats)
    except InputError:  # the viz extra is missing: the text report alone
        figures, captions = [], [_NO_FIGURES + "."]
        print(f"sumo-erss: {_NO_FIGURES}", file=stream if stream is not None else sys.stderr)
    lines = [
        f"# Study {_title(meta, out)}",
        "",
        str(meta.get("description", "")),
        "",
        f"{len(runs)} runs: scenarios {', '.join(meta.get('scenarios', []))}; planners "
        f"{', '.join(meta.get('planners', []))}; {len(meta.get('seeds', []))} seeds"
        + "".join(f"; {k} in {v}" for k, v in meta.get("grid", {}).items())
        + "".join(
            f"; part {p.get('name', '')}: {', '.join(p.get('scenarios', []))}"
            + "".join(f", {k} in {v}" for k, v in p.get("grid", {}).items())
            for p in meta.get("parts", [])
        ),
        "",
        "Status counts: " + ", ".join(f"{k} {v}" for k, v in runs["status"].value_counts().items()),
        "",
        "## Summary",
        "",
        "Means over the runs where a KPI applies (`_n` of them). `_boot95`: 95 % bootstrap "
        "percentile interval of the mean (2000 resamples, seed 0; within the observed "
        "values, too narrow at small n). `_wilson95`: Wilson 95 % interval of a share.",
        "",
        *_table(summary, params),
        "",
        *adherence_section(out, runs, meta, params),
        "",
        *exid_section(runs, params),
        "",
        "## Figures",
        "",
        *captions,
    ]
    report = out / "report.md"
    report.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return [report, *figures]


def _title(meta: dict[str, Any], out: Path) -> str:
    """The study's name, or its folder's for a study given on the command line (whose
    name is the default "study")."""
    name = str(meta.get("name") or "")
    return out.name if name in ("", "study") else name
