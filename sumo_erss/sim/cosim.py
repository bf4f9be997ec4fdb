"""The co-simulation loop: one readable loop from SUMO step to SUMO command.

Per step:  backend.step() -> snapshot -> (every control period) perception ->
planner.plan(observation) -> tracking -> bicycle model -> moveToXY -> monitor +
recorder. A run ends in a :class:`RunOutcome`; KPIs are computed afterwards
from the history alone (``metrics/kpis.py``).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from sumo_erss.comm.v2v import Delivered, V2VBus
from sumo_erss.planning.base import (
    EgoObs,
    ObjectObs,
    Observation,
    Phase,
    Plan,
    PlannerContext,
    SteeringLimits,
)
from sumo_erss.planning.registry import make_planner, planner_entry
from sumo_erss.road.merge import MergeGeometry, merge_geometry
from sumo_erss.safety.erss import PlatoonSpacing
from sumo_erss.safety.params import VehicleSize
from sumo_erss.safety.rss import max_safe_rear_speed
from sumo_erss.scenario.config import ScenarioConfig, VehicleConfig
from sumo_erss.sim.backend import (
    LaneChangeMode,
    Snapshot,
    SpeedMode,
    SumoBackend,
    SumoError,
    SumoOptions,
    VehicleSnapshot,
)
from sumo_erss.sim.fleet import ConnectedFleet
from sumo_erss.sim.monitor import Box, CollisionLog, PairMeasure, boxes_overlap, measure
from sumo_erss.sim.recorder import Recorder
from sumo_erss.sim.scripted import ScriptedObstacles
from sumo_erss.sim.takeover import Takeovers
from sumo_erss.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from sumo_erss.vehicle.tracking import PathTracker, SpeedTracker, TrackingParams, wrap_angle

_INSERT_TIMEOUT_S = 20.0  # SUMO retries an insertion every step while traffic blocks the spot


def _pair(a: str, b: str) -> tuple[str, str]:
    return (a, b) if a <= b else (b, a)


def _pair_columns(
    lead: PairMeasure | None, follow: PairMeasure | None, prefix: str = ""
) -> dict[str, object]:
    """The monitor's leader / follower columns of one history row."""
    out: dict[str, object] = {}
    for name, m in ((f"{prefix}lead", lead), (f"{prefix}follow", follow)):
        out[f"{name}_id"] = m.other if m else ""
        out[f"{name}_gap_m"] = m.gap_m if m else math.nan
        out[f"{name}_ttc_s"] = m.ttc_s if m else math.nan
        out[f"{name}_rss_margin_m"] = m.rss_margin_m if m else math.nan
    return out


#: the RSS-safe start keeps this much more than D_rss^long (rounding at the edge), m
_START_MARGIN_M = 0.01


def _partners(pairs: set[tuple[str, str]], vid: str) -> str:
    """';'-joined ids of the vehicles ``vid`` is in contact with."""
    return ";".join(sorted({p for pair in pairs if vid in pair for p in pair if p != vid}))


@dataclass
class RunOutcome:
    """What the loop produced: status, reason, history, events, timing."""

    status: str
    reason: str
    history: pd.DataFrame
    events: list[dict[str, Any]] = field(default_factory=list)
    wall_time_s: float = 0.0
    sim_time_s: float = 0.0
    sumo_time_s: float = 0.0
    merged: bool = False


def sumo_options(cfg: ScenarioConfig, backend: str = "libsumo", gui: bool = False) -> SumoOptions:
    return SumoOptions(
        net_file=cfg.network,
        route_files=(cfg.background.route_file,),
        additional_files=cfg.additional,
        step_length_s=cfg.sim.step_length_s,
        seed=cfg.seed,
        lateral_resolution_m=cfg.sim.lateral_resolution_m,
        backend=backend,
        gui=gui,
    )


