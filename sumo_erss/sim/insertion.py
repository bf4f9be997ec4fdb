"""Insertion: each scenario vehicle is handed to SUMO at its departure time (after the
warm-up); SUMO retries every step while traffic blocks the spot."""

from __future__ import annotations

from sumo_erss.scenario.config import VehicleConfig
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.step import RunState, StepListener


class Insertion(StepListener):
    """Adds the scenario's vehicles when they are due."""

    def __init__(self, vehicles: tuple[VehicleConfig, ...], warmup_s: float, run: RunState) -> None:
        self.pending = sorted(vehicles, key=lambda v: v.depart_s)
        self.warmup_s = warmup_s
        self.run = run

    def before_step(self, sumo: SumoBackend, index: int, t_s: float) -> None:
        rest = []
        for v in self.pending:
            if self.warmup_s + v.depart_s <= t_s + 1e-9:
                sumo.add_vehicle(v.id, v.route, v.type_id, v.lane, v.pos_m, v.speed_mps)
                self.run.events.append(
                    {"t": round(t_s, 6), "kind": "insert_requested", "vehicle": v.id}
                )
            else:
                rest.append(v)
        self.pending = rest
