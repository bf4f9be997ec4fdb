"""Path and speed tracking for the ego.

Lateral: a Stanley controller at the front axle on a path d(s) given in lane
coordinates, with curvature feed-forward (kinematic plus understeer) and
yaw-rate damping:

``steer = atan(L k_p) + K_us v^2 k_p + psi_e + atan2(-k_e e, v + v_soft) - k_r (r - v k_p)``

where ``e`` is the front axle's lateral error (m, + = left of the path),
``psi_e`` the error between the path heading and the front axle's course (rad),
``k_p`` the path curvature (1/m),
``K_us = m / L (lr / C_f - lf / C_r)`` the understeer gradient (rad s^2/m).

Longitudinal: proportional speed tracking with acceleration, braking and jerk
limits (``a = clip(k_v (v_ref - v), -brake, accel)``, rate-limited by jerk).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_erss.checks import check_finite_positive, check_range
from sumo_erss.planning.paths import LateralPath
from sumo_erss.road.frenet import ReferenceLine
from sumo_erss.vehicle.bicycle import BicycleParams, BicycleState


def wrap_angle(a: float) -> float:
    """Angle wrapped to (-pi, pi], rad."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True, slots=True)
class TrackingParams:
    """Gains and limits of the trackers (units in the names)."""

    stanley_gain: float = 0.8
    softening_mps: float = 2.0
    yaw_damping_s: float = 0.08
    speed_gain_1ps: float = 0.8
    accel_limit_mps2: float = 2.5
    brake_limit_mps2: float = 8.0
    jerk_limit_mps3: float = 10.0

    def __post_init__(self) -> None:
        for name in (
            "stanley_gain",
            "softening_mps",
            "speed_gain_1ps",
            "accel_limit_mps2",
            "brake_limit_mps2",
            "jerk_limit_mps3",
        ):
            check_finite_positive(f"TrackingParams.{name}", getattr(self, name))
        check_range("TrackingParams", "yaw_damping_s", self.yaw_damping_s, 0.0, 100.0, unit="s")


class PathTracker:
    """Stanley lateral control on a :class:`LateralPath` along a :class:`ReferenceLine`."""

    def __init__(self, ref: ReferenceLine, vehicle: BicycleParams, params: TrackingParams) -> None:
        self.ref = ref
        self.vehicle = vehicle
        self.params = params
        p = vehicle
        self.understeer = (
            p.mass_kg
            / p.wheelbase_m
            * (p.lr_m / p.cornering_front_npr - p.lf_m / p.cornering_rear_npr)
        )

    def steer(self, state: BicycleState, path: LateralPath) -> float:
        """Front-wheel steering command, rad (the model applies the limits)."""
        p = self.vehicle
        fx = state.x_m + p.lf_m * math.cos(state.yaw_rad)
        fy = state.y_m + p.lf_m * math.sin(state.yaw_rad)
        s_arr, d_arr = self.ref.to_frenet(fx, fy)
        s, d = float(s_arr), float(d_arr)
        slope = path.dd_ds(s)
        theta_ref = float(self.ref.heading_at(s))
        k_ref = float(self.ref.curvature_at(s))
        path_heading = theta_ref + math.atan(slope)
        k_path = k_ref + path.d2d_ds2(s) / (1.0 + slope * slope) ** 1.5
        e = d - path.d(s)
        v = max(state.vx_mps, 0.0)
        # heading error of the front axle's velocity (course), so that no
        # steady-state offset is needed to hold the sideslip on curves
        course = state.yaw_rad + (
            math.atan2(state.vy_mps + p.lf_m * state.yaw_rate_radps, v) if v > 0.5 else 0.0
        )
        psi_e = wrap_angle(path_heading - course)
        g = self.params
        ff = math.atan(p.wheelbase_m * k_path) + self.understeer * v * v * k_path
        fb = psi_e + math.atan2(-g.stanley_gain * e, v + g.softening_mps)
        damp = -g.yaw_damping_s * (state.yaw_rate_radps - v * k_path)
        return float(ff + fb + damp)


class SpeedTracker:
    """Speed-profile tracking with acceleration, braking and jerk limits."""

    def __init__(self, params: TrackingParams) -> None:
        self.params = params

    def accel(
        self,
        speed_mps: float,
        target_mps: float,
        last_accel_mps2: float,
        dt_s: float,
        brake_limit_mps2: float | None = None,
        brake_at_least_mps2: float | None = None,
    ) -> float:
        """Acceleration command, m/s^2 (negative = braking).

        ``brake_at_least_mps2`` is the RSS proper response: while the speed is
        above the target the command is at least that deceleration, with no jerk
        delay (a proportional law alone brakes too gently near the target).
        """
        g = self.params
        brake = g.brake_limit_mps2 if brake_limit_mps2 is None else brake_limit_mps2
        a = min(max(g.speed_gain_1ps * (target_mps - speed_mps), -brake), g.accel_limit_mps2)
        if target_mps <= 0.0 and speed_mps < 0.5:
            a = -brake  # hold at standstill
        if brake_at_least_mps2 is not None and speed_mps > target_mps + 0.05:
            return min(a, -min(brake_at_least_mps2, g.brake_limit_mps2))
        dj = g.jerk_limit_mps3 * dt_s
        # braking harder than the jerk limit allows is never delayed by more than one step
        if a < last_accel_mps2 - dj and a > -brake + 1e-9:
            a = last_accel_mps2 - dj
        elif a > last_accel_mps2 + dj:
            a = last_accel_mps2 + dj
        return a
