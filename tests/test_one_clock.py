"""One clock (docs/architecture.md): the loop alone steps SUMO and owns the step index, the
simulated time and the warm-up; the time agrees with SUMO's own. Real SUMO runs of the
bundled ``merge`` scenario (the ego is taken over in its first tenths of a second)."""

from __future__ import annotations

from pathlib import Path

import pytest

import sumo_erss
import sumo_erss.sim.cosim
from sumo_erss.sim.backend import Snapshot, SumoBackend
from sumo_erss.sim.step import StepListener, StepState

HERE = Path(__file__).resolve().parent


@pytest.fixture(autouse=True)
def _importable(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.syspath_prepend(str(HERE))


class _SumoTimes(StepListener):
    """Per step: the loop's index and time, SUMO's own time; when ``main`` departed."""

    def __init__(self) -> None:
        self.before: list[tuple[int, float, float]] = []
        self.after: list[tuple[int, float, float]] = []
        self.departed_s: float | None = None

    def before_step(self, sumo: SumoBackend, index: int, t_s: float) -> None:
        self.before.append((index, t_s, float(sumo.api.simulation.getTime())))

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        self.after.append((step.index, step.time_s, float(sumo.api.simulation.getTime())))
        if self.departed_s is None and "main" in sumo.present():
            self.departed_s = float(sumo.api.vehicle.getDeparture("main"))


def test_a_vehicle_departing_after_the_takeover_is_inserted_at_its_time() -> None:
    seen = _SumoTimes()
    ov = {"sim.duration_s": 6.0, "sim.warmup_s": 1.0, "vehicles.main.depart_s": 2.5}
    r = sumo_erss.run("merge", planner="eramp-nc", overrides=ov, listeners=[seen])
    assert r.status != "error", r.reason
    takeover = next(e for e in r.events if e["kind"] == "takeover")
    requested = next(
        e for e in r.events if e["kind"] == "insert_requested" and e["vehicle"] == "main"
    )
    assert float(takeover["t"]) < 3.5 - 1.0  # the ego was taken over well before
    assert requested["t"] == pytest.approx(3.5, abs=1e-9)
    assert seen.departed_s == pytest.approx(3.5, abs=1e-9)  # SUMO's depart time
    # every part of every step saw SUMO's own time
    assert all(t == pytest.approx(sumo_t, abs=1e-9) for _, t, sumo_t in seen.before)
    assert all(t == pytest.approx(sumo_t, abs=1e-9) for _, t, sumo_t in seen.after)


def test_a_run_lasts_its_configured_duration_and_no_part_steps_sumo(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    calls: list[int] = []

    class Counting(SumoBackend):
        def step(self) -> Snapshot:
            calls.append(1)
            return super().step()

    monkeypatch.setattr(sumo_erss.sim.cosim, "SumoBackend", Counting)
    seen = _SumoTimes()
    ov = {"sim.duration_s": 6.0, "sim.warmup_s": 1.0}
    r = sumo_erss.run(
        "merge", planner="study_planners:KeepLanePlanner", overrides=ov, listeners=[seen]
    )
    assert r.status in ("timeout", "duration_reached", "merge_failed"), r.reason
    assert r.timing["sim_s"] == pytest.approx(7.0, abs=1e-9)
    assert [a[0] for a in seen.after] == list(range(70))
    assert seen.after[-1][1] == pytest.approx(7.0, abs=1e-9)
    assert len(calls) == len(seen.after) == 70  # the loop's steps, and no other
    ego = r.history[r.history["id"] == "ego"]
    assert float(ego["t"].iloc[-1]) == pytest.approx(7.0, abs=1e-9)


class _Stepper(StepListener):
    """Steps SUMO itself at one step: through the backend, or past it."""

    def __init__(self, at: int, direct: bool) -> None:
        self.at, self.direct = at, direct

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        if step.index == self.at:
            if self.direct:
                sumo.api.simulationStep()
            else:
                sumo.step()


@pytest.mark.parametrize(("at", "direct"), [(20, False), (29, True)])
def test_a_part_that_steps_sumo_makes_the_run_an_error(at: int, direct: bool) -> None:
    ov = {"sim.duration_s": 3.0}
    r = sumo_erss.run("merge", planner="eramp-nc", overrides=ov, listeners=[_Stepper(at, direct)])
    assert r.status == "error"
    assert r.reason.startswith("ClockError: ") and "outside the loop" in r.reason
