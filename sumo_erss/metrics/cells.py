"""How a KPI reads the history's cells: a missing cell, and the NaN-skipping extremes
(docs/kpis.md, "Missing values")."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

NAN = float("nan")


def missing(value: object) -> bool:
    """A cell without a value: None or NaN (HistoryTable.from_frame turns a DataFrame's
    missing cells into None)."""
    return value is None or (isinstance(value, float) and math.isnan(value))


def text(value: object) -> str:
    """A text cell as text: "" for a missing one."""
    return "" if missing(value) else str(value)


def nan_max(values: ArrayLike) -> float:
    """The largest value that is not NaN (infinities count); NaN when there is none."""
    vals = np.asarray(values, dtype=np.float64)
    vals = vals[~np.isnan(vals)]
    return float(vals.max()) if vals.size else NAN


def nan_min(values: ArrayLike) -> float:
    """The smallest value that is not NaN (infinities count); NaN when there is none."""
    vals = np.asarray(values, dtype=np.float64)
    vals = vals[~np.isnan(vals)]
    return float(vals.min()) if vals.size else NAN


def nan_min_over(*series: ArrayLike) -> float:
    """:func:`nan_min` over several columns together."""
    return nan_min(np.concatenate([np.asarray(s, dtype=np.float64) for s in series]))
