"""Golden cases: the runs whose behaviour a refactoring must not change.

``python tests/golden/cases.py freeze`` (re)writes ``tests/golden/kpis.csv`` (one KPI row
per case) and ``tests/golden/runs.jsonl`` (per case its events and the trajectory of each
controlled vehicle) from the current tree; ``tests/test_golden.py`` (slow) re-runs every
case and compares with ``compare.py``: discrete facts exactly, numbers within a relative
tolerance. Freeze again only in a commit that changes behaviour on purpose, and say what
moved in that commit.

The cases: the reproduce study's runs (merge and emergency-brake, five planners, seed 1),
merge-dense seeds 1-60 for both eRAMP planners, and every emergency and static scenario
over the variations of the slow tests.
"""

from __future__ import annotations

import csv
import io
import json
import math
import sys
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import pandas as pd

import sumo_erss
from sumo_erss.metrics.export import KPI_COLUMNS

HERE = Path(__file__).resolve().parent
GOLDEN_CSV = HERE / "kpis.csv"
GOLDEN_RUNS = HERE / "runs.jsonl"


@dataclass(frozen=True)
class Case:
    label: str
    scenario: str
    planner: str
    seed: int | None = None
    overrides: dict[str, Any] = field(default_factory=dict)


def cases() -> list[Case]:
    out: list[Case] = []
    for scenario in ("merge", "emergency-brake"):
        for planner in ("cmp", "gmp", "eramp-nc", "eramp-c", "sumo"):
            ov = {"sim.lateral_resolution_m": 0.8} if planner == "sumo" else {}
            out.append(Case(f"reproduce/{scenario}", scenario, planner, 1, ov))
    eramp = ("eramp-nc", "eramp-c")
    for planner in eramp:
        out += [Case("merge-dense", "merge-dense", planner, s) for s in range(1, 61)]
    for planner in eramp:
        for scenario in ("emergency-swerve", "emergency-brake-3lane", "static-obstacles"):
            out.append(Case(scenario, scenario, planner))
        for onset in (1.0, 2.0, 3.0, 5.0, 8.0, 10.0):
            for decel in (6.0, 8.0):
                ov = {"vehicles.fv.brake_at_s": onset, "vehicles.fv.brake_decel_mps2": decel}
                out.append(
                    Case(
                        f"emergency-brake/onset{onset}/decel{decel}",
                        "emergency-brake",
                        planner,
                        None,
                        ov,
                    )
                )
        for swerve in (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0):
            out.append(
                Case(
                    f"emergency-swerve/at{swerve}",
                    "emergency-swerve",
                    planner,
                    None,
                    {"vehicles.fv.swerve_at_s": swerve},
                )
            )
        for lane in (0, 1):
            for pos in (615.0, 630.0, 640.0, 645.0, 660.0, 680.0):
                out.append(
                    Case(
                        f"static-obstacles/lane{lane}/o2_{pos}",
                        "static-obstacles",
                        planner,
                        None,
                        {"vehicles.o2.pos_m": pos, "vehicles.o1.lane": lane},
                    )
                )
        for offset in (-40.0, 0.0, 30.0, 60.0, 120.0):
            ov = {
                f"vehicles.p{i + 1}.pos_m": round(272.4 - 20.13 * i + offset, 2) for i in range(4)
            }
            out.append(
                Case(f"emergency-brake/platoon{offset}", "emergency-brake", planner, None, ov)
            )
    return out


#: every how many steps a vehicle's number columns are sampled (0.1 s steps: once a second)
SAMPLE_EVERY = 10
#: significant digits kept of a frozen number (rounding 5e-10, far below REL_TOL)
DIGITS = 9


def _num(v: Any) -> Any:
    f = float(v)
    return f if not math.isfinite(f) else float(f"{f:.{DIGITS}g}")


def _vehicle(rows: pd.DataFrame) -> dict[str, Any]:
    """One vehicle's steps: text and integer columns run-length coded at every step, the
    real columns sampled every SAMPLE_EVERY steps plus their min, max and mean."""
    t = rows["t"].tolist()
    text: dict[str, list[list[Any]]] = {}
    reals = [c for c in rows.columns if c != "id" and rows[c].dtype.kind == "f"]
    for col in rows.columns:
        if col in reals or col == "id":
            continue
        runs: list[list[Any]] = []
        for ti, v in zip(t, rows[col].tolist(), strict=True):
            v = "" if pd.isna(v) else v
            if not runs or runs[-1][1] != v:
                runs.append([_num(ti), v])
        text[col] = runs
    picks = sorted({*range(0, len(rows), SAMPLE_EVERY), len(rows) - 1})
    sampled = rows.iloc[picks]
    stats = {}
    for name in ("min", "max", "mean"):
        stats[name] = {c: _num(getattr(rows[c], name)()) for c in reals}
    return {
        "steps": len(rows),
        "text": text,
        "sampled": {c: [_num(v) for v in sampled[c].tolist()] for c in reals},
        **stats,
    }


def run_case(case: Case) -> tuple[str, str]:
    """The case's kpis.csv row (CSV text, label first, no header) and its runs.jsonl line
    (its events and the trajectory of each controlled vehicle, see ``_vehicle``)."""
    r = sumo_erss.run(case.scenario, planner=case.planner, seed=case.seed, overrides=case.overrides)
    row = r.kpi_row()
    row.insert(0, "label", case.label)
    kpis = str(row.to_csv(index=False, header=False, lineterminator="\n"))
    history = r.history
    record = {
        "label": case.label,
        "planner": case.planner,
        "seed": case.seed,
        "events": json.loads(json.dumps(r.events, sort_keys=True, default=str)),
        "vehicles": {str(v): _vehicle(rows) for v, rows in history.groupby("id", sort=True)},
    }
    return kpis, json.dumps(record, sort_keys=True) + "\n"


def header() -> str:
    cols = ("label", "scenario", "planner", "seed", "status", *KPI_COLUMNS)
    return ",".join(cols) + "\n"


def run_all(workers: int = 2) -> Iterator[tuple[str, str]]:
    # one SUMO per process (a libsumo limit): a fresh worker for every run
    ctx = get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=ctx, max_tasks_per_child=1) as pool:
        yield from pool.map(run_case, cases())


def read_kpis(text: str) -> list[dict[str, str]]:
    """kpis.csv text as one dict per row (column -> cell text)."""
    return list(csv.DictReader(io.StringIO(text)))


if __name__ == "__main__":
    if sys.argv[1:] != ["freeze"]:
        sys.exit("usage: python tests/golden/cases.py freeze")
    results = list(run_all())
    GOLDEN_CSV.write_text(header() + "".join(k for k, _ in results))
    GOLDEN_RUNS.write_text("".join(r for _, r in results))
    print(f"wrote {len(results)} rows to {GOLDEN_CSV} and {GOLDEN_RUNS}")
