"""RSS verdict of one vehicle pair from Intel's ad-rss-lib (PyPI ``ad-rss`` 5.x), test-only.

Unlike :mod:`adrss_ref` (which rebuilds the distance formulas from ad-rss building blocks),
this module runs the library's own situation pipeline on a hand-built
``ad_rss.rss.world.WorldModel``: ``RssCheck.calculateProperResponse`` (situation extraction ->
situation checking -> response resolving). The three stages can also be called one by one
(:func:`adrss_verdict` with ``stages=True``); both give the same answer.

Road model
----------
A straight road of ``n_lanes`` parallel lanes of width ``lane_width_m``, all driven in the
same (positive) direction. ``s`` grows along the driving direction; ``d`` is lateral, positive
to the left, with ``d = 0`` at the centre of the rightmost lane (lane ``k`` is centred at
``d = k * lane_width_m``, as ``sumo_erss.road.merge.MergeGeometry.lane_index`` counts). The road
spans ``d`` in ``[-w/2, (n_lanes - 1/2) w]``; a vehicle must lie inside it.

The road is one ad-rss ``RoadSegment`` holding one ``LaneSegment`` per lane (length >= 1000 m).
Each vehicle gets one ``OccupiedRegion`` per lane it covers, with ``lon_range`` / ``lat_range``
as fractions of that lane segment, as ad-rss's own tests build them.

ad-rss conventions the mapping takes care of
--------------------------------------------
* ad-rss's lateral axis grows to the **right**: ``lane_segments[0]`` is the leftmost lane,
  ``lat_range`` 0 is a lane's left border, and a positive lateral speed moves right. Hence
  ``v_lat`` (left positive) is passed negated.
* Decelerations are negative accelerations (``brake_min = -4``), so the positive
  ``brake_*_mps2`` of :class:`Car` are negated.
* Every speed must be within [-100, 100] m/s, so ``max_speed_on_acceleration`` is 100 m/s
  (the valid maximum): it caps the speed reached during the response time.
* A distance is safe only when it exceeds the safe distance, compared with ad::physics'
  precision of 1e-3: a gap up to ~1 mm above the safe distance still counts as unsafe.
* The lateral safe distance adds the mean of the two ``lateral_fluctuation_margin`` values.
* Input that fails ad-rss's range checks makes the pipeline return False (the reason is
  logged on the console); :func:`adrss_verdict` then raises ``RuntimeError``.
* ad-rss is ego-centric and has memory: with no history (the default) a pair that is
  dangerous at first sight and overlaps laterally is treated as "longitudinally safe before",
  so the lateral responses are cleared; a pair dangerous at first sight side by side keeps
  all responses. ``prior`` feeds earlier (ego, other) states to the same ``RssCheck`` so the
  responsibility rule (definition 10 of the RSS paper) uses them.
"""

from __future__ import annotations

import math
import re
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

with warnings.catch_warnings():
    warnings.simplefilter("ignore", RuntimeWarning)
    import ad_physics
    import ad_rss

_ph: Any = ad_physics.physics
_world: Any = ad_rss.rss.world
_core: Any = ad_rss.rss.core
_state: Any = ad_rss.rss.state

# the "State is dangerous ..." info lines of the rss_core logger are noise in tests; input
# range errors (logged by a separate logger) still show up when a situation is rejected
_core.setLogLevel("error")

EGO_ID = 0
OTHER_ID = 1
MAX_SPEED_ON_ACCELERATION_MPS = 100.0  # the largest value ad-rss accepts for a speed
MIN_SEGMENT_LENGTH_M = 1000.0
_S_MARGIN_M = 10.0
_INFINITE_M = 1e9  # ad::physics::Distance::getMax()


@dataclass(frozen=True)
class Car:
    s_m: float  # centre, along the road
    d_m: float  # centre, lateral (left positive)
    length_m: float
    width_m: float
    v_lon_mps: float  # >= 0
    v_lat_mps: float  # left positive
    response_time_s: float
    accel_max_mps2: float
    brake_min_mps2: float
    brake_max_mps2: float
    lat_accel_max_mps2: float
    lat_brake_min_mps2: float
    lateral_margin_m: float = 0.0


