"""Reference RSS distances from Intel's ad-rss-lib (PyPI ``ad-rss``), test-only.

ad-rss-lib's top-level ``calculateSafe*Distance`` entry points reject every
hand-built ``RelativeObjectState`` in the 5.0.0 Python binding (they return
False without a log line), so we call the library's own stated-braking-pattern
functions and combine them exactly as ``RssFormulas.cpp`` does:

* longitudinal: ``max(offset_following - stop_leading, 0)``;
* lateral: ``max(offset_left - offset_right + mu, 0)`` with the right
  vehicle's acceleration and braking negated.
"""

from __future__ import annotations

import warnings

with warnings.catch_warnings():
    warnings.simplefilter("ignore", RuntimeWarning)
    import ad_physics
    import ad_rss

_ph = ad_physics.physics
_st = ad_rss.rss.structured
_core = ad_rss.rss.core


def long_safe_distance(
    v_rear: float,
    v_front: float,
    response_time_s: float,
    accel_max: float,
    brake_min: float,
    brake_max_front: float,
    max_speed_on_acceleration: float = 100.0,
) -> float:
    offset = _ph.Distance(0.0)
    ok = _st.calculateLongitudinalDistanceOffsetAfterStatedBrakingPattern(
        _ph.Speed(v_rear),
        _ph.Speed(max_speed_on_acceleration),
        _ph.Duration(response_time_s),
        _ph.Acceleration(accel_max),
        _ph.Acceleration(-brake_min),
        offset,
    )
    stop = _ph.Distance(0.0)
    ok = ok and _core.calculateStoppingDistance(
        _ph.Speed(v_front), _ph.Acceleration(-brake_max_front), stop
    )
    if not ok:
        raise RuntimeError("ad-rss rejected the longitudinal input")
    return max(float(offset.mDistance) - float(stop.mDistance), 0.0)


def lat_safe_distance(
    v_left: float,
    v_right: float,
    rt_left: float,
    rt_right: float,
    lat_accel_left: float,
    lat_brake_left: float,
    lat_accel_right: float,
    lat_brake_right: float,
    margin: float = 0.0,
) -> float:
    off_l = _ph.Distance(0.0)
    ok = _st.calculateLateralDistanceOffsetAfterStatedBrakingPattern(
        _ph.Speed(v_left),
        _ph.Duration(rt_left),
        _ph.Acceleration(lat_accel_left),
        _ph.Acceleration(-lat_brake_left),
        off_l,
    )
    off_r = _ph.Distance(0.0)
    ok = ok and _st.calculateLateralDistanceOffsetAfterStatedBrakingPattern(
        _ph.Speed(v_right),
        _ph.Duration(rt_right),
        _ph.Acceleration(-lat_accel_right),
        _ph.Acceleration(lat_brake_right),
        off_r,
    )
    if not ok:
        raise RuntimeError("ad-rss rejected the lateral input")
    return max(float(off_l.mDistance) - float(off_r.mDistance) + margin, 0.0)
