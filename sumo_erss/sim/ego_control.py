"""The ego's control behind one interface: steered by us through the bicycle model
(:class:`BicycleEgo`, moved into SUMO with moveToXY) or driven by SUMO's own models
(:class:`SumoDrivenEgo`, the ``sumo`` baseline: observed only).

Both take the ego over once SUMO has inserted it (the other scenario vehicles are
watched from then on) and keep :attr:`RunState.ego_state` current.

What the bicycle ego follows is the planner's plan, unless an outside caller (a Gym
environment, say) commands it (:attr:`BicycleEgo.command`, set through
:meth:`~.cosim.CoSimulation.command_ego`): a :class:`~sumo_erss.planning.base.Plan` of
its own (a path and a speed, tracked as the planner's are), or an :class:`Actuation`
(a steering angle and an acceleration, applied through the vehicle model's limits).
The planner keeps planning meanwhile (its phase, events and V2V messages are the run's
record); only what the ego follows changes (docs/architecture.md).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from sumo_erss.planning.base import Plan
from sumo_erss.road.merge import edge_of
from sumo_erss.safety.rss import max_safe_rear_speed
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.sim.backend import LaneChangeMode, Snapshot, SpeedMode, SumoBackend, VehicleSnapshot
from sumo_erss.sim.perception import Perception
from sumo_erss.sim.rss_params import VehicleRss
from sumo_erss.sim.step import RunState, StepListener, StepState
from sumo_erss.sim.takeover import Takeovers
from sumo_erss.vehicle.bicycle import BicycleModel, BicycleParams, BicycleState
from sumo_erss.vehicle.takeover_pose import along_the_road
from sumo_erss.vehicle.tracking import PathTracker, SpeedTracker, wrap_angle

#: the RSS-safe start keeps this much more than D_rss^long (rounding at the edge), m
_START_MARGIN_M = 0.01


@dataclass(frozen=True, slots=True)
class Actuation:
    """A direct command for the ego: the front-wheel steering angle (rad, left > 0) and
    the longitudinal acceleration (m/s^2, braking < 0). The vehicle model bounds the
    steering by its angle and rate limits; the acceleration is clipped to the speed
    tracker's limits (``planner.accel_mps2`` up, ``rss.brake_max_mps2`` down) and
    follows through the actuator's lag."""

    steer_rad: float
    accel_mps2: float

    def __post_init__(self) -> None:
        for name in ("steer_rad", "accel_mps2"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"Actuation.{name}: must be finite, got {getattr(self, name)}")


#: what the ego can be commanded to follow from outside the planner
EgoCommand = Plan | Actuation


class EgoControl(StepListener):
    """Takes the ego over and keeps its state; :meth:`act` applies the current plan."""

    native = False  # SUMO drives the ego

    def __init__(
        self,
        cfg: ScenarioConfig,
        vehicle: BicycleParams,
        perception: Perception,
        takeovers: Takeovers,
        run: RunState,
    ) -> None:
        self.cfg = cfg
        self.vehicle = vehicle
        self.perception = perception
        self.takeovers = takeovers
        self.run = run
        self.ego_id = cfg.ego.id
        road = cfg.road
        on_road = {edge_of(lane) for lane in (*road.merge_lanes, *road.target_lanes)}
        # an ego that starts upstream (on a ramp) is SUMO's until it enters the merge lane
        self._enter_lanes = (
            frozenset(road.merge_lanes) if cfg.ego.route[0] not in on_road else frozenset()
        )
        self._subscribed = False  # the ego is taken over, its state starts next step

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        if self.run.ego_state is not None:
            return
        if not self._subscribed:
            self._subscribed = self._take_over(sumo)
        elif self.ego_id in step.snap.vehicles:  # the first step that read the ego
            self.run.ego_state = self._first_state(step.snap)

    def act(self, step: StepState) -> None:
        """Drive the ego for the next step (nothing when SUMO drives it)."""

    def _take_over(self, sumo: SumoBackend) -> bool:
        """Once SUMO has inserted the ego (and it entered the acceleration lane): take it
        over and subscribe to it. SUMO drives it one more step (the loop's next), whose
        snapshot reads it through the new subscription: its state starts from there
        (:meth:`_first_state`; no step outside the loop)."""
        present = sumo.present()
        if self.ego_id not in present:
            return False
        if self._enter_lanes and sumo.lane_id(self.ego_id) not in self._enter_lanes:
            # SUMO drives it on the ramp, without its own lane changes, so that it enters
            # the acceleration lane and stays there until we take over
            if self.ego_id not in self.takeovers:
                self.takeovers.take(
                    sumo, self.ego_id, "ego", SpeedMode.sumo_default(), LaneChangeMode.none()
                )
            return False
        for v in self.cfg.vehicles:
            if v.id != self.ego_id and v.id in present:
                if v.max_speed_mps > 0.0:
                    sumo.set_max_speed(v.id, v.max_speed_mps)
                sumo.watch(v.id)
        if not self.native:
            self.takeovers.take(sumo, self.ego_id, "ego", SpeedMode(0), LaneChangeMode.none())
        elif self.ego_id in self.takeovers:
            self.takeovers.release(sumo, self.ego_id)  # SUMO's own models from here on
        sumo.observe(self.ego_id, self.cfg.sim.observe_radius_m)
        sumo.watch(self.ego_id)
        sumo.track(self.ego_id)
        return True

    def _first_state(self, snap: Snapshot) -> BicycleState:
        """The ego's model state from the first snapshot that read it."""
        me = snap.vehicles[self.ego_id]
        kind = "observed" if self.native else "takeover"
        self.run.events.append({"t": round(snap.time_s, 6), "kind": kind, "vehicle": self.ego_id})
        c = self.vehicle.cg_to_front_bumper_m
        state = BicycleState(
            x_m=me.x_m - c * math.cos(me.heading_rad),
            y_m=me.y_m - c * math.sin(me.heading_rad),
            yaw_rad=me.heading_rad,
            vx_mps=me.speed_mps,
            steer_rad=math.nan if self.native else 0.0,
        )
        return self._start_state(state, snap)

    def _start_state(self, state: BicycleState, snap: Snapshot) -> BicycleState:
        return state