@dataclass(frozen=True)
class Verdict:
    longitudinal_safe: bool
    lateral_safe: bool  # left and right side both safe (ad-rss isLateralSafe)
    dangerous: bool  # not (longitudinal_safe or lateral_safe)
    # ego's proper response after response resolving ("none", "brake_min", "brake_min_correct")
    ego_long_response: str
    ego_lat_left_response: str
    ego_lat_right_response: str
    # raw RssState of the pair
    state_long_response: str
    state_lat_left_response: str
    state_lat_right_response: str
    lat_left_safe: bool
    lat_right_safe: bool
    long_evaluator: str
    long_current_distance_m: float
    long_safe_distance_m: float
    lat_left_current_distance_m: float  # inf when the side is not evaluated
    lat_left_safe_distance_m: float
    lat_right_current_distance_m: float
    lat_right_safe_distance_m: float
    # relative position from situation extraction: where the EGO is relative to the other
    longitudinal_position: str  # in_front / overlap_front / overlap / overlap_back / at_back
    lateral_position: str  # at_left / overlap_left / overlap / overlap_right / at_right
    longitudinal_distance_m: float
    lateral_distance_m: float
    # ProperResponse
    response_is_safe: bool
    long_accel_min_mps2: float
    long_accel_max_mps2: float
    lat_left_accel_max_mps2: float
    lat_right_accel_max_mps2: float


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def _m(distance: Any) -> float:
    value = float(distance.mDistance)
    return math.inf if value >= _INFINITE_M else value


def _dynamics(car: Car) -> Any:
    dyn = _world.RssDynamics()
    dyn.alpha_lon.accel_max = _ph.Acceleration(car.accel_max_mps2)
    dyn.alpha_lon.brake_max = _ph.Acceleration(-car.brake_max_mps2)
    dyn.alpha_lon.brake_min = _ph.Acceleration(-car.brake_min_mps2)
    dyn.alpha_lon.brake_min_correct = _ph.Acceleration(-car.brake_min_mps2)
    dyn.alpha_lat.accel_max = _ph.Acceleration(car.lat_accel_max_mps2)
    dyn.alpha_lat.brake_min = _ph.Acceleration(-car.lat_brake_min_mps2)
    dyn.lateral_fluctuation_margin = _ph.Distance(car.lateral_margin_m)
    dyn.response_time = _ph.Duration(car.response_time_s)
    dyn.max_speed_on_acceleration = _ph.Speed(MAX_SPEED_ON_ACCELERATION_MPS)
    dyn.min_longitudinal_safety_distance = _ph.Distance(0.0)
    # unstructured settings: the values of ad-rss's own tests (unused on a structured road,
    # but NaN defaults fail the input range check)
    uns = dyn.unstructured_settings
    uns.pedestrian_turning_radius = _ph.Distance(2.0)
    uns.drive_away_max_angle = _ph.Angle(2.4)
    uns.vehicle_yaw_rate_change = _ph.AngularAcceleration(0.3)
    uns.vehicle_min_radius = _ph.Distance(3.5)
    uns.vehicle_trajectory_calculation_step = _ph.Duration(0.2)
    uns.vehicle_front_intermediate_yaw_rate_change_ratio_steps = 3
    uns.vehicle_back_intermediate_yaw_rate_change_ratio_steps = 0
    uns.vehicle_brake_intermediate_acceleration_steps = 1
    uns.vehicle_continue_forward_intermediate_acceleration_steps = 0
    uns.vehicle_continue_forward_intermediate_yaw_rate_change_ratio_steps = 3
    uns.pedestrian_continue_forward_intermediate_heading_change_ratio_steps = 3
    uns.pedestrian_continue_forward_intermediate_acceleration_steps = 0
    uns.pedestrian_brake_intermediate_acceleration_steps = 3
    uns.pedestrian_front_intermediate_heading_change_ratio_steps = 4
    uns.pedestrian_back_intermediate_heading_change_ratio_steps = 0
    return dyn


