"""The co-simulation loop: one readable loop from SUMO step to SUMO command.

Each step the loop's parts run in this order (each a :class:`~.step.StepListener`):

=====================  ============================================================
before SUMO's step     :class:`~.insertion.Insertion`, the ego control (moveToXY)
after SUMO's step      :class:`~.adoption.Adoption`, the ego control (takeover),
                       :class:`~.perception.Perception`, :class:`~.v2v_round.V2VRound`
                       (V2V, the ego's plan, the connected vehicles' commands),
                       :class:`~.collisions.CollisionCheck`,
                       :class:`~.recorder.HistoryRecorder`, then the user's listeners
then                   :class:`~.termination.Termination`'s rules, and the ego control
                       applies the plan (:mod:`.ego_control`)
=====================  ============================================================

A run ends in a :class:`RunOutcome`; KPIs are computed afterwards from the history alone
(``metrics/kpis.py``).
"""

from __future__ import annotations

import dataclasses
import math
import shutil
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_erss.comm.v2v import V2VBus
from sumo_erss.metrics.history_table import HistoryTable
from sumo_erss.metrics.merge_sources import run_merges
from sumo_erss.metrics.traffic import dangerous_by_type, traffic_kpis
from sumo_erss.planning.base import PlannerContext, SteeringLimits
from sumo_erss.planning.registry import make_planner, planner_entry
from sumo_erss.road.merge import MergeGeometry, merge_geometry
from sumo_erss.safety.erss_coop import PlatoonSpacing
from sumo_erss.safety.params import VehicleSize
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.sim.adoption import Adoption
from sumo_erss.sim.backend import SumoBackend, SumoOptions
from sumo_erss.sim.clock import Clock, ClockConfig
from sumo_erss.sim.collisions import CollisionCheck
from sumo_erss.sim.ego_control import BicycleEgo, EgoControl, SumoDrivenEgo
from sumo_erss.sim.fleet import ConnectedFleet
from sumo_erss.sim.insertion import Insertion
from sumo_erss.sim.perception import Perception
from sumo_erss.sim.recorder import HistoryRecorder
from sumo_erss.sim.rss_monitor import RssMonitor
from sumo_erss.sim.rss_params import VehicleRss, planner_rss
from sumo_erss.sim.scripted import ScriptedObstacles
from sumo_erss.sim.step import Ending, RunState, Status, StepListener, StepState
from sumo_erss.sim.takeover import Takeovers
from sumo_erss.sim.termination import Termination
from sumo_erss.sim.traffic_outputs import TrafficOutputs, traffic_outputs
from sumo_erss.sim.v2v_round import V2VRound
from sumo_erss.vehicle.bicycle import BicycleParams
from sumo_erss.vehicle.tracking import PathTracker, SpeedTracker, TrackingParams


@dataclass
class RunOutcome:
    """What the loop produced: status, reason, history, events, timing."""

    status: Status
    reason: str
    history: HistoryTable  # read by column; ``.frame()`` is the DataFrame
    events: list[dict[str, Any]] = field(default_factory=list)
    wall_time_s: float = 0.0
    sim_time_s: float = 0.0
    sumo_time_s: float = 0.0
    merged: bool = False
    loop_time_s: float = 0.0  # the stepping loop alone (no SUMO start-up or close), s
    after_warmup_s: float = 0.0  # the loop's part after the warm-up, s
    monitor_s: float = 0.0  # the RSS monitor's part of the loop, s
    fleet_s: float = 0.0  # the connected vehicles' V2V and commands, s
    connected_steps: int = 0  # connected vehicles commanded, summed over the steps
    #: the traffic KPIs (``kpis``), the RSS monitor's totals and the dangerous rate by type
    traffic: dict[str, Any] = field(default_factory=dict)
    traceback: str = ""  # status error from an exception: where it was raised


def sumo_output_files(cfg: ScenarioConfig, folder: Path) -> tuple[tuple[str, Path], ...]:
    """Where SUMO writes the scenario's ``sim.sumo_outputs`` in ``folder`` (by kind)."""
    ext = cfg.sim.sumo_output_format
    return tuple((kind, folder / f"{kind}.{ext}") for kind in cfg.sim.sumo_outputs)


@dataclass(frozen=True)
class GuiOptions:
    """sumo-gui: the delay per step (ms), and whether the window stays open at the end."""

    delay_ms: float = 0.0
    stay: bool = False


