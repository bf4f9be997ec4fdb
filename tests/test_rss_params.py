"""One RSS parameter set per vehicle (docs/responsibility.md): the ego's start speed at the
takeover, the history's margin columns and the monitor judge each vehicle by the same
parameters, the ego's the planner's with the V2V delay folded in. Real SUMO runs."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pytest

import sumo_erss.api as api
from sumo_erss.safety.params import RssParams, rss_preset
from sumo_erss.safety.rss import safe_longitudinal_distance
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.cosim import CoSimulation
from sumo_erss.sim.rss_monitor import RssMonitor
from sumo_erss.sim.step import Status, StepListener, StepState

DELAY_S = 0.3  # the largest V2V delay the bundled coop-faults study sweeps


@dataclass
class Track:
    s_m: float
    speed_mps: float
    length_m: float
    heading_error_rad: float
    vtype: str


@dataclass
class Tracks(StepListener):
    """Every step's perceived vehicles (after the loop's parts: the recorder, the monitor)."""

    ego_id: str
    steps: dict[float, dict[str, Track]] = field(default_factory=dict)
    ego_dangers: dict[float, list[str]] = field(default_factory=dict)

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        if step.ego is None:
            return
        self.steps[step.time_s] = {
            o.id: Track(
                o.s_m,
                o.speed_mps,
                o.length_m,
                o.heading_error_rad,
                v.type_id if (v := step.snap.vehicles.get(o.id)) is not None else "",
            )
            for o in step.tracks.values()
        }
        ego = self.ego_id
        self.ego_dangers[step.time_s] = [
            g.b if g.a == ego else g.a for g in step.dangers if ego in (g.a, g.b)
        ]


def _run(cfg: ScenarioConfig) -> tuple[CoSimulation, Tracks]:
    tracks = Tracks(cfg.ego.id)
    sim = CoSimulation(cfg, cfg.planner.name, listeners=[tracks])
    outcome = sim.run()
    assert outcome.status is not Status.ERROR, outcome.traceback
    return sim, tracks


def _d_long(rear: Track, front: Track, p_rear: RssParams, p_front: RssParams) -> float:
    return float(
        safe_longitudinal_distance(
            rear.speed_mps, front.speed_mps, p_rear, p_front, rear.length_m, front.length_m
        )
    )


def test_the_start_speed_is_rss_safe_as_the_monitor_judges_it_with_v2v_delay() -> None:
    """Issue 28: a takeover 40 m behind a car at 20 m/s with v2v.delay_s = 0.3. The start
    speed was RSS-safe by the scenario's [rss] (0.5 ms delay) only: the monitor, which
    judges the ego by the planner's parameters (0.3 s delay), found it about 11 m inside
    D_rss^long at the takeover (a 39.9 m centre gap, D_rss^long 50.9 m)."""
    overrides = {"vehicles.fv.pos_m": 342.4, "v2v.delay_s": DELAY_S, "sim.duration_s": 2.0}
    cfg = api.load("emergency-brake", planner="eramp-nc", overrides=overrides)
    sim, tracks = _run(cfg)
    events = sim.run_state.events
    limited = [e for e in events if e["kind"] == "insert_speed_limited"]
    assert len(limited) == 1 and limited[0]["leader"] == "fv"
    t0 = min(tracks.steps)  # the takeover's step: the ego's first state
    assert [e["t"] for e in events if e["kind"] == "takeover"] == [pytest.approx(t0)]
    ego, fv = tracks.steps[t0]["ego"], tracks.steps[t0]["fv"]
    monitor: RssMonitor = sim.rss_monitor
    p_ego, p_fv = monitor.params("ego", ego.vtype), monitor.params("fv", fv.vtype)
    assert p_ego.comm_delay_s == DELAY_S and p_fv == cfg.rss  # the monitor's parameters
    fv_along = Track(fv.s_m, fv.speed_mps * math.cos(fv.heading_error_rad), fv.length_m, 0, "")
    gap_m = fv.s_m - ego.s_m
    assert ego.speed_mps == pytest.approx(limited[0]["to_mps"], abs=1e-3)
    assert gap_m >= _d_long(ego, fv_along, p_ego, p_fv)
    assert tracks.ego_dangers[t0] == []  # the monitor sees no danger at the takeover
    assert not [e for e in sim.rss_monitor.events() if "ego" in e["vehicles"]]


def test_the_histories_margins_use_the_monitors_parameters() -> None:
    """A real merge-dense run with v2v.delay_s = 0.3 and SUMO's traffic judged by another
    preset: every margin column of every row is the centre gap minus D_rss^long with each
    vehicle's own parameters, those the monitor judges it by (the ego's the planner's)."""
    overrides = {"v2v.delay_s": DELAY_S, "background.rss_preset": "ieee9304756-aggressive"}
    cfg = api.load("merge-dense", planner="eramp-c", seed=1, overrides=overrides)
    sim, tracks = _run(cfg)
    monitor = sim.rss_monitor
    ours = {v.id for v in cfg.vehicles}

    def params(vid: str, track: Track) -> RssParams:
        expected = (
            cfg.rss.with_(comm_delay_s=DELAY_S)
            if vid == cfg.ego.id
            else (cfg.rss if vid in ours else rss_preset("ieee9304756-aggressive"))
        )
        assert monitor.params(vid, track.vtype) == expected
        return expected

    h = sim.history.recorder.table()
    checked = {"ego": 0, "ours": 0, "sumo": 0}
    for k in range(len(h["t"])):
        t, me = float(h["t"][k]), str(h["id"][k])
        step = tracks.steps.get(t)
        if step is None or me not in step:
            continue
        for prefix in ("lead", "follow", "tlead", "tfollow"):
            other = str(h[f"{prefix}_id"][k])
            if other in ("", "nan") or other not in step:
                continue
            a, b = step[me], step[other]
            rear, front = ((a, me), (b, other)) if "lead" in prefix else ((b, other), (a, me))
            centre = front[0].s_m - rear[0].s_m
            d = _d_long(rear[0], front[0], params(rear[1], rear[0]), params(front[1], front[0]))
            assert float(h[f"{prefix}_rss_margin_m"][k]) == pytest.approx(centre - d, abs=1e-6)
            kind = "ego" if cfg.ego.id in (me, other) else ("ours" if other in ours else "sumo")
            checked[kind] += 1
    assert all(n > 10 for n in checked.values()), checked


def test_the_planner_assumes_the_scenarios_parameters_of_the_others() -> None:
    """The V2V delay is the ego's own: its rules fold it into the ego's response time, not
    into the other vehicles' (the monitor judges SUMO's cars and the platoon by the
    scenario's [rss])."""
    import sumo_erss.api as api
    from sumo_erss.road.merge import merge_geometry
    from sumo_erss.sim.parts import planner_context
    from sumo_erss.vehicle.bicycle import BicycleParams

    cfg = api.load("merge-dense", overrides={"v2v.delay_s": 0.3})
    r = cfg.road
    geo = merge_geometry(cfg.network, r.target_lanes, r.merge_lanes, r.left_lanes)
    ctx = planner_context(cfg, geo, BicycleParams())
    assert ctx.rss.comm_delay_s == 0.3
    assert ctx.assumed_rss == cfg.rss and ctx.assumed_rss.comm_delay_s == cfg.rss.comm_delay_s