@dataclass(frozen=True)
class _Road:
    lane_width_m: float
    n_lanes: int
    s_origin_m: float
    length_m: float

    def area(self) -> Any:
        segment = _world.RoadSegment()
        segment.type = _world.RoadSegmentType.Normal
        for j in range(self.n_lanes):  # j = 0 is the LEFTMOST lane in ad-rss
            lane = _world.LaneSegment()
            lane.id = j
            lane.driving_direction = _world.LaneDrivingDirection.Positive
            lane.length.minimum = _ph.Distance(self.length_m)
            lane.length.maximum = _ph.Distance(self.length_m)
            lane.width.minimum = _ph.Distance(self.lane_width_m)
            lane.width.maximum = _ph.Distance(self.lane_width_m)
            segment.lane_segments.append(lane)
        area = _world.RoadArea()
        area.append(segment)
        return area

    def regions(self, car: Car) -> list[tuple[int, float, float, float, float]]:
        """(lane segment id, lon_min, lon_max, lat_min, lat_max) fractions per covered lane."""
        w = self.lane_width_m
        # ad-rss lateral coordinate: from the road's left border, growing to the right
        y_centre = (self.n_lanes - 0.5) * w - car.d_m
        y_lo, y_hi = y_centre - 0.5 * car.width_m, y_centre + 0.5 * car.width_m
        if y_lo < 0.0 or y_hi > self.n_lanes * w:
            raise ValueError(f"car at d={car.d_m} m (width {car.width_m} m) is off the road")
        s_lo = car.s_m - 0.5 * car.length_m - self.s_origin_m
        s_hi = car.s_m + 0.5 * car.length_m - self.s_origin_m
        lon_lo, lon_hi = s_lo / self.length_m, s_hi / self.length_m
        out = []
        for j in range(self.n_lanes):
            lo, hi = max(y_lo - j * w, 0.0), min(y_hi - j * w, w)
            if hi > lo:
                out.append((j, lon_lo, lon_hi, lo / w, hi / w))
        return out


def _road_for(pairs: Sequence[tuple[Car, Car]], lane_width_m: float, n_lanes: int) -> _Road:
    cars = [car for pair in pairs for car in pair]
    s_lo = min(c.s_m - 0.5 * c.length_m for c in cars) - _S_MARGIN_M
    s_hi = max(c.s_m + 0.5 * c.length_m for c in cars) + _S_MARGIN_M
    return _Road(lane_width_m, n_lanes, s_lo, max(MIN_SEGMENT_LENGTH_M, s_hi - s_lo))


def _object(car: Car, object_id: int, object_type: Any, road: _Road) -> Any:
    if car.v_lon_mps < 0.0:
        raise ValueError("ad-rss needs v_lon_mps >= 0")
    obj = _world.Object()
    obj.object_id = object_id
    obj.object_type = object_type
    for seg_id, lon_lo, lon_hi, lat_lo, lat_hi in road.regions(car):
        region = _world.OccupiedRegion()
        region.segment_id = seg_id
        region.lon_range.minimum = _ph.ParametricValue(lon_lo)
        region.lon_range.maximum = _ph.ParametricValue(lon_hi)
        region.lat_range.minimum = _ph.ParametricValue(lat_lo)
        region.lat_range.maximum = _ph.ParametricValue(lat_hi)
        obj.occupied_regions.append(region)
    v_lat_ad = -car.v_lat_mps  # ad-rss: positive = to the right
    obj.velocity.speed_lon_min = _ph.Speed(car.v_lon_mps)
    obj.velocity.speed_lon_max = _ph.Speed(car.v_lon_mps)
    obj.velocity.speed_lat_min = _ph.Speed(v_lat_ad)
    obj.velocity.speed_lat_max = _ph.Speed(v_lat_ad)
    # unstructured object state: unused on a structured road, but must be valid
    st = obj.state
    st.yaw = _ph.Angle(0.0)
    st.steering_angle = _ph.Angle(0.0)
    st.yaw_rate = _ph.AngularVelocity(0.0)
    st.dimension.length = _ph.Distance(car.length_m)
    st.dimension.width = _ph.Distance(car.width_m)
    st.center_point.x = _ph.Distance(car.s_m - road.s_origin_m)
    st.center_point.y = _ph.Distance(car.d_m)
    speed = math.hypot(car.v_lon_mps, car.v_lat_mps)
    st.speed_range.minimum = _ph.Speed(speed)
    st.speed_range.maximum = _ph.Speed(speed)
    return obj


