"""The loop's timing is one timer watching it (docs/architecture.md, "Timing"): run.json's
timing holds every wall time the bench reads, each part inside the one that holds it. A
real SUMO run of ``merge-dense`` (a connected platoon, so the fleet's share is measured)
and the timer's wrapper on a listener of its own."""

from __future__ import annotations

import time

import pytest

import sumo_erss
from sumo_erss.sim.backend import Snapshot, SumoBackend
from sumo_erss.sim.step import StepListener, StepState
from sumo_erss.sim.timing import LoopTimer, Share, Timing


def test_run_json_timing_nests_each_part_in_the_one_that_holds_it() -> None:
    r = sumo_erss.run("merge-dense", planner="eramp-c", seed=1, overrides={"sim.duration_s": 12.0})
    assert r.status != "error", r.reason
    t = r.timing
    assert 0.0 < t["loop_after_warmup_s"] < t["loop_s"] < t["wall_s"]
    assert 0.0 < t["sumo_s"] < t["loop_s"]
    assert 0.0 < t["monitor_s"] < t["loop_after_warmup_s"]
    assert 0.0 < t["fleet_s"] < t["loop_s"] - t["sumo_s"]
    assert t["connected_steps"] > 0  # the platoon, commanded every step it is in
    assert t["sim_s_per_wall_s"] == pytest.approx(t["sim_s"] / t["wall_s"])


class _Sleeps(StepListener):
    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        time.sleep(0.002)


def test_a_timed_part_counts_into_its_share_and_the_monitor_only_after_the_warm_up() -> None:
    timer = LoopTimer(warmup_steps=3)
    fleet = timer.timed(_Sleeps(), Share.FLEET)
    monitor = timer.timed(_Sleeps(), Share.MONITOR)
    for k in range(5):
        step = StepState(k, Snapshot(k, 0.1 * k, {}, (), ()))
        fleet.after_step(None, step)  # type: ignore[arg-type]
        monitor.after_step(None, step)  # type: ignore[arg-type]
    report = timer.report()
    assert report.fleet_s >= 5 * 0.002
    assert 2 * 0.002 <= report.monitor_s < report.fleet_s  # steps 3 and 4 alone


def test_a_timing_is_never_negative() -> None:
    with pytest.raises(ValueError, match="Timing.loop_s"):
        Timing(loop_s=-1.0)
