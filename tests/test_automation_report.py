"""The study report's curves against the automated share, and the bench's bands
(docs/automation.md)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_erss.bench.automation import band_costs_ms
from sumo_erss.studies.automation_report import automation_figures
from sumo_erss.studies.summary import summarise


def _runs() -> pd.DataFrame:
    rng = np.random.default_rng(0)
    rows = []
    for scenario in ("merge-dense", "a10kw-east"):
        for share in (0.0, 0.5, 1.0):
            for seed in range(1, 5):
                rows.append(
                    {
                        "scenario": scenario,
                        "planner": "eramp-c",
                        "seed": seed,
                        "status": "completed",
                        "automation.ramp_share": share,
                        "merge_throughput_vph": 3000 - 500 * share + rng.normal(0, 50),
                        "ramp_time_loss_s_mean": 5 + 10 * share + rng.normal(0, 1),
                        "main_time_loss_s_mean": 2 + rng.normal(0, 0.5),
                        "bottleneck_speed_mps": 25 - 3 * share,
                        "automated_n": 4 * share,
                        "automated_responsible_s": 0.0,
                    }
                )
    return pd.DataFrame(rows)


def test_a_share_sweep_gets_its_curves_and_a_caption(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    params = ["automation.ramp_share"]
    figures, captions = automation_figures(_runs(), params, tmp_path, ("png", "svg"))
    assert [p.name for p in figures] == [
        "curves_automation_ramp_share.png",
        "curves_automation_ramp_share.svg",
    ]
    assert all(p.stat().st_size > 1000 for p in figures)
    assert any("automation.ramp_share" in c for c in captions)
    # without a share swept: nothing
    assert automation_figures(_runs(), [], tmp_path, ("png",)) == ([], [])


def test_the_summary_aggregates_the_automation_kpis() -> None:
    s = summarise(_runs(), ["automation.ramp_share"])
    row = s[(s["scenario"] == "merge-dense") & (s["automation.ramp_share"] == 1.0)].iloc[0]
    assert row["automated_n_mean"] == 4.0 and row["automated_n_n"] == 4
    assert row["bottleneck_speed_mps_mean"] == pytest.approx(22.0)
    assert math.isfinite(row["ramp_time_loss_s_mean_boot95_lo"])


def test_the_bench_files_each_step_under_the_vehicles_it_drove() -> None:
    samples = [(1, 0.001), (1, 0.003), (10, 0.010), (9, 0.020), (11, 0.030), (30, 0.1)]
    costs = band_costs_ms(samples)
    assert costs["1"] == pytest.approx(2.0)
    assert costs["10"] == pytest.approx(20.0)
    assert costs["30"] == pytest.approx(100.0)
    assert math.isnan(band_costs_ms([(5, 0.01)])["30"])
