"""A connected car's predecessor is any vehicle ahead whose yawed outline reaches into its
path, not only one whose centre is in its lane."""

from __future__ import annotations

import math

import sumo_erss
from sumo_erss.planning.base import ObjectObs
from sumo_erss.sim.fleet import in_path

ME = ObjectObs("me", 100.0, 0.0, 10.0, 0.0, 4.8, 1.8, 0)


def car(d_m: float, yaw_rad: float = 0.0, lane: int = 1) -> ObjectObs:
    return ObjectObs("o", 120.0, d_m, 0.2, 0.0, 4.6, 1.8, lane, False, yaw_rad)


def test_a_car_in_the_next_lane_is_not_in_path() -> None:
    assert not in_path(car(3.5), ME)
    assert not in_path(car(2.5), ME)  # drifting in its own lane, straight


def test_a_car_nosing_in_at_an_angle_or_straddling_is_in_path() -> None:
    # merge heavy seed 2: bg_main.41 queued at d = 2.91 m, yawed into the lane
    assert in_path(car(2.91, math.radians(-30.0)), ME)
    assert in_path(car(1.9), ME)  # straddling the marking, centre still in lane 1
    assert not in_path(car(2.91, math.radians(-5.0)), ME)


def test_no_collision_with_a_car_nosing_into_the_connected_cars_lane() -> None:
    """merge, heavy demand, sublane model, seed 2: the connected main-lane car lost its
    straddling leader as predecessor, accelerated and hit a queued car nosing into its
    lane (a collision in both eRAMP runs); it now follows them."""
    for planner in ("eramp-nc", "eramp-c"):
        r = sumo_erss.run(
            "merge",
            planner=planner,
            seed=2,
            overrides={"background.demand": "heavy", "sim.lateral_resolution_m": 0.8},
        )
        assert r.kpis["collisions_geom"] == 0 and r.kpis["collisions_sumo"] == 0, planner
        assert r.status != "collision", (planner, r.reason)
