"""RSS minimum safe distances with V2V delay and vehicle sizes (paper Lemmas 1 and 2).

Each lemma has one definition, in Python floats, for one pair of vehicles
(:func:`d_long_m`, :func:`d_lat_m`: the planner's rules and the recorder ask about one
pair at a time), and one vectorised form over numpy arrays, for the two places where a
batch is real: the risk check over a path's samples and its obstacles
(``planning/eramp/risk.py``) and the responsibility monitor over every pair of vehicles
(``safety/responsibility.py``). ``tests/test_rss_forms.py`` holds the two forms
together to a relative 1e-12 and both to Intel's ad-rss-lib to 1e-9 m (docs/errata.md:
errata 1 and 2 apply to both: the half-sizes and the margin stay outside the clamp, and
the right-hand vehicle's lateral braking distance is added, as in classic RSS).

Speeds in m/s, distances in m.
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_erss.safety.params import RssParams

FloatArray = NDArray[np.float64]


class RssTerms(Protocol):
    """What Lemmas 1 and 2 read of a vehicle's RSS parameters: an :class:`RssParams`, or
    the same fields as arrays (one entry per vehicle, ``safety/responsibility.py``)."""

    @property
    def total_delay_s(self) -> float | FloatArray: ...
    @property
    def accel_max_mps2(self) -> float | FloatArray: ...
    @property
    def brake_min_mps2(self) -> float | FloatArray: ...
    @property
    def brake_max_mps2(self) -> float | FloatArray: ...
    @property
    def lat_accel_max_mps2(self) -> float | FloatArray: ...
    @property
    def lat_brake_min_mps2(self) -> float | FloatArray: ...
    @property
    def lateral_margin_m(self) -> float | FloatArray: ...


# --------------------------------------------------------------------------
# The definitions: one pair, Python floats
# --------------------------------------------------------------------------


def rear_reach_m(v_rear_mps: float, rear: RssParams) -> float:
    """How far the rear car of Lemma 1 may travel: accelerating at ``accel_max`` during
    its response time plus the V2V delay rho, then braking at ``brake_min`` to a stop,
    ``v rho + a rho^2 / 2 + (v + a rho)^2 / (2 b_min)``, m."""
    rho, a = rear.total_delay_s, rear.accel_max_mps2
    v_after = v_rear_mps + a * rho
    return v_rear_mps * rho + 0.5 * a * rho * rho + v_after * v_after / (2.0 * rear.brake_min_mps2)


def front_stop_m(v_front_mps: float, front: RssParams) -> float:
    """How far the front car of Lemma 1 travels braking at ``brake_max``, ``v^2 / (2 B)``."""
    return v_front_mps * v_front_mps / (2.0 * front.brake_max_mps2)


def d_long_m(
    v_rear_mps: float,
    v_front_mps: float,
    rear: RssParams,
    front: RssParams,
    length_rear_m: float = 0.0,
    length_front_m: float = 0.0,
) -> float:
    """Lemma 1 (`long_rss`): the minimum safe centre-to-centre gap, same direction, m.

    ``D_long = (l_r + l_f) / 2 + [rear reach - front stop]_+`` (erratum 2). The rear car
    accelerates at most ``rear.accel_max_mps2`` during its response time plus the V2V
    delay, then brakes at least ``rear.brake_min_mps2``; the front car brakes at most
    ``front.brake_max_mps2``. With zero delay and zero lengths this is classic RSS.
    """
    kin = rear_reach_m(v_rear_mps, rear) - front_stop_m(v_front_mps, front)
    return 0.5 * (length_rear_m + length_front_m) + max(kin, 0.0)


def lateral_reach_m(v_toward_mps: float, params: RssParams) -> float:
    """Lateral displacement toward the other vehicle, m, from a lateral speed toward it.

    The vehicle accelerates toward the other at ``lat_accel_max`` during rho, then brakes
    at ``lat_brake_min`` to zero lateral speed. If its speed after rho points away from
    the other no braking distance is added (ad-rss-lib's stated braking pattern).
    """
    rho = params.total_delay_s
    v_rho = v_toward_mps + params.lat_accel_max_mps2 * rho
    travel = 0.5 * (v_toward_mps + v_rho) * rho
    braking = v_rho * v_rho / (2.0 * params.lat_brake_min_mps2) if v_rho > 0.0 else 0.0
    return travel + braking


def d_lat_m(
    v_lat_left_mps: float,
    v_lat_right_mps: float,
    left: RssParams,
    right: RssParams,
    width_left_m: float = 0.0,
    width_right_m: float = 0.0,
) -> float:
    """Lemma 2 (`lateral_rss`) with erratum 1: the minimum safe centre-to-centre lateral
    gap, m.

    Lateral speeds are given in one frame whose positive direction points from the left
    vehicle toward the right vehicle (an approaching right vehicle has
    ``v_lat_right < 0``).

    ``D_lat = (w_l + w_r) / 2 + mu + [ (v_l + v_l,rho)/2 rho_l + v_l,rho^2 / (2 a_l)
    - ((v_r + v_r,rho)/2 rho_r - v_r,rho^2 / (2 a_r)) ]_+``
    with ``v_l,rho = v_l + a_lat,acc rho_l`` and ``v_r,rho = v_r - a_lat,acc rho_r``; a
    braking term is dropped when that vehicle's speed after rho points away from the
    other. ``mu`` is the larger of the two vehicles' margins (each vehicle keeps its own
    margin; for equal margins this is the paper's mu).
    """
    kin = lateral_reach_m(v_lat_left_mps, left) + lateral_reach_m(-v_lat_right_mps, right)
    mu = max(left.lateral_margin_m, right.lateral_margin_m)
    return 0.5 * (width_left_m + width_right_m) + mu + max(kin, 0.0)


def max_safe_rear_speed(
    centre_gap_m: float,
    v_front: float,
    rear: RssParams,
    front: RssParams,
    length_rear_m: float = 0.0,
    length_front_m: float = 0.0,
) -> float:
    """The highest rear speed at which ``centre_gap_m`` is RSS-safe by Lemma 1, m/s.

    Solves ``(l_r + l_f)/2 + [K(v)]_+ = gap`` for the rear speed, K the kinematic term:
    with ``u = v + a rho``, ``u^2 / (2 b) + rho u - a rho^2 / 2 - C = 0``, ``C = gap -
    (l_r + l_f)/2 + v_f^2 / (2 B)``. 0 when even a standing rear vehicle is too close
    (the gap is shorter than what it may cover accelerating during its response time).
    """
    g = centre_gap_m - 0.5 * (length_rear_m + length_front_m)
    if g < 0.0:
        return 0.0
    rho = rear.total_delay_s
    a, b = rear.accel_max_mps2, rear.brake_min_mps2
    c = g + front_stop_m(v_front, front)
    disc = (b * rho) ** 2 + b * (a * rho**2 + 2.0 * c)
    u = -b * rho + math.sqrt(max(disc, 0.0))
    return max(u - a * rho, 0.0)


# --------------------------------------------------------------------------
# The vectorised forms: the same lemmas over numpy arrays (speeds, sizes and
# parameters broadcast)
# --------------------------------------------------------------------------


def rear_reach(v_rear: ArrayLike, rear: RssTerms) -> FloatArray:
    """:func:`rear_reach_m` over arrays, m."""
    v = np.asarray(v_rear, dtype=np.float64)
    rho, a = rear.total_delay_s, rear.accel_max_mps2
    v_after = v + a * rho
    result: FloatArray = (
        v * rho + 0.5 * a * rho * rho + v_after * v_after / (2.0 * rear.brake_min_mps2)
    )
    return result


def front_stop(v_front: ArrayLike, front: RssTerms) -> FloatArray:
    """:func:`front_stop_m` over arrays, m."""
    v = np.asarray(v_front, dtype=np.float64)
    result: FloatArray = v * v / (2.0 * front.brake_max_mps2)
    return result


def safe_longitudinal_distance(
    v_rear: ArrayLike,
    v_front: ArrayLike,
    rear: RssTerms,
    front: RssTerms,
    length_rear_m: ArrayLike = 0.0,
    length_front_m: ArrayLike = 0.0,
) -> FloatArray:
    """:func:`d_long_m` (Lemma 1) over arrays: minimum safe centre-to-centre gaps, m."""
    half = 0.5 * (
        np.asarray(length_rear_m, dtype=np.float64) + np.asarray(length_front_m, dtype=np.float64)
    )
    kin = rear_reach(v_rear, rear) - front_stop(v_front, front)
    result: FloatArray = half + np.maximum(kin, 0.0)
    return result


def lateral_travel(v: FloatArray, toward_sign: float, params: RssTerms) -> FloatArray:
    """:func:`lateral_reach_m` over arrays, for lateral speeds ``v`` of which
    ``toward_sign * v`` points toward the other vehicle, m."""
    rho = params.total_delay_s
    v_toward = toward_sign * np.asarray(v, dtype=np.float64)
    v_rho = v_toward + params.lat_accel_max_mps2 * rho
    travel = 0.5 * (v_toward + v_rho) * rho
    braking = np.where(v_rho > 0.0, v_rho * v_rho / (2.0 * params.lat_brake_min_mps2), 0.0)
    result: FloatArray = travel + braking
    return result


def safe_lateral_distance(
    v_lat_left: ArrayLike,
    v_lat_right: ArrayLike,
    left: RssTerms,
    right: RssTerms,
    width_left_m: ArrayLike = 0.0,
    width_right_m: ArrayLike = 0.0,
) -> FloatArray:
    """:func:`d_lat_m` (Lemma 2) over arrays: minimum safe centre-to-centre lateral
    gaps, m (the same frame: positive from the left vehicle toward the right one)."""
    vl = np.asarray(v_lat_left, dtype=np.float64)
    vr = np.asarray(v_lat_right, dtype=np.float64)
    half = 0.5 * (
        np.asarray(width_left_m, dtype=np.float64) + np.asarray(width_right_m, dtype=np.float64)
    )
    mu = np.maximum(left.lateral_margin_m, right.lateral_margin_m)
    kin = lateral_travel(vl, 1.0, left) + lateral_travel(vr, -1.0, right)
    result: FloatArray = half + mu + np.maximum(kin, 0.0)
    return result
