"""Lemma 1 and 2 have one definition in Python floats (``d_long_m``, ``d_lat_m``) and one
vectorised form (``safe_longitudinal_distance``, ``safe_lateral_distance``) for the
batches of the risk check and the responsibility monitor. These properties hold the two
together to a relative 1e-12 (absolute 1e-12 m near zero: the forms may round in a
different order, never differ beyond that) and both to Intel's ad-rss-lib to 1e-9 m
(docs/errata.md, errata 1 and 2), over batches of vehicles with their own parameters."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest
from adrss_ref import lat_safe_distance, long_safe_distance
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.safety.params import RssParams
from sumo_erss.safety.rss import (
    FloatArray,
    d_lat_m,
    d_long_m,
    safe_lateral_distance,
    safe_longitudinal_distance,
)

#: how far the two forms of a lemma may differ: a few roundings of a ~100 m distance
FORM_REL = 1e-12
FORM_ABS_M = 1e-12
#: how far both may be from ad-rss-lib (the project's erratum 1 / 2 bound)
ADRSS_ABS_M = 1e-9


def _flush(v: float) -> float:
    """ad-rss-lib's types reject values (and their squares) close to zero, and treat
    values below their precision as zero: the draws skip (0, 1e-3)."""
    return 0.0 if abs(v) < 1e-3 else v


def _num(lo: float, hi: float) -> st.SearchStrategy[float]:
    return st.floats(lo, hi).map(_flush)


@st.composite
def params(draw: st.DrawFn, *, delay: bool = True, margin: bool = True) -> RssParams:
    b_min = draw(_num(1.0, 8.0))
    return RssParams(
        response_time_s=draw(_num(0.0, 2.0)),
        comm_delay_s=draw(_num(0.0, 0.5)) if delay else 0.0,
        accel_max_mps2=draw(_num(0.0, 5.0)),
        brake_min_mps2=b_min,
        brake_max_mps2=b_min + draw(_num(0.0, 5.0)),
        lat_accel_max_mps2=draw(_num(0.0, 1.0)),
        lat_brake_min_mps2=draw(_num(0.2, 3.0)),
        lateral_margin_m=draw(_num(0.0, 1.0)) if margin else 0.0,
    )


@dataclass(frozen=True)
class Columns:
    """Each vehicle's RSS parameters as arrays, one entry per vehicle (an RssTerms)."""

    total_delay_s: FloatArray
    accel_max_mps2: FloatArray
    brake_min_mps2: FloatArray
    brake_max_mps2: FloatArray
    lat_accel_max_mps2: FloatArray
    lat_brake_min_mps2: FloatArray
    lateral_margin_m: FloatArray

    @staticmethod
    def of(ps: list[RssParams]) -> Columns:
        def col(name: str) -> FloatArray:
            return np.array([getattr(p, name) for p in ps], dtype=np.float64)

        return Columns(*(col(f) for f in Columns.__dataclass_fields__))


speed = st.floats(0.0, 45.0).map(_flush)
lat_speed = st.floats(-3.0, 3.0).map(_flush)
vehicle = st.tuples(params(), st.floats(0.0, 50.0), st.floats(-3.0, 3.0), st.floats(0.0, 20.0))
pairs = st.lists(st.tuples(vehicle, vehicle), min_size=1, max_size=30)


@settings(max_examples=200, deadline=None)
@given(pairs)
def test_the_vectorised_lemmas_are_the_definitions_over_a_batch(
    batch: list[tuple[tuple[RssParams, float, float, float], ...]],
) -> None:
    rear = [r for r, _ in batch]
    front = [f for _, f in batch]
    p_r, p_f = Columns.of([r[0] for r in rear]), Columns.of([f[0] for f in front])
    v_r, v_f = np.array([r[1] for r in rear]), np.array([f[1] for f in front])
    u_r, u_f = np.array([r[2] for r in rear]), np.array([f[2] for f in front])
    l_r, l_f = np.array([r[3] for r in rear]), np.array([f[3] for f in front])
    lon = safe_longitudinal_distance(v_r, v_f, p_r, p_f, l_r, l_f)
    lat = safe_lateral_distance(u_r, u_f, p_r, p_f, 0.5 * l_r, 0.5 * l_f)
    for k, ((pa, va, ua, la), (pb, vb, ub, lb)) in enumerate(batch):
        assert float(lon[k]) == pytest.approx(
            d_long_m(va, vb, pa, pb, la, lb), rel=FORM_REL, abs=FORM_ABS_M
        )
        assert float(lat[k]) == pytest.approx(
            d_lat_m(ua, ub, pa, pb, 0.5 * la, 0.5 * lb), rel=FORM_REL, abs=FORM_ABS_M
        )


