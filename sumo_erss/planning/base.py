"""The planner interface, after nuPlan's ``AbstractPlanner``: a planner is built with no
arguments, :meth:`Planner.initialize` gives it the road and its parameters once, and
:meth:`Planner.plan` maps one frozen :class:`Observation` to one :class:`Plan`.

All positions are lane coordinates of the merge geometry's reference line
(s along the target lane, d to the left, m); speeds m/s; times s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any, Protocol

from sumo_erss.checks import check_finite_positive
from sumo_erss.comm.v2v import Delivered, Message
from sumo_erss.planning.config import PlannerConfig
from sumo_erss.planning.paths import LateralPath
from sumo_erss.road.merge import MergeGeometry
from sumo_erss.safety.erss_coop import PlatoonSpacing
from sumo_erss.safety.params import RssParams, VehicleSize


class Phase(StrEnum):
    """What a vehicle is doing, recorded every step (``trajectory.csv``'s ``phase``)."""

    CRUISE = "cruise"  # keeping the lane, no danger (the ``danger`` trigger)
    APPROACH = "approach"  # looking for a gap / waiting
    CHANGING = "changing"  # committed to a lane change (or waiting for V2V replies)
    MERGED = "merged"  # in the target lane
    CACC = "cacc"  # a connected car following its platoon
    COOPERATING = "cooperating"  # a connected car executing a cooperation request
    SCRIPTED = "scripted"  # a scripted obstacle


@dataclass(frozen=True, slots=True)
class ObjectObs:
    """A perceived vehicle: centre (s, d), speed, acceleration, size, lane index, and its
    yaw relative to the road."""

    id: str
    s_m: float
    d_m: float
    speed_mps: float
    accel_mps2: float
    length_m: float
    width_m: float
    lane: int
    connected: bool = False
    heading_error_rad: float = 0.0  # yaw relative to the road (a car changing lanes), rad
    #: one of the scenario's own connected vehicles (its platoon, Definitions 3-5), not
    #: V2V-equipped background traffic (background.connected_share)
    platoon: bool = False


@dataclass(frozen=True, slots=True)
class EgoObs:
    """The ego's centre (s, d), speed along the road, acceleration, heading error, lane."""

    s_m: float
    d_m: float
    speed_mps: float
    accel_mps2: float
    heading_error_rad: float
    lane: int
    length_m: float
    width_m: float


@dataclass(frozen=True)
class Observation:
    """What the planner may know at one control period."""

    time_s: float
    ego: EgoObs
    objects: tuple[ObjectObs, ...]
    messages: tuple[Delivered, ...] = ()  # the V2V deliveries since the last period


@dataclass(frozen=True, slots=True)
class PlanEvent:
    """A decision worth recording in run.json (T_LC^dec, revoke, wait, ...)."""

    time_s: float
    kind: str
    details: tuple[tuple[str, Any], ...] = ()

    def as_dict(self) -> dict[str, Any]:
        return {"t": round(self.time_s, 6), "kind": self.kind, **dict(self.details)}


@dataclass(frozen=True, slots=True)
class SpeedCommand:
    """The longitudinal part of a plan: the speed to track and how hard to brake for it.

    Attributes:
        target_mps: the speed to track now.
        brake_limit_mps2: the hardest braking the tracker may use for this target (None:
            the vehicle's maximum, for safety-critical targets).
        brake_floor_mps2: RSS proper response: while above the target, brake at least
            this hard (None: no floor).
    """

    target_mps: float
    brake_limit_mps2: float | None = None
    brake_floor_mps2: float | None = None
    rule: str = ""  # the constraint that set the target (eRAMP's SpeedRule), "" if none

    def __post_init__(self) -> None:
        if math.isnan(self.target_mps):
            raise ValueError("SpeedCommand.target_mps: must be a number, got nan")
        for name in ("brake_limit_mps2", "brake_floor_mps2"):
            value = getattr(self, name)
            if value is not None:
                check_finite_positive(f"SpeedCommand.{name}", value)


@dataclass(frozen=True)
class Plan:
    """The planner's output for one control period.

    Attributes:
        path: the lateral path d(s) to track.
        speed: the speed command (target, brake limit, brake floor).
        phase: the planner's state (recorded every step).
        events: decisions made in this period.
        risk: max potential-field value along the planned path (dimensionless).
        outbox: V2V messages to send (cooperative planners).
    """

    path: LateralPath
    speed: SpeedCommand
    phase: Phase
    events: tuple[PlanEvent, ...] = ()
    risk: float = 0.0
    outbox: tuple[Message, ...] = field(default_factory=tuple)


@dataclass(frozen=True, slots=True)
class SteeringLimits:
    """How hard the ego can steer back: the tightest turn its steering allows (1/m) and
    the time to swing the wheels from one stop to the other (s). The defaults are those
    of the default vehicle model (10 deg on a 2.8 m wheelbase, 30 deg/s)."""

    turn_curvature_max_1pm: float = 0.063
    steer_reversal_s: float = 0.667

    def __post_init__(self) -> None:
        for name in ("turn_curvature_max_1pm", "steer_reversal_s"):
            check_finite_positive(f"SteeringLimits.{name}", getattr(self, name))


@dataclass(frozen=True)
class PlannerContext:
    """Static things a planner is built with (road, parameters, the ego's size)."""

    geometry: MergeGeometry
    config: PlannerConfig
    rss: RssParams
    ego_size: VehicleSize
    step_length_s: float
    ego_id: str = "ego"
    # the connected platoon's constant-time-gap policy (tau, D_p,safe^min); None: no
    # platoon. Definition 5's cooperative rules (ineq_9, ineq_11, ineq_12) add its
    # spacing to D_rss^long,* when the partner is a platoon member.
    platoon_spacing: PlatoonSpacing | None = None
    steering: SteeringLimits = field(default_factory=SteeringLimits)
    # from a cooperation request to the partner's first braking: the V2V delay, its
    # response delay and two control periods (the reply's and the command's), s
    coop_reaction_s: float = 0.0
    # how much later than an instant a_brake^max the ego's brakes stop it, as time at its
    # speed: the actuator lag plus the brake ramp's b_max / (2 j) (docs/vehicle.md), s
    brake_delay_s: float = 0.0
    #: the RSS parameters the ego assumes of the other vehicles in its rules (the
    #: scenario's ``[rss]``, as the monitor judges them; None: the ego's own ``rss``, which
    #: has the ego's V2V delay folded in)
    others_rss: RssParams | None = None

    @property
    def assumed_rss(self) -> RssParams:
        """What the ego assumes of the other vehicles."""
        return self.rss if self.others_rss is None else self.others_rss


class Planner(Protocol):
    """A motion planner for the ego (``--planner package.module:Class`` or the entry-point
    group ``sumo_erss.planners``: the class is called with no arguments)."""

    name: str

    def initialize(self, ctx: PlannerContext) -> None:
        """Take the road and the parameters, once, before the first :meth:`plan`."""
        ...

    def plan(self, obs: Observation) -> Plan:
        """Decide the path and speed for the next control period."""
        ...
