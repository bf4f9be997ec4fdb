"""The planner the environment's runs are built with: it drives nothing (the environment
commands the ego, :mod:`.stepping`) and keeps the run's record as a planner does - the
phase and the ``merge_complete`` event once the ego is merged (what the loop's
termination rules and the KPIs read)."""

from __future__ import annotations

from sumo_erss.planning.base import (
    Observation,
    Phase,
    Plan,
    PlanEvent,
    PlannerContext,
    SpeedCommand,
)
from sumo_erss.planning.paths import LaneKeepPath
from sumo_erss.road.merge import TARGET_LANE, is_merged

#: the planner's reference, ``planner.name`` of the environment's scenario
AGENT_PLANNER = "sumo_erss.envs.agent:AgentPlanner"


class AgentPlanner:
    """A record keeper: lane keeping at the current speed, never followed."""

    name = "gym-agent"

    def initialize(self, ctx: PlannerContext) -> None:
        self.ctx = ctx
        self.merged_at_s: float | None = None

    def plan(self, obs: Observation) -> Plan:
        ego = obs.ego
        events: tuple[PlanEvent, ...] = ()
        merged = ego.lane == TARGET_LANE and is_merged(ego.d_m, ego.heading_error_rad)
        if merged and self.merged_at_s is None:
            self.merged_at_s = obs.time_s
            events = (PlanEvent(obs.time_s, "merge_complete", (("s_m", round(ego.s_m, 3)),)),)
        phase = Phase.MERGED if self.merged_at_s is not None else Phase.APPROACH
        return Plan(LaneKeepPath(ego.d_m), SpeedCommand(max(ego.speed_mps, 0.0)), phase, events)
