"""A run's history as columns of numpy arrays, without pandas (docs/performance.md).

The loop records one row per step per controlled vehicle (``sim/recorder.py``). The
KPIs read the rows here, column by column; the DataFrame handed to the user is built
from the same rows by ``metrics/export.py`` (``history_frame``), the pandas side, which
a run does not import.

Column values are the recorded Python objects (floats, ints, strings; NaN where a
column was not given; None for a DataFrame's missing cell). :meth:`HistoryTable.floats`
gives a column as float64 (NaN for a missing value); :meth:`HistoryTable.__getitem__`
gives the objects.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import pandas as pd


class HistoryTable:
    """Rows (tuples in ``columns`` order) read by column; a row subset via :meth:`take`."""

    def __init__(self, columns: Sequence[str], rows: Sequence[tuple[Any, ...]]) -> None:
        self.columns = tuple(columns)
        self._rows = rows
        self._at = {c: i for i, c in enumerate(self.columns)}
        self._cache: dict[str, np.ndarray] = {}
        self._float_cache: dict[str, np.ndarray] = {}

    @classmethod
    def from_frame(cls, frame: pd.DataFrame) -> HistoryTable:
        """A DataFrame's rows (the KPIs of a history read back from ``trajectory.csv``);
        a missing cell (NaN, None, pandas' NA) becomes None."""
        columns = [str(c) for c in frame.columns]
        cells = frame.astype(object).where(frame.notna(), None)
        rows = list(cells.itertuples(index=False, name=None))
        return cls(columns, rows)

    def __len__(self) -> int:
        return len(self._rows)

    def __contains__(self, name: object) -> bool:
        return name in self._at

    def __getitem__(self, name: str) -> np.ndarray:
        """Column ``name`` as an object array of the recorded values."""
        out = self._cache.get(name)
        if out is None:
            k = self._at[name]
            out = np.empty(len(self._rows), dtype=object)
            out[:] = [row[k] for row in self._rows]
            out.flags.writeable = False
            self._cache[name] = out
        return out

    def floats(self, name: str) -> np.ndarray:
        """Column ``name`` as float64 (NaN for a missing value)."""
        out = self._float_cache.get(name)
        if out is None:
            k = self._at[name]
            out = np.array([row[k] for row in self._rows], dtype=np.float64)
            out.flags.writeable = False  # shared by every metric: copy before changing
            self._float_cache[name] = out
        return out

    def take(self, mask: np.ndarray) -> HistoryTable:
        """The rows where ``mask`` is true, in order."""
        keep = np.flatnonzero(mask).tolist()
        rows = self._rows
        return HistoryTable(self.columns, [rows[i] for i in keep])

    @property
    def rows(self) -> Sequence[tuple[Any, ...]]:
        """The rows, tuples in ``columns`` order (shared: not to be changed)."""
        return self._rows
