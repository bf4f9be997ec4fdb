"""Each eRSS rule against the paper's inequality, written out here with ad-rss-lib's
Lemma 1 (``tests/adrss_ref.py``, plus the half-lengths of erratum 2), not against
another implementation of the rule: the speed a rule returns satisfies its inequality
(within ``TOL_M``), a speed ``STEP_MPS`` beyond it does not, and ``holds`` is the
inequality at the current speeds. A column of vehicles gets, row by row, what each
vehicle gets alone."""

from __future__ import annotations

import numpy as np
from adrss_ref import long_safe_distance
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from sumo_erss.safety import erss, erss_coop
from sumo_erss.safety.erss import LongState
from sumo_erss.safety.params import RSS_PRESETS, RssParams, VehicleSize, rss_preset

#: a returned speed may miss its inequality by this much (the bisection's and ad-rss-lib's
#: rounding), m
TOL_M = 1e-6
#: a speed this much beyond the returned one violates the inequality by more than TOL_M
STEP_MPS = 1e-3

presets = st.sampled_from(sorted(RSS_PRESETS))
pos = st.floats(0.0, 400.0)
speed = st.floats(0.0, 40.0)
length = st.floats(3.0, 12.0)


def _d(v_r: float, v_f: float, rear: RssParams, front: RssParams, l_r: float, l_f: float) -> float:
    """Lemma 1 by ad-rss-lib (response time rho_rt + rho_cd) plus the half-lengths (a speed
    below 1e-9 m/s as 0: ad-rss-lib's types reject the square of a tinier one)."""
    v_r, v_f = (0.0 if v < 1e-9 else v for v in (v_r, v_f))
    ref = long_safe_distance(
        v_r, v_f, rear.total_delay_s, rear.accel_max_mps2, rear.brake_min_mps2,
        front.brake_max_mps2,
    )  # fmt: skip
    return 0.5 * (l_r + l_f) + ref


def _state(x: float, v: float, preset: str, length_m: float) -> LongState:
    return LongState(x, v, rss_preset(preset), VehicleSize(length_m, 1.8))


@settings(max_examples=200, deadline=None)
@given(presets, pos, speed, length, presets, pos, speed, length, st.floats(0.5, 8.0))
def test_ineq_1_the_slowest_speed_to_merge_ahead(
    pe: str, xe: float, ve: float, le: float, po: str, xo: float, vo: float, lo: float,
    rho_lc: float,
) -> None:  # fmt: skip
    """``X_o + v_o rho/2 + a_o rho^2/8 <= X + v rho/2 - D(v_o + a_o rho/2, v)``."""
    ego, rear = _state(xe, ve, pe, le), _state(xo, vo, po, lo)
    a_o, h = rear.params.accel_max_mps2, 0.5 * rho_lc

    def g(v: float) -> float:
        d = _d(vo + a_o * h, v, rear.params, ego.params, lo, le)
        return xe + v * h - d - (xo + vo * h + a_o * rho_lc**2 / 8.0)

    r = erss.merge_ahead_noncoop(ego, rear, rho_lc, 40.0)
    v = float(r.speed_mps)
    assert bool(r.holds) == (g(ve) >= 0.0) or abs(g(ve)) < TOL_M
    if bool(r.feasible):
        assert g(v) >= -TOL_M
        assert v == 0.0 or g(max(v - STEP_MPS, 0.0)) < TOL_M
    else:
        assert g(40.0) < TOL_M


@settings(max_examples=200, deadline=None)
@given(presets, pos, speed, length, presets, pos, speed, length, st.floats(0.0, 8.0))
def test_ineq_2_the_fastest_speed_to_merge_behind(
    pe: str, xe: float, ve: float, le: float, pf: str, xf: float, vf: float, lf: float,
    rho_lc: float,
) -> None:  # fmt: skip
    """``X + v rho <= X_f + v_f rho - D(v, v_f)``."""
    ego, front = _state(xe, ve, pe, le), _state(xf, vf, pf, lf)

    def g(v: float) -> float:
        return xf + vf * rho_lc - xe - v * rho_lc - _d(v, vf, ego.params, front.params, le, lf)

    r = erss.merge_behind_noncoop(ego, front, rho_lc, 40.0)
    v = float(r.speed_mps)
    assert bool(r.holds) == (g(ve) >= 0.0) or abs(g(ve)) < TOL_M
    if bool(r.feasible):
        assert g(v) >= -TOL_M
        assert v == 40.0 or g(v + STEP_MPS) < TOL_M
    else:
        assert g(0.0) < TOL_M


