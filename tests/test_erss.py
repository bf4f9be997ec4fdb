"""Definitions 1-5: hand-worked cases, one per branch.

Unless stated, RSS params are rho = 1 s (no delay), a_acc = 2, b_min = 4,
b_max = 8, and vehicles are 4 m long, so (l_r + l_f)/2 = 4 m and

    D_long(v_r, v_f) = 4 + [v_r + 1 + (v_r + 2)^2 / 8 - v_f^2 / 16]_+ .
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.safety import erss, erss_coop
from sumo_erss.safety.erss import LongState
from sumo_erss.safety.erss_coop import PlatoonSpacing
from sumo_erss.safety.params import RssParams, VehicleSize
from sumo_erss.safety.rss import safe_longitudinal_distance

P = RssParams(
    response_time_s=1.0,
    comm_delay_s=0.0,
    accel_max_mps2=2.0,
    brake_min_mps2=4.0,
    brake_max_mps2=8.0,
)
SIZE = VehicleSize(4.0, 1.8)


def veh(x: float, v: float) -> LongState:
    return LongState(x, v, P, SIZE)


def d_long(v_r: float, v_f: float) -> float:
    return 4.0 + max(v_r + 1.0 + (v_r + 2.0) ** 2 / 8.0 - v_f**2 / 16.0, 0.0)


def test_hand_d_long_helper_agrees() -> None:
    assert float(safe_longitudinal_distance(10, 12, P, P, 4, 4)) == pytest.approx(d_long(10, 12))


# --- Definition 1.1 (ineq_1), merge ahead: threshold is a minimum speed ----------------
def test_merge_ahead_noncoop_threshold() -> None:
    # rho_lc = 2: rear at 10 m/s, 2 m/s^2 -> worst-case position 0 + 10 + 1 = 11, speed 12.
    # need 11 <= 40 + v - D(12, v); D(12, v) = 4 + [13 + 24.5 - v^2/16]_+ .
    # clamp active: 11 <= 40 + v - 41.5 + v^2/16 -> v^2/16 + v - 12.5 >= 0
    # -> v = 8 (-1 + sqrt(1 + 3.125))
    v_expected = 8.0 * (-1.0 + np.sqrt(1.0 + 12.5 / 4.0))
    r = erss.merge_ahead_noncoop(veh(40.0, 5.0), veh(0.0, 10.0), rho_lc_s=2.0, v_max_mps=40.0)
    assert bool(r.feasible)
    assert float(r.speed_mps) == pytest.approx(v_expected, abs=1e-9)
    assert not bool(r.holds)  # 5 m/s is below the threshold
    assert bool(erss.merge_ahead_noncoop(veh(40.0, 10.0), veh(0.0, 10.0), 2.0, 40.0).holds)


def test_merge_ahead_noncoop_infeasible_when_too_close() -> None:
    r = erss.merge_ahead_noncoop(veh(2.0, 10.0), veh(0.0, 20.0), rho_lc_s=2.0, v_max_mps=25.0)
    assert not bool(r.feasible)
    assert not bool(r.holds)


def test_merge_ahead_noncoop_far_ahead_needs_no_speed() -> None:
    r = erss.merge_ahead_noncoop(veh(300.0, 0.0), veh(0.0, 10.0), 2.0, 40.0)
    assert float(r.speed_mps) == 0.0 and bool(r.holds) and bool(r.feasible)


# --- Definition 1.2 (ineq_2), merge behind: threshold is a maximum speed ---------------
def test_merge_behind_noncoop_threshold() -> None:
    # front at 100 m, 20 m/s, rho_lc = 2: need v*2 + D(v, 20) <= 140.
    # D(v,20) = 4 + v + 1 + (v+2)^2/8 - 25 -> 3v + (v+2)^2/8 - 20 <= 140 -> v^2 + 28 v - 1276 <= 0
    v_expected = -14.0 + np.sqrt(196.0 + 1276.0)
    r = erss.merge_behind_noncoop(veh(0.0, 30.0), veh(100.0, 20.0), rho_lc_s=2.0, v_max_mps=40.0)
    assert float(r.speed_mps) == pytest.approx(v_expected, abs=1e-9)
    assert bool(r.feasible) and not bool(r.holds)  # 30 m/s is above the threshold
    assert bool(erss.merge_behind_noncoop(veh(0.0, 20.0), veh(100.0, 20.0), 2.0, 40.0).holds)


def test_merge_behind_noncoop_infeasible_when_front_is_alongside() -> None:
    r = erss.merge_behind_noncoop(veh(0.0, 20.0), veh(1.0, 0.0), rho_lc_s=2.0)
    assert not bool(r.feasible)


# --- Definition 2.1 (ineq_3), cooperative ahead: rear vehicle brakes -----------------


# --- Definition 2.2 (ineq_4), cooperative behind: front vehicle accelerates ----------
def test_merge_behind_coop_target_speed() -> None:
    # ego at 0, 20 m/s, rho_ct = 1 -> travels 20 - 2 = 18, speed 16.
    # front at 40, 16 m/s: need 18 <= 40 + (16 + v)/2 - D(16, v), D = 4 + 17 + 18^2/8 - v^2/16
    # D(16, v) = 4 + 16 + 1 + 18^2/8 - v^2/16 = 61.5 - v^2/16
    # -> 18 <= 48 + v/2 - 61.5 + v^2/16 -> v^2 + 8 v - 504 >= 0 -> v = -4 + sqrt(520)
    v_expected = -4.0 + np.sqrt(520.0)
    r = erss_coop.merge_behind_coop(veh(0.0, 20.0), veh(40.0, 16.0), rho_ct_s=1.0, v_limit_mps=40.0)
    assert float(r.speed_mps) == pytest.approx(v_expected, abs=1e-9)
    assert not bool(r.holds)
    assert not bool(r.feasible)  # needs +2.8 m/s in 1 s > a_max * rho_ct = 2
    far = erss_coop.merge_behind_coop(
        veh(0.0, 20.0), veh(60.0, 16.0), rho_ct_s=5.0, v_limit_mps=40.0
    )
    assert bool(far.feasible)


@pytest.mark.parametrize("ego_brakes", [True, False])
def test_merge_behind_coop_ctg_extra_is_a_shorter_gap(ego_brakes: bool) -> None:
    """ineq_11 / ineq_12: the CTG term adds to D_long, i.e. the partner counts as that
    much closer. Hand-worked for ego_brakes: 18 + 10 <= 48 + v/2 - 61.5 + v^2/16
    -> v^2 + 8 v - 664 >= 0 -> v = -4 + sqrt(680)."""
    with_extra = erss_coop.merge_behind_coop(
        veh(0.0, 20.0), veh(40.0, 16.0), 1.0, 40.0, ego_brakes=ego_brakes, extra_m=10.0
    )
    closer = erss_coop.merge_behind_coop(
        veh(0.0, 20.0), veh(30.0, 16.0), 1.0, 40.0, ego_brakes=ego_brakes
    )
    assert float(with_extra.speed_mps) == pytest.approx(float(closer.speed_mps), abs=1e-9)
    plain = erss_coop.merge_behind_coop(
        veh(0.0, 20.0), veh(40.0, 16.0), 1.0, 40.0, ego_brakes=ego_brakes
    )
    assert float(with_extra.speed_mps) > float(plain.speed_mps)
    if ego_brakes:
        assert float(with_extra.speed_mps) == pytest.approx(-4.0 + np.sqrt(680.0), abs=1e-9)


def test_merge_behind_coop_speed_limit_caps() -> None:
    r = erss_coop.merge_behind_coop(veh(0.0, 20.0), veh(40.0, 16.0), rho_ct_s=1.0, v_limit_mps=25.0)
    assert not bool(r.feasible)
    assert float(r.speed_mps) <= 25.0


# --- Definition 3 (ineq_5) --------------------------------------------------------------
def test_static_obstacles_max_speed_closed_form() -> None:
    # gap 60 -> D <= 30: 4 + v + 1 + (v+2)^2/8 <= 30 -> v^2 + 12 v - 196 <= 0
    v_expected = -6.0 + np.sqrt(36.0 + 196.0)
    r = erss.static_obstacles_max_speed(veh(0.0, 20.0), veh(100.0, 0.0), veh(160.0, 0.0))
    assert float(r.speed_mps) == pytest.approx(v_expected, abs=1e-9)
    assert not bool(r.holds) and bool(r.feasible)
    slow = erss.static_obstacles_max_speed(veh(0.0, 5.0), veh(100.0, 0.0), veh(160.0, 0.0))
    assert bool(slow.holds)


def test_static_obstacles_too_close_infeasible() -> None:
    r = erss.static_obstacles_max_speed(veh(0.0, 20.0), veh(100.0, 0.0), veh(110.0, 0.0))
    assert not bool(r.feasible)


# --- Definition 4 ------------------------------------------------------------------------


# --- Definition 5 ------------------------------------------------------------------------
SPACING = PlatoonSpacing(time_gap_s=0.5, d_min_m=2.0)


def test_emergency_swerve_ahead_coop_ineq13() -> None:
    # horizon = rho_ct + rho_lc/2 = 1 + 1 = 2 -> identical to ineq_2 with rho_lc = 2
    r = erss_coop.emergency_swerve_ahead_coop(veh(0.0, 30.0), veh(100.0, 20.0), 1.0, 2.0, 40.0)
    assert float(r.speed_mps) == pytest.approx(-14.0 + np.sqrt(1472.0), abs=1e-9)


def test_rules_are_vectorised() -> None:
    ego = LongState(np.array([40.0, 40.0, 300.0]), np.array([5.0, 12.0, 0.0]), P, SIZE)
    rear = LongState(np.zeros(3), np.full(3, 10.0), P, SIZE)
    r = erss.merge_ahead_noncoop(ego, rear, 2.0, 40.0)
    assert r.speed_mps.shape == (3,)
    assert list(r.holds) == [False, True, True]


def test_ctg_spacing() -> None:
    assert float(erss_coop.ctg_spacing_m(20.0, 0.6, 2.0, 4.0, 5.0)) == pytest.approx(18.5)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"time_gap_s": -1.0}, "PlatoonSpacing.time_gap_s"),
        ({"d_min_m": float("nan")}, "PlatoonSpacing.d_min_m"),
    ],
)
def test_spacing_validation(kwargs: dict[str, float], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        PlatoonSpacing(**kwargs)


def test_state_and_time_validation() -> None:
    with pytest.raises(ValueError, match=r"LongState\.v_mps"):
        LongState(0.0, -1.0)
    with pytest.raises(ValueError, match="rho_lc_s"):
        erss.merge_ahead_noncoop(veh(0, 1), veh(0, 1), rho_lc_s=-1.0)


def test_merge_behind_coop_holding_speed_is_the_worst_case() -> None:
    # ego holds 20 m/s for rho_ct = 1: travels 20 and D uses 20 m/s -> a higher v_o*
    braking = erss_coop.merge_behind_coop(veh(0.0, 20.0), veh(40.0, 16.0), 1.0, 40.0)
    holding = erss_coop.merge_behind_coop(
        veh(0.0, 20.0), veh(40.0, 16.0), 1.0, 40.0, ego_brakes=False
    )
    assert float(holding.speed_mps) > float(braking.speed_mps)
    # 20 <= 40 + (16 + v)/2 - D(20, v), D(20, v) = 4 + 21 + 60.5 - v^2/16
    # -> v^2/16 + v/2 - 57.5 >= 0 -> v = -4 + sqrt(16 + 920)
    assert float(holding.speed_mps) == pytest.approx(-4.0 + np.sqrt(936.0), abs=1e-9)


def test_coop_brake_target_at_cp_closed_form() -> None:
    # ego at 40 m, 20 m/s; partner at 0 m, 20 m/s, brakes at 4 m/s^2; CP at 95 m in 3 s.
    # without braking: x = 60, D(20, 20) = 4 + 21 + 22^2/8 - 25 = 60.5 -> 120.5 > 95
    ego = veh(40.0, 20.0)
    r = erss_coop.coop_brake_target_at_cp(ego, veh(0.0, 20.0), 95.0, 3.0)
    assert bool(r.feasible) and not bool(r.holds)
    v = float(r.speed_mps)
    t_b = (20.0 - v) / 4.0  # brake at 4 m/s^2 to v*, then hold it
    x = 20.0 * min(3.0, t_b) - 2.0 * min(3.0, t_b) ** 2 + v * max(3.0 - t_b, 0.0)
    assert x + d_long(v, 20.0) == pytest.approx(95.0, abs=1e-6)  # on the boundary
    assert 0.0 < v < 20.0
    # far enough behind: no braking needed
    assert bool(erss_coop.coop_brake_target_at_cp(ego, veh(-60.0, 20.0), 95.0, 3.0).holds)
    # a partner already close to the CP cannot stop in time
    assert not bool(erss_coop.coop_brake_target_at_cp(ego, veh(90.0, 20.0), 95.0, 3.0).feasible)


def test_coop_brake_target_at_cp_uses_the_speed_the_partner_has_at_the_cp() -> None:
    # merge-dense seed 9: the partner 8.6 m behind at 25 m/s, the ego at 18 m/s, CP in 3 s.
    # At a_brake^min = 4 the partner cannot get down to a low v* by the CP; D_long must be
    # taken at its speed there (the old check used v* and let the ego cut in: a collision).
    ego = veh(0.0, 18.0)
    partner = veh(-8.6, 25.0)
    p_c, t_cp = 54.0, 3.0
    r = erss_coop.coop_brake_target_at_cp(ego, partner, p_c, t_cp)
    v_cp_floor = 25.0 - 4.0 * t_cp  # 13 m/s: the lowest speed it can have at the CP
    x_floor = -8.6 + 25.0 * t_cp - 2.0 * t_cp**2  # 48.4 m
    assert x_floor + d_long(v_cp_floor, 18.0) > p_c  # even full braking is not enough
    assert not bool(r.feasible)


@settings(max_examples=300, deadline=None)
@given(
    gap=st.floats(-60.0, 5.0),
    v_e=st.floats(5.0, 30.0),
    v_c=st.floats(0.5, 35.0),
    t_cp=st.floats(0.2, 6.0),
    delay=st.floats(0.0, 1.0),
)
def test_coop_brake_target_at_cp_is_safe_at_the_cp(
    gap: float, v_e: float, v_c: float, t_cp: float, delay: float
) -> None:
    """Whatever v* it returns, the partner holding its speed for ``delay`` and then braking
    at a_brake^min to v* is D_long behind the ego's CP when the ego gets there."""
    ego = veh(0.0, v_e)
    p_c = v_e * t_cp
    r = erss_coop.coop_brake_target_at_cp(ego, veh(gap, v_c), p_c, t_cp, delay_s=delay)
    if not bool(r.feasible):
        return
    v = float(r.speed_mps)
    hold = min(delay, t_cp)
    t_b = (v_c - v) / 4.0
    during = min(t_cp - hold, t_b)
    x = gap + v_c * (hold + during) - 2.0 * during**2 + v * max(t_cp - hold - t_b, 0.0)
    v_at_cp = max(v, v_c - 4.0 * (t_cp - hold))
    assert x + d_long(v_at_cp, v_e) <= p_c + 1e-3


