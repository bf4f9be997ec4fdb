"""Hypothesis properties of Lemma 1 and Lemma 2."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.safety.params import RssParams
from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance

speed = st.floats(0.0, 50.0)
lat_speed = st.floats(-3.0, 3.0)
length = st.floats(0.5, 20.0)
time = st.floats(0.0, 2.0)


@st.composite
def params(draw: st.DrawFn) -> RssParams:
    b_min = draw(st.floats(1.0, 8.0))
    return RssParams(
        response_time_s=draw(time),
        comm_delay_s=draw(st.floats(0.0, 0.5)),
        accel_max_mps2=draw(st.floats(0.0, 5.0)),
        brake_min_mps2=b_min,
        brake_max_mps2=b_min + draw(st.floats(0.0, 5.0)),
        lat_accel_max_mps2=draw(st.floats(0.0, 1.0)),
        lat_brake_min_mps2=draw(st.floats(0.2, 3.0)),
        lateral_margin_m=draw(st.floats(0.0, 1.0)),
    )


@given(speed, speed, params(), params(), length, length)
def test_long_at_least_half_lengths(v_r, v_f, rear, front, l_r, l_f) -> None:  # type: ignore[no-untyped-def]
    assert float(safe_longitudinal_distance(v_r, v_f, rear, front, l_r, l_f)) >= (l_r + l_f) / 2


@given(speed, speed, st.floats(0.0, 10.0), params(), params())
def test_long_monotone_in_speeds(v_r, v_f, dv, rear, front) -> None:  # type: ignore[no-untyped-def]
    base = float(safe_longitudinal_distance(v_r, v_f, rear, front, 4.0, 4.0))
    assert float(safe_longitudinal_distance(v_r + dv, v_f, rear, front, 4.0, 4.0)) >= base
    assert float(safe_longitudinal_distance(v_r, v_f + dv, rear, front, 4.0, 4.0)) <= base


@given(speed, speed, st.floats(0.0, 1.0), params(), params())
@settings(max_examples=200)
def test_long_monotone_in_response_time_and_delay(v_r, v_f, dt, rear, front) -> None:  # type: ignore[no-untyped-def]
    base = float(safe_longitudinal_distance(v_r, v_f, rear, front))
    slower = rear.with_(response_time_s=rear.response_time_s + dt)
    delayed = rear.with_(comm_delay_s=rear.comm_delay_s + dt)
    assert float(safe_longitudinal_distance(v_r, v_f, slower, front)) >= base
    assert float(safe_longitudinal_distance(v_r, v_f, delayed, front)) >= base


@given(lat_speed, lat_speed, params(), params(), st.floats(1.0, 3.0), st.floats(1.0, 3.0))
def test_lat_symmetric_under_mirroring(v_l, v_r, a, b, w_a, w_b) -> None:  # type: ignore[no-untyped-def]
    """Mirror the scene: the right vehicle becomes the left one; the frame's
    positive direction flips with it, so both lateral speeds change sign."""
    direct = float(safe_lateral_distance(v_l, v_r, a, b, w_a, w_b))
    mirrored = float(safe_lateral_distance(-v_r, -v_l, b, a, w_b, w_a))
    assert abs(direct - mirrored) <= 1e-9 * max(1.0, direct)


@given(lat_speed, lat_speed, params(), params())
def test_lat_at_least_half_widths_and_margin(v_l, v_r, a, b) -> None:  # type: ignore[no-untyped-def]
    d = float(safe_lateral_distance(v_l, v_r, a, b, 1.8, 2.5))
    assert d >= 0.5 * (1.8 + 2.5) + max(a.lateral_margin_m, b.lateral_margin_m) - 1e-12


@given(lat_speed, lat_speed, st.floats(0.0, 2.0), params(), params())
def test_lat_grows_when_vehicles_approach_faster(v_l, v_r, dv, a, b) -> None:  # type: ignore[no-untyped-def]
    base = float(safe_lateral_distance(v_l, v_r, a, b))
    assert float(safe_lateral_distance(v_l + dv, v_r, a, b)) >= base - 1e-12
    assert float(safe_lateral_distance(v_l, v_r - dv, a, b)) >= base - 1e-12


def test_classic_rss_when_delay_and_sizes_are_zero() -> None:
    p = RssParams(response_time_s=0.5, comm_delay_s=0.0, lateral_margin_m=0.0)
    # two vehicles drifting toward each other at 0.5 m/s each
    rho, a, b = 0.5, 0.2, 0.8
    one = (0.5 + (0.5 + a * rho)) / 2 * rho + (0.5 + a * rho) ** 2 / (2 * b)
    assert float(safe_lateral_distance(0.5, -0.5, p, p)) == 2 * one


@settings(max_examples=300, deadline=None)
@given(
    gap=st.floats(0.0, 400.0),
    v_front=st.floats(0.0, 50.0),
    rho=st.floats(0.0, 2.0),
    b_min=st.floats(1.0, 8.0),
    length=st.floats(0.0, 20.0),
)
def test_max_safe_rear_speed_is_the_edge_of_lemma_1(
    gap: float, v_front: float, rho: float, b_min: float, length: float
) -> None:
    from sumo_erss.safety.rss import max_safe_rear_speed

    p = RssParams(response_time_s=rho, brake_min_mps2=b_min)
    v = max_safe_rear_speed(gap, v_front, p, p, length, length)
    assert v >= 0.0
    d = float(safe_longitudinal_distance(v, v_front, p, p, length, length))
    if v > 0.0:
        assert d == pytest.approx(gap, abs=1e-6)  # on the edge: safe, and no faster is
        assert float(safe_longitudinal_distance(v + 0.01, v_front, p, p, length, length)) > gap
    else:
        assert d >= gap - 1e-9  # even standing still the gap is not RSS-safe
