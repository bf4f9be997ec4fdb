"""Frenet reference line on straight and curved polylines."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from sumo_erss.road.frenet import ReferenceLine


def test_straight_line_round_trip() -> None:
    ref = ReferenceLine.from_points([[0.0, 0.0], [100.0, 0.0]])
    s, d = ref.to_frenet([10.0, 50.0], [2.0, -3.5])
    np.testing.assert_allclose(s, [10.0, 50.0])
    np.testing.assert_allclose(d, [2.0, -3.5])  # left is positive
    x, y = ref.to_xy(s, d)
    np.testing.assert_allclose(x, [10.0, 50.0], atol=1e-9)
    np.testing.assert_allclose(y, [2.0, -3.5], atol=1e-9)
    assert ref.length_m == pytest.approx(100.0)
    assert float(ref.curvature_at(50.0)) == pytest.approx(0.0)


def arc(radius: float, angle: float, n: int = 60) -> np.ndarray:
    th = np.linspace(-np.pi / 2, -np.pi / 2 + angle, n)
    return np.column_stack([radius * np.cos(th), radius * (np.sin(th) + 1.0)])


def test_curved_line_heading_and_curvature() -> None:
    ref = ReferenceLine.from_points(arc(200.0, np.pi / 2), spacing_m=0.5)
    assert ref.length_m == pytest.approx(200.0 * np.pi / 2, rel=1e-3)
    mid = ref.length_m / 2
    assert float(ref.curvature_at(mid)) == pytest.approx(1 / 200.0, rel=0.02)
    assert float(ref.heading_at(mid)) == pytest.approx(np.pi / 4, abs=2e-3)


@given(st.floats(20.0, 280.0), st.floats(-8.0, 8.0))
def test_curved_round_trip(s0: float, d0: float) -> None:  # type: ignore[no-untyped-def]
    ref = ReferenceLine.from_points(arc(200.0, np.pi / 2, 200), spacing_m=0.5)
    x, y = ref.to_xy(s0, d0)
    # the exact point on the circle
    th = -np.pi / 2 + s0 / 200.0
    r = 200.0 - d0  # left of a counter-clockwise arc is toward the centre
    assert float(x) == pytest.approx(r * np.cos(th), abs=0.05)
    assert float(y) == pytest.approx(r * np.sin(th) + 200.0, abs=0.05)
    s, d = ref.to_frenet(x, y)
    assert float(s) == pytest.approx(s0, abs=0.05)
    assert float(d) == pytest.approx(d0, abs=0.02)


def test_extrapolates_beyond_ends() -> None:
    ref = ReferenceLine.from_points([[0.0, 0.0], [10.0, 0.0], [20.0, 0.0]])
    s, d = ref.to_frenet([-5.0, 25.0], [1.0, -1.0])
    np.testing.assert_allclose(s, [-5.0, 25.0])
    np.testing.assert_allclose(d, [1.0, -1.0])


def test_bad_points() -> None:
    with pytest.raises(ValueError, match="ReferenceLine.points"):
        ReferenceLine.from_points([[0.0, 0.0]])
    with pytest.raises(ValueError, match="coincide"):
        ReferenceLine.from_points([[1.0, 1.0], [1.0, 1.0]])