def test_coop_brake_target_at_cp_allows_for_the_partners_reaction() -> None:
    """merge-dense seed 31: the partner 13.3 m ahead of the ego, both at ~25 m/s, CP 78.3 m
    on (P_c less the 2 m margin) in 3.18 s. Braking at once, v* = 12.9 m/s would do; but it
    started braking 0.3 s after the request (link, response delay, two control periods),
    was ~1.8 m further on at the CP and SUMO saw the two touch. With the delay no v* is
    enough: even a full a_brake^min stop leaves it short of D_long behind the CP."""
    ego = veh(0.0, 25.28)
    partner = veh(13.26, 25.08)
    p_c, t_cp, delay = 78.32, 3.18, 0.3
    at_once = erss_coop.coop_brake_target_at_cp(ego, partner, p_c, t_cp)
    assert bool(at_once.feasible) and float(at_once.speed_mps) == pytest.approx(12.856, abs=1e-3)
    late = erss_coop.coop_brake_target_at_cp(ego, partner, p_c, t_cp, delay_s=delay)
    x_floor = 13.26 + 25.08 * t_cp - 2.0 * (t_cp - delay) ** 2
    v_floor = 25.08 - 4.0 * (t_cp - delay)
    assert x_floor + d_long(v_floor, 25.28) > p_c
    assert not bool(late.feasible)
    # a partner 10 m further back can still make room, on the delayed boundary
    r = erss_coop.coop_brake_target_at_cp(ego, veh(3.26, 25.08), p_c, t_cp, delay_s=delay)
    assert bool(r.feasible)
    v = float(r.speed_mps)
    t_b = (25.08 - v) / 4.0
    during = min(t_cp - delay, t_b)
    x = 3.26 + 25.08 * (delay + during) - 2.0 * during**2 + v * max(t_cp - delay - t_b, 0.0)
    assert x + d_long(max(v, 25.08 - 4.0 * (t_cp - delay)), 25.28) == pytest.approx(p_c, abs=1e-6)
    with pytest.raises(ValueError, match="delay_s"):
        erss_coop.coop_brake_target_at_cp(ego, partner, p_c, t_cp, delay_s=-0.1)