def _world_model(ego: Car, other: Car, road: _Road, time_index: int = 1) -> Any:
    """The ad-rss WorldModel of the pair (one SameDirection constellation)."""
    area = road.area()
    constellation = _world.Constellation()
    constellation.constellation_type = _world.ConstellationType.SameDirection
    constellation.ego_vehicle = _object(ego, EGO_ID, _world.ObjectType.EgoVehicle, road)
    constellation.ego_vehicle_rss_dynamics = _dynamics(ego)
    constellation.object = _object(other, OTHER_ID, _world.ObjectType.OtherVehicle, road)
    constellation.object_rss_dynamics = _dynamics(other)
    constellation.ego_vehicle_road = area
    model = _world.WorldModel()
    model.time_index = time_index
    model.default_ego_vehicle_rss_dynamics = _dynamics(ego)
    model.constellations.append(constellation)
    return model


class _Pipeline:
    """RssCheck, or its three stages called by hand; keeps state across time steps."""

    def __init__(self, stages: bool) -> None:
        self.stages = stages
        self.check = _core.RssCheck()
        self.extraction = _core.RssSituationExtraction()
        self.checking = _core.RssSituationChecking()
        self.resolving = _core.RssResponseResolving()

    def run(self, model: Any) -> tuple[Any, Any, Any]:
        situation = _core.RssSituationSnapshot()
        states = _state.RssStateSnapshot()
        response = _state.ProperResponse()
        if self.stages:
            if not self.extraction.extractSituation(model, situation):
                raise RuntimeError("ad-rss RssSituationExtraction.extractSituation returned False")
            if not self.checking.checkSituation(situation, states):
                raise RuntimeError("ad-rss RssSituationChecking.checkSituation returned False")
            if not self.resolving.provideProperResponse(states, response):
                raise RuntimeError("ad-rss RssResponseResolving.provideProperResponse failed")
        elif not self.check.calculateProperResponse(model, situation, states, response):
            raise RuntimeError("ad-rss RssCheck.calculateProperResponse returned False")
        return situation, states, response


def adrss_verdict(
    ego: Car,
    other: Car,
    lane_width_m: float = 3.2,
    n_lanes: int = 3,
    *,
    prior: Sequence[tuple[Car, Car]] = (),
    stages: bool = False,
) -> Verdict:
    """ad-rss's verdict for ``ego`` against ``other`` (same road, same direction).

    ``prior``: earlier (ego, other) states, oldest first, evaluated at time indices 1, 2, ...
    by the same checker before the current one (only matters for the responses).
    ``stages``: call extraction / checking / resolving one by one instead of ``RssCheck``.
    """
    history = [*prior, (ego, other)]
    road = _road_for(history, lane_width_m, n_lanes)
    pipeline = _Pipeline(stages)
    for t, (e, o) in enumerate(history, start=1):
        situation, states, response = pipeline.run(_world_model(e, o, road, t))
    if len(situation.constellations) != 1 or len(states.individual_responses) != 1:
        raise RuntimeError("ad-rss did not return exactly one constellation for the pair")
    rel = situation.constellations[0].relative_position
    rss = states.individual_responses[0]
    lon, left, right = rss.longitudinal_state, rss.lateral_state_left, rss.lateral_state_right
    restrict = response.acceleration_restrictions
    return Verdict(
        longitudinal_safe=bool(_state.isLongitudinalSafe(rss)),
        lateral_safe=bool(_state.isLateralSafe(rss)),
        dangerous=bool(_state.isDangerous(rss)),
        ego_long_response=_snake(response.longitudinal_response.name),
        ego_lat_left_response=_snake(response.lateral_response_left.name),
        ego_lat_right_response=_snake(response.lateral_response_right.name),
        state_long_response=_snake(lon.response.name),
        state_lat_left_response=_snake(left.response.name),
        state_lat_right_response=_snake(right.response.name),
        lat_left_safe=bool(left.is_safe),
        lat_right_safe=bool(right.is_safe),
        long_evaluator=lon.rss_state_information.evaluator.name,
        long_current_distance_m=_m(lon.rss_state_information.current_distance),
        long_safe_distance_m=_m(lon.rss_state_information.safe_distance),
        lat_left_current_distance_m=_m(left.rss_state_information.current_distance),
        lat_left_safe_distance_m=_m(left.rss_state_information.safe_distance),
        lat_right_current_distance_m=_m(right.rss_state_information.current_distance),
        lat_right_safe_distance_m=_m(right.rss_state_information.safe_distance),
        longitudinal_position=_snake(rel.longitudinal_position.name),
        lateral_position=_snake(rel.lateral_position.name),
        longitudinal_distance_m=_m(rel.longitudinal_distance),
        lateral_distance_m=_m(rel.lateral_distance),
        response_is_safe=bool(response.is_safe),
        long_accel_min_mps2=float(restrict.longitudinal_range.minimum.mAcceleration),
        long_accel_max_mps2=float(restrict.longitudinal_range.maximum.mAcceleration),
        lat_left_accel_max_mps2=float(restrict.lateral_left_range.maximum.mAcceleration),
        lat_right_accel_max_mps2=float(restrict.lateral_right_range.maximum.mAcceleration),
    )


