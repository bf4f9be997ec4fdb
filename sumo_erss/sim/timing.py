"""The loop's wall-clock timing, in one object that watches the loop (as nuPlan's
``TimingCallback`` watches its simulation): no part of a step times itself.

:class:`LoopTimer` is told when the run starts, when its loop starts, when the warm-up
ends and when the loop ends; it times SUMO's step (:meth:`LoopTimer.sumo_step`) and wraps
the parts whose share ``sumo-erss bench`` reports (:meth:`LoopTimer.timed`: the RSS
monitor, the connected vehicles' V2V and commands). It reports one :class:`Timing`, which
is ``run.json``'s ``timing`` (docs/performance.md). The simulated time is the clock's
(:mod:`.clock`), not this.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from enum import Enum

from sumo_erss.sim.backend import Snapshot, SumoBackend
from sumo_erss.sim.step import StepListener, StepState


class Share(Enum):
    """A part of the loop whose wall time is reported on its own."""

    MONITOR = "monitor"  # the RSS monitor, after the warm-up
    FLEET = "fleet"  # the connected vehicles' V2V delivery, beacons and commands


@dataclass(frozen=True)
class Timing:
    """One run's wall times (s) and the connected vehicles commanded over its steps."""

    wall_s: float = 0.0  # the whole run: SUMO's start-up, the loop and its close
    sumo_s: float = 0.0  # inside SUMO's step
    loop_s: float = 0.0  # the stepping loop alone (no SUMO start-up or close)
    loop_after_warmup_s: float = 0.0  # the loop's part after the warm-up
    monitor_s: float = 0.0  # the RSS monitor's part of the loop after the warm-up
    fleet_s: float = 0.0  # the connected vehicles' V2V and commands
    connected_steps: int = 0  # connected vehicles commanded, summed over the steps

    def __post_init__(self) -> None:
        for name, value in vars(self).items():
            if not value >= 0:
                raise ValueError(f"Timing.{name}: must be >= 0, got {value}")


class _Timed(StepListener):
    """``part`` with its ``after_step`` timed into ``share`` from step ``from_index`` on."""

    def __init__(self, part: StepListener, timer: LoopTimer, share: Share, from_index: int) -> None:
        self.part = part
        self.timer = timer
        self.share = share
        self.from_index = from_index

    def before_step(self, sumo: SumoBackend, index: int, t_s: float) -> None:
        self.part.before_step(sumo, index, t_s)

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        t0 = time.perf_counter()
        self.part.after_step(sumo, step)
        if step.index >= self.from_index:
            self.timer.shares[self.share] += time.perf_counter() - t0


class LoopTimer(StepListener):
    """Watches one run's loop; as a step listener it counts the commanded vehicles."""

    def __init__(self, warmup_steps: int) -> None:
        self.warmup_steps = warmup_steps
        self.shares = dict.fromkeys(Share, 0.0)
        self.sumo_s = 0.0
        self.connected_steps = 0
        self._run_at: float | None = None
        self._loop_from: float | None = None
        self._warm_from: float | None = None
        self._loop_to: float | None = None

    def timed(self, part: StepListener, share: Share) -> StepListener:
        """``part``, its wall time counted in ``share`` (the monitor's after the warm-up
        alone: the bench compares it with the loop after the warm-up)."""
        from_index = self.warmup_steps if share is Share.MONITOR else 0
        return _Timed(part, self, share, from_index)

    def run_started(self) -> None:
        self._run_at = time.perf_counter()

    def loop_started(self) -> None:
        self._loop_from = self._warm_from = time.perf_counter()

    def warmup_ended(self) -> None:
        self._warm_from = time.perf_counter()

    def loop_ended(self) -> None:
        if self._loop_from is not None and self._loop_to is None:
            self._loop_to = time.perf_counter()

    def sumo_step(self, sumo: SumoBackend) -> Snapshot:
        """SUMO's step, timed."""
        t0 = time.perf_counter()
        snap = sumo.step()
        self.sumo_s += time.perf_counter() - t0
        return snap

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        self.connected_steps += len(step.commands)

    def report(self) -> Timing:
        """What was measured until now (a loop that never started: 0)."""
        now = time.perf_counter()
        loop_to = self._loop_to if self._loop_to is not None else now
        loop_s = loop_to - self._loop_from if self._loop_from is not None else 0.0
        warm_s = loop_to - self._warm_from if self._warm_from is not None else 0.0
        return Timing(
            wall_s=now - self._run_at if self._run_at is not None else 0.0,
            sumo_s=self.sumo_s,
            loop_s=loop_s,
            loop_after_warmup_s=warm_s,
            monitor_s=self.shares[Share.MONITOR],
            fleet_s=self.shares[Share.FLEET],
            connected_steps=self.connected_steps,
        )