class BicycleEgo(EgoControl):
    """The ego steered by the planner: path and speed tracking on a bicycle model."""

    def __init__(
        self,
        cfg: ScenarioConfig,
        vehicle: BicycleParams,
        perception: Perception,
        takeovers: Takeovers,
        run: RunState,
        tracker: PathTracker,
        speed: SpeedTracker,
        rss: VehicleRss,
    ) -> None:
        super().__init__(cfg, vehicle, perception, takeovers, run)
        self.rss = rss  # each vehicle's parameters, as the planner and the monitor have them
        self.model = BicycleModel(vehicle, cfg.sim.substep_s, cfg.actuator.lag_s)
        self.tracker = tracker
        self.speed = speed
        self._last_cmd_mps2 = 0.0  # the previous acceleration command (before the lag)
        #: an outside caller's command, followed instead of the planner's plan (None: the
        #: plan); it holds until it is replaced
        self.command: EgoCommand | None = None

    def before_step(self, sumo: SumoBackend, index: int, t_s: float) -> None:
        state = self.run.ego_state
        if state is not None:
            cx, cy = state.front_bumper(self.vehicle)
            sumo.move_to_xy(self.ego_id, cx, cy, state.yaw_rad)

    def act(self, step: StepState) -> None:
        state = self.run.ego_state
        follow = self.command if self.command is not None else self.run.plan
        if state is None or follow is None:
            return
        dt = self.cfg.sim.step_length_s
        if isinstance(follow, Actuation):
            limits = self.speed.params
            steer = follow.steer_rad
            accel = min(max(follow.accel_mps2, -limits.brake_limit_mps2), limits.accel_limit_mps2)
            self.run.long_mode = None
        else:
            steer = self.tracker.steer(state, follow.path)
            accel, self.run.long_mode = self.speed.accel(
                state.vx_mps,
                follow.speed.target_mps,
                self._last_cmd_mps2,
                dt,
                follow.speed.brake_limit_mps2,
                follow.speed.brake_floor_mps2,
            )
        self._last_cmd_mps2 = accel
        self.run.ego_state = self.model.step(state, steer, accel, dt)

    def _start_state(self, state: BicycleState, snap: Snapshot) -> BicycleState:
        """The takeover never begins in RSS violation: SUMO may insert a delayed ego at its
        full speed just behind a slower car (its own insertion gap is far shorter than
        D_rss^long); the ego then starts at the highest speed that is RSS-safe behind its
        leader (Lemma 1 as the monitor judges the pair: the ego's parameters are the
        planner's, V2V delay included, the leader's its own; the leader's speed along the
        road). It starts along the road at its front bumper
        (:func:`~sumo_erss.vehicle.takeover_pose.along_the_road`)."""
        state = along_the_road(state, self.perception.geometry.reference, self.vehicle)
        ego = self.perception.ego_obs(state)
        tracks = {o.id: o for o in self.perception.objects(snap)}
        ahead = [o for o in tracks.values() if o.lane == ego.lane and o.s_m > ego.s_m]
        if not ahead:
            return state
        lead = min(ahead, key=lambda o: o.s_m)
        known = snap.vehicles.get(lead.id)
        front = self.rss.of(lead.id, known.type_id if known is not None else "")
        v_front = lead.speed_mps * math.cos(lead.heading_error_rad)
        gap = lead.s_m - ego.s_m - _START_MARGIN_M
        v_safe = max_safe_rear_speed(
            gap, v_front, self.rss.of(self.ego_id), front, ego.length_m, lead.length_m
        )
        if v_safe >= state.vx_mps:
            return state
        self.run.events.append(
            {
                "t": round(snap.time_s, 6),
                "kind": "insert_speed_limited",
                "vehicle": self.ego_id,
                "leader": lead.id,
                "from_mps": round(state.vx_mps, 3),
                "to_mps": round(v_safe, 3),
            }
        )
        return dataclasses.replace(state, vx_mps=v_safe)


class SumoDrivenEgo(EgoControl):
    """The ego as SUMO drives it (the ``sumo`` baseline): observed every step."""

    native = True

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        state = self.run.ego_state
        if state is None:
            super().after_step(sumo, step)
        elif self.ego_id in step.snap.vehicles:
            self.run.ego_state = self._observed(step.snap.vehicles[self.ego_id], state)

    def _observed(self, me: VehicleSnapshot, last: BicycleState) -> BicycleState:
        """Pose, speed, acceleration; the yaw rate from the heading change; no steering or
        sideslip (SUMO has none)."""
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
