"""RSS minimum safe distances with V2V delay and vehicle sizes (paper Lemmas 1 and 2).

Both functions are vectorised over numpy arrays (speeds and sizes broadcast).
Speeds in m/s, distances in m. Errata 1 and 2 of docs/errata.md apply:
the half-sizes and the margin stay outside the clamp, and the right-hand
vehicle's lateral braking distance is added (classic RSS / ad-rss-lib).
"""

from __future__ import annotations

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


def longitudinal_kinematic_term(
    v_rear: ArrayLike, v_front: ArrayLike, rear: RssTerms, front: RssTerms
) -> FloatArray:
    """The unclamped kinematic part of Lemma 1 (`long_rss`), m.

    ``v_r rho + a_acc rho^2 / 2 + (v_r + a_acc rho)^2 / (2 a_brake_min)
    - v_f^2 / (2 a_brake_max,front)`` with ``rho = rho_rt + rho_cd`` of the
    rear vehicle. May be negative (the front car can stop further away).
    """
    vr = np.asarray(v_rear, dtype=np.float64)
    vf = np.asarray(v_front, dtype=np.float64)
    rho = rear.total_delay_s
    a = rear.accel_max_mps2
    v_after = vr + a * rho
    result: FloatArray = (
        vr * rho
        + 0.5 * a * rho**2
        + v_after**2 / (2.0 * rear.brake_min_mps2)
        - vf**2 / (2.0 * front.brake_max_mps2)
    )
    return result


def safe_longitudinal_distance(
    v_rear: ArrayLike,
    v_front: ArrayLike,
    rear: RssTerms,
    front: RssTerms,
    length_rear_m: ArrayLike = 0.0,
    length_front_m: ArrayLike = 0.0,
) -> FloatArray:
    """Lemma 1 (`long_rss`): minimum safe centre-to-centre gap, same direction, m.

    ``D_long = (l_r + l_f) / 2 + [kinematic]_+`` (erratum 2). The rear
    vehicle accelerates at most ``rear.accel_max_mps2`` during its response
    time plus the V2V delay, then brakes at least ``rear.brake_min_mps2``;
    the front vehicle brakes at most ``front.brake_max_mps2``. With zero
    delay and zero lengths this is classic RSS.

    Args:
        v_rear: rear vehicle speed, m/s (>= 0).
        v_front: front vehicle speed, m/s (>= 0).
        rear, front: the two vehicles' RSS parameters.
        length_rear_m, length_front_m: vehicle lengths, m.
    """
    half = 0.5 * (
        np.asarray(length_rear_m, dtype=np.float64) + np.asarray(length_front_m, dtype=np.float64)
    )
    result: FloatArray = half + np.maximum(
        longitudinal_kinematic_term(v_rear, v_front, rear, front), 0.0
    )
    return result


def lateral_travel(v: FloatArray, toward_sign: float, params: RssTerms) -> FloatArray:
    """Lateral displacement toward the other vehicle (sign ``toward_sign``), m.

    The vehicle accelerates toward the other at ``lat_accel_max`` during
    rho, then brakes at ``lat_brake_min`` to zero lateral speed. If its speed
    after rho points away from the other vehicle no braking distance is added
    (ad-rss-lib's stated braking pattern).
    """
    rho = params.total_delay_s
    v_toward = toward_sign * v
    v_rho = v_toward + params.lat_accel_max_mps2 * rho
    travel = 0.5 * (v_toward + v_rho) * rho
    braking = np.where(v_rho > 0.0, v_rho**2 / (2.0 * params.lat_brake_min_mps2), 0.0)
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
    """Lemma 2 (`lateral_rss`) with erratum 1: minimum safe centre-to-centre lateral gap, m.

    Lateral speeds are given in one frame whose positive direction points
    from the left vehicle toward the right vehicle (an approaching right
    vehicle has ``v_lat_right < 0``).

    ``D_lat = (w_l + w_r) / 2 + mu + [ (v_l + v_l,rho)/2 rho_l + v_l,rho^2 / (2 a_l)
    - ((v_r + v_r,rho)/2 rho_r - v_r,rho^2 / (2 a_r)) ]_+``
    with ``v_l,rho = v_l + a_lat,acc rho_l`` and ``v_r,rho = v_r - a_lat,acc rho_r``;
    a braking term is dropped when that vehicle's speed after rho points away
    from the other. ``mu`` is the larger of the two vehicles' margins
    (each vehicle keeps its own margin; for equal margins this is the paper's mu).
    """
    vl = np.asarray(v_lat_left, dtype=np.float64)
    vr = np.asarray(v_lat_right, dtype=np.float64)
    half = 0.5 * (
        np.asarray(width_left_m, dtype=np.float64) + np.asarray(width_right_m, dtype=np.float64)
    )
    mu = np.maximum(left.lateral_margin_m, right.lateral_margin_m)
    kin = lateral_travel(vl, 1.0, left) + lateral_travel(vr, -1.0, right)
    result: FloatArray = half + mu + np.maximum(kin, 0.0)
    return result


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
    c = g + v_front**2 / (2.0 * front.brake_max_mps2)
    disc = (b * rho) ** 2 + b * (a * rho**2 + 2.0 * c)
    u = -b * rho + float(np.sqrt(max(disc, 0.0)))
    return max(u - a * rho, 0.0)
