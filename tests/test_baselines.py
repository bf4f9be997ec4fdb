"""The potential-field baselines run through the same loop and produce the same KPIs."""

import math

import pytest

import sumo_erss
from sumo_erss.planning.registry import planner_names


def test_all_planners_registered() -> None:
    assert set(planner_names()) == {"eramp-nc", "eramp-c", "cmp", "gmp", "sumo"}


@pytest.mark.parametrize("planner", ["cmp", "gmp"])
def test_baseline_merges_on_merge(planner: str) -> None:
    """The baselines merge on the paper's merge scenario, without a collision and with a
    gentle steering (half the model's 10 deg clamp; measured at most 2.9 deg)."""
    r = sumo_erss.run("merge", planner=planner)
    assert r.status == "completed", r.reason
    k = r.kpis
    assert k["collisions_geom"] == 0 and k["collisions_sumo"] == 0
    assert math.isfinite(k["merge_length_m"]) and k["merge_length_m"] > 0
    assert 0.0 < k["max_abs_steer_deg"] <= 5.0


def test_gmp_slows_down_in_front_of_a_field_cmp_does_not() -> None:
    cmp = sumo_erss.run("emergency-brake", planner="cmp")
    gmp = sumo_erss.run("emergency-brake", planner="gmp")
    assert cmp.kpis["ego_min_speed_mps"] > 20.0  # constant speed
    assert gmp.kpis["ego_min_speed_mps"] < cmp.kpis["ego_min_speed_mps"] - 5.0


@pytest.mark.parametrize("scenario", ["emergency-brake", "static-obstacles"])
def test_gmp_takes_the_free_lane_when_its_own_is_blocked(scenario: str) -> None:
    """The target-lane attraction switches on when a car ahead in the ego's own lane puts
    the look-ahead point in its field (the method's lane-change intention). Without it an
    ego on the lane centre behind a car on the same centre feels no lateral push and GMP
    ran into the braking front car."""
    r = sumo_erss.run(scenario, planner="gmp")
    assert r.status == "completed", r.reason
    assert r.kpis["collisions_geom"] == 0 and r.kpis["collisions_sumo"] == 0
    ego = r.history[r.history["role"] == "ego"]
    assert abs(float(ego["d"].iloc[-1])) < 0.2  # in the adjacent lane's centre
