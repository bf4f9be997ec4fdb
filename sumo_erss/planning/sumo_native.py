"""The ``sumo`` baseline: SUMO's own models drive the ego (what a user runs without this plugin).

The simulation does not take the ego over (LC2013, or SL2015 with
``sim.lateral_resolution_m`` > 0, and Krauss keep driving it); this observer
only labels the phases from the ego's lane coordinates so the same KPIs
apply: ``changing`` from the first step the ego leaves the acceleration-lane
centre (|d - d_merge| > 0.2 m) until it is settled in the target lane.
"""

from __future__ import annotations

import math

from sumo_erss.planning.base import Observation, Plan, PlanEvent, PlannerContext
from sumo_erss.planning.paths import LaneKeepPath

_OFF_CENTRE_M = 0.2
_DONE_D_M = 0.2
_DONE_HEADING_RAD = math.radians(1.0)


class SumoNativePlanner:
    """Observer of an ego that SUMO drives; never commands anything."""

    name = "sumo"
    drives_ego = False

    def __init__(self, ctx: PlannerContext) -> None:
        self.ctx = ctx
        self.phase = "approach"

    def plan(self, obs: Observation) -> Plan:
        ego = obs.ego
        events: tuple[PlanEvent, ...] = ()
        merge_d = self.ctx.geometry.merge_lane_d_m
        if self.phase == "approach" and abs(ego.d_m - merge_d) > _OFF_CENTRE_M:
            self.phase = "changing"
            events = (
                PlanEvent(
                    obs.time_s,
                    "lane_change_decision",
                    (("branch", "sumo"), ("s_m", round(ego.s_m, 3))),
                ),
            )
        elif (
            self.phase == "changing"
            and abs(ego.d_m) < _DONE_D_M
            and (abs(ego.heading_error_rad) < _DONE_HEADING_RAD)
        ):
            self.phase = "merged"
            events = (PlanEvent(obs.time_s, "merge_complete", (("s_m", round(ego.s_m, 3)),)),)
        return Plan(LaneKeepPath(ego.d_m), ego.speed_mps, self.phase, events)
