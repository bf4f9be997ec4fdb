"""Longitudinal control of connected vehicles: CTG spacing, CACC and ACC.

Spacing policy (constant time gap, paper Definition 5): the centre distance
to the predecessor should be ``v tau + D_p,safe^min + (l_i + l_{i-1}) / 2``.

CACC (acceleration form, predecessor acceleration fed forward from V2V):

``a_i = k_a a_{i-1}(t - rho_cd) + k_v (v_{i-1} - v_i) + k_s (gap - v_i tau - D_min - l/2)``

Its spacing-error transfer function from vehicle i-1 to i is

``G(s) = (k_a e^{-s rho} s^2 + k_v s + k_s) / (s^2 + (k_v + k_s tau) s + k_s)``;
the platoon is string-stable when ``|G(j w)| <= 1`` for all w
(:func:`string_gain`). Without V2V data (k_a = 0) this is ACC. Accelerations
are clipped to the vehicle's limits.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_erss.checks import check_range


@dataclass(frozen=True, slots=True)
class CaccParams:
    """CTG/CACC parameters (units in the names; gains k_s in 1/s^2, k_v in 1/s)."""

    time_gap_s: float = 0.6
    d_min_m: float = 2.0
    k_s: float = 0.45
    k_v: float = 1.2
    k_a: float = 0.7
    accel_max_mps2: float = 2.5
    brake_max_mps2: float = 8.0
    cruise_gain_1ps: float = 0.5

    def __post_init__(self) -> None:
        limits = {
            "time_gap_s": (10.0, "s"),
            "k_s": (10.0, "1/s^2"),
            "k_v": (10.0, "1/s"),
            "accel_max_mps2": (10.0, "m/s^2"),
            "brake_max_mps2": (15.0, "m/s^2"),
            "cruise_gain_1ps": (10.0, "1/s"),
        }
        for name, (high, unit) in limits.items():
            check_range("platoon", name, getattr(self, name), 0.0, high, low_open=True, unit=unit)
        check_range("platoon", "d_min_m", self.d_min_m, 0.0, 50.0, unit="m")
        check_range("platoon", "k_a", self.k_a, 0.0, 1.0)

    def desired_centre_gap_m(self, v_mps: float, length_m: float, length_pred_m: float) -> float:
        """CTG spacing ``v tau + D_min + (l + l_pred) / 2`` (centre to centre), m."""
        return v_mps * self.time_gap_s + self.d_min_m + 0.5 * (length_m + length_pred_m)


def cacc_accel(
    p: CaccParams,
    v_mps: float,
    v_des_mps: float,
    centre_gap_m: float | None,
    v_pred_mps: float,
    a_pred_mps2: float | None,
    length_m: float,
    length_pred_m: float,
) -> float:
    """Acceleration command of a connected vehicle, m/s^2.

    ``centre_gap_m`` None: no predecessor (cruise at ``v_des``).
    ``a_pred_mps2`` None: no V2V data from the predecessor (ACC: no feed-forward).
    The result never exceeds the cruise command (the vehicle does not speed up
    beyond its desired speed to close a gap).
    """
    cruise = p.cruise_gain_1ps * (v_des_mps - v_mps)
    if centre_gap_m is None:
        a = cruise
    else:
        err = centre_gap_m - p.desired_centre_gap_m(v_mps, length_m, length_pred_m)
        ff = p.k_a * a_pred_mps2 if a_pred_mps2 is not None else 0.0
        a = min(ff + p.k_v * (v_pred_mps - v_mps) + p.k_s * err, cruise)
    return min(max(a, -p.brake_max_mps2), p.accel_max_mps2)


def string_gain(p: CaccParams, omega_radps: ArrayLike, delay_s: float) -> NDArray[np.float64]:
    """``|G(j w)|`` of the CACC spacing-error propagation (see the module docstring)."""
    s = 1j * np.asarray(omega_radps, dtype=np.float64)
    num = p.k_a * np.exp(-s * delay_s) * s**2 + p.k_v * s + p.k_s
    den = s**2 + (p.k_v + p.k_s * p.time_gap_s) * s + p.k_s
    out: NDArray[np.float64] = np.abs(num / den)
    return out