@settings(max_examples=300, deadline=None)
@given(params(delay=False, margin=False), params(delay=False, margin=False),
       speed, speed, lat_speed, lat_speed)  # fmt: skip
def test_both_forms_are_ad_rss_lib(
    a: RssParams, b: RssParams, v_1: float, v_2: float, u_1: float, u_2: float
) -> None:
    """With no delay, sizes or margin both forms are ad-rss-lib's distances."""
    ref_long = long_safe_distance(
        v_1, v_2, a.response_time_s, a.accel_max_mps2, a.brake_min_mps2, b.brake_max_mps2
    )
    ref_lat = lat_safe_distance(
        u_1, u_2, a.response_time_s, b.response_time_s, a.lat_accel_max_mps2,
        a.lat_brake_min_mps2, b.lat_accel_max_mps2, b.lat_brake_min_mps2,
    )  # fmt: skip
    assert d_long_m(v_1, v_2, a, b) == pytest.approx(ref_long, abs=ADRSS_ABS_M)
    vec = safe_longitudinal_distance(np.array([v_1]), np.array([v_2]), a, b)
    assert float(vec[0]) == pytest.approx(ref_long, abs=ADRSS_ABS_M)
    assert d_lat_m(u_1, u_2, a, b) == pytest.approx(ref_lat, abs=ADRSS_ABS_M)
    vec = safe_lateral_distance(np.array([u_1]), np.array([u_2]), a, b)
    assert float(vec[0]) == pytest.approx(ref_lat, abs=ADRSS_ABS_M)


@settings(max_examples=200, deadline=None)
@given(params(), params(), speed, speed, st.floats(0.0, 20.0), st.floats(0.0, 20.0))
def test_the_delay_adds_to_the_response_time_and_the_sizes_stay_outside_the_clamp(
    a: RssParams, b: RssParams, v_r: float, v_f: float, l_r: float, l_f: float
) -> None:
    """Lemma 1 with the V2V delay is ad-rss-lib's distance for a response time rho_rt +
    rho_cd, plus the half-lengths (erratum 2)."""
    ref = long_safe_distance(
        v_r, v_f, a.total_delay_s, a.accel_max_mps2, a.brake_min_mps2, b.brake_max_mps2
    )
    assert d_long_m(v_r, v_f, a, b, l_r, l_f) == pytest.approx(
        0.5 * (l_r + l_f) + ref, abs=ADRSS_ABS_M
    )


def test_the_definitions_on_hand_worked_numbers() -> None:
    """25 m/s behind 20 m/s, rho = 1 s, a = 3.5, b_min = 4, b_max = 8:
    25 + 1.75 + 28.5^2 / 8 - 400 / 16 = 103.28125 (the paper's Lemma 1)."""
    p = RssParams(response_time_s=1.0, comm_delay_s=0.0)
    assert d_long_m(25.0, 20.0, p, p) == pytest.approx(103.28125, abs=1e-12)
    assert d_long_m(0.0, 40.0, p, p, 4.0, 6.0) == 5.0  # a faster front car: half-lengths
    # Lemma 2, both approaching at 0.5 m/s, rho = 1, a_lat = 0.2, b_lat = 0.8, mu = 0.1:
    # each (0.5 + 0.7) / 2 + 0.7^2 / 1.6 = 0.90625, plus mu
    assert d_lat_m(0.5, -0.5, p, p) == pytest.approx(2 * 0.90625 + 0.1, abs=1e-12)
