"""One V2V round per step: messages due are delivered and the connected vehicles answer,
the ego plans (every control period) with what reached it, then every vehicle beacons
and each connected vehicle gets its speed command."""

from __future__ import annotations

import time

from sumo_erss.comm.v2v import Delivered
from sumo_erss.planning.base import Observation, Planner
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.fleet import ConnectedFleet
from sumo_erss.sim.step import RunState, StepListener, StepState
from sumo_erss.sim.takeover import Takeovers


class V2VRound(StepListener):
    """V2V delivery, the ego's planning and the connected vehicles' commands."""

    def __init__(
        self,
        planner: Planner,
        fleet: ConnectedFleet,
        ego_id: str,
        control_every: int,
        step_length_s: float,
        run: RunState,
        takeovers: Takeovers | None = None,
    ) -> None:
        self.planner = planner
        self.fleet = fleet
        self.ego_id = ego_id
        self.control_every = control_every
        self.step_length_s = step_length_s
        self.run = run
        self.takeovers = takeovers
        self._inbox: list[Delivered] = []  # what reached the ego since it last planned

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        t = step.time_s
        t0 = time.perf_counter()
        self._inbox.extend(self.fleet.exchange(t))
        fleet_s = time.perf_counter() - t0
        run = self.run
        if step.ego is not None and (run.plan is None or step.index % self.control_every == 0):
            obs = Observation(t, step.ego, step.objects, tuple(self._inbox))
            self._inbox.clear()
            plan = self.planner.plan(obs)
            run.plan = plan
            self.fleet.send(plan.outbox)
            for ev in plan.events:
                run.events.append({"vehicle": self.ego_id, **ev.as_dict()})
                if ev.kind == "merge_complete" and run.merged_at_s is None:
                    run.merged_at_s = ev.time_s
        t0 = time.perf_counter()
        self.fleet.send_beacons(step.index, t, step.tracks)
        step.commands = self.fleet.command(
            sumo, t, step.tracks, self.step_length_s, self.takeovers, step.scene
        )
        run.fleet_time_s += fleet_s + time.perf_counter() - t0  # (sumo-erss bench)
        run.connected_steps += len(step.commands)
