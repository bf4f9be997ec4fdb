"""RSS parameter sets and vehicle sizes (frozen, validated dataclasses).

All times in s, accelerations as positive magnitudes in m/s^2, lengths in m.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Self

from sumo_erss.checks import check_range


@dataclass(frozen=True, slots=True)
class RssParams:
    """Responsibility-Sensitive Safety parameters of one vehicle.

    Defaults: response time 0.83 s and V2V delay 0.5 ms are the paper's
    (Lemma 1 text); the accelerations and the lateral margin are ad-rss-lib's
    defaults.

    Attributes:
        response_time_s: rho_rt, reaction time to an emergency, s.
        comm_delay_s: rho_cd, V2V communication delay added to rho_rt, s.
        accel_max_mps2: a_accel^max, worst-case longitudinal acceleration
            during the response time, m/s^2.
        brake_min_mps2: a_brake^min, the braking the vehicle is guaranteed to
            apply after its response time, m/s^2 (> 0).
        brake_max_mps2: a_brake^max, the hardest braking the vehicle can
            apply, m/s^2 (>= brake_min).
        lat_accel_max_mps2: a_accel^lat,max, lateral acceleration during the
            response time, m/s^2.
        lat_brake_min_mps2: a_brake^lat,min, lateral braking afterwards, m/s^2 (> 0).
        lateral_margin_m: mu, lateral fluctuation margin, m.
    """

    response_time_s: float = 0.83
    comm_delay_s: float = 0.0005
    accel_max_mps2: float = 3.5
    brake_min_mps2: float = 4.0
    brake_max_mps2: float = 8.0
    lat_accel_max_mps2: float = 0.2
    lat_brake_min_mps2: float = 0.8
    lateral_margin_m: float = 0.1

    def __post_init__(self) -> None:
        check_range(
            type(self).__name__, "response_time_s", self.response_time_s, 0.0, 10.0, unit="s"
        )
        check_range(type(self).__name__, "comm_delay_s", self.comm_delay_s, 0.0, 10.0, unit="s")
        check_range(
            type(self).__name__, "accel_max_mps2", self.accel_max_mps2, 0.0, 20.0, unit="m/s^2"
        )
        check_range(
            type(self).__name__,
            "brake_min_mps2",
            self.brake_min_mps2,
            0.0,
            20.0,
            low_open=True,
            unit="m/s^2",
        )
        check_range(
            type(self).__name__,
            "brake_max_mps2",
            self.brake_max_mps2,
            0.0,
            20.0,
            low_open=True,
            unit="m/s^2",
        )
        if self.brake_min_mps2 > self.brake_max_mps2:
            raise ValueError(
                f"RssParams.brake_min_mps2: must be <= brake_max_mps2 "
                f"({self.brake_max_mps2}), got {self.brake_min_mps2}"
            )
        check_range(
            type(self).__name__,
            "lat_accel_max_mps2",
            self.lat_accel_max_mps2,
            0.0,
            20.0,
            unit="m/s^2",
        )
        check_range(
            type(self).__name__,
            "lat_brake_min_mps2",
            self.lat_brake_min_mps2,
            0.0,
            20.0,
            low_open=True,
            unit="m/s^2",
        )
        check_range(
            type(self).__name__, "lateral_margin_m", self.lateral_margin_m, 0.0, 10.0, unit="m"
        )

    @property
    def total_delay_s(self) -> float:
        """rho = rho_rt + rho_cd, the time before the guaranteed braking starts, s."""
        return self.response_time_s + self.comm_delay_s

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in fields(cls))

    def with_(self, **changes: float) -> Self:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    @classmethod
    def conservative(cls) -> RssParams:
        """A cautious set: human-like 2 s response, gentle guaranteed braking."""
        return cls(
            response_time_s=2.0,
            accel_max_mps2=3.5,
            brake_min_mps2=3.0,
            brake_max_mps2=8.0,
            lat_accel_max_mps2=0.2,
            lat_brake_min_mps2=0.8,
            lateral_margin_m=0.3,
        )

    @classmethod
    def aggressive(cls) -> RssParams:
        """A permissive set close to the HighD-calibrated values of Naumann et al."""
        return cls(
            response_time_s=0.5,
            accel_max_mps2=2.0,
            brake_min_mps2=6.0,
            brake_max_mps2=9.0,
            lat_accel_max_mps2=0.1,
            lat_brake_min_mps2=1.0,
            lateral_margin_m=0.05,
        )


RSS_PRESETS: tuple[str, ...] = ("default", "conservative", "aggressive")


def rss_preset(name: str) -> RssParams:
    """The named preset: one of RSS_PRESETS."""
    if name == "default":
        return RssParams()
    if name == "conservative":
        return RssParams.conservative()
    if name == "aggressive":
        return RssParams.aggressive()
    raise ValueError(f"rss preset: unknown name {name!r}; allowed: {', '.join(RSS_PRESETS)}")


@dataclass(frozen=True, slots=True)
class VehicleSize:
    """Footprint of a vehicle: length_m (l) and width_m (l_w), both > 0, in m."""

    length_m: float = 4.8
    width_m: float = 1.8

    def __post_init__(self) -> None:
        check_range(
            type(self).__name__, "length_m", self.length_m, 0.0, 50.0, low_open=True, unit="m"
        )
        check_range(
            type(self).__name__, "width_m", self.width_m, 0.0, 10.0, low_open=True, unit="m"
        )
