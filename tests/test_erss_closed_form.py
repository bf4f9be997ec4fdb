"""The closed-form thresholds of ineq_1 / ineq_2 agree with a brute-force bisection."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.safety import erss
from sumo_erss.safety.erss import LongState, boundary
from sumo_erss.safety.params import RssParams, VehicleSize
from sumo_erss.safety.rss import safe_longitudinal_distance

V_MAX = 40.0


@st.composite
def params(draw: st.DrawFn) -> RssParams:
    b = draw(st.floats(2.0, 7.0))
    return RssParams(
        response_time_s=draw(st.floats(0.0, 2.0)),
        comm_delay_s=draw(st.floats(0.0, 0.3)),
        accel_max_mps2=draw(st.floats(0.0, 4.0)),
        brake_min_mps2=b,
        brake_max_mps2=b + draw(st.floats(0.0, 4.0)),
    )


def d(v_r, v_f, rear: LongState, front: LongState):  # type: ignore[no-untyped-def]
    return safe_longitudinal_distance(
        v_r, v_f, rear.params, front.params, rear.size.length_m, front.size.length_m
    )


@settings(max_examples=300)
@given(
    st.floats(-150, 150),
    st.floats(0, 35),
    st.floats(0, 35),
    params(),
    params(),
    st.floats(0.0, 8.0),
    st.floats(3, 18),
)
def test_ineq_1_closed_form(dx, v_e, v_o, pe, po, rho_lc, length) -> None:  # type: ignore[no-untyped-def]
    ego = LongState(dx, v_e, pe, VehicleSize(4.8, 1.8))
    rear = LongState(0.0, v_o, po, VehicleSize(length, 2.5))
    h = 0.5 * rho_lc
    v_w = v_o + po.accel_max_mps2 * h
    pos = v_o * h + po.accel_max_mps2 * rho_lc**2 / 8

    def g(v):  # type: ignore[no-untyped-def]
        return dx + v * h - d(v_w, v, rear, ego) - pos

    ref, ref_ok = boundary(g, 0.0, V_MAX, increasing=True)
    r = erss.merge_ahead_noncoop(ego, rear, rho_lc, V_MAX)
    assert bool(r.feasible) == bool(ref_ok)
    if ref_ok:
        assert abs(float(r.speed_mps) - float(ref)) < 1e-6
    assert bool(r.holds) == bool(g(np.float64(v_e)) >= 0.0)


@settings(max_examples=300)
@given(
    st.floats(-150, 150),
    st.floats(0, 35),
    st.floats(0, 35),
    params(),
    params(),
    st.floats(0.0, 8.0),
    st.floats(3, 18),
)
def test_ineq_2_closed_form(dx, v_e, v_f, pe, pf, rho_lc, length) -> None:  # type: ignore[no-untyped-def]
    ego = LongState(0.0, v_e, pe, VehicleSize(4.8, 1.8))
    front = LongState(dx, v_f, pf, VehicleSize(length, 2.5))

    def g(v):  # type: ignore[no-untyped-def]
        return dx + v_f * rho_lc - d(v, v_f, ego, front) - v * rho_lc

    ref, ref_ok = boundary(g, 0.0, V_MAX, increasing=False)
    r = erss.merge_behind_noncoop(ego, front, rho_lc, V_MAX)
    assert bool(r.feasible) == bool(ref_ok)
    if ref_ok:
        assert abs(float(r.speed_mps) - float(ref)) < 1e-6
    assert bool(r.holds) == bool(g(np.float64(v_e)) >= 0.0)
