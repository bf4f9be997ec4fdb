"""The co-simulation stepped from outside, one SUMO step at a time, with a seam for the
ego's command (what the environment drives the ego with instead of a planner's plan).

It has the interface the co-simulation's own stepping API has (``start``, ``step`` until
an :class:`~sumo_erss.sim.step.Ending`, ``close`` -> outcome, ``command_ego``): when
:class:`~sumo_erss.sim.cosim.CoSimulation` has it, :func:`stepper` returns the
simulation itself; until then :class:`LoopStepper` drives the loop's parts in the loop's
order (docs/gym.md, "The loop").
"""

from __future__ import annotations

from typing import Protocol

from sumo_erss.planning.base import Plan
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.cosim import CoSimulation, RunOutcome, with_traffic_outputs
from sumo_erss.sim.step import Ending, StepState


class Stepper(Protocol):
    """A run stepped from outside."""

    def start(self) -> None: ...
    def step(self) -> StepState | Ending: ...
    def close(self) -> RunOutcome: ...
    def command_ego(self, command: Plan | None) -> None: ...


class LoopStepper:
    """:class:`CoSimulation`'s loop, one step per :meth:`step` (the ego applies the
    command, else the planner's plan, at the start of the next step)."""

    def __init__(self, sim: CoSimulation) -> None:
        self.sim = sim
        self._sumo: SumoBackend | None = None
        self._ending: Ending | None = None
        self._acting: StepState | None = None
        self._command: Plan | None = None

    def start(self) -> None:
        sim = self.sim
        if sim.cfg.sim.traffic_kpis:
            sim.options, sim.traffic_files = with_traffic_outputs(
                sim.options, sim.cfg, sim.geometry, None
            )
        sumo = SumoBackend(sim.options)
        try:
            sumo.start()
        except Exception as exc:  # SUMO refused: the run's status says so
            self._ending = Ending.failure(exc)
            return
        self._sumo = sumo

    def command_ego(self, command: Plan | None) -> None:
        self._command = command

    def step(self) -> StepState | Ending:
        if self._ending is not None:
            return self._ending
        if self._sumo is None:
            raise RuntimeError("LoopStepper.step: call start() first")
        try:
            result = self._step(self._sumo)
        except Exception as exc:  # SUMO failed, or a bug inside the run: status error
            result = Ending.failure(exc)
        if isinstance(result, Ending):
            self._ending = result
        return result

    def _step(self, sumo: SumoBackend) -> StepState | Ending:
        sim = self.sim
        run, clock = sim.run_state, sim.clock
        if self._acting is not None:
            if self._command is not None:
                run.plan = self._command
            sim.ego.act(self._acting)
            self._acting = None
        if clock.index >= clock.config.steps:
            return sim.termination.duration_reached()
        k = clock.index
        for part in sim.before:
            part.before_step(sumo, k, clock.time_s)
        snap = sumo.step()
        clock.advance(snap)
        run.last_time_s = snap.time_s
        end = sim.termination.left_network(snap)
        if end is not None:
            return end
        step = StepState(k, snap)
        for part in sim.after:
            part.after_step(sumo, step)
        end = sim.termination.check(sumo, step)
        if end is not None:
            return end
        if step.ego is not None:
            self._acting = step
        return step

    def close(self) -> RunOutcome:
        sim = self.sim
        end = self._ending or sim.termination.duration_reached()
        self._ending = end
        sumo, self._sumo = self._sumo, None
        try:
            if sumo is not None:
                for vid in sim.takeovers.ids():
                    if vid in sumo.present():
                        sim.takeovers.release(sumo, vid)
                sumo.close()
            return sim._outcome(end, 0.0)
        finally:
            if sim.traffic_files is not None:
                sim.traffic_files.discard()


def stepper(sim: CoSimulation) -> Stepper:
    """The simulation stepped from outside (its own API where it has one)."""
    if hasattr(sim, "command_ego"):
        own: Stepper = sim  # type: ignore[assignment]
        return own
    return LoopStepper(sim)
