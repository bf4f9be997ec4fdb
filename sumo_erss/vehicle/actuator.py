"""The ego car's longitudinal response: jerk limits on the command, an actuator lag.

A real car does not take an acceleration command at once (docs/vehicle.md):

- the command is rate-limited: in comfort driving by the ACC comfort jerk of ISO 15622 /
  ISO 22179 (2.5 m/s^3 at and above 20 m/s, 5 m/s^3 at and below 5 m/s, linear between),
  and when braking is urgent (an RSS floor, or more than comfortable braking asked for)
  by the brake system's ramp (``brake_jerk_mps3``, the 10-15 m/s^3 of UN R157 / AEB
  systems);
- the car follows the rate-limited command through a first-order lag
  (``lag_s``, 0.2-0.5 s in Plexe and the CACC literature);
- at standstill with no drive asked for the brakes hold it and its acceleration is 0.

The recorded acceleration is the car's (after the lag), not the command.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from sumo_erss.checks import check_range

#: ISO 15622 / 22179 comfort jerk: the speeds between which it goes from low to high, m/s
COMFORT_LOW_SPEED_MPS = 5.0
COMFORT_HIGH_SPEED_MPS = 20.0


class LongMode(StrEnum):
    """How the command of one step was rate-limited (``trajectory.csv``'s ``long_mode``)."""

    COMFORT = "comfort"  # the comfort jerk
    URGENT = "urgent"  # the brake system's ramp (RSS floor or hard braking)


@dataclass(frozen=True, slots=True)
class ActuatorParams:
    """The ego's longitudinal response (the ``[actuator]`` section; units in the names)."""

    lag_s: float = 0.3
    comfort_jerk_mps3: float = 2.5
    comfort_jerk_low_speed_mps3: float = 5.0
    brake_jerk_mps3: float = 12.0

    def __post_init__(self) -> None:
        # up to 0.5 s: the range the literature gives, and the one tests/test_actuator.py
        # shows RSS's response time covers (a 1 s lag overruns Lemma 1's distance)
        check_range("actuator", "lag_s", self.lag_s, 0.0, 0.5, unit="s")
        for name in ("comfort_jerk_mps3", "comfort_jerk_low_speed_mps3", "brake_jerk_mps3"):
            check_range("actuator", name, getattr(self, name), 0.0, 100.0, unit="m/s^3",
                        low_open=True)  # fmt: skip
        if self.comfort_jerk_low_speed_mps3 < self.comfort_jerk_mps3:
            raise ValueError(
                "actuator.comfort_jerk_low_speed_mps3: must be >= comfort_jerk_mps3 "
                f"({self.comfort_jerk_mps3}), got {self.comfort_jerk_low_speed_mps3}"
            )
        if self.brake_jerk_mps3 < self.comfort_jerk_low_speed_mps3:
            raise ValueError(
                "actuator.brake_jerk_mps3: must be >= comfort_jerk_low_speed_mps3 "
                f"({self.comfort_jerk_low_speed_mps3}), got {self.brake_jerk_mps3}"
            )

    def comfort_jerk(self, speed_mps: float) -> float:
        """The comfort jerk at ``speed_mps`` (ISO 15622 / 22179), m/s^3."""
        lo, hi = COMFORT_LOW_SPEED_MPS, COMFORT_HIGH_SPEED_MPS
        w = min(max((speed_mps - lo) / (hi - lo), 0.0), 1.0)
        return self.comfort_jerk_low_speed_mps3 + w * (
            self.comfort_jerk_mps3 - self.comfort_jerk_low_speed_mps3
        )
