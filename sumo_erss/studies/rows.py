"""One row of a study's ``runs.csv``: ids, swept parameters, status, KPIs, cost, versions.

Built in the worker for a run that ended (whatever its status) and in the parent for a
run that never reported (killed at its time limit, crashed worker), so both have the same columns.
"""

from __future__ import annotations

import math
import platform
import socket
from collections.abc import Mapping, Sequence
from importlib import metadata
from typing import Any

from sumo_erss.metrics.kpis import KPI_COLUMNS
from sumo_erss.sim.step import Status

ID_COLUMNS: tuple[str, ...] = ("run_id", "config_hash", "scenario", "planner", "seed")
STATUS_COLUMNS: tuple[str, ...] = ("status", "reason")
COST_COLUMNS: tuple[str, ...] = (
    "wall_s",
    "sim_s",
    "host",
    "sumo_erss_version",
    "sumo_version",
    "python_version",
)

#: The status tables written before the split (0.1.0) gave both a run whose simulated
#: duration ran out and a worker killed at its wall-clock limit; read by its reason.
LEGACY_TIMEOUT = "timeout"


def read_status(status: str, reason: str) -> str:
    """A row's status as this version names it: an old table's ``timeout`` is
    ``time_limit`` when its reason says the worker was killed at its time limit, and
    ``duration_reached`` otherwise (docs/studies.md)."""
    if status != LEGACY_TIMEOUT:
        return status
    return "time_limit" if "time limit" in reason else "duration_reached"


def is_failure(status: str) -> bool:
    """The tool failed this run (error, time_limit; an unknown status too): the study
    exits 1. Outcomes of the experiment (a collision, a failed merge) are not failures."""
    try:
        return Status(status).is_tool_failure
    except ValueError:
        return True


def columns(param_columns: Sequence[str]) -> tuple[str, ...]:
    """The table's columns, in order, for a study sweeping ``param_columns``."""
    return (*ID_COLUMNS, *param_columns, *STATUS_COLUMNS, *KPI_COLUMNS, *COST_COLUMNS)


def versions() -> dict[str, str]:
    """This process's versions (one lookup per worker, not per run)."""

    def ver(pkg: str) -> str:
        try:
            return metadata.version(pkg)
        except metadata.PackageNotFoundError:
            return "missing"

    return {
        "host": socket.gethostname(),
        "sumo_erss_version": ver("sumo-erss"),
        "sumo_version": ver("libsumo"),
        "python_version": platform.python_version(),
    }


def one_line(text: str, limit: int = 500) -> str:
    flat = " ".join(str(text).split())
    return flat if len(flat) <= limit else flat[: limit - 3] + "..."


def make_row(
    payload: Mapping[str, Any],
    status: str,
    reason: str,
    kpis: Mapping[str, Any] | None,
    wall_s: float,
    sim_s: float,
    env: Mapping[str, str],
) -> dict[str, Any]:
    """A row for the run described by ``payload`` (see ResolvedCell.payload)."""
    row: dict[str, Any] = {
        "run_id": payload["run_id"],
        "config_hash": payload["config_hash"],
        "scenario": payload["scenario_name"],
        "planner": payload["planner"],
        "seed": payload["seed"],
    }
    for key, value in payload["params"]:
        row[key] = value
    row["status"] = status
    row["reason"] = one_line(reason)

    for col in KPI_COLUMNS:
        value = (kpis or {}).get(col, math.nan)
        row[col] = value.item() if hasattr(value, "item") else value
    row["wall_s"] = round(wall_s, 3)
    row["sim_s"] = round(sim_s, 3) if math.isfinite(sim_s) else math.nan
    row.update(env)
    return row
