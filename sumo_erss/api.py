"""The Python API: ``sumo_erss.run(...)`` for one run, ``sumo_erss.study(...)`` for many.

Works from a notebook and from a worker process (one SUMO per process at a time, a
libsumo limit). The CLI is a thin layer over it.
"""

from __future__ import annotations

import dataclasses
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sumo_erss.errors import InputError
from sumo_erss.runs import RunResult, load, run
from sumo_erss.studies.batch import run_study
from sumo_erss.studies.frames import read_runs
from sumo_erss.studies.grid import Axis, StudySpec, parse_seeds
from sumo_erss.studies.study_file import load_study, override_study

if TYPE_CHECKING:  # pandas is imported where a DataFrame is made: a run alone needs none
    import pandas as pd

    from sumo_erss.studies.grid import StudySpec

__all__ = ["RunResult", "load", "run", "study"]


def study(
    spec: str | Path | None = None,
    *,
    scenarios: str | Sequence[str] | None = None,
    planners: str | Sequence[str] | None = None,
    seeds: str | int | Sequence[int] | None = None,
    grid: Mapping[str, Sequence[Any] | Any] | None = None,
    overrides: Mapping[str, Any] | None = None,
    out: Path | str | None = None,
    workers: int | None = None,
    dask: str | None = None,
    run_timeout_s: float | None = None,
    keep_runs: bool = False,
    quiet: bool = True,
) -> pd.DataFrame:
    """Run a study and return its tidy table (one row per run, ``runs.csv``).

    Either ``spec``, a study TOML (``studies/*.toml``), or the grid itself: ``scenarios``,
    ``planners``, ``seeds`` ("1-20", a list or an int) and ``grid`` (scenario key ->
    values). ``overrides`` fix keys for every cell (a study TOML's ``[set]``). With
    ``out`` the study is durable and resumable there; without, it runs in a temporary
    folder. ``dask``: None (local processes, ``workers`` of them, default the cores),
    ``"local"`` (a Dask LocalCluster) or a scheduler address ``"tcp://host:port"``.
    Bad input raises InputError before any run starts.
    """
    _check_study_arguments(grid, overrides, run_timeout_s, scenarios, planners)
    s = _study_spec(spec, scenarios, planners, seeds, grid, overrides, run_timeout_s)
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)):
        raise InputError(f"study: workers must be a number of processes, got {workers!r}")
    if dask is not None and not isinstance(dask, str):
        raise InputError(f"study: dask must be 'local' or a scheduler address, got {dask!r}")
    if out is not None and not isinstance(out, str | Path):
        raise InputError(f"study: out must be a folder path, got {out!r}")

    def table_of(folder: Path, keep: bool) -> pd.DataFrame:
        res = run_study(s, folder, workers=workers, dask=dask, keep_runs=keep, quiet=quiet)
        runs: pd.DataFrame = read_runs(folder)
        mine = runs[runs["run_id"].astype(str).isin(set(res.run_ids))]
        return mine.reset_index(drop=True)

    if out is None:
        with tempfile.TemporaryDirectory(prefix="sumo-erss-study-") as tmp:
            return table_of(Path(tmp), False)
    return table_of(Path(out), keep_runs)


def _names(value: str | Sequence[str] | None, what: str) -> tuple[str, ...]:
    if value is None:
        return ()
    if isinstance(value, str):
        return tuple(v.strip() for v in value.split(",") if v.strip())
    if not all(isinstance(v, str) for v in value):
        raise InputError(f"study: {what} must be names, got {value!r}")
    return tuple(value)


def _check_study_arguments(
    grid: object, overrides: object, run_timeout_s: object, scenarios: object, planners: object
) -> None:
    if grid is not None and not isinstance(grid, Mapping):
        raise InputError(f"study: grid must map scenario keys to lists of values, got {grid!r}")
    if overrides is not None and not isinstance(overrides, Mapping):
        raise InputError(f"study: overrides must map scenario keys to values, got {overrides!r}")
    if run_timeout_s is not None and (
        isinstance(run_timeout_s, bool) or not isinstance(run_timeout_s, int | float)
    ):
        raise InputError(f"study: run_timeout_s must be a number of seconds, got {run_timeout_s!r}")
    for what, value in (("scenarios", scenarios), ("planners", planners)):
        if value is not None and not isinstance(value, str | list | tuple):
            raise InputError(f"study: {what} must be a name or a list of names, got {value!r}")


def _study_spec(
    spec: str | Path | None,
    scenarios: str | Sequence[str] | None,
    planners: str | Sequence[str] | None,
    seeds: str | int | Sequence[int] | None,
    grid: Mapping[str, Sequence[Any] | Any] | None,
    overrides: Mapping[str, Any] | None,
    run_timeout_s: float | None,
) -> StudySpec:
    """The study: a TOML with the arguments given replacing its fields, or the arguments."""
    if spec is None:
        return StudySpec(
            scenarios=_names(scenarios, "scenarios"),
            planners=_names(planners, "planners"),
            seeds=parse_seeds(1 if seeds is None else seeds, "study: seeds"),
            axes=_axes(grid or {}),
            fixed=tuple((overrides or {}).items()),
            run_timeout_s=run_timeout_s,
        )
    if not isinstance(spec, str | Path):
        raise InputError(f"study: spec must be a path to a study TOML, got {spec!r}")
    s = override_study(
        load_study(Path(spec)),
        scenarios=_names(scenarios, "scenarios") if scenarios is not None else (),
        planners=_names(planners, "planners") if planners is not None else (),
        seeds=parse_seeds(seeds, "study: seeds") if seeds is not None else (),
        axes=_axes(grid or {}),
        fixed=tuple((overrides or {}).items()),
    )  # (as the command line does: docs/studies.md, "Parts")
    if run_timeout_s is not None:
        s = dataclasses.replace(s, run_timeout_s=float(run_timeout_s))
    return s


def _axes(grid: Mapping[str, Sequence[Any] | Any]) -> tuple[Any, ...]:
    out = []
    for key, values in grid.items():
        vals = tuple(values) if isinstance(values, list | tuple) else (values,)
        out.append(Axis(str(key), vals))
    return tuple(out)