def closed_form_long_safe_distance(
    v_rear: float, v_front: float, rt: float, a_max: float, b_min: float, b_max: float
) -> float:
    """RSS Lemma 1 (bumper to bumper), rear's rt / a_max / b_min, front's b_max."""
    v_after = v_rear + rt * a_max
    d = v_rear * rt + 0.5 * a_max * rt**2 + v_after**2 / (2.0 * b_min) - v_front**2 / (2.0 * b_max)
    return max(d, 0.0)


def car(s: float, d: float = 0.0, v: float = 25.0, v_lat: float = 0.0, **kw: float) -> Car:
    """A 4.5 x 1.8 m car at (s, d) with ad-rss-like parameters (``kw`` overrides)."""
    params: dict[str, float] = {
        "length_m": 4.5,
        "width_m": 1.8,
        "response_time_s": 1.0,
        "accel_max_mps2": 2.0,
        "brake_min_mps2": 4.0,
        "brake_max_mps2": 8.0,
        "lat_accel_max_mps2": 0.2,
        "lat_brake_min_mps2": 0.8,
        "lateral_margin_m": 0.1,
    }
    params.update(kw)
    return Car(s_m=s, d_m=d, v_lon_mps=v, v_lat_mps=v_lat, **params)


def _show(name: str, v: Verdict) -> None:
    print(
        f"{name}: lon_safe={v.longitudinal_safe} lat_safe={v.lateral_safe} "
        f"dangerous={v.dangerous} | ego response lon={v.ego_long_response} "
        f"left={v.ego_lat_left_response} right={v.ego_lat_right_response} | "
        f"lon {v.long_current_distance_m:.3f}/{v.long_safe_distance_m:.3f} m "
        f"({v.longitudinal_position}), lat L {v.lat_left_current_distance_m:.3f}/"
        f"{v.lat_left_safe_distance_m:.3f} R {v.lat_right_current_distance_m:.3f}/"
        f"{v.lat_right_safe_distance_m:.3f} m ({v.lateral_position})"
    )


