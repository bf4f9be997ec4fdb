"""The RSS monitor and the traffic KPIs in real SUMO runs (merge-dense)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

import sumo_erss.api as api


@pytest.fixture(scope="module")
def sumo_ego() -> api.RunResult:
    # SUMO's LC2013 changes lanes in one step into a gap far shorter than Lemma 1 asks
    return api.run("merge-dense", planner="sumo", seed=1)


def test_a_sumo_driven_ego_that_cuts_in_is_blamed(sumo_ego: api.RunResult) -> None:
    k = sumo_ego.kpis
    assert k["ego_responsible_s"] > 1.0
    assert k["ego_responsible_s"] <= k["rss_dangerous_s"]
    eps = [e for e in sumo_ego.events if e["kind"] == "rss_dangerous" and "ego" in e["vehicles"]]
    assert any(e["mode"] in ("lateral", "simultaneous") and "ego" in e["cause"] for e in eps)
    assert all(e["t_end"] > e["t"] for e in eps)


def test_the_history_columns_carry_the_verdicts(sumo_ego: api.RunResult) -> None:
    ego = sumo_ego.history[sumo_ego.history["role"] == "ego"]
    blamed = ego["rss_responsible"].fillna("").str.split(";").map(lambda r: "ego" in r)
    dt = sumo_ego.config.sim.step_length_s if sumo_ego.config else 0.1
    assert math.isclose(blamed.sum() * dt, sumo_ego.kpis["ego_responsible_s"], abs_tol=1e-6)
    with_ = ego["rss_danger_with"].fillna("")
    assert ((with_ != "") | ~blamed).all()  # blamed only while in danger


def test_traffic_kpis_come_from_sumo_outputs(sumo_ego: api.RunResult, tmp_path) -> None:
    k = sumo_ego.kpis
    assert k["bg_time_loss_s_mean"] > 0.0
    assert 500.0 < k["merge_throughput_vph"] < 6000.0  # two lanes through the merge
    assert k["traffic_dangerous_per_veh_km"] >= 0.0
    assert sumo_ego.traffic["background_vehicle_km"] > 1.0
    out = sumo_ego.write(tmp_path / "run")
    meta = json.loads((out / "run.json").read_text())
    assert "dangerous_per_veh_km_by_type" in meta["traffic"]


def test_traffic_kpis_off_leaves_them_empty() -> None:
    r = api.run("merge-dense", planner="sumo", seed=1, overrides={"sim.traffic_kpis": "false"})
    assert math.isnan(r.kpis["bg_time_loss_s_mean"]) and math.isnan(r.kpis["merge_throughput_vph"])
    assert r.kpis["ego_responsible_s"] > 1.0  # the monitor does not need SUMO's outputs


@pytest.mark.slow
@pytest.mark.parametrize("planner", ["eramp-c", "eramp-nc"])
def test_eramp_is_never_responsible_on_merge_dense_seeds_1_to_20(planner: str) -> None:
    blamed = {}
    for seed in range(1, 21):
        r = api.run("merge-dense", planner=planner, seed=seed)
        if r.kpis["ego_responsible_s"] > 0.0:
            blamed[seed] = r.kpis["ego_responsible_s"]
    assert blamed == {}


def test_the_traffic_outputs_folder_is_created_by_the_run_and_removed_after_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import tempfile

    from sumo_erss.sim.cosim import CoSimulation

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # this test's own temp folder
    sim = CoSimulation(api.load("merge-dense", seed=1), "sumo")
    assert not list(tmp_path.glob("sumo-erss-traffic-*"))  # built, not run: nothing on disk
    outcome = sim.run()
    assert not list(tmp_path.glob("sumo-erss-traffic-*"))
    assert math.isfinite(outcome.traffic["kpis"]["merge_throughput_vph"])
