"""The ego car's longitudinal response: jerk limits, actuator lag, standstill, and the
RSS response-time budget that covers them (docs/vehicle.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from sumo_erss.safety.params import RssParams
from sumo_erss.safety.rss import safe_longitudinal_distance
from sumo_erss.vehicle.actuator import ActuatorParams, LongMode
from sumo_erss.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from sumo_erss.vehicle.tracking import SpeedTracker, TrackingParams

DT = 0.1
RSS = RssParams()


def _tracker(act: ActuatorParams, brake: float = 8.0) -> SpeedTracker:
    return SpeedTracker(TrackingParams(accel_limit_mps2=2.5, brake_limit_mps2=brake), act, 3.0)


def test_the_comfort_jerk_follows_iso_15622_over_speed() -> None:
    a = ActuatorParams()
    assert [a.comfort_jerk(v) for v in (0.0, 5.0, 12.5, 20.0, 35.0)] == pytest.approx(
        [5.0, 5.0, 3.75, 2.5, 2.5]
    )


def test_no_branch_skips_the_rate_limit() -> None:
    """At the brake limit, under an RSS floor and at a stop the command still ramps (the old
    tracker jumped to the limit: 30 m/s^3 in the demo, 76 at a gentle stop)."""
    t = _tracker(ActuatorParams())
    # safety-critical target far below: urgent, ramps at the brake system's 12 m/s^3
    assert t.accel(30.0, 0.0, 0.0, DT) == (pytest.approx(-1.2), LongMode.URGENT)
    # an RSS floor of 4 m/s^2 near the target: urgent ramp too, not a jump to -4
    assert t.accel(20.0, 19.9, -1.0, DT, None, 4.0) == (pytest.approx(-2.2), LongMode.URGENT)
    # a comfortable stop at low speed: at least the 0.4 m/s^2 that ends a stop, within the
    # comfort jerk (5 m/s^3 below 5 m/s), no hard hold at the brake limit
    cmd, mode = t.accel(0.4, 0.0, 0.0, DT, 3.0)
    assert mode is LongMode.COMFORT and cmd == pytest.approx(-0.4)


def test_urgent_braking_is_released_at_the_brake_jerk() -> None:
    """After hard braking the brakes come off as fast as they went on (a comfort release
    from -8 m/s^2 would keep the car braking for 2 more seconds), then comfort again."""
    t = _tracker(ActuatorParams())
    assert t.accel(12.0, 15.0, -8.0, DT) == (pytest.approx(-6.8), LongMode.URGENT)
    cmd, mode = t.accel(12.0, 15.0, -2.0, DT)
    assert mode is LongMode.COMFORT and cmd == pytest.approx(-2.0 + 0.1 * (5.0 - 7.0 / 6.0))


def test_the_car_follows_the_command_through_a_first_order_lag() -> None:
    m = BicycleModel(BicycleParams(), 0.02, lag_s=0.3)
    s = BicycleState(0.0, 0.0, 0.0, 20.0)
    for _ in range(3):  # 0.3 s: one time constant
        s = m.step(s, 0.0, 1.0, DT)
    assert s.accel_mps2 == pytest.approx(1.0 - math.exp(-1.0), rel=1e-9)


def test_acceleration_is_zero_at_standstill() -> None:
    m = BicycleModel(BicycleParams(), 0.02, lag_s=0.3)
    s = BicycleState(0.0, 0.0, 0.0, 0.3, accel_mps2=-3.0)
    for _ in range(5):
        s = m.step(s, 0.0, -3.0, DT)
    assert s.vx_mps == 0.0 and s.accel_mps2 == 0.0
    s = m.step(s, 0.0, 1.0, DT)  # driving off: the lag starts from 0
    assert 0.0 < s.accel_mps2 < 1.0 and s.vx_mps > 0.0


def _proper_response_distance(v0: float, a0: float, lag_s: float, delay_steps: int) -> float:
    """Distance from the moment the danger appears until standstill: the old command a0
    stays for ``delay_steps`` control periods, then the RSS floor a_brake^min applies.
    The car brakes no harder than a_brake^min (the weakest car Lemma 1 allows)."""
    t = _tracker(ActuatorParams(), brake=RSS.brake_min_mps2)  # the lag is the car's
    m = BicycleModel(BicycleParams(), 0.02, lag_s)
    s = BicycleState(0.0, 0.0, 0.0, v0, accel_mps2=a0)
    cmd = a0
    for k in range(2000):
        if s.vx_mps <= 0.0:
            break
        if k >= delay_steps:
            cmd, _ = t.accel(s.vx_mps, 0.0, cmd, DT, None, RSS.brake_min_mps2)
        s = m.step(s, 0.0, cmd, DT)
    return s.x_m


@settings(max_examples=150, deadline=None)
@given(
    v0=st.floats(0.5, 40.0),
    a0=st.floats(-4.0, 2.5),
    lag_s=st.floats(0.0, 0.5),
)
def test_a_proper_response_stops_within_what_lemma_1_assumes(
    v0: float, a0: float, lag_s: float
) -> None:
    """Lemma 1 lets the rear car accelerate at a_accel^max for rho, then brake at
    a_brake^min. The real car (its command kept for one control period, then ramped at the
    brake jerk, through a lag of up to 0.5 s) stops no later: the response time rho = 0.83 s
    covers the detection delay, the ramp and the lag."""
    lemma_1 = float(safe_longitudinal_distance(v0, 0.0, RSS, RSS))
    assert _proper_response_distance(v0, a0, lag_s, delay_steps=1) <= lemma_1 + 1e-6


def test_the_budget_is_not_free() -> None:
    """The check above can fail: a car with a 1 s lag overruns Lemma 1's distance."""
    lemma_1 = float(safe_longitudinal_distance(30.0, 0.0, RSS, RSS))
    assert _proper_response_distance(30.0, 2.5, 1.0, delay_steps=1) > lemma_1


