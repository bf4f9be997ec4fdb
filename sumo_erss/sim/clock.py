"""The run's one clock: the step index, the simulated time and the warm-up boundary.

The co-simulation loop alone advances it, once per SUMO step; every part of a step reads
the time from it (``before_step``'s index and time, a snapshot's time after the step).
The time is the index times the step length (docs/architecture.md), and it must agree with
SUMO's: a snapshot of another step (a part that stepped SUMO itself) or a SUMO time that
differs at the end is an internal error (:class:`ClockError`, the run's status error).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_erss.sim.backend import Snapshot

#: how far SUMO's time may differ from the index times the step length (rounding), s
_TIME_TOLERANCE_S = 1e-6


class ClockError(RuntimeError):
    """The clock and SUMO disagree: something stepped SUMO outside the loop."""


@dataclass(frozen=True)
class ClockConfig:
    """The step length (s), the number of steps of the run and the warm-up's steps."""

    step_length_s: float
    steps: int
    warmup_steps: int = 0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.step_length_s) and self.step_length_s > 0.0):
            raise ValueError(f"step_length_s must be > 0, got {self.step_length_s}")
        if self.steps < 0:
            raise ValueError(f"steps must be >= 0, got {self.steps}")
        if self.warmup_steps < 0:
            raise ValueError(f"warmup_steps must be >= 0, got {self.warmup_steps}")

    @property
    def duration_s(self) -> float:
        """The simulated time at the end of the last step."""
        return self.steps * self.step_length_s


class Clock:
    """Where the run is: ``index`` steps done, SUMO at :attr:`time_s`."""

    def __init__(self, config: ClockConfig) -> None:
        self.config = config
        self.index = 0

    @property
    def time_s(self) -> float:
        """The simulated time now (before the next step: SUMO's time), s."""
        return self.index * self.config.step_length_s

    @property
    def at_warmup_end(self) -> bool:
        """The next step is the first after the warm-up."""
        return self.index == self.config.warmup_steps

    @property
    def done(self) -> bool:
        """Every step of the run has been made."""
        return self.index >= self.config.steps

    def advance(self, snap: Snapshot) -> None:
        """SUMO made one step and ``snap`` is what it read: the clock moves one step."""
        self.index += 1
        if snap.step != self.index or abs(snap.time_s - self.time_s) > _TIME_TOLERANCE_S:
            raise ClockError(
                f"SUMO is at step {snap.step} ({snap.time_s:g} s), the loop at step "
                f"{self.index} ({self.time_s:g} s): something stepped SUMO outside the loop"
            )

    def verify(self, sumo_time_s: float) -> None:
        """SUMO's own time agrees with the clock's."""
        if abs(sumo_time_s - self.time_s) > _TIME_TOLERANCE_S:
            raise ClockError(
                f"SUMO's time is {sumo_time_s:g} s, the loop's {self.time_s:g} s after "
                f"{self.index} steps: something stepped SUMO outside the loop"
            )
