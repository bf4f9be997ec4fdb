"""Golden KPI cases: the runs whose kpis.csv rows must not change under a refactoring.

``python tests/golden/cases.py freeze`` (re)writes ``tests/golden/kpis.csv`` from the
current tree; ``tests/test_golden.py`` (slow) re-runs every case and compares each row
exactly, as text. Freeze again only in a commit that changes behaviour on purpose, and say
so in that commit.

The cases: the reproduce study's runs (merge and emergency-brake, five planners, seed 1),
merge-dense seeds 1-60 for both eRAMP planners, and every emergency and static scenario
over the variations of the slow tests.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
GOLDEN_CSV = HERE / "kpis.csv"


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


#: the trajectory columns whose exact text is digested per case (those of the first freeze;
#: a column added later does not enter the digest, so adding one is not a change)
TRAJECTORY_DIGEST_COLUMNS = (
    "t", "id", "x", "y", "s", "d", "speed", "accel", "heading", "yaw_rate", "sideslip",
    "steer", "role", "heading_error", "lane", "phase", "target_speed", "risk",
    "brake_floor_mps2", "lead_id", "lead_gap_m", "follow_id", "follow_gap_m",
    "tlead_id", "tfollow_id", "collision_geom", "collision_sumo",
)  # fmt: skip


def run_case(case: Case) -> str:
    """The case's kpis.csv row as CSV text (label first, no header), with the sha256 of
    its trajectory's digest columns and of its events as the last two fields."""
    import hashlib
    import json

    import sumo_erss

    r = sumo_erss.run(case.scenario, planner=case.planner, seed=case.seed, overrides=case.overrides)
    row = r.kpi_row()
    row.insert(0, "label", case.label)
    traj = r.history[list(TRAJECTORY_DIGEST_COLUMNS)].to_csv(index=False, lineterminator="\n")
    row["trajectory_sha256"] = hashlib.sha256(traj.encode()).hexdigest()[:16]
    events = json.dumps(r.events, sort_keys=True, default=str)
    row["events_sha256"] = hashlib.sha256(events.encode()).hexdigest()[:16]
    return str(row.to_csv(index=False, header=False, lineterminator="\n"))


def header() -> str:
    from sumo_erss.metrics.export import KPI_COLUMNS

    cols = ("label", "scenario", "planner", "seed", "status", *KPI_COLUMNS)
    return ",".join((*cols, "trajectory_sha256", "events_sha256")) + "\n"


def run_all(workers: int = 2) -> Iterator[str]:
    # one SUMO per process (a libsumo limit): a fresh worker for every run
    ctx = get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=ctx, max_tasks_per_child=1) as pool:
        yield from pool.map(run_case, cases())


if __name__ == "__main__":
    if sys.argv[1:] != ["freeze"]:
        sys.exit("usage: python tests/golden/cases.py freeze")
    rows = list(run_all())
    GOLDEN_CSV.write_text(header() + "".join(rows))
    print(f"wrote {len(rows)} rows to {GOLDEN_CSV}")
