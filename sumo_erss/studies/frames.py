"""A study's tables as DataFrames: ``runs.csv`` read back (:func:`read_runs`) and
``summary.csv`` written from it (:func:`write_summary`). This module imports pandas at its
top; the run side (``sumo_erss.runs``, the study workers, studies/table.py that appends
the rows) does not import it, so a run, and each worker, loads no pandas.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.studies.grid import StudySpec
from sumo_erss.studies.rows import read_status
from sumo_erss.studies.summary import summarise
from sumo_erss.studies.table import RUNS_CSV

SUMMARY_CSV = "summary.csv"
#: columns ``read_runs`` reads as text, whatever they hold (``123e4567``, ``NA``)
_TEXT_COLUMNS = ("run_id", "config_hash", "scenario", "planner", "status", "reason", "host")
#: the columns without which a table is not a study's
_REQUIRED = ("run_id", "scenario", "planner", "seed", "status")


def read_runs(out: Path) -> pd.DataFrame:
    """The study's table as a DataFrame.
    Ids, names, statuses and reasons are text; only an empty cell is missing. An old
    table's ``timeout`` is read as ``time_limit`` or ``duration_reached`` (its reason)."""
    path = Path(out) / RUNS_CSV
    if not path.is_file():
        raise InputError(f"{path}: no runs.csv here; run 'sumo-erss study run ... --out {out}'")
    try:
        runs = pd.read_csv(
            path,
            dtype={c: str for c in _TEXT_COLUMNS},
            keep_default_na=False,
            na_values=[""],
        )
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not a study table ({exc})") from None
    missing = [c for c in _REQUIRED if c not in runs.columns]
    if missing:
        raise InputError(f"{path}: not a study table; missing columns: {', '.join(missing)}")
    reasons = runs["reason"] if "reason" in runs else pd.Series("", index=runs.index)
    runs["status"] = [
        read_status(str(s), str(r)) for s, r in zip(runs["status"], reasons.fillna(""), strict=True)
    ]
    return runs


def write_summary(out: Path, spec: StudySpec, run_ids: set[str] | None = None) -> Path:
    """``summary.csv`` of the study's rows (those of ``run_ids`` when given)."""
    runs = read_runs(out)
    if run_ids is not None:
        runs = runs[runs["run_id"].astype(str).isin(run_ids)]
    path = out / SUMMARY_CSV
    tmp = out / f".{SUMMARY_CSV}.tmp"
    summarise(runs, spec.param_columns).to_csv(tmp, index=False)
    tmp.replace(path)
    return path
