"""Lemma 1 and 2 cross-checked against Intel's ad-rss-lib (300+ seeded cases each)."""

import numpy as np
import pytest
from adrss_ref import lat_safe_distance, long_safe_distance

from sumo_erss.safety.params import RssParams
from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance

N_CASES = 400


def _params(rng: np.random.Generator, *, delay: bool, margin: bool) -> RssParams:
    b_min = rng.uniform(2.0, 7.0)
    return RssParams(
        response_time_s=rng.uniform(0.1, 2.0),
        comm_delay_s=rng.uniform(0.0, 0.3) if delay else 0.0,
        accel_max_mps2=rng.uniform(0.0, 4.0),
        brake_min_mps2=b_min,
        brake_max_mps2=b_min + rng.uniform(0.0, 4.0),
        lat_accel_max_mps2=rng.uniform(0.0, 1.0),
        lat_brake_min_mps2=rng.uniform(0.3, 2.0),
        lateral_margin_m=rng.uniform(0.0, 0.5) if margin else 0.0,
    )


def test_longitudinal_matches_ad_rss_with_zero_delay_and_sizes() -> None:
    rng = np.random.default_rng(20261213)
    worst = 0.0
    for _ in range(N_CASES):
        rear, front = (
            _params(rng, delay=False, margin=False),
            _params(rng, delay=False, margin=False),
        )
        v_r, v_f = rng.uniform(0.0, 45.0), rng.uniform(0.0, 45.0)
        ours = float(safe_longitudinal_distance(v_r, v_f, rear, front))
        ref = long_safe_distance(
            v_r,
            v_f,
            rear.response_time_s,
            rear.accel_max_mps2,
            rear.brake_min_mps2,
            front.brake_max_mps2,
        )
        worst = max(worst, abs(ours - ref))
    assert worst <= 1e-9


def test_lateral_matches_ad_rss_with_zero_delay_sizes_and_margin() -> None:
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(N_CASES):
        left, right = (
            _params(rng, delay=False, margin=False),
            _params(rng, delay=False, margin=False),
        )
        v_l, v_r = rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)
        ours = float(safe_lateral_distance(v_l, v_r, left, right))
        ref = lat_safe_distance(
            v_l,
            v_r,
            left.response_time_s,
            right.response_time_s,
            left.lat_accel_max_mps2,
            left.lat_brake_min_mps2,
            right.lat_accel_max_mps2,
            right.lat_brake_min_mps2,
        )
        worst = max(worst, abs(ours - ref))
    assert worst <= 1e-9


def test_delay_adds_to_response_time_in_ad_rss_terms() -> None:
    """With delay, Lemma 1 equals ad-rss with response time rho_rt + rho_cd, plus half-lengths."""
    rng = np.random.default_rng(11)
    for _ in range(N_CASES):
        rear, front = _params(rng, delay=True, margin=False), _params(rng, delay=True, margin=False)
        v_r, v_f = rng.uniform(0.0, 45.0), rng.uniform(0.0, 45.0)
        l_r, l_f = rng.uniform(3.0, 18.0), rng.uniform(3.0, 18.0)
        ours = float(safe_longitudinal_distance(v_r, v_f, rear, front, l_r, l_f))
        ref = long_safe_distance(
            v_r,
            v_f,
            rear.total_delay_s,
            rear.accel_max_mps2,
            rear.brake_min_mps2,
            front.brake_max_mps2,
        )
        assert ours == pytest.approx(0.5 * (l_r + l_f) + ref, abs=1e-9)


def _closed_form_long(
    v_r: float, v_f: float, rear: RssParams, front: RssParams, l_r: float, l_f: float
) -> float:
    rho = rear.response_time_s + rear.comm_delay_s
    a = rear.accel_max_mps2
    kin = (
        v_r * rho
        + 0.5 * a * rho**2
        + (v_r + a * rho) ** 2 / (2 * rear.brake_min_mps2)
        - v_f**2 / (2 * front.brake_max_mps2)
    )
    return (l_r + l_f) / 2 + max(kin, 0.0)


def _closed_form_lat(
    v1: float, v2: float, left: RssParams, right: RssParams, w1: float, w2: float
) -> float:
    r1 = left.response_time_s + left.comm_delay_s
    r2 = right.response_time_s + right.comm_delay_s
    v1r = v1 + left.lat_accel_max_mps2 * r1
    v2r = v2 - right.lat_accel_max_mps2 * r2
    left_term = (v1 + v1r) / 2 * r1 + (v1r**2 / (2 * left.lat_brake_min_mps2) if v1r > 0 else 0.0)
    right_term = (v2 + v2r) / 2 * r2 - (v2r**2 / (2 * right.lat_brake_min_mps2) if v2r < 0 else 0.0)
    mu = max(left.lateral_margin_m, right.lateral_margin_m)
    return (w1 + w2) / 2 + mu + max(left_term - right_term, 0.0)


def test_sizes_delay_and_margin_match_errata_closed_form() -> None:
    rng = np.random.default_rng(3)
    for _ in range(N_CASES):
        a, b = _params(rng, delay=True, margin=True), _params(rng, delay=True, margin=True)
        v1, v2 = rng.uniform(0.0, 45.0), rng.uniform(0.0, 45.0)
        l1, l2 = rng.uniform(3.0, 18.0), rng.uniform(3.0, 18.0)
        assert float(safe_longitudinal_distance(v1, v2, a, b, l1, l2)) == pytest.approx(
            _closed_form_long(v1, v2, a, b, l1, l2), abs=1e-9
        )
        u1, u2 = rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)
        w1, w2 = rng.uniform(1.5, 2.6), rng.uniform(1.5, 2.6)
        assert float(safe_lateral_distance(u1, u2, a, b, w1, w2)) == pytest.approx(
            _closed_form_lat(u1, u2, a, b, w1, w2), abs=1e-9
        )


def test_vectorised_equals_scalar_loop() -> None:
    rng = np.random.default_rng(5)
    p, q = RssParams(), RssParams(response_time_s=1.2)
    v_r, v_f = rng.uniform(0, 40, 1000), rng.uniform(0, 40, 1000)
    vec = safe_longitudinal_distance(v_r, v_f, p, q, 4.8, 12.0)
    loop = [
        float(safe_longitudinal_distance(a, b, p, q, 4.8, 12.0))
        for a, b in zip(v_r, v_f, strict=True)
    ]
    np.testing.assert_allclose(vec, loop, rtol=0, atol=0)
    assert vec.shape == (1000,)


def test_hand_worked_lemma1() -> None:
    """25 m/s behind 20 m/s, rho = 1 s, a = 3.5, b_min = 4, b_max = 8."""
    p = RssParams(response_time_s=1.0, comm_delay_s=0.0)
    # 25 + 1.75 + 28.5^2/8 - 400/16 = 103.28125
    assert float(safe_longitudinal_distance(25.0, 20.0, p, p)) == pytest.approx(103.28125)
    # front much faster: clamp -> only half-lengths remain
    assert float(safe_longitudinal_distance(0.0, 40.0, p, p, 4.0, 6.0)) == pytest.approx(5.0)