@settings(max_examples=100, deadline=None)
@given(presets, speed, length, presets, pos, st.floats(0.0, 200.0), length)
def test_ineq_5_the_fastest_speed_past_two_static_obstacles(
    pe: str, ve: float, le: float, po: str, x1: float, spacing: float, lo: float
) -> None:
    """``D(v, 0) <= (X_o^2 - X_o^1) / 2`` with the ego behind the second obstacle."""
    ego = _state(0.0, ve, pe, le)
    first, second = _state(x1, 0.0, po, lo), _state(x1 + spacing, 0.0, po, lo)

    def g(v: float) -> float:
        return 0.5 * spacing - _d(v, 0.0, ego.params, second.params, le, lo)

    r = erss.static_obstacles_max_speed(ego, first, second, 40.0)
    v = float(r.speed_mps)
    assert bool(r.holds) == (g(ve) >= 0.0) or abs(g(ve)) < TOL_M
    if bool(r.feasible):
        assert g(v) >= -TOL_M
        assert v == 40.0 or g(v + STEP_MPS) < TOL_M
    else:
        assert g(0.0) < TOL_M


@settings(max_examples=200, deadline=None)
@given(presets, pos, speed, length, presets, pos, speed, length, st.floats(0.2, 4.0),
       st.booleans(), st.floats(0.0, 30.0))  # fmt: skip
def test_ineq_4_the_partners_slowest_target_ahead_of_the_ego(
    pe: str, xe: float, ve: float, le: float, pf: str, xf: float, vf: float, lf: float,
    rho_ct: float, brakes: bool, extra: float,
) -> None:  # fmt: skip
    """``X + travel <= X_o + (v_o + v*)/2 rho_ct - D(v_e', v*) - extra``, the ego braking
    at a_brake^min (to a stop) or holding its speed, the partner accelerating."""
    ego, front = _state(xe, ve, pe, le), _state(xf, vf, pf, lf)
    b = ego.params.brake_min_mps2
    if brakes:
        stops = ve / b < rho_ct
        travel = ve**2 / (2 * b) if stops else ve * rho_ct - 0.5 * b * rho_ct**2
        v_after = max(ve - b * rho_ct, 0.0)
    else:
        travel, v_after = ve * rho_ct, ve

    def g(v: float) -> float:
        d = _d(v_after, v, ego.params, front.params, le, lf)
        return xf + 0.5 * (vf + v) * rho_ct - d - extra - (xe + travel)

    limit = 45.0
    r = erss_coop.merge_behind_coop(ego, front, rho_ct, limit, brakes, extra)
    v = float(r.speed_mps)
    assert bool(r.holds) == (g(vf) >= 0.0) or abs(g(vf)) < TOL_M
    reachable = min(vf + front.params.accel_max_mps2 * rho_ct, limit)
    if bool(r.feasible):
        assert g(v) >= -TOL_M and vf - 1e-12 <= v <= reachable + 1e-9
        assert v == vf or g(max(v - STEP_MPS, vf)) < TOL_M
    else:
        assert g(reachable) < TOL_M or reachable < vf


