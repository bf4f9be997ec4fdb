"""Bicycle model and trackers: limits, consistency and a clean lane change."""

import math

import numpy as np
import pytest

from sumo_erss.planning.paths import LaneKeepPath, SigmoidPath
from sumo_erss.planning.sigmoid import Sigmoid
from sumo_erss.road.frenet import ReferenceLine
from sumo_erss.vehicle.actuator import ActuatorParams, LongMode
from sumo_erss.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from sumo_erss.vehicle.tracking import PathTracker, SpeedTracker, TrackingParams

P = BicycleParams()


def test_straight_driving_keeps_heading() -> None:
    m = BicycleModel(P)
    s = BicycleState(0.0, 0.0, 0.0, 20.0)
    for _ in range(50):
        s = m.step(s, 0.0, 0.0, 0.1)
    assert s.x_m == pytest.approx(100.0)
    assert s.y_m == pytest.approx(0.0) and s.yaw_rad == pytest.approx(0.0)


def test_steering_angle_and_rate_limits() -> None:
    m = BicycleModel(P)
    s = BicycleState(0.0, 0.0, 0.0, 20.0)
    s1 = m.step(s, math.radians(45.0), 0.0, 0.1)
    assert s1.steer_rad == pytest.approx(P.max_steer_rate_radps * 0.1)
    for _ in range(30):
        s1 = m.step(s1, math.radians(45.0), 0.0, 0.1)
    assert s1.steer_rad == pytest.approx(P.max_steer_rad)


def test_steady_state_cornering_matches_linear_theory() -> None:
    """Constant steer at 20 m/s: yaw rate -> v delta / (L + K_us v^2)."""
    m = BicycleModel(P)
    delta = math.radians(1.0)
    s = BicycleState(0.0, 0.0, 0.0, 20.0, steer_rad=delta)
    for _ in range(100):
        s = m.step(s, delta, 0.0, 0.1)
    k_us = (
        P.mass_kg / P.wheelbase_m * (P.lr_m / P.cornering_front_npr - P.lf_m / P.cornering_rear_npr)
    )
    v = s.vx_mps
    assert s.yaw_rate_radps == pytest.approx(v * delta / (P.wheelbase_m + k_us * v**2), rel=0.02)


def test_low_speed_is_kinematic() -> None:
    m = BicycleModel(P)
    delta = math.radians(8.0)
    s = BicycleState(0.0, 0.0, 0.0, 2.0, steer_rad=delta)
    for _ in range(20):
        s = m.step(s, delta, 0.0, 0.1)
    beta = math.atan(P.lr_m * math.tan(delta) / P.wheelbase_m)
    assert s.yaw_rate_radps == pytest.approx(2.0 * math.cos(beta) * math.tan(delta) / 2.8, rel=0.05)


def test_no_reversing_under_braking() -> None:
    m = BicycleModel(P)
    s = BicycleState(0.0, 0.0, 0.0, 1.0)
    for _ in range(20):
        s = m.step(s, 0.0, -8.0, 0.1)
    assert s.vx_mps == 0.0


def _drive(path, v0: float, seconds: float, ref: ReferenceLine, d0: float = 0.0):  # type: ignore[no-untyped-def]
    model = BicycleModel(P)
    tracker = PathTracker(ref, P, TrackingParams())
    x, y = ref.to_xy(0.0, d0)
    st = BicycleState(float(x), float(y), float(ref.heading_at(0.0)), v0)
    out = []
    for _ in range(int(seconds / 0.1)):
        st = model.step(st, tracker.steer(st, path), 0.0, 0.1)
        s, d = ref.to_frenet(st.x_m, st.y_m)
        out.append((float(s), float(d), st.steer_rad, st.sideslip_rad))
    return np.array(out)


def test_sigmoid_lane_change_without_oscillation() -> None:
    ref = ReferenceLine.from_points([[0.0, 0.0], [1000.0, 0.0]])
    path = SigmoidPath(Sigmoid(width_m=3.5, slope_1pm=0.1, center_m=120.0, bias_m=0.0))
    hist = _drive(path, 25.0, 16.0, ref)
    d = hist[:, 1]
    err = d - np.array([path.d(s) for s in hist[:, 0]])
    assert np.max(np.abs(err)) < 0.15  # follows the sigmoid closely
    assert np.max(d) - 3.5 < 0.1  # overshoot below the PO threshold
    assert np.max(np.abs(np.degrees(hist[:, 2]))) <= 10.0
    assert np.max(np.abs(hist[:, 3])) < 0.02
    v_lat = np.diff(d) / 0.1
    signs = np.sign(v_lat[np.abs(v_lat) > 0.05])
    assert np.count_nonzero(np.diff(signs)) <= 1


def test_curved_lane_keeping() -> None:
    th = np.linspace(-np.pi / 2, 0.0, 200)
    ref = ReferenceLine.from_points(np.column_stack([300 * np.cos(th), 300 * (np.sin(th) + 1)]))
    hist = _drive(LaneKeepPath(0.0), 20.0, 20.0, ref, d0=0.5)
    assert np.max(np.abs(hist[-50:, 1])) < 0.05


def test_speed_tracker_limits() -> None:
    fast = ActuatorParams(comfort_jerk_mps3=100.0, comfort_jerk_low_speed_mps3=100.0,
                          brake_jerk_mps3=100.0)  # fmt: skip
    t = SpeedTracker(TrackingParams(accel_limit_mps2=2.0, brake_limit_mps2=4.0), fast, 3.0)
    assert t.accel(10.0, 30.0, 0.0, 0.1)[0] == 2.0
    assert t.accel(30.0, 10.0, 0.0, 0.1) == (-4.0, LongMode.URGENT)
    assert t.accel(20.0, 20.0, 0.0, 0.1) == (0.0, LongMode.COMFORT)
    slow = SpeedTracker(TrackingParams(), ActuatorParams(), 3.0)
    assert slow.accel(12.5, 30.0, 0.0, 0.1)[0] == pytest.approx(0.5 * 0.1 * (2.5 + 5.0))
