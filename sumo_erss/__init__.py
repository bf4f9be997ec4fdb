"""sumo_erss: eRSS-RAMP motion planning co-simulated with Eclipse SUMO.

The method is Lin et al., "eRSS-RAMP: A Rule-Adherence Motion Planner Based on
Extended Responsibility-Sensitive Safety for Autonomous Driving"; the package
layout is in the README and the errata we apply are in docs/errata.md.

    import sumo_erss
    result = sumo_erss.run("merge", planner="eramp-nc", seed=1)
    result.kpi_row()      # one-row DataFrame
    result.history        # per-step DataFrame
    table = sumo_erss.study("studies/merge-demand.toml", out="out/study")  # runs.csv

The API is imported on first use, so ``import sumo_erss.safety.rss`` (or a study
worker) loads neither pandas nor SUMO until it needs them: ``run`` and ``RunResult`` come
from ``sumo_erss.runs`` (a run imports no pandas), ``study`` from ``sumo_erss.api`` (a
study's table is a DataFrame: that side imports pandas at its top).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from sumo_erss.version import __version__

if TYPE_CHECKING:
    from sumo_erss.api import study
    from sumo_erss.runs import RunResult, run

__all__ = ["RunResult", "__version__", "run", "study"]


def __getattr__(name: str) -> Any:
    if name in ("RunResult", "run"):
        from sumo_erss import runs  # noqa: PLC0415 (import sumo_erss stays light: a run on first use)

        return getattr(runs, name)
    if name == "study":
        from sumo_erss import api  # noqa: PLC0415 (import sumo_erss stays light: the API on first use)

        return api.study
    raise AttributeError(f"module 'sumo_erss' has no attribute {name!r}")