@settings(max_examples=200, deadline=None)
@given(
    presets, speed, length, presets, st.floats(-100.0, 100.0), speed, length,
    st.floats(0.0, 200.0), st.floats(0.0, 8.0), st.floats(0.0, 20.0), st.floats(0.0, 0.5),
)  # fmt: skip
def test_ineq_3_the_braking_partners_fastest_target_behind_the_cp(
    pe: str, ve: float, le: float, pc: str, xc: float, vc: float, lc: float,
    p_c: float, t_cp: float, extra: float, delay: float,
) -> None:  # fmt: skip
    """The partner holds v_c for the delay, brakes at a_brake^min to v* and holds it; at
    the CP ``X_c(t_cp) + D(v_c(t_cp), v_e) + extra <= P_c``."""
    ego, coop = _state(0.0, ve, pe, le), _state(xc, vc, pc, lc)
    b = coop.params.brake_min_mps2
    hold = min(delay, t_cp)

    def g(v: float) -> float:
        t_b = (vc - v) / b
        during = min(t_cp - hold, t_b)
        x = xc + vc * (hold + during) - 0.5 * b * during**2 + v * max(t_cp - hold - t_b, 0.0)
        v_at = max(v, vc - b * (t_cp - hold))
        return p_c - x - _d(v_at, ve, coop.params, ego.params, lc, le) - extra

    r = erss_coop.coop_brake_target_at_cp(ego, coop, p_c, t_cp, extra, delay)
    v = float(r.speed_mps)
    assert bool(r.holds) == (g(vc) >= 0.0) or abs(g(vc)) < TOL_M
    if bool(r.feasible):
        assert 0.0 <= v <= vc and g(v) >= -TOL_M
        assert v == vc or g(min(v + STEP_MPS, vc)) < TOL_M
    else:
        assert g(0.0) < TOL_M


def _column(xs: list[float], vs: list[float], ls: list[float], params: RssParams) -> LongState:
    return LongState(np.array(xs), np.array(vs), params, VehicleSize(4.8, 1.8), np.array(ls))


@settings(max_examples=100, deadline=None)
@given(
    presets, pos, speed, length, presets,
    st.lists(st.tuples(pos, speed, length), min_size=1, max_size=20), st.floats(0.0, 8.0),
)  # fmt: skip
def test_a_column_gets_what_each_vehicle_gets_alone(
    pe: str, xe: float, ve: float, le: float, po: str,
    vehicles: list[tuple[float, float, float]], h: float,
) -> None:  # fmt: skip
    """The gap search asks a rule for the whole target lane at once: each row is that
    vehicle's own answer, whatever the others are (the same definition, so exactly)."""
    ego, p = _state(xe, ve, pe, le), rss_preset(po)
    xs, vs, ls = (list(c) for c in zip(*vehicles, strict=True))
    col = _column(xs, vs, ls, p)
    for rule in (erss.merge_ahead_noncoop, erss.merge_behind_noncoop):
        whole = rule(ego, col, h, 30.0)
        assert whole.speed_mps.shape == (len(vehicles),)
        for k, (x, v, ln) in enumerate(vehicles):
            alone = rule(ego, LongState(x, v, p, VehicleSize(ln, 1.8)), h, 30.0)
            assert float(whole.speed_mps[k]) == float(alone.speed_mps)
            assert bool(whole.feasible[k]) == bool(alone.feasible)
            assert bool(whole.holds[k]) == bool(alone.holds)
    coop = erss_coop.merge_behind_coop(ego, col, 1.0, 40.0)
    alone = LongState(xs[0], vs[0], p, VehicleSize(ls[0]))
    first = erss_coop.merge_behind_coop(ego, alone, 1.0, 40.0)
    assert float(coop.speed_mps[0]) == float(first.speed_mps)


def test_an_empty_column_has_empty_answers() -> None:
    ego = LongState(0.0, 20.0)
    col = LongState(np.zeros(0), np.zeros(0))
    r = erss.merge_ahead_noncoop(ego, col, 2.0)
    assert r.speed_mps.shape == r.feasible.shape == r.holds.shape == (0,)


@settings(max_examples=100, deadline=None)
@given(st.floats(1e3, 1e300), st.floats(0.0, 1e6))
def test_the_rules_answer_for_any_finite_state(x: float, v: float) -> None:
    """Far positions and absurd speeds give answers, not an overflow error."""
    assume(np.isfinite(x + v))
    ego, other = LongState(0.0, v), LongState(x, v)
    for rule in (erss.merge_ahead_noncoop, erss.merge_behind_noncoop):
        r = rule(ego, other, 2.0)
        assert r.speed_mps.shape == ()
    assert erss_coop.coop_brake_target_at_cp(ego, other, x, 2.0).speed_mps.shape == ()
