"""RSS parameter sets and vehicle sizes (frozen, validated dataclasses).

All times in s, accelerations as positive magnitudes in m/s^2, lengths in m.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Self

from sumo_erss.checks import check_range


@dataclass(frozen=True, slots=True)
class RssParams:
    """Responsibility-Sensitive Safety parameters of one vehicle.

    Defaults: the ``erss-ramp-paper`` preset (:data:`RSS_PRESETS`): response time
    0.83 s and V2V delay 0.5 ms are the paper's (Lemma 1 text); the accelerations and
    the lateral margin are ad-rss-lib's defaults.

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
        preset: the name of the preset (:data:`RSS_PRESETS`) the values started from, a
            label ("" for none): :meth:`from_preset` and the scenario loader apply its
            values, and keys given explicitly override them.
    """

    response_time_s: float = 0.83
    comm_delay_s: float = 0.0005
    accel_max_mps2: float = 3.5
    brake_min_mps2: float = 4.0
    brake_max_mps2: float = 8.0
    lat_accel_max_mps2: float = 0.2
    lat_brake_min_mps2: float = 0.8
    lateral_margin_m: float = 0.1
    preset: str = ""

    def __post_init__(self) -> None:
        if self.preset and self.preset not in RSS_PRESETS:
            raise ValueError(
                f"rss.preset: unknown name {self.preset!r}; allowed: {', '.join(RSS_PRESETS)}"
            )
        check_range("rss", "response_time_s", self.response_time_s, 0.0, 10.0, unit="s")
        check_range("rss", "comm_delay_s", self.comm_delay_s, 0.0, 10.0, unit="s")
        check_range("rss", "accel_max_mps2", self.accel_max_mps2, 0.0, 20.0, unit="m/s^2")
        check_range(
            "rss",
            "brake_min_mps2",
            self.brake_min_mps2,
            0.0,
            20.0,
            low_open=True,
            unit="m/s^2",
        )
        check_range(
            "rss",
            "brake_max_mps2",
            self.brake_max_mps2,
            0.0,
            20.0,
            low_open=True,
            unit="m/s^2",
        )
        if self.brake_min_mps2 > self.brake_max_mps2:
            raise ValueError(
                f"rss.brake_min_mps2: must be <= rss.brake_max_mps2 "
                f"({self.brake_max_mps2}), got {self.brake_min_mps2}"
            )
        check_range(
            "rss",
            "lat_accel_max_mps2",
            self.lat_accel_max_mps2,
            0.0,
            20.0,
            unit="m/s^2",
        )
        check_range(
            "rss",
            "lat_brake_min_mps2",
            self.lat_brake_min_mps2,
            0.0,
            20.0,
            low_open=True,
            unit="m/s^2",
        )
        check_range("rss", "lateral_margin_m", self.lateral_margin_m, 0.0, 10.0, unit="m")

    @property
    def total_delay_s(self) -> float:
        """rho = rho_rt + rho_cd, the time before the guaranteed braking starts, s."""
        return self.response_time_s + self.comm_delay_s

    @classmethod
    def from_preset(cls, name: str, **changes: Any) -> RssParams:
        """The preset's values with ``changes`` applied, labelled with its name."""
        return replace(replace(rss_preset(name), **changes), preset=name)

    def with_(self, **changes: Any) -> Self:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)


@dataclass(frozen=True, slots=True)
class RssPreset:
    """A named RSS parameter set and where its values come from (docs/errata.md, item 8)."""

    params: RssParams
    source: str


#: The named RSS parameter sets (``rss.preset``). One set applies to every vehicle (the
#: ego assumes its own parameters for the others), so a source's separate response time
#: for other road users is not used.
RSS_PRESETS: dict[str, RssPreset] = {
    "erss-ramp-paper": RssPreset(
        RssParams(),
        "the paper's response time 0.83 s and V2V delay 0.5 ms (Lemma 1's text); the paper "
        "states no accelerations: ad-rss-lib's defaults (an assumption)",
    ),
    "ad-rss-default": RssPreset(
        RssParams(response_time_s=1.0, comm_delay_s=0.0),
        "ad-rss-lib's suggested starting values (doc/ad_rss/Appendix-ParameterDiscussion.md): "
        "rho_ego 1 s (rho_other 2 s not used), a_accel^max 3.5, a_brake^min 4, a_brake^max 8, "
        "lateral 0.2 / 0.8 m/s^2, margin 0.1 m; no V2V delay",
    ),
    "ieee9304756-conservative": RssPreset(
        RssParams(
            response_time_s=1.94,
            comm_delay_s=0.0,
            accel_max_mps2=5.91,
            brake_min_mps2=4.13,
            brake_max_mps2=9.50,
            lat_accel_max_mps2=0.45,
            lat_brake_min_mps2=0.86,
            lateral_margin_m=0.07,
        ),
        "the conservative set calibrated on cut-ins in IEEE Xplore document 9304756 (values as "
        "listed by github.com/joehutcheson/minf-part1, constants.py); no V2V delay",
    ),
    "ieee9304756-aggressive": RssPreset(
        RssParams(
            response_time_s=0.53,
            comm_delay_s=0.0,
            accel_max_mps2=4.10,
            brake_min_mps2=4.64,
            brake_max_mps2=8.03,
            lat_accel_max_mps2=0.43,
            lat_brake_min_mps2=0.96,
            lateral_margin_m=0.07,
        ),
        "the aggressive set of the same calibration (IEEE Xplore document 9304756); no V2V delay",
    ),
}


def rss_preset(name: str) -> RssParams:
    """The named preset's parameters: a key of RSS_PRESETS."""
    if name not in RSS_PRESETS:
        raise ValueError(f"rss.preset: unknown name {name!r}; allowed: {', '.join(RSS_PRESETS)}")
    return RSS_PRESETS[name].params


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
