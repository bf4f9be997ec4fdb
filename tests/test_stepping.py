"""The loop stepped from outside (docs/architecture.md, "Stepping the loop"): start /
step / close give the run that run() gives, a caller may stop early, and it may command
the ego instead of the planner (a Plan of its own or an Actuation). Real SUMO runs of the
bundled ``merge`` scenario."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

import sumo_erss.runs
from sumo_erss.planning.base import EgoObs, Phase, Plan, SpeedCommand
from sumo_erss.planning.paths import LaneKeepPath
from sumo_erss.sim.cosim import CoSimulation, RunOutcome
from sumo_erss.sim.ego_control import Actuation
from sumo_erss.sim.step import Ending, Status, StepState

_SHORT = {"sim.duration_s": 8.0, "sim.warmup_s": 1.0}


def _sim(planner: str = "eramp-nc", **overrides: object) -> CoSimulation:
    cfg = sumo_erss.runs.load("merge", planner=planner, overrides={**_SHORT, **overrides})
    return CoSimulation(cfg, planner)


def _ego_speeds(outcome: RunOutcome) -> np.ndarray:
    h = outcome.history
    return np.asarray(h["speed"][h["id"] == "ego"], dtype=float)


def test_stepping_by_hand_is_the_run() -> None:
    ran = _sim().run()
    sim = _sim()
    sim.start()
    states = list(sim.steps())
    stepped = sim.close()
    assert stepped.status is ran.status and stepped.reason == ran.reason
    assert [s.index for s in states] == list(range(len(states)))
    assert stepped.events == ran.events
    for column in ("t", "s", "d", "speed", "phase"):
        assert list(stepped.history[column]) == list(ran.history[column]), column


def test_a_caller_may_stop_early_and_every_later_step_says_so() -> None:
    sim = _sim()
    sim.start()
    for _ in range(25):
        state = sim.step()
        assert isinstance(state, StepState)
    outcome = sim.close()
    assert outcome.status is Status.DURATION_REACHED
    assert outcome.sim_time_s == pytest.approx(2.5, abs=1e-9)
    assert isinstance(sim.step(), Ending)


def _drive(sim: CoSimulation, command: Callable[[EgoObs], Plan | Actuation]) -> RunOutcome:
    """Steps the run; commands the ego from its first state on (once)."""
    sim.start()
    commanded = False
    for state in sim.steps():
        if state.ego is not None and not commanded:
            sim.command_ego(command(state.ego))
            commanded = True
    return sim.close()


def test_an_actuation_brakes_the_ego_where_the_planner_would_not() -> None:
    planned = _ego_speeds(_sim().run())
    braked = _ego_speeds(_drive(_sim(), lambda _: Actuation(steer_rad=0.0, accel_mps2=-3.0)))
    assert planned.size == braked.size
    assert braked[-1] < planned[-1] - 5.0
    steps = np.diff(braked[5:])  # (the actuator's lag first)
    assert np.all(steps <= 1e-9) and np.min(steps) == pytest.approx(-0.3, abs=0.02)


def test_an_actuation_beyond_the_limits_is_clipped_to_them() -> None:
    hard = _ego_speeds(_drive(_sim(), lambda _: Actuation(steer_rad=0.0, accel_mps2=-50.0)))
    limit = sumo_erss.runs.load("merge").rss.brake_max_mps2
    assert np.min(np.diff(hard)) >= -limit * 0.1 - 1e-9


def test_a_plan_of_the_callers_own_is_tracked() -> None:
    sim = _sim(**{"sim.duration_s": 15.0})
    keep = _drive(sim, lambda ego: Plan(LaneKeepPath(ego.d_m), SpeedCommand(12.0), Phase.APPROACH))
    assert keep.status is not Status.ERROR, keep.reason
    speeds = _ego_speeds(keep)
    lanes = keep.history["lane"][keep.history["id"] == "ego"]
    assert set(lanes) == {lanes[0]}  # it kept its lane
    assert abs(speeds[-1] - 12.0) < 0.5  # (the planner's target is far above)
    assert math.isfinite(speeds[0]) and speeds[0] > 14.0


def test_an_ego_sumo_drives_cannot_be_commanded() -> None:
    sim = _sim(planner="sumo")
    with pytest.raises(ValueError, match="SUMO drives this ego"):
        sim.command_ego(Actuation(0.0, 0.0))


def test_an_actuation_must_be_finite() -> None:
    with pytest.raises(ValueError, match="Actuation.accel_mps2"):
        Actuation(0.0, math.nan)