@settings(max_examples=60, deadline=None)
@given(targets=st.lists(st.floats(0.0, 35.0), min_size=2, max_size=8), v0=st.floats(0.0, 35.0))
@example(targets=[0.8125, 0.0], v0=0.0)  # a creep then a stop: the last step is 4.004 m/s^3
def test_comfort_driving_keeps_the_car_within_the_comfort_jerk(
    targets: list[float], v0: float
) -> None:
    """Comfort targets held 2 s each: the car's acceleration (after the lag) changes at
    most at the comfort jerk of its speed at that step (2.5 m/s^3 at speed, not just the
    5 m/s^3 low-speed bound); the stop's last step to 0 is within the low-speed one."""
    act = ActuatorParams()
    t = _tracker(act)
    m = BicycleModel(BicycleParams(), 0.02, act.lag_s)
    s = BicycleState(0.0, 0.0, 0.0, v0)
    cmd = 0.0
    for target in targets:
        for _ in range(20):
            cmd, _ = t.accel(s.vx_mps, target, cmd, DT, 3.0)
            before = s
            s = m.step(s, 0.0, cmd, DT)
            jerk = abs(s.accel_mps2 - before.accel_mps2) / DT
            if s.vx_mps == 0.0:  # stopped in this step: the brakes hold, accel to 0
                assert jerk <= act.comfort_jerk_low_speed_mps3 + 1e-9
                continue
            lowest = min(before.vx_mps, s.vx_mps)
            assert jerk <= act.comfort_jerk(lowest) + 0.05, (before, s)


def test_a_stop_from_creep_speed_ends_and_does_not_creep_for_seconds() -> None:
    """From 1 m/s with target 0 the car stands within 2.5 s and 1.2 m (the proportional
    law alone took 11 s to reach 0), and the last step to standstill stays within the
    comfort jerk."""
    act = ActuatorParams()
    t = _tracker(act)
    m = BicycleModel(BicycleParams(), 0.02, act.lag_s)
    s = BicycleState(0.0, 0.0, 0.0, 1.0)
    cmd, accel, k = 0.0, [0.0], 0
    while s.vx_mps > 0.0 and k < 300:
        cmd, _ = t.accel(s.vx_mps, 0.0, cmd, DT, 3.0)
        s = m.step(s, 0.0, cmd, DT)
        accel.append(s.accel_mps2)
        k += 1
    assert k * DT <= 2.5 and s.x_m <= 1.2
    assert float(np.max(np.abs(np.diff(accel)))) / DT <= act.comfort_jerk_low_speed_mps3 + 1e-9