def gui_settings_xml(geometry: MergeGeometry, delay_ms: float) -> str:
    """sumo-gui view settings that centre the merge zone (the acceleration lane and 100 m
    either side) in the window."""
    g = geometry
    s_mid = 0.5 * (g.merge_start_s_m + g.merge_end_s_m)
    x, y = g.reference.to_xy(s_mid, 0.5 * g.merge_lane_d_m)
    span_m = g.merge_end_s_m - g.merge_start_s_m + 200.0
    # sumo-gui's zoom is a percentage of the view that shows the whole network
    zoom = 100.0 * max(g.reference.length_m / span_m, 1.0)
    return (
        "<viewsettings>\n"
        '    <scheme name="real world"/>\n'
        f'    <viewport zoom="{zoom:.1f}" x="{float(x):.2f}" y="{float(y):.2f}"/>\n'
        f'    <delay value="{delay_ms:g}"/>\n'
        "</viewsettings>\n"
    )


def sumo_options(
    cfg: ScenarioConfig,
    backend: str = "libsumo",
    gui: bool | GuiOptions = False,
    output_dir: Path | None = None,
    gui_settings: Path | None = None,
) -> SumoOptions:
    outputs = sumo_output_files(cfg, output_dir) if output_dir is not None else ()
    additional = cfg.additional
    view = gui if isinstance(gui, GuiOptions) else GuiOptions()
    return SumoOptions(
        net_file=cfg.network,
        route_files=cfg.background.route_files,
        scale=cfg.background.scale,
        additional_files=additional,
        step_length_s=cfg.sim.step_length_s,
        seed=cfg.seed,
        lateral_resolution_m=cfg.sim.lateral_resolution_m,
        backend=backend,
        gui=bool(gui),
        extra_args=cfg.sim.sumo_args,
        outputs=outputs,
        gui_delay_ms=view.delay_ms,
        gui_stay=view.stay,
        gui_settings=gui_settings,
    )


def with_traffic_outputs(
    options: SumoOptions, cfg: ScenarioConfig, geometry: MergeGeometry, output_dir: Path | None
) -> tuple[SumoOptions, TrafficOutputs]:
    """``options`` with the SUMO outputs the traffic KPIs are read from added (in a
    temporary folder of their own; those the scenario writes into ``output_dir`` already
    are read from there): what :meth:`CoSimulation.run` starts SUMO with."""
    user = dict(sumo_output_files(cfg, output_dir)) if output_dir is not None else {}
    files = traffic_outputs(cfg, geometry, user)
    extra = (files.additional,) if files.additional else ()
    return (
        dataclasses.replace(
            options,
            outputs=(*options.outputs, *files.outputs),
            additional_files=(*options.additional_files, *extra),
            extra_args=(*options.extra_args, *files.args),
        ),
        files,
    )


def planner_context(
    cfg: ScenarioConfig, geometry: MergeGeometry, vehicle: BicycleParams
) -> PlannerContext:
    """What the planner is initialised with: the road, its parameters, the ego's size."""
    rss = planner_rss(cfg)  # (the V2V delay folded in)
    has_platoon = any(v.role == "platoon" for v in cfg.vehicles)
    spacing = PlatoonSpacing(cfg.platoon.time_gap_s, cfg.platoon.d_min_m) if has_platoon else None
    return PlannerContext(
        geometry,
        cfg.planner,
        rss,
        VehicleSize(vehicle.length_m, vehicle.width_m),
        cfg.sim.step_length_s,
        cfg.ego.id,
        platoon_spacing=spacing,
        steering=SteeringLimits(
            math.tan(vehicle.max_steer_rad) / vehicle.wheelbase_m,
            2.0 * vehicle.max_steer_rad / vehicle.max_steer_rate_radps,
        ),
        coop_reaction_s=(
            cfg.v2v.delay_s + cfg.v2v.response_delay_s + 2.0 * cfg.sim.control_period_s
        ),
        brake_delay_s=(
            cfg.actuator.lag_s + cfg.rss.brake_max_mps2 / (2.0 * cfg.actuator.brake_jerk_mps3)
        ),
        others_rss=cfg.rss,  # (the V2V delay is the ego's own, not the others')
    )


