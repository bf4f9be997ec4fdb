"""Dynamic single-track (bicycle) model with linear tyres, kinematic at low speed.

State (SI units): position of the centre of gravity ``x_m, y_m``, yaw
``yaw_rad`` (mathematical, 0 = +x), body-frame velocities ``vx_mps`` (forward)
and ``vy_mps`` (left), yaw rate ``yaw_rate_radps``, front-wheel steering angle
``steer_rad`` and longitudinal acceleration ``accel_mps2``.

Dynamic model (linear tyres, small-angle drag-free):
``alpha_f = steer - atan2(vy + lf r, vx)``, ``alpha_r = -atan2(vy - lr r, vx)``,
``F_yf = C_f alpha_f``, ``F_yr = C_r alpha_r``,
``dvx = a + vy r - F_yf sin(steer) / m``,
``dvy = (F_yf cos(steer) + F_yr) / m - vx r``,
``dr = (lf F_yf cos(steer) - lr F_yr) / Iz``.
Below ``blend_low_mps`` the kinematic model is used
(``beta = atan(lr tan(steer) / L)``, ``r = v cos(beta) tan(steer) / L``); between
``blend_low_mps`` and ``blend_high_mps`` the two derivatives are blended
linearly. Steering is limited in angle and rate; integration is RK2 (midpoint)
with fixed substeps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from sumo_erss.checks import check_finite_positive


@dataclass(frozen=True, slots=True)
class BicycleParams:
    """Typical passenger car (m = 1575 kg, Iz = 2875 kg m^2, lf = 1.2 m, lr = 1.6 m)."""

    mass_kg: float = 1575.0
    yaw_inertia_kgm2: float = 2875.0
    lf_m: float = 1.2
    lr_m: float = 1.6
    cornering_front_npr: float = 1.2e5  # N/rad, both front tyres
    cornering_rear_npr: float = 1.4e5  # N/rad, both rear tyres
    max_steer_rad: float = math.radians(10.0)
    max_steer_rate_radps: float = math.radians(30.0)
    blend_low_mps: float = 3.0
    blend_high_mps: float = 6.0
    front_overhang_m: float = 1.0  # front axle to front bumper
    length_m: float = 4.8
    width_m: float = 1.8

    def __post_init__(self) -> None:
        for name in (
            "mass_kg",
            "yaw_inertia_kgm2",
            "lf_m",
            "lr_m",
            "cornering_front_npr",
            "cornering_rear_npr",
            "max_steer_rad",
            "max_steer_rate_radps",
            "length_m",
            "width_m",
        ):
            check_finite_positive(f"BicycleParams.{name}", getattr(self, name))
        if not 0.0 <= self.blend_low_mps < self.blend_high_mps:
            raise ValueError(
                "BicycleParams.blend_low_mps: need 0 <= blend_low_mps < blend_high_mps"
            )

    @property
    def wheelbase_m(self) -> float:
        return self.lf_m + self.lr_m

    @property
    def cg_to_front_bumper_m(self) -> float:
        return self.lf_m + self.front_overhang_m


@dataclass(frozen=True, slots=True)
class BicycleState:
    """Ego motion state; see the module docstring for the symbols and units."""

    x_m: float
    y_m: float
    yaw_rad: float
    vx_mps: float
    vy_mps: float = 0.0
    yaw_rate_radps: float = 0.0
    steer_rad: float = 0.0
    accel_mps2: float = 0.0

    @property
    def speed_mps(self) -> float:
        return math.hypot(self.vx_mps, self.vy_mps)

    @property
    def sideslip_rad(self) -> float:
        """beta = atan2(vy, vx), rad (0 at standstill)."""
        if abs(self.vx_mps) < 1e-6:
            return 0.0
        return math.atan2(self.vy_mps, self.vx_mps)

    def front_bumper(self, params: BicycleParams) -> tuple[float, float]:
        """(x, y) of the front bumper centre, m (what SUMO's moveToXY expects)."""
        c = params.cg_to_front_bumper_m
        return self.x_m + c * math.cos(self.yaw_rad), self.y_m + c * math.sin(self.yaw_rad)

    def centre(self, params: BicycleParams) -> tuple[float, float]:
        """(x, y) of the footprint centre, m."""
        c = params.cg_to_front_bumper_m - 0.5 * params.length_m
        return self.x_m + c * math.cos(self.yaw_rad), self.y_m + c * math.sin(self.yaw_rad)


def _derivatives(
    p: BicycleParams, yaw: float, vx: float, vy: float, r: float, steer: float, accel: float
) -> tuple[float, float, float, float, float, float]:
    """(dx, dy, dyaw, dvx, dvy, dr) of the blended model."""
    cos_y, sin_y = math.cos(yaw), math.sin(yaw)
    big_l = p.wheelbase_m
    # kinematic model: velocity along the body with slip angle beta
    v = max(vx, 0.0)
    tan_s = math.tan(steer)
    beta_k = math.atan(p.lr_m * tan_s / big_l)
    r_k = v * math.cos(beta_k) * tan_s / big_l
    # the kinematic model's rates drive vy and r toward its own values
    k_dvx = accel
    k_vy = v * math.tan(beta_k)
    span = p.blend_high_mps - p.blend_low_mps
    w = 0.0 if v <= p.blend_low_mps else min((v - p.blend_low_mps) / span, 1.0)
    if w > 0.0:
        alpha_f = steer - math.atan2(vy + p.lf_m * r, v)
        alpha_r = -math.atan2(vy - p.lr_m * r, v)
        fyf = p.cornering_front_npr * alpha_f
        fyr = p.cornering_rear_npr * alpha_r
        d_dvx = accel + vy * r - fyf * math.sin(steer) / p.mass_kg
        d_dvy = (fyf * math.cos(steer) + fyr) / p.mass_kg - v * r
        d_dr = (p.lf_m * fyf * math.cos(steer) - p.lr_m * fyr) / p.yaw_inertia_kgm2
    else:
        d_dvx = d_dvy = d_dr = 0.0
    # relax vy, r toward the kinematic values on a 0.05 s time constant
    tau = 0.05
    k_dvy = (k_vy - vy) / tau
    k_dr = (r_k - r) / tau
    dvx = w * d_dvx + (1.0 - w) * k_dvx
    dvy = w * d_dvy + (1.0 - w) * k_dvy
    dr = w * d_dr + (1.0 - w) * k_dr
    dx = vx * cos_y - vy * sin_y
    dy = vx * sin_y + vy * cos_y
    return dx, dy, r, dvx, dvy, dr


def _midpoint(
    p: BicycleParams, h: float, yaw: float, vx: float, vy: float, r: float, steer: float, a: float
) -> tuple[float, float, float, float, float, float]:
    """The derivatives at the midpoint of a substep of ``h`` s (the RK2 step's slope)."""
    k1 = _derivatives(p, yaw, vx, vy, r, steer, a)
    hm = 0.5 * h
    return _derivatives(
        p, yaw + hm * k1[2], vx + hm * k1[3], vy + hm * k1[4], r + hm * k1[5], steer, a
    )


class BicycleModel:
    """Integrates :class:`BicycleState` under steering/acceleration commands."""

    def __init__(self, params: BicycleParams, substep_s: float = 0.02, lag_s: float = 0.0) -> None:
        if not math.isfinite(substep_s) or substep_s <= 0.0:
            raise ValueError(f"BicycleModel.substep_s: must be > 0 s, got {substep_s!r}")
        if not math.isfinite(lag_s) or lag_s < 0.0:
            raise ValueError(f"BicycleModel.lag_s: must be >= 0 s, got {lag_s!r}")
        self.params = params
        self.substep_s = substep_s
        self.lag_s = lag_s

    def step(
        self, state: BicycleState, steer_cmd_rad: float, accel_cmd_mps2: float, dt_s: float
    ) -> BicycleState:
        """Advance by ``dt_s`` (split into substeps) holding the commands.

        The steering angle follows the command at most at the rate limit and
        stays within +/- max_steer; the acceleration follows the command through a
        first-order lag of ``lag_s`` (0: at once); speed does not go below 0 (no
        reversing), and at standstill with no drive asked for the acceleration is 0.
        """
        p = self.params
        n = max(1, round(dt_s / self.substep_s))
        h = dt_s / n
        x, y, yaw, vx, vy, r, steer = (
            state.x_m,
            state.y_m,
            state.yaw_rad,
            state.vx_mps,
            state.vy_mps,
            state.yaw_rate_radps,
            state.steer_rad,
        )
        target = min(max(steer_cmd_rad, -p.max_steer_rad), p.max_steer_rad)
        max_ds = p.max_steer_rate_radps * h
        lag = 1.0 if self.lag_s <= 0.0 else 1.0 - math.exp(-h / self.lag_s)
        a = state.accel_mps2
        for _ in range(n):
            steer += min(max(target - steer, -max_ds), max_ds)
            if vx <= 0.0 and accel_cmd_mps2 <= 0.0:
                vx, vy, r, a = 0.0, 0.0, 0.0, 0.0  # the brakes hold it
                continue
            a += lag * (accel_cmd_mps2 - a)
            if vx <= 0.0 and a <= 0.0:  # starting: no drive yet
                vx, vy, r = 0.0, 0.0, 0.0
                continue
            k2 = _midpoint(p, h, yaw, vx, vy, r, steer, a)
            x += h * k2[0]
            y += h * k2[1]
            yaw += h * k2[2]
            vx += h * k2[3]
            vy += h * k2[4]
            r += h * k2[5]
            if vx < 0.0:
                vx, vy, r = 0.0, 0.0, 0.0
                if accel_cmd_mps2 <= 0.0:
                    a = 0.0
        return replace(
            state,
            x_m=x,
            y_m=y,
            yaw_rad=yaw,
            vx_mps=vx,
            vy_mps=vy,
            yaw_rate_radps=r,
            steer_rad=steer,
            accel_mps2=a,
        )
