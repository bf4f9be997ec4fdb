"""The planner interface: one ``plan`` method taking a frozen :class:`Observation`.

All positions are lane coordinates of the merge geometry's reference line
(s along the target lane, d to the left, m); speeds m/s; times s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Protocol

from sumo_erss.planning.paths import LateralPath
from sumo_erss.road.merge import MergeGeometry
from sumo_erss.safety.erss import PlatoonSpacing
from sumo_erss.safety.params import RssParams, VehicleSize
from sumo_erss.scenario.config import PlannerConfig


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
    messages: tuple[Any, ...] = ()


@dataclass(frozen=True, slots=True)
class PlanEvent:
    """A decision worth recording in run.json (T_LC^dec, revoke, wait, ...)."""

    time_s: float
    kind: str
    details: tuple[tuple[str, Any], ...] = ()

    def as_dict(self) -> dict[str, Any]:
        return {"t": round(self.time_s, 6), "kind": self.kind, **dict(self.details)}


@dataclass(frozen=True)
class Plan:
    """The planner's output for one control period.

    Attributes:
        path: the lateral path d(s) to track.
        target_speed_mps: the speed to track now.
        phase: a short label of the planner's state (recorded every step).
        events: decisions made in this period.
        risk: max potential-field value along the planned path (dimensionless).
        outbox: V2V messages to send (cooperative planners).
        brake_limit_mps2: the hardest braking the tracker may use for this
            target (None: the vehicle's maximum, for safety-critical targets).
        brake_at_least_mps2: RSS proper response: while above the target, brake
            at least this hard (None: no floor).
    """

    path: LateralPath
    target_speed_mps: float
    phase: str
    events: tuple[PlanEvent, ...] = ()
    risk: float = 0.0
    outbox: tuple[Any, ...] = field(default_factory=tuple)
    brake_limit_mps2: float | None = None
    brake_at_least_mps2: float | None = None


@dataclass(frozen=True, slots=True)
class SteeringLimits:
    """How hard the ego can steer back: the tightest turn its steering allows (1/m) and
    the time to swing the wheels from one stop to the other (s). The defaults are those
    of the default vehicle model (10 deg on a 2.8 m wheelbase, 30 deg/s)."""

    turn_curvature_max_1pm: float = 0.063
    steer_reversal_s: float = 0.667

    def __post_init__(self) -> None:
        for name in ("turn_curvature_max_1pm", "steer_reversal_s"):
            value = getattr(self, name)
            if not math.isfinite(value) or value <= 0.0:
                raise ValueError(f"SteeringLimits.{name}: must be finite and > 0, got {value!r}")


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


class Planner(Protocol):
    """A motion planner for the ego."""

    name: str

    def plan(self, obs: Observation) -> Plan:
        """Decide the path and speed for the next control period."""
        ...