class CoSimulation:
    """One scenario run with one planner. Build, then call :meth:`run` once."""

    def __init__(
        self,
        cfg: ScenarioConfig,
        planner_name: str,
        backend: str = "libsumo",
        gui: bool | GuiOptions = False,
        listeners: Sequence[StepListener] = (),
        output_dir: Path | None = None,
    ) -> None:
        self.cfg = cfg
        self.geometry = merge_geometry(
            cfg.network, cfg.road.target_lanes, cfg.road.merge_lanes, cfg.road.left_lanes
        )
        vehicle = BicycleParams()
        context = planner_context(cfg, self.geometry, vehicle)
        self.planner = make_planner(planner_name, context)
        # each vehicle's RSS parameters, the ego's the planner's: one set for all parts
        self.rss = VehicleRss.of_scenario(cfg, context.rss)
        native = not planner_entry(planner_name).drives_ego  # SUMO drives the ego
        self._output_dir = output_dir
        # the GUI's view settings and the traffic KPIs' SUMO outputs get their temporary
        # folders when the run starts (run()), so a simulation built but never run leaves
        # nothing behind
        self._gui_dir: Path | None = None
        self.traffic_files: TrafficOutputs | None = None
        self.options = sumo_options(cfg, backend, gui, output_dir)
        self.run_state = run = RunState()
        sim = cfg.sim
        steps = ClockConfig(sim.step_length_s, sim.steps, round(sim.warmup_s / sim.step_length_s))
        self.clock = Clock(steps)  # the loop's alone (_loop)
        self._loop_s = 0.0  # wall time of the stepping loop alone, s
        self._after_warmup_s = 0.0  # ... of its part after the warm-up, s
        self._warm_at = 0.0
        self.takeovers = Takeovers()
        self.fleet = ConnectedFleet(cfg, V2VBus(cfg.v2v, cfg.seed), cfg.ego.id)
        self.obstacles = ScriptedObstacles(cfg)
        ego_id = cfg.ego.id
        perception = Perception(
            self.geometry, vehicle, cfg.road.left_lanes, ego_id, self.fleet, run, self.fleet.ids
        )
        self.ego = self._ego_control(cfg, vehicle, perception, native)
        self.collisions = CollisionCheck(ego_id, vehicle, run, perception.on_corridor)
        self.rss_monitor = RssMonitor(cfg, self.rss)
        self.history = HistoryRecorder(
            self.geometry, vehicle, self.rss, ego_id, self.fleet.roles, native, run
        )
        self.termination = Termination(cfg, self.geometry, not native, run)
        self.before: tuple[StepListener, ...] = (
            Insertion(cfg.vehicles, cfg.sim.warmup_s, run),
            self.ego,
            *listeners,
        )
        self.after: tuple[StepListener, ...] = (
            Adoption(self.fleet, self.obstacles, self.takeovers),
            self.ego,
            perception,
            V2VRound(
                self.planner,
                self.fleet,
                ego_id,
                cfg.sim.control_every,
                cfg.sim.step_length_s,
                run,
                self.takeovers,
            ),
            self.collisions,
            self.rss_monitor,
            self.history,
            *listeners,
        )

    def _ego_control(
        self, cfg: ScenarioConfig, vehicle: BicycleParams, perception: Perception, native: bool
    ) -> EgoControl:
        if native:
            return SumoDrivenEgo(cfg, vehicle, perception, self.takeovers, self.run_state)
        tp = TrackingParams(
            accel_limit_mps2=cfg.planner.accel_mps2, brake_limit_mps2=cfg.rss.brake_max_mps2
        )
        tracker = PathTracker(self.geometry.reference, vehicle, tp)
        speed = SpeedTracker(tp, cfg.actuator, cfg.planner.brake_comfort_mps2)
        run = self.run_state
        return BicycleEgo(cfg, vehicle, perception, self.takeovers, run, tracker, speed, self.rss)

    # ------------------------------------------------------------------ the loop
    def run(self) -> RunOutcome:
        started = time.perf_counter()
        try:
            if self.options.gui:
                self._gui_settings()
            if self.cfg.sim.traffic_kpis:
                self.options, self.traffic_files = with_traffic_outputs(
                    self.options, self.cfg, self.geometry, self._output_dir
                )
            return self._run(started)
        finally:
            if self._gui_dir is not None:
                shutil.rmtree(self._gui_dir, ignore_errors=True)
            if self.traffic_files is not None:  # (after the KPIs were read from it)
                self.traffic_files.discard()

    def _gui_settings(self) -> None:
        """sumo-gui's view settings, in a temporary folder removed when the run ends."""
        self._gui_dir = folder = Path(tempfile.mkdtemp(prefix="sumo-erss-gui-"))
        settings = folder / "view.xml"
        xml = gui_settings_xml(self.geometry, self.options.gui_delay_ms)
        settings.write_text(xml, encoding="utf-8")
        self.options = dataclasses.replace(self.options, gui_settings=settings)

    def _run(self, started: float) -> RunOutcome:
        try:
            with SumoBackend(self.options) as sumo:
                t_loop = time.perf_counter()
                end = self._loop(sumo)
                self.clock.verify(float(sumo.api.simulation.getTime()))  # SUMO's own
                done = time.perf_counter()
                self._loop_s = done - t_loop
                self._after_warmup_s = done - self._warm_at
                for vid in self.takeovers.ids():
                    if vid in sumo.present():
                        self.takeovers.release(sumo, vid)
        except Exception as exc:  # SUMO failed, or a bug inside the run: status error
            end = Ending.failure(exc)  # (bad input was refused before SUMO started)
        return self._outcome(end, time.perf_counter() - started)

    def _loop(self, sumo: SumoBackend) -> Ending:
        """The steps: the clock is advanced here alone (no part steps SUMO)."""
        run, clock = self.run_state, self.clock
        self._warm_at = time.perf_counter()
        for k in clock.ticks():
            if clock.at_warmup_end:
                self._warm_at = time.perf_counter()  # the loop after the warm-up starts
            for part in self.before:
                part.before_step(sumo, k, clock.time_s)
            t0 = time.perf_counter()
            snap = sumo.step()
            run.sumo_time_s += time.perf_counter() - t0
            clock.advance(snap)
            run.last_time_s = snap.time_s
            end = self.termination.left_network(snap)
            if end is not None:
                return end
            step = StepState(k, snap)
            for part in self.after:
                part.after_step(sumo, step)
            end = self.termination.check(sumo, step)
            if end is not None:
                return end
            if step.ego is not None:
                self.ego.act(step)
        return self.termination.duration_reached()

    def _outcome(self, end: Ending, wall_s: float) -> RunOutcome:
        run = self.run_state
        events = sorted(
            run.events
            + self.fleet.events()
            + self.obstacles.events
            + self.collisions.geom_log.events
            + self.collisions.sumo_log.events
            + self.rss_monitor.events(),
            key=lambda e: float(e["t"]),
        )
        history = self.history.recorder.table()
        try:
            traffic = self._traffic(events, history)
        except Exception as exc:  # a bug in the traffic KPIs: the run's status says so
            traffic = {}
            end = end if end.status is Status.ERROR else Ending.failure(exc)
        return RunOutcome(
            status=end.status,
            reason=end.reason,
            history=history,
            events=events,
            wall_time_s=wall_s,
            sim_time_s=run.last_time_s,
            sumo_time_s=run.sumo_time_s,
            merged=run.merged_at_s is not None,
            loop_time_s=self._loop_s,
            after_warmup_s=self._after_warmup_s,
            monitor_s=self.rss_monitor.wall_s,
            fleet_s=run.fleet_time_s,
            connected_steps=run.connected_steps,
            traffic=traffic,
            traceback=end.traceback,
        )

    def _traffic(self, events: list[dict[str, Any]], history: HistoryTable) -> dict[str, Any]:
        """The traffic KPIs (metrics/traffic.py) and the RSS monitor's totals; SUMO has
        closed, so its outputs are complete. Our temporary outputs are deleted."""
        totals: dict[str, Any] = dict(self.rss_monitor.summary())
        cfg = self.cfg
        ours = frozenset({cfg.ego.id, *(v.id for v in cfg.vehicles)})
        ego_rows = history["t"][history["id"] == cfg.ego.id]
        t_from = float(ego_rows[0]) if len(ego_rows) else cfg.sim.warmup_s
        km = float(totals["background_vehicle_km"])
        files = self.traffic_files.files if self.traffic_files is not None else {}
        totals["kpis"] = traffic_kpis(
            files, events, cfg.ego.id, ours, km, t_from, self.run_state.last_time_s
        )
        totals["dangerous_per_veh_km_by_type"] = dangerous_by_type(events, ours, km)
        rows, kpis = run_merges(files, self.geometry, history, cfg.additional, ours)
        totals["merges"], totals["kpis"] = rows, {**totals["kpis"], **kpis}  # merges.csv
        return totals
