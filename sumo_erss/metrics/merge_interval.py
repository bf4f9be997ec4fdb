"""The merge interval of a run's ego rows (docs/kpis.md, "The merge interval").

It is geometric and the same for every planner: it starts at the first step at which the
ego has moved 0.2 m toward the target lane in its final approach (:func:`lateral_start`)
and ends at the first step, after the last ``changing`` phase began (T_LC^dec), with
``|d - d_target| < 0.2 m`` and ``|heading - lane heading| < 1 deg``.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from sumo_erss.road.merge import merge_done

#: the merge interval starts once the ego has moved this far toward the target lane, m
MERGE_START_D_M = 0.2
#: a lane change that stops (below this speed) has ended; a change from there is new, m/s
STANDSTILL_MPS = 0.1


class Columns(Protocol):
    """Rows read by column name: a :class:`~sumo_erss.metrics.history_table.HistoryTable`
    or a pandas DataFrame."""

    def __getitem__(self, name: str) -> Any: ...

    def __len__(self) -> int: ...


def _decision_and_end(ego: Columns, d_target_m: float) -> tuple[int, int] | None:
    """Row positions of T_LC^dec (the first step of the last ``changing`` run before the
    merge ends) and of the merge's end (the first later step that is merge-done)."""
    phase = np.asarray(ego["phase"], dtype=object)
    d = np.asarray(ego["d"], dtype=float)
    herr = np.asarray(ego["heading_error"], dtype=float)
    changing = phase == "changing"
    if not changing.any():
        return None
    done = merge_done(d - d_target_m, herr)
    # candidate ends: steps that are done and follow some changing step
    first_change = int(np.argmax(changing))
    ends = np.nonzero(done & (np.arange(d.size) > first_change))[0]
    if ends.size == 0:
        return None
    end = int(ends[0])
    idx = np.nonzero(changing[:end])[0]
    if idx.size == 0:
        return None
    dec = int(idx[-1])
    while dec > 0 and changing[dec - 1]:
        dec -= 1
    return dec, end


def lateral_start(d: np.ndarray, speed: np.ndarray, end: int, d_target_m: float) -> int:
    """The geometric start of the merge that ends at row ``end``, the same for every
    planner: the first step at which the ego has moved more than ``MERGE_START_D_M``
    toward the target lane from the farthest point of its final approach (its last step
    there). The final approach goes back
    from the end until the ego stood (below ``STANDSTILL_MPS``) or had moved away from the
    target lane by more than ``MERGE_START_D_M`` (a revoked change); a weave smaller than
    that is part of the approach."""
    off = np.abs(d[: end + 1] - d_target_m)
    j, peak = end, off[end]
    while j > 0 and speed[j - 1] >= STANDSTILL_MPS and off[j - 1] >= peak - MERGE_START_D_M:
        j -= 1
        peak = max(peak, off[j])
    # from the approach's farthest point (its last step there), the first 0.2 m
    far = j + int(np.flatnonzero(off[j:] >= peak - 1e-9)[-1])
    moved = np.nonzero(off[far:] < peak - MERGE_START_D_M)[0]
    return far + int(moved[0]) if moved.size else end


def merge_window(ego: Columns, d_target_m: float = 0.0) -> tuple[int, int, int] | None:
    """Row positions (T_LC^dec, geometric start, end) of the merge, or None."""
    found = _decision_and_end(ego, d_target_m)
    if found is None:
        return None
    dec, end = found
    d, speed = np.asarray(ego["d"], dtype=float), np.asarray(ego["speed"], dtype=float)
    start = lateral_start(d, speed, end, d_target_m)
    return dec, min(start, end), end


def merge_interval(ego: Columns, d_target_m: float = 0.0) -> tuple[int, int] | None:
    """Row positions (start, end) of the merge interval in ``ego``, or None."""
    w = merge_window(ego, d_target_m)
    return None if w is None else (w[1], w[2])
