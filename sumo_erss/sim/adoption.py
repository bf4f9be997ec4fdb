"""Adoption: the connected vehicles and the scripted obstacles are taken over from SUMO
as soon as SUMO has inserted them; the obstacles then get their scripted speeds."""

from __future__ import annotations

from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.fleet import ConnectedFleet
from sumo_erss.sim.scripted import ScriptedObstacles
from sumo_erss.sim.step import StepListener, StepState
from sumo_erss.sim.takeover import Takeovers


class Adoption(StepListener):
    """Takes over the fleet and the obstacles on entry; commands the obstacles."""

    def __init__(
        self, fleet: ConnectedFleet, obstacles: ScriptedObstacles, takeovers: Takeovers
    ) -> None:
        self.fleet = fleet
        self.obstacles = obstacles
        self.takeovers = takeovers

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        if len(self.fleet.adopted) < len(self.fleet.agents) or self.obstacles.pending:
            present = sumo.present()
            self.fleet.adopt(sumo, present, self.takeovers)
            self.obstacles.adopt(sumo, present, self.takeovers)
        self.fleet.equip(sumo, step.snap.vehicles.keys())  # connected background traffic
        step.scripted = self.obstacles.command(sumo, step.snap)
