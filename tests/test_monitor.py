"""Monitor geometry: oriented-box overlap, gaps, TTC and RSS margins; collision events."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.safety.params import RssParams
from sumo_erss.safety.rss import safe_longitudinal_distance
from sumo_erss.sim.monitor import Box, CollisionLog, boxes_overlap, measure


def test_aligned_boxes() -> None:
    a = Box(0.0, 0.0, 0.0, 4.8, 1.8)
    assert boxes_overlap(a, Box(4.0, 0.0, 0.0, 4.8, 1.8))
    assert not boxes_overlap(a, Box(5.0, 0.0, 0.0, 4.8, 1.8))
    assert boxes_overlap(a, Box(0.0, 1.7, 0.0, 4.8, 1.8))
    assert not boxes_overlap(a, Box(0.0, 1.9, 0.0, 4.8, 1.8))


def test_rotated_box_corner() -> None:
    a = Box(0.0, 0.0, 0.0, 4.0, 2.0)
    # a box turned 45 deg whose corner pokes into a's front
    c = math.sqrt(2.0)
    assert boxes_overlap(a, Box(2.0 + c - 0.1, 0.0, math.pi / 4, 2.0, 2.0))
    assert not boxes_overlap(a, Box(2.0 + c + 0.1, 0.0, math.pi / 4, 2.0, 2.0))


@given(st.floats(-10, 10), st.floats(-5, 5), st.floats(-math.pi, math.pi))
def test_overlap_is_symmetric(dx: float, dy: float, yaw: float) -> None:
    a = Box(0.0, 0.0, 0.3, 4.8, 1.8)
    b = Box(dx, dy, yaw, 16.5, 2.55)
    assert boxes_overlap(a, b) == boxes_overlap(b, a)


def test_measure_gap_ttc_margin() -> None:
    p = RssParams()
    m = measure(0.0, 25.0, 4.8, 50.0, 20.0, 4.8, p, "front")
    assert m.gap_m == pytest.approx(45.2)
    assert m.ttc_s == pytest.approx(45.2 / 5.0)
    assert m.rss_margin_m == pytest.approx(
        50.0 - float(safe_longitudinal_distance(25, 20, p, p, 4.8, 4.8))
    )
    assert math.isinf(measure(0.0, 20.0, 4.8, 50.0, 25.0, 4.8, p, "x").ttc_s)


def test_collision_log_counts_contacts_not_steps() -> None:
    log = CollisionLog()
    for t in (1.0, 1.1, 1.2):
        log.update(t, {("a", "ego")}, "geom")
    log.update(1.3, set(), "geom")
    log.update(1.4, {("a", "ego"), ("b", "ego")}, "geom")
    assert log.count == 3
    assert [e["t"] for e in log.events] == [1.0, 1.4, 1.4]


@settings(max_examples=500, deadline=None)
@given(
    st.floats(0.0, 2000.0), st.floats(0.0, 60.0), st.floats(2.0, 20.0),
    st.floats(-50.0, 300.0), st.floats(0.0, 60.0), st.floats(2.0, 20.0),
    st.sampled_from([RssParams(), RssParams(response_time_s=0.3, brake_min_mps2=3.0)]),
)  # fmt: skip
def test_measure_margin_is_lemma_1_bit_for_bit(
    rear_s: float, rear_v: float, rear_len: float, ahead: float, front_v: float,
    front_len: float, rss: RssParams,
) -> None:  # fmt: skip
    """The history's RSS margin (computed in floats) is the centre gap minus Lemma 1's
    distance from safety/rss.py, exactly."""
    m = measure(rear_s, rear_v, rear_len, rear_s + ahead, front_v, front_len, rss, "f")
    d = float(safe_longitudinal_distance(rear_v, front_v, rss, rss, rear_len, front_len))
    assert m.rss_margin_m == (rear_s + ahead) - rear_s - d