def _self_test() -> None:
    w = 3.2
    length = 4.5

    # 1. same lane, ego's front bumper 20 m behind the other's rear bumper
    v1 = adrss_verdict(car(0.0), car(20.0 + length))
    _show("1 same lane, 20 m gap", v1)
    assert not v1.longitudinal_safe and not v1.lateral_safe and v1.dangerous
    assert v1.ego_long_response == "brake_min"
    assert abs(v1.long_current_distance_m - 20.0) < 1e-9
    assert abs(v1.long_safe_distance_m - closed_form_long_safe_distance(25, 25, 1, 2, 4, 8)) < 1e-9
    assert v1.long_accel_max_mps2 == -4.0 and v1.long_accel_min_mps2 == -8.0

    # 2. same lane, 200 m gap
    v2 = adrss_verdict(car(0.0), car(200.0 + length))
    _show("2 same lane, 200 m gap", v2)
    assert v2.longitudinal_safe and not v2.dangerous and v2.response_is_safe
    assert (v2.ego_long_response, v2.ego_lat_left_response, v2.ego_lat_right_response) == (
        "none",
        "none",
        "none",
    )

    # 3. adjacent lanes side by side, no lateral speed (gap 3.2 - 1.8 = 1.4 m)
    v3 = adrss_verdict(car(0.0, d=0.0), car(0.0, d=w))
    _show("3 adjacent, side by side", v3)
    assert v3.lateral_position == "at_right"  # the ego (lane 0) is right of the other
    assert not v3.longitudinal_safe and v3.lateral_safe and not v3.dangerous
    assert abs(v3.lat_left_current_distance_m - 1.4) < 1e-9
    assert v3.ego_long_response == "none" and v3.response_is_safe

    # 4. the other (left lane) moves right, toward the ego, at 1 m/s
    v4 = adrss_verdict(car(0.0, d=0.0), car(0.0, d=w, v_lat=-1.0))
    _show("4 adjacent, other closing 1 m/s", v4)
    assert not v4.lateral_safe and v4.dangerous and not v4.lat_left_safe and v4.lat_right_safe
    assert v4.ego_lat_left_response == "brake_min" and v4.ego_lat_right_response == "none"
    # no history: dangerous at first sight, so the longitudinal brake stays as well
    assert v4.ego_long_response == "brake_min"
    # same with the ego on the left: the response moves to the ego's right side
    v4m = adrss_verdict(car(0.0, d=w), car(0.0, d=0.0, v_lat=1.0))
    _show("4m mirrored (ego left)", v4m)
    assert v4m.dangerous and v4m.ego_lat_right_response == "brake_min"
    assert v4m.ego_lat_left_response == "none"
    # moving away instead: lateral safe
    v4a = adrss_verdict(car(0.0, d=0.0), car(0.0, d=w, v_lat=1.0))
    assert v4a.lateral_safe and not v4a.dangerous
    # with a history in which the pair was laterally safe (other two lanes away), RSS's
    # responsibility rule (t_b = t_b,lat) removes the longitudinal brake: lateral only
    v4h = adrss_verdict(
        car(0.0, d=0.0), car(0.0, d=w, v_lat=-1.0), prior=[(car(0.0), car(0.0, d=2 * w))]
    )
    _show("4h with lateral-safe history", v4h)
    assert v4h.dangerous and v4h.ego_long_response == "none"
    assert v4h.ego_lat_left_response == "brake_min"

    # 5. ego in front, the other (rear) 10 m behind: dangerous, but the rear must brake
    v5 = adrss_verdict(car(10.0 + length), car(0.0))
    _show("5 ego in front, 10 m gap", v5)
    assert v5.longitudinal_position == "in_front"
    assert v5.dangerous and not v5.longitudinal_safe and v5.ego_long_response == "none"
    assert v5.long_evaluator == "LongitudinalDistanceSameDirectionEgoFront"

    # 6. other straddling the lane marking (d = w/2): it occupies two lane segments and
    # overlaps the ego laterally, the ego sticking out on the right
    v6 = adrss_verdict(car(0.0), car(15.0 + length, d=0.5 * w))
    _show("6 other straddling the marking", v6)
    assert v6.lateral_position == "overlap_right" and v6.dangerous
    assert v6.ego_long_response == "brake_min"

    # the three-stage pipeline gives the same verdicts
    for ego, other in [
        (car(0.0), car(20.0 + length)),
        (car(0.0, d=0.0), car(0.0, d=w, v_lat=-1.0)),
        (car(10.0 + length), car(0.0)),
    ]:
        assert adrss_verdict(ego, other, stages=True) == adrss_verdict(ego, other)

    # threshold: the safe/unsafe flip sits at the closed-form distance. ad::physics compares
    # with a precision of 1e-3 (``a > b`` needs ``a - b > 1e-3``), so a gap up to d + 1 mm
    # still counts as unsafe.
    offsets = (-0.5, -0.01, 0.0005, 0.002, 0.01, 0.5)
    print(f"threshold check, gap = d + {offsets} m (S safe, U unsafe):")
    cases = [
        # v_rear, v_front, rt, a_max, b_min, b_max
        (25.0, 25.0, 1.0, 2.0, 4.0, 8.0),
        (30.0, 20.0, 0.5, 3.0, 5.0, 9.0),
        (20.0, 25.0, 1.5, 1.0, 3.0, 6.0),
        (35.0, 0.0, 0.8, 2.5, 4.5, 8.0),
        (20.0, 22.0, 2.0, 0.5, 2.0, 10.0),
    ]
    for v_r, v_f, rt, a_max, b_min, b_max in cases:
        d = closed_form_long_safe_distance(v_r, v_f, rt, a_max, b_min, b_max)
        p = {
            "response_time_s": rt,
            "accel_max_mps2": a_max,
            "brake_min_mps2": b_min,
            "brake_max_mps2": b_max,
        }
        flips: dict[bool, str] = {True: "", False: ""}
        for ego_rear in (True, False):
            for off in offsets:
                rear = car(0.0, v=v_r, **p)
                front = car(d + off + length, v=v_f, **p)
                v = adrss_verdict(rear, front) if ego_rear else adrss_verdict(front, rear)
                assert abs(v.long_safe_distance_m - d) < 1e-9, (v.long_safe_distance_m, d)
                assert abs(v.long_current_distance_m - (d + off)) < 1e-9
                assert v.longitudinal_safe == (off > 1e-3), (v_r, v_f, off, ego_rear)
                brakes = ego_rear and not v.longitudinal_safe
                assert v.ego_long_response == ("brake_min" if brakes else "none")
                flips[ego_rear] += "S" if v.longitudinal_safe else "U"
        print(
            f"  v_r={v_r:4.1f} v_f={v_f:4.1f} rt={rt} a={a_max} bmin={b_min} bmax={b_max}: "
            f"d={d:8.4f} m  ego rear {flips[True]}  ego front {flips[False]}"
        )
    # lateral: the pipeline's safe distance equals adrss_ref's stated-braking combination with
    # mu = mean of the two margins, and the flip sits there (ego right, other one lane left)
    from adrss_ref import lat_safe_distance

    print("lateral threshold check, gap = d + (-0.05, 0.0005, 0.002, 0.05) m:")
    for v_ego_lat, v_other_lat in [(0.0, -1.0), (0.3, -0.2), (0.0, -0.5), (0.4, 0.0), (-0.1, 0.0)]:
        ego, other = car(0.0, v_lat=v_ego_lat), car(0.0, d=w, v_lat=v_other_lat)
        d_lat = lat_safe_distance(
            -v_other_lat,  # left = other; ad-rss lateral speeds are positive to the right
            -v_ego_lat,
            other.response_time_s,
            ego.response_time_s,
            other.lat_accel_max_mps2,
            other.lat_brake_min_mps2,
            ego.lat_accel_max_mps2,
            ego.lat_brake_min_mps2,
            0.5 * (ego.lateral_margin_m + other.lateral_margin_m),
        )
        lat_flips = ""
        for off in (-0.05, 0.0005, 0.002, 0.05):
            gap = d_lat + off
            other_at = replace(other, d_m=ego.width_m + gap)  # both 1.8 m wide
            v = adrss_verdict(ego, other_at)
            assert abs(v.lat_left_safe_distance_m - d_lat) < 1e-9, (v, d_lat)
            assert abs(v.lat_left_current_distance_m - gap) < 1e-9
            assert v.lat_left_safe == (off > 1e-3) and v.lat_right_safe
            lat_flips += "S" if v.lat_left_safe else "U"
        print(f"  v_lat ego={v_ego_lat:+.1f} other={v_other_lat:+.1f}: d={d_lat:.4f} m {lat_flips}")
    print("all ad-rss situation checks passed")


if __name__ == "__main__":
    _self_test()
