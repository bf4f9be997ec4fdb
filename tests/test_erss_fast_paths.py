"""The cooperative rules' Python-float paths for one ego and one partner give, bit for
bit, what the numpy paths give for the same scalars (the planner's usual call)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.safety import erss_coop
from sumo_erss.safety.erss import LongState
from sumo_erss.safety.params import RSS_PRESETS, VehicleSize, rss_preset

presets = st.sampled_from(sorted(RSS_PRESETS))
pos = st.floats(0.0, 900.0)
speed = st.floats(0.0, 40.0)
length = st.floats(3.0, 12.0)


def _state(x: float, v: float, preset: str, length_m: float) -> LongState:
    """One vehicle; each test draws the two vehicles' presets apart, so a swap of the
    rear's and the front's parameters shows."""
    return LongState(x, v, rss_preset(preset), VehicleSize(length_m, 1.8))


def _same(a: erss_coop.RuleResult, b: erss_coop.RuleResult) -> None:
    assert float(a.speed_mps) == float(b.speed_mps)  # exactly, not approximately
    assert bool(a.feasible) == bool(b.feasible) and bool(a.holds) == bool(b.holds)
    assert a.speed_mps.shape == b.speed_mps.shape == ()


@settings(max_examples=300, deadline=None)
@given(
    presets, pos, speed, length, presets, pos, speed, length,
    st.floats(0.0, 1000.0), st.floats(0.0, 8.0), st.floats(0.0, 30.0), st.floats(0.0, 0.5),
)  # fmt: skip
def test_brake_target_float_path_is_the_numpy_path(
    preset: str, xe: float, ve: float, le: float, preset2: str, xc: float, vc: float,
    lc: float, p_c: float, t_cp: float, extra: float, delay: float,
) -> None:  # fmt: skip
    ego, coop = _state(xe, ve, preset, le), _state(xc, vc, preset2, lc)
    fast = erss_coop.coop_brake_target_at_cp(ego, coop, p_c, t_cp, extra, delay)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(erss_coop, "is_scalar_pair", lambda *s: False)
        slow = erss_coop.coop_brake_target_at_cp(ego, coop, p_c, t_cp, extra, delay)
    _same(fast, slow)


@settings(max_examples=300, deadline=None)
@given(
    presets, pos, speed, length, presets, pos, speed, length,
    st.floats(0.1, 5.0), st.floats(10.0, 45.0), st.booleans(), st.floats(0.0, 30.0),
)  # fmt: skip
def test_accelerate_target_float_path_is_the_numpy_path(
    preset: str, xe: float, ve: float, le: float, preset2: str, xc: float, vc: float,
    lc: float, rho_ct: float, v_limit: float, brakes: bool, extra: float,
) -> None:  # fmt: skip
    ego, front = _state(xe, ve, preset, le), _state(xc, vc, preset2, lc)
    fast = erss_coop.merge_behind_coop(ego, front, rho_ct, v_limit, brakes, extra)
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(erss_coop, "is_scalar_pair", lambda *s: False)
        slow = erss_coop.merge_behind_coop(ego, front, rho_ct, v_limit, brakes, extra)
    _same(fast, slow)


def _same_tuple(a: tuple[object, ...], b: tuple[object, ...]) -> None:
    import math

    for x, y in zip(a, b, strict=True):
        fx, fy = float(x), float(y)  # type: ignore[arg-type]
        assert fx == fy or (math.isnan(fx) and math.isnan(fy))


@settings(max_examples=300, deadline=None)
@given(
    presets, pos, speed, length, presets, pos, speed, length,
    st.one_of(st.just(0.0), st.floats(0.0, 8.0)), st.floats(10.0, 100.0),
)  # fmt: skip
def test_rule_speed_float_paths_are_the_numpy_paths(
    preset: str, xe: float, ve: float, le: float, preset2: str, xo: float, vo: float,
    lo: float, h: float, v_max: float,
) -> None:  # fmt: skip
    """ineq_2's maximum speed behind one vehicle and ineq_1's minimum speed ahead of one."""
    from sumo_erss.safety import erss

    ego, other = _state(xe, ve, preset, le), _state(xo, vo, preset2, lo)
    fast = (
        erss._max_rear_speed(ego, other, h, v_max),
        erss.merge_ahead_noncoop(ego, other, h, v_max),
    )
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(erss, "is_scalar_pair", lambda *s: False)
        slow = (
            erss._max_rear_speed(ego, other, h, v_max),
            erss.merge_ahead_noncoop(ego, other, h, v_max),
        )
    _same_tuple(fast[0], slow[0])
    r_f, r_s = fast[1], slow[1]
    _same_tuple((r_f.speed_mps, r_f.feasible, r_f.holds), (r_s.speed_mps, r_s.feasible, r_s.holds))


@settings(max_examples=300, deadline=None)
@given(
    presets, pos, speed, length, presets,
    st.lists(st.tuples(pos, speed, length), min_size=1, max_size=8),
    st.one_of(st.just(0.0), st.floats(0.0, 8.0)), st.floats(10.0, 100.0), st.booleans(),
)  # fmt: skip
def test_rule_speeds_per_vehicle_are_the_numpy_paths(
    preset: str, xe: float, ve: float, le: float, preset2: str,
    rows: list[tuple[float, float, float]], h: float, v_max: float, one_size: bool,
) -> None:  # fmt: skip
    """ineq_1 / ineq_2 against a column of a few vehicles, element by element in floats."""
    import numpy as np

    from sumo_erss.safety import erss

    ego = _state(xe, ve, preset, le)
    xs, vs, ls = (np.array(c) for c in zip(*rows, strict=True))
    column = LongState(
        xs, vs, rss_preset(preset2), VehicleSize(4.8, 1.8), length_m=None if one_size else ls
    )
    fast = (
        erss._max_rear_speed(ego, column, h, v_max),
        erss.merge_ahead_noncoop(ego, column, h, v_max),
    )
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(erss, "_few_rows", lambda *s: False)
        slow = (
            erss._max_rear_speed(ego, column, h, v_max),
            erss.merge_ahead_noncoop(ego, column, h, v_max),
        )
    for f, s in zip(fast[0], slow[0], strict=True):
        assert f.dtype == s.dtype and f.shape == s.shape
        assert np.array_equal(f, s, equal_nan=f.dtype.kind == "f")
    for attr in ("speed_mps", "feasible", "holds"):
        f, s = np.asarray(getattr(fast[1], attr)), np.asarray(getattr(slow[1], attr))
        assert f.shape == s.shape and np.array_equal(f, s, equal_nan=f.dtype.kind == "f")


@settings(max_examples=200, deadline=None)
@given(
    presets, pos, speed, length, presets,
    st.one_of(  # half of the columns beyond the float paths' 16 vehicles
        st.lists(st.tuples(pos, st.floats(0.0, 40.0), length, st.booleans()), min_size=1,
                 max_size=16),
        st.lists(st.tuples(pos, st.floats(0.0, 40.0), length, st.booleans()), min_size=17,
                 max_size=24),
    ),
    st.floats(0.0, 8.0),
)  # fmt: skip
def test_a_vehicles_rule_speed_does_not_depend_on_the_others(
    preset: str, xe: float, ve: float, le: float, preset2: str,
    rows: list[tuple[float, float, float, bool]], h: float,
) -> None:  # fmt: skip
    """ineq_1 / ineq_2 of each vehicle of a column are the same numbers when only some of
    the vehicles are asked, on either side of the float paths' size limit (the gap
    re-check asks each side's rule for that side's vehicles only)."""
    import numpy as np

    from sumo_erss.safety import erss

    ego = _state(xe, ve, preset, le)
    params = rss_preset(preset2)

    def column(sel: list[tuple[float, float, float, bool]]) -> LongState:
        xs, vs, ls = (np.array(c) for c in list(zip(*sel, strict=True))[:3])
        return LongState(xs, vs, params, VehicleSize(4.8, 1.8), length_m=ls)

    keep = [i for i, r in enumerate(rows) if r[3]] or [0]
    part = [rows[i] for i in keep]
    for rule in (erss.merge_ahead_noncoop, erss.merge_behind_noncoop):
        whole, some = rule(ego, column(rows), h, 30.0), rule(ego, column(part), h, 30.0)
        for attr in ("speed_mps", "feasible"):
            w = np.atleast_1d(getattr(whole, attr))[keep]
            s = np.atleast_1d(getattr(some, attr))
            assert np.array_equal(w, s, equal_nan=w.dtype.kind == "f"), (rule.__name__, attr)
