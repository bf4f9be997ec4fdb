"""Properties of the environment's pure parts: the shield only ever makes a request
safer, and a lateral move's sigmoid starts where the ego is and ends at the target within
the planner's comfort limits (docs/gym.md)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("gymnasium")

from sumo_erss.envs.actions import LateralPaths
from sumo_erss.envs.agent import AGENT_PLANNER
from sumo_erss.envs.shield import ErssShield, Request
from sumo_erss.planning.base import EgoObs, ObjectObs, SpeedCommand
from sumo_erss.planning.paths import SigmoidPath
from sumo_erss.planning.sigmoid import SETTLE_LOGIT
from sumo_erss.runs import load
from sumo_erss.sim.cosim import CoSimulation

CTX = CoSimulation(load("merge-dense", planner=AGENT_PLANNER), AGENT_PLANNER).planner.ctx  # type: ignore[attr-defined]
SHIELD = ErssShield(CTX)
G = CTX.geometry
LANES = (G.merge_lane_d_m, 0.0, G.lane_width_m)

cars = st.lists(
    st.tuples(
        st.floats(-120.0, 120.0),  # s relative to the ego, m
        st.sampled_from(LANES),
        st.floats(0.0, 35.0),  # speed, m/s
    ),
    max_size=8,
)


@settings(max_examples=150, deadline=None)
@given(
    v=st.floats(0.0, 33.0),
    s_rel=st.floats(0.0, 150.0),
    target_d=st.floats(G.merge_lane_d_m, G.lane_width_m),
    target_v=st.floats(0.0, 33.0),
    others=cars,
)
def test_the_shield_never_asks_for_more_than_the_agent(
    v: float, s_rel: float, target_d: float, target_v: float, others: list
) -> None:
    ego = EgoObs(G.merge_start_s_m + s_rel, G.merge_lane_d_m, v, 0.0, 0.0, -1, 4.8, 1.8)
    objects = tuple(
        ObjectObs(f"c{i}", ego.s_m + ds, d, speed, 0.0, 4.8, 1.8, G.lane_index(d))
        for i, (ds, d, speed) in enumerate(others)
        if abs(ds) > 5.0 or d != ego.d_m  # (no car inside the ego)
    )
    asked = Request(SpeedCommand(target_v), target_d)
    verdict = SHIELD.check(ego, objects, asked)
    got = verdict.request
    assert got.speed.target_mps <= target_v
    lo, hi = sorted((ego.d_m, target_d))
    assert lo - 1e-9 <= got.target_d_m <= hi + 1e-9  # between the ego and the target
    if not verdict.intervened:
        assert got == asked


@settings(max_examples=150, deadline=None)
@given(
    v=st.floats(1.0, 33.0),
    d0=st.floats(G.merge_lane_d_m, G.lane_width_m),
    d1=st.floats(G.merge_lane_d_m, G.lane_width_m),
)
def test_a_lateral_move_starts_at_the_ego_and_ends_at_the_target(
    v: float, d0: float, d1: float
) -> None:
    ego = EgoObs(800.0, d0, v, 0.0, 0.0, G.lane_index(d0), 4.8, 1.8)
    path = LateralPaths(CTX).path(ego, d1)
    if not isinstance(path, SigmoidPath):  # (a few cm: the lane keeping takes it up)
        assert abs(d1 - d0) < 0.05 and path.d(ego.s_m) == d1
        return
    assert math.isclose(path.d(ego.s_m), d0, abs_tol=1e-9)
    sig = path.sigmoid
    assert math.isclose(float(sig.lateral(sig.end_m + 50.0 / sig.slope_1pm)), d1, abs_tol=1e-6)
    c = CTX.config
    assert c.kappa_min_1pm <= sig.slope_1pm <= c.kappa_max_1pm
    peak_lat = v**2 * abs(sig.width_m) * sig.slope_1pm**2 / (6.0 * math.sqrt(3.0))
    if sig.slope_1pm > c.kappa_min_1pm:  # (at kappa_min a wide, fast move may exceed it)
        assert peak_lat <= c.lat_accel_max_mps2 * 1.001
    # never steeper than rho_lc at the ego's speed asks (98 % of the move within it)
    rho_kappa = 2.0 * SETTLE_LOGIT / (v * c.rho_lc_s)
    assert sig.slope_1pm <= max(rho_kappa, c.kappa_min_1pm) * (1.0 + 1e-9)