class CoSimulation:
    """One scenario run with one planner. Build, then call :meth:`run` once."""

    def __init__(
        self, cfg: ScenarioConfig, planner_name: str, backend: str = "libsumo", gui: bool = False
    ) -> None:
        self.cfg = cfg
        self.geometry: MergeGeometry = merge_geometry(
            cfg.network, cfg.road.target_lanes, cfg.road.merge_lanes, cfg.road.left_lanes
        )
        self.vehicle = BicycleParams()
        self._route_end_s: float | None = None
        self.ego_size = VehicleSize(self.vehicle.length_m, self.vehicle.width_m)
        # the planner never assumes less V2V delay (rho_cd in Lemma 1) than the link has
        rss = cfg.rss.with_(comm_delay_s=max(cfg.rss.comm_delay_s, cfg.v2v.delay_s))
        has_platoon = any(v.role == "platoon" for v in cfg.vehicles)
        spacing = (
            PlatoonSpacing(cfg.platoon.time_gap_s, cfg.platoon.d_min_m) if has_platoon else None
        )
        ctx = PlannerContext(
            self.geometry,
            cfg.planner,
            rss,
            self.ego_size,
            cfg.sim.step_length_s,
            cfg.ego.id,
            platoon_spacing=spacing,
            steering=SteeringLimits(
                math.tan(self.vehicle.max_steer_rad) / self.vehicle.wheelbase_m,
                2.0 * self.vehicle.max_steer_rad / self.vehicle.max_steer_rate_radps,
            ),
            coop_reaction_s=(
                cfg.v2v.delay_s + cfg.v2v.response_delay_s + 2.0 * cfg.sim.control_period_s
            ),
        )
        self.planner = make_planner(planner_name, ctx)
        self.native = not planner_entry(planner_name).drives_ego  # SUMO drives the ego
        self.options = sumo_options(cfg, backend, gui)
        tp = TrackingParams(
            accel_limit_mps2=cfg.planner.accel_mps2, brake_limit_mps2=cfg.rss.brake_max_mps2
        )
        self.model = BicycleModel(self.vehicle, cfg.sim.substep_s)
        self.tracker = PathTracker(self.geometry.reference, self.vehicle, tp)
        self.speed = SpeedTracker(tp)
        self.recorder = Recorder()
        self.events: list[dict[str, Any]] = []
        self.geom_log = CollisionLog()
        self.sumo_log = CollisionLog()
        self.fleet = ConnectedFleet(cfg, V2VBus(cfg.v2v, cfg.seed), cfg.ego.id)
        self.obstacles = ScriptedObstacles(cfg)

    # ------------------------------------------------------------------ perception
    def _frenet(self, vehicles: list[VehicleSnapshot]) -> tuple[np.ndarray, np.ndarray]:
        cx = np.array([v.centre[0] for v in vehicles])
        cy = np.array([v.centre[1] for v in vehicles])
        s, d = self.geometry.reference.to_frenet(cx, cy)
        return np.atleast_1d(s), np.atleast_1d(d)

    def _objects(
        self, snap: Snapshot, ego_id: str, connected: frozenset[str]
    ) -> tuple[ObjectObs, ...]:
        others = [v for vid, v in snap.vehicles.items() if vid != ego_id]
        if not others:
            return ()
        s, d = self._frenet(others)
        g = self.geometry
        out = []
        for v, si, di in zip(others, s, d, strict=True):
            lane = g.lane_index(float(di))
            if lane < -1 or lane > self.cfg.road.left_lanes:
                continue  # on the ramp upstream or elsewhere: not on the merge road
            if abs(float(di) - lane * g.lane_width_m) > g.lane_width_m:
                continue
            out.append(
                ObjectObs(
                    v.id,
                    float(si),
                    float(di),
                    v.speed_mps,
                    v.accel_mps2,
                    v.length_m,
                    v.width_m,
                    lane,
                    v.id in connected,
                    wrap_angle(v.heading_rad - float(g.reference.heading_at(float(si)))),
                )
            )
        return tuple(out)

    def _ego_obs(self, st: BicycleState) -> EgoObs:
        cx, cy = st.centre(self.vehicle)
        s_arr, d_arr = self.geometry.reference.to_frenet(cx, cy)
        s, d = float(s_arr), float(d_arr)
        heading_err = wrap_angle(st.yaw_rad - float(self.geometry.reference.heading_at(s)))
        return EgoObs(
            s,
            d,
            st.speed_mps * math.cos(heading_err),
            st.accel_mps2,
            heading_err,
            self.geometry.lane_index(d),
            self.vehicle.length_m,
            self.vehicle.width_m,
        )

    # ------------------------------------------------------------------ monitor
    def _pairs(
        self, me: ObjectObs | EgoObs, my_id: str, tracks: dict[str, ObjectObs]
    ) -> tuple[PairMeasure | None, PairMeasure | None]:
        """Leader and follower of ``me`` in its lane: gap, TTC, RSS margin."""
        same = [o for o in tracks.values() if o.id != my_id and o.lane == me.lane]
        ahead = [o for o in same if o.s_m > me.s_m]
        behind = [o for o in same if o.s_m <= me.s_m]
        rss = self.cfg.rss
        lead = follow = None
        if ahead:
            f = min(ahead, key=lambda o: o.s_m)
            lead = measure(
                me.s_m, me.speed_mps, me.length_m, f.s_m, f.speed_mps, f.length_m, rss, f.id
            )
        if behind:
            r = max(behind, key=lambda o: o.s_m)
            follow = measure(
                r.s_m, r.speed_mps, r.length_m, me.s_m, me.speed_mps, me.length_m, rss, r.id
            )
        return lead, follow

    def _geom_collisions(self, my_id: str, mine: Box, snap: Snapshot) -> set[str]:
        """Ids of the vehicles whose footprint overlaps ``mine`` (oriented boxes).

        Only vehicles within the sum of both half (length + width) in x and y are
        tested with the SAT (a bound on the half-diagonals, valid for any size).
        """
        mine_reach = 0.5 * (mine.length_m + mine.width_m)
        hits = set()
        for vid, v in snap.vehicles.items():
            if vid == my_id:
                continue
            ox, oy = v.centre
            reach = mine_reach + 0.5 * (v.length_m + v.width_m)
            if abs(ox - mine.x_m) > reach or abs(oy - mine.y_m) > reach:
                continue
            if boxes_overlap(mine, Box(ox, oy, v.heading_rad, v.length_m, v.width_m)):
                hits.add(vid)
        return hits

    def _ego_box(self, st: BicycleState) -> Box:
        cx, cy = st.centre(self.vehicle)
        return Box(cx, cy, st.yaw_rad, self.vehicle.length_m, self.vehicle.width_m)

    # ------------------------------------------------------------------ the loop
    def run(self) -> RunOutcome:
        cfg = self.cfg
        started = time.perf_counter()
        sumo_time = 0.0
        ego_cfg = cfg.ego
        pending = sorted(cfg.vehicles, key=lambda v: v.depart_s)
        takeovers = Takeovers()
        state: BicycleState | None = None
        plan: Plan | None = None
        status, reason = "timeout", "duration reached"
        merged_at: float | None = None
        last_t = 0.0
        inbox: list[Delivered] = []
        try:
            with SumoBackend(self.options) as sumo:
                for k in range(cfg.sim.steps):
                    t = k * cfg.sim.step_length_s
                    pending = self._insert_due(sumo, pending, t)
                    if state is not None and not self.native:
                        cx, cy = state.front_bumper(self.vehicle)
                        sumo.move_to_xy(ego_cfg.id, cx, cy, state.yaw_rad)
                    t0 = time.perf_counter()
                    snap = sumo.step()
                    sumo_time += time.perf_counter() - t0
                    last_t = snap.time_s
                    if ego_cfg.id in snap.arrived:
                        status, reason = (
                            ("completed", "ego left the network")
                            if merged_at is not None
                            else ("merge_failed", "ego left without merging")
                        )
                        break
                    if len(self.fleet.adopted) < len(self.fleet.agents) or self.obstacles.pending:
                        present = sumo.present()
                        self.fleet.adopt(sumo, present, takeovers)
                        self.obstacles.adopt(sumo, present, takeovers)
                    scripted = self.obstacles.command(sumo, snap)
                    if state is None:
                        taken = self._take_over(sumo, takeovers, ego_cfg)
                        if taken is not None:
                            state, snap = taken
                    elif self.native and ego_cfg.id in snap.vehicles:
                        state = self._observed_state(snap.vehicles[ego_cfg.id], state)
                    # perception of everything around: lane coordinates of every vehicle
                    objects = self._objects(snap, ego_cfg.id, self.fleet.ids)
                    tracks = {o.id: o for o in objects}
                    ego = self._ego_obs(state) if state is not None else None
                    if ego is not None:
                        tracks[ego_cfg.id] = ObjectObs(
                            ego_cfg.id,
                            ego.s_m,
                            ego.d_m,
                            ego.speed_mps,
                            ego.accel_mps2,
                            ego.length_m,
                            ego.width_m,
                            ego.lane,
                            True,
                            ego.heading_error_rad,
                        )
                    # V2V: deliveries and the connected vehicles' answers, then the ego plans
                    inbox.extend(self.fleet.exchange(snap.time_s))
                    if ego is not None and (plan is None or k % cfg.sim.control_every == 0):
                        obs = Observation(snap.time_s, ego, objects, tuple(inbox))
                        inbox.clear()
                        plan = self.planner.plan(obs)
                        self.fleet.send(plan.outbox)
                        for ev in plan.events:
                            self.events.append({"vehicle": ego_cfg.id, **ev.as_dict()})
                            if ev.kind == "merge_complete" and merged_at is None:
                                merged_at = ev.time_s
                    self.fleet.send_beacons(k, snap.time_s, tracks)
                    commands = self.fleet.command(sumo, snap.time_s, tracks, cfg.sim.step_length_s)
                    # monitor: geometric overlaps of every controlled vehicle, SUMO's list
                    hits = (
                        self._geom_collisions(ego_cfg.id, self._ego_box(state), snap)
                        if state is not None
                        else set()
                    )
                    pairs = {_pair(ego_cfg.id, h) for h in hits}
                    for vid in commands:
                        me = snap.vehicles.get(vid)
                        if me is not None:
                            box = Box(*me.centre, me.heading_rad, me.length_m, me.width_m)
                            pairs |= {_pair(vid, h) for h in self._geom_collisions(vid, box, snap)}
                    self.geom_log.update(snap.time_s, pairs, "geom")
                    sumo_pairs = {_pair(c.collider, c.victim) for c in snap.collisions}
                    self.sumo_log.update(snap.time_s, sumo_pairs, "sumo")
                    for vid, cmd in commands.items():
                        phase = Phase.COOPERATING if cmd.cooperating else Phase.CACC
                        self._record_other(
                            snap,
                            tracks[vid],
                            self.fleet.roles[vid],
                            phase,
                            cmd.speed_mps,
                            tracks,
                            pairs,
                            sumo_pairs,
                        )
                    for vid, speed in scripted.items():
                        if vid in tracks and vid in snap.vehicles:
                            self._record_other(
                                snap,
                                tracks[vid],
                                "obstacle",
                                Phase.SCRIPTED,
                                speed,
                                tracks,
                                pairs,
                                sumo_pairs,
                            )
                    if state is None or ego is None or plan is None:
                        if pairs or sumo_pairs:
                            status, reason = "collision", "collision before the ego entered"
                            break
                        due = cfg.sim.warmup_s + ego_cfg.depart_s
                        if snap.time_s > due + _INSERT_TIMEOUT_S:
                            raise SumoError(f"vehicle {ego_cfg.id!r} was never inserted")
                        continue
                    lead, follow = self._pairs(ego, ego_cfg.id, tracks)
                    target = self._pairs(dataclasses.replace(ego, lane=0), ego_cfg.id, tracks)
                    self._record(
                        snap.time_s,
                        ego_cfg.id,
                        state,
                        ego,
                        plan,
                        lead,
                        follow,
                        hits,
                        sumo_pairs,
                        target,
                    )
                    if pairs or sumo_pairs:
                        status, reason = "collision", "collision detected"
                        break
                    if not self.native and self._at_route_end(sumo, ego_cfg, ego):
                        # a controlled ego leaves at the end of its route, as a SUMO car does
                        sumo.remove_arrived(ego_cfg.id)
                        self.events.append(
                            {"vehicle": ego_cfg.id, "t": snap.time_s, "kind": "route_end"}
                        )
                        status, reason = (
                            ("completed", "merged; the ego reached the end of its route")
                            if merged_at is not None
                            else ("merge_failed", "the ego reached the end of its route unmerged")
                        )
                        break
                    if merged_at is not None and snap.time_s - merged_at >= cfg.sim.post_merge_s:
                        status, reason = "completed", "merged"
                        break
                    if self.native:
                        continue  # SUMO moves the ego itself
                    steer = self.tracker.steer(state, plan.path)
                    accel = self.speed.accel(
                        state.vx_mps,
                        plan.speed.target_mps,
                        state.accel_mps2,
                        cfg.sim.step_length_s,
                        plan.speed.brake_limit_mps2,
                        plan.speed.brake_floor_mps2,
                    )
                    state = self.model.step(state, steer, accel, cfg.sim.step_length_s)
                else:
                    if merged_at is None:
                        stopped = state is not None and state.vx_mps < 0.5
                        status = "merge_failed" if stopped else "timeout"
                        reason = (
                            "ego waited at the lane end without a gap"
                            if stopped
                            else "duration reached before the merge"
                        )
                    else:
                        status, reason = "completed", "merged"
                for vid in takeovers.ids():
                    if vid in sumo.present():
                        takeovers.release(sumo, vid)
        except SumoError as exc:
            status, reason = "error", str(exc)
        events = sorted(
            self.events
            + self.fleet.events()
            + self.obstacles.events
            + self.geom_log.events
            + self.sumo_log.events,
            key=lambda e: float(e["t"]),  # type: ignore[arg-type]
        )
        return RunOutcome(
            status=status,
            reason=reason,
            history=self.recorder.frame(),
            events=events,
            wall_time_s=time.perf_counter() - started,
            sim_time_s=last_t,
            sumo_time_s=sumo_time,
            merged=merged_at is not None,
        )

    def _at_route_end(self, sumo: SumoBackend, ego_cfg: VehicleConfig, ego: EgoObs) -> bool:
        """The ego's front has passed the end of its route's last edge."""
        if self._route_end_s is None:
            x, y = sumo.lane_shape(f"{ego_cfg.route[-1]}_0")[-1]
            s_end, _ = self.geometry.reference.to_frenet(np.array([x]), np.array([y]))
            self._route_end_s = float(s_end[0])
        return ego.s_m + 0.5 * ego.length_m >= self._route_end_s

    def _insert_due(
        self, sumo: SumoBackend, pending: list[VehicleConfig], t: float
    ) -> list[VehicleConfig]:
        rest = []
        for v in pending:
            if self.cfg.sim.warmup_s + v.depart_s <= t + 1e-9:
                sumo.add_vehicle(v.id, v.route, v.type_id, v.lane, v.pos_m, v.speed_mps)
                self.events.append({"t": round(t, 6), "kind": "insert_requested", "vehicle": v.id})
            else:
                rest.append(v)
        return rest

    def _take_over(
        self, sumo: SumoBackend, takeovers: Takeovers, ego_cfg: VehicleConfig
    ) -> tuple[BicycleState, Snapshot] | None:
        present = sumo.present()
        if ego_cfg.id not in present:
            return None
        for v in self.cfg.vehicles:
            if v.id != ego_cfg.id and v.id in present:
                if v.max_speed_mps > 0.0:
                    sumo.set_max_speed(v.id, v.max_speed_mps)
                sumo.watch(v.id)
        if not self.native:
            takeovers.take(sumo, ego_cfg.id, "ego", SpeedMode(0), LaneChangeMode.none())
        sumo.observe(ego_cfg.id, self.cfg.sim.observe_radius_m)
        sumo.watch(ego_cfg.id)
        snap2 = sumo.step()  # read the ego once through its new subscription
        me = snap2.vehicles[ego_cfg.id]
        kind = "observed" if self.native else "takeover"
        self.events.append({"t": round(snap2.time_s, 6), "kind": kind, "vehicle": ego_cfg.id})
        c = self.vehicle.cg_to_front_bumper_m
        state = BicycleState(
            x_m=me.x_m - c * math.cos(me.heading_rad),
            y_m=me.y_m - c * math.sin(me.heading_rad),
            yaw_rad=me.heading_rad,
            vx_mps=me.speed_mps,
            steer_rad=math.nan if self.native else 0.0,
        )
        if not self.native:
            state = self._rss_safe_start(state, ego_cfg.id, snap2)
        return state, snap2

    def _rss_safe_start(self, state: BicycleState, ego_id: str, snap: Snapshot) -> BicycleState:
        """The takeover never begins in RSS violation: SUMO may insert a delayed ego at its
        full speed just behind a slower car (its own insertion gap is far shorter than
        D_rss^long); the ego then starts at the highest speed that is RSS-safe behind its
        leader (Lemma 1, the monitor's parameters)."""
        ego = self._ego_obs(state)
        tracks = {o.id: o for o in self._objects(snap, ego_id, self.fleet.ids)}
        ahead = [o for o in tracks.values() if o.lane == ego.lane and o.s_m > ego.s_m]
        if not ahead:
            return state
        lead = min(ahead, key=lambda o: o.s_m)
        v_safe = max_safe_rear_speed(
            lead.s_m - ego.s_m - _START_MARGIN_M,
            lead.speed_mps,
            self.cfg.rss,
            self.cfg.rss,
            ego.length_m,
            lead.length_m,
        )
        if v_safe >= state.vx_mps:
            return state
        self.events.append(
            {
                "t": round(snap.time_s, 6),
                "kind": "insert_speed_limited",
                "vehicle": ego_id,
                "leader": lead.id,
                "from_mps": round(state.vx_mps, 3),
                "to_mps": round(v_safe, 3),
            }
        )
        return dataclasses.replace(state, vx_mps=v_safe)

    def _observed_state(self, me: VehicleSnapshot, last: BicycleState) -> BicycleState:
        """The ego as SUMO moved it (the ``sumo`` baseline): pose, speed, acceleration;
        the yaw rate from the heading change; no steering or sideslip (SUMO has none)."""
        c = self.vehicle.cg_to_front_bumper_m
        dt = self.cfg.sim.step_length_s
        return BicycleState(
            x_m=me.x_m - c * math.cos(me.heading_rad),
            y_m=me.y_m - c * math.sin(me.heading_rad),
            yaw_rad=me.heading_rad,
            vx_mps=me.speed_mps,
            yaw_rate_radps=wrap_angle(me.heading_rad - last.yaw_rad) / dt,
            steer_rad=math.nan,
            accel_mps2=me.accel_mps2,
        )

    def _record_other(
        self,
        snap: Snapshot,
        me: ObjectObs,
        role: str,
        phase: Phase,
        target_speed_mps: float,
        tracks: dict[str, ObjectObs],
        geom_pairs: set[tuple[str, str]],
        sumo_pairs: set[tuple[str, str]],
    ) -> None:
        """A history row for a vehicle we command but do not steer (connected, obstacle)."""
        v = snap.vehicles[me.id]
        lead, follow = self._pairs(me, me.id, tracks)
        cx, cy = v.centre

        heading_err = wrap_angle(v.heading_rad - float(self.geometry.reference.heading_at(me.s_m)))
        self.recorder.add(
            t=snap.time_s,
            id=me.id,
            x=cx,
            y=cy,
            s=me.s_m,
            d=me.d_m,
            speed=v.speed_mps,
            accel=v.accel_mps2,
            heading=v.heading_rad,
            role=role,
            heading_error=heading_err,
            lane=me.lane,
            phase=str(phase),
            target_speed=target_speed_mps,
            **_pair_columns(lead, follow),
            collision_geom=_partners(geom_pairs, me.id),
            collision_sumo=_partners(sumo_pairs, me.id),
        )

    def _record(
        self,
        t: float,
        vid: str,
        st: BicycleState,
        ego: EgoObs,
        plan: Plan,
        lead: PairMeasure | None,
        follow: PairMeasure | None,
        hits: set[str],
        sumo_pairs: set[tuple[str, str]],
        target: tuple[PairMeasure | None, PairMeasure | None] = (None, None),
    ) -> None:
        cx, cy = st.centre(self.vehicle)
        self.recorder.add(
            t=t,
            id=vid,
            x=cx,
            y=cy,
            s=ego.s_m,
            d=ego.d_m,
            speed=st.speed_mps,
            accel=st.accel_mps2,
            heading=st.yaw_rad,
            yaw_rate=st.yaw_rate_radps,
            sideslip=math.nan if self.native else st.sideslip_rad,
            steer=st.steer_rad,
            role="ego",
            heading_error=ego.heading_error_rad,
            lane=ego.lane,
            phase=str(plan.phase),
            target_speed=plan.speed.target_mps,
            risk=plan.risk,
            brake_floor_mps2=(
                math.nan if plan.speed.brake_floor_mps2 is None else plan.speed.brake_floor_mps2
            ),
            speed_rule=str(plan.speed.rule),
            **_pair_columns(lead, follow),
            **_pair_columns(*target, prefix="t"),
            collision_geom=";".join(sorted(hits)),
            collision_sumo=_partners(sumo_pairs, vid),
        )
