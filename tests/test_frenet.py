"""Frenet reference line on straight and curved polylines."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.road.frenet import HEADING_WINDOW_M, ReferenceLine, interp_one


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


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.tuples(st.floats(40.0, 170.0), st.floats(-0.08, 0.08)), min_size=2, max_size=5),
    st.floats(-math.pi, math.pi), st.sampled_from([0.5, 1.0]),
)  # fmt: skip
def test_heading_is_the_lines_own_direction_along_long_segments(
    segments: list[tuple[float, float]], start: float, spacing: float
) -> None:
    """OSM lane shapes are long straight segments that turn at their vertices (a10kw-west:
    57-164 m, up to 0.075 rad). Along a segment, away from its vertices, the heading is
    that segment's direction and the curvature 0: a heading that turned along the whole
    segment disagreed with the line d is measured against (half a vertex's turn), and a
    tracker that followed it drifted 0.5 m off the lane's centre."""
    pts, cum, heading = [(0.0, 0.0)], [0.0], start
    directions = []
    for length, turn in segments:
        heading += turn
        directions.append(heading)
        x, y = pts[-1]
        pts.append((x + length * math.cos(heading), y + length * math.sin(heading)))
        cum.append(cum[-1] + length)
    ref = ReferenceLine.from_points(pts, spacing)
    start_h = float(ref.heading[0]) - directions[0]  # the unwrapped line's 2 pi offset
    margin = HEADING_WINDOW_M + 2.0 * spacing
    for i, direction in enumerate(directions):
        s = np.linspace(cum[i] + margin, cum[i + 1] - margin, 25)
        np.testing.assert_allclose(ref.heading_at(s), direction + start_h, atol=1e-9)
        np.testing.assert_allclose(ref.curvature_at(s), 0.0, atol=1e-9)
    # the turns are kept: the heading gets from one segment's direction to the next's
    assert float(ref.heading[-1]) - float(ref.heading[0]) == pytest.approx(
        directions[-1] - directions[0], abs=1e-9
    )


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


def _road(kind: int, length_m: float, radius_m: float) -> np.ndarray:
    """A straight line, an arc, an S-curve (the shapes of merge roads), or a polyline
    with two kinks (SUMO shapes joined at an angle), ~length_m."""
    if kind == 0:
        return np.array([[0.0, 0.0], [length_m, 0.0]])
    if kind == 1:
        return arc(radius_m, length_m / radius_m, 120)
    if kind == 3:
        turn = radius_m / 2000.0 * 0.35  # 0.03 .. 0.35 rad
        third = length_m / 3.0
        c, s = np.cos(turn), np.sin(turn)
        return np.array(
            [[0.0, 0.0], [third, 0.0], [third * (1 + c), third * s],
             [third * (1 + 2 * c), third * (2 * s - 0.1)]]
        )  # fmt: skip
    half = arc(radius_m, 0.5 * length_m / radius_m, 60)
    # the second half turns the other way: the first half mirrored through its end
    end = half[-1]
    return np.vstack([half, (2.0 * end - half[::-1])[1:]])


_roads = st.builds(
    lambda kind, length, radius, spacing: ReferenceLine.from_points(
        _road(kind, length, radius), spacing_m=spacing
    ),
    st.integers(0, 3),
    st.floats(60.0, 900.0),
    st.floats(150.0, 2000.0),
    st.sampled_from([0.5, 1.0, 2.0]),
)


@settings(max_examples=600, deadline=None)
@given(_roads, st.floats(-0.2, 1.2), st.floats(-40.0, 40.0), st.integers(-40, 40))
def test_project_one_is_to_frenet_bit_for_bit(
    ref: ReferenceLine, frac: float, d0: float, off: int
) -> None:
    """A point near the road or far from it (and past its ends), hinted up to 40
    segments away from where it projects: the same s, d and segment as to_frenet. On
    the inner side of a kink, far out, the distance has two minima: there the walk's
    bound hands over to to_frenet."""
    x, y = ref.to_xy(frac * ref.length_m, d0)
    x, y = float(x), float(y)
    s_ref, d_ref = ref.to_frenet(x, y)
    s_full, d_full, k = ref.project_one(x, y)
    assert (s_full, d_full) == (float(s_ref), float(d_ref))
    s, d, k2 = ref.project_one(x, y, hint=k + off)
    assert (s, d) == (float(s_ref), float(d_ref))
    assert k2 == k


@settings(max_examples=300, deadline=None)
@given(_roads, st.floats(-50.0, 1000.0) | st.just(0.0) | st.just(float("nan")))
def test_heading_and_curvature_one_are_numpys_interp(ref: ReferenceLine, s: float) -> None:
    s_at = ref.s[min(int(abs(s)), ref.s.size - 1)] if s == s else s  # exact knots too
    for x in (s, float(s_at), ref.length_m, ref.length_m + 1.0):
        h, k = ref.heading_one(x), ref.curvature_one(x)
        h_np, k_np = float(ref.heading_at(x)), float(ref.curvature_at(x))
        assert (h == h_np or (h != h and h_np != h_np)) and (k == k_np or (k != k and k_np != k_np))


def test_interp_one_takes_numpys_nan_fallbacks() -> None:
    xp = [0.0, 1.0, 2.0]
    for fp in ([0.0, float("inf"), 1.0], [float("inf"), float("inf"), 1.0], [1.0, 2.0, 3.0]):
        for x in (0.5, 1.0, 1.5, -1.0, 3.0, 2.0):
            got, want = interp_one(x, xp, fp), float(np.interp(x, xp, fp))
            assert got == want or (got != got and want != want), (fp, x)


def test_project_one_of_a_point_that_is_not_finite_is_to_frenets() -> None:
    ref = ReferenceLine.from_points(arc(300.0, 1.0, 80), spacing_m=1.0)
    for x, y in ((float("nan"), 5.0), (10.0, float("inf"))):
        s_ref, d_ref = (float(v) for v in ref.to_frenet(x, y))
        for hint in (None, 40):
            s, d, _ = ref.project_one(x, y, hint)
            assert (s == s_ref or (s != s and s_ref != s_ref)) and (
                d == d_ref or (d != d and d_ref != d_ref)
            )


@settings(max_examples=300, deadline=None)
@given(
    st.floats(0.05, 0.35), st.floats(-15.0, 15.0), st.floats(5.0, 45.0),
    st.integers(-30, 30), st.sampled_from([0.5, 1.0]),
)  # fmt: skip
def test_project_one_on_the_inner_side_of_a_kink(
    turn: float, along: float, inward: float, off: int, spacing: float
) -> None:
    """Inside a kink, far enough out, the distance to the segments before the vertex
    and to those after it has two minima; a walk from the wrong side would stop at the
    farther one. project_one must still give to_frenet's answer."""
    c, s = math.cos(turn), math.sin(turn)
    ref = ReferenceLine.from_points([[0.0, 0.0], [300.0, 0.0], [300 + 300 * c, 300 * s]], spacing)
    # around the vertex (300, 0), toward the inside (left of both segments)
    bisector = (-math.sin(0.5 * turn), math.cos(0.5 * turn))
    x = 300.0 + along * math.cos(0.5 * turn) + inward * bisector[0]
    y = along * math.sin(0.5 * turn) + inward * bisector[1]
    s_ref, d_ref = (float(v) for v in ref.to_frenet(x, y))
    vertex_k = round(300.0 / float(ref._seg_len[0]))
    s_got, d_got, _ = ref.project_one(x, y, hint=vertex_k + off)
    assert (s_got, d_got) == (s_ref, d_ref)
