"""Tiny planners for the extension-point and study-failure tests (``module:Class``).

They live outside the package on purpose: a user adds a planner the same way.
"""

from __future__ import annotations

import os
import signal
import time

from sumo_erss.planning.base import Observation, Phase, Plan, PlannerContext, SpeedCommand
from sumo_erss.planning.paths import LaneKeepPath


class KeepLanePlanner:
    """Keeps its lane at a constant 15 m/s (never merges)."""

    name = "keep-lane"

    def initialize(self, ctx: PlannerContext) -> None:
        self.ctx = ctx

    def plan(self, obs: Observation) -> Plan:
        return Plan(LaneKeepPath(obs.ego.d_m), SpeedCommand(15.0), Phase.APPROACH)


class RaisingPlanner(KeepLanePlanner):
    """Raises after 1 simulated s: a bug in a user's planner."""

    def plan(self, obs: Observation) -> Plan:
        if obs.time_s > 1.0:
            raise RuntimeError("planner bug on purpose")
        return super().plan(obs)


class HangingPlanner(KeepLanePlanner):
    """Never returns from its first plan: a run that hangs."""

    def plan(self, obs: Observation) -> Plan:
        while True:
            time.sleep(1.0)


class CrashingPlanner(KeepLanePlanner):
    """Kills its own process with SIGSEGV, as a crash inside SUMO would."""

    def plan(self, obs: Observation) -> Plan:
        os.kill(os.getpid(), signal.SIGSEGV)
        return super().plan(obs)
