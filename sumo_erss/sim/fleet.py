"""The connected vehicles of one simulation: adoption, V2V exchange, beacons, CACC commands.

Each step the loop calls :meth:`ConnectedFleet.exchange` (deliver due
messages, let the agents answer) and :meth:`ConnectedFleet.command` (one speed
command per connected vehicle, from its agent's acceleration). Positions are
the merge geometry's lane coordinates (``ObjectObs``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_erss.comm.v2v import Delivered, Message, StateBeacon, V2VBus
from sumo_erss.planning.base import ObjectObs
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.sim.backend import LaneChangeMode, SpeedMode, SumoBackend
from sumo_erss.sim.takeover import Takeovers
from sumo_erss.vehicle.connected import ConnectedAgent

#: lateral clearance below which a vehicle ahead counts as in a connected car's path, m
_IN_PATH_MARGIN_M = 0.2


def in_path(o: ObjectObs, me: ObjectObs) -> bool:
    """Part of ``o``'s yawed outline is in ``me``'s swept width: a car nosing into the lane
    at an angle (a lane change, the sublane model) or straddling the marking is ahead of
    ``me`` before its centre crosses; ``me`` keeps its lane."""
    psi = o.heading_error_rad
    half = 0.5 * (o.length_m * abs(math.sin(psi)) + o.width_m * math.cos(psi))
    return abs(o.d_m - me.d_m) < half + 0.5 * me.width_m + _IN_PATH_MARGIN_M


@dataclass(frozen=True, slots=True)
class Command:
    """What a connected vehicle was told in a step (for the history)."""

    accel_mps2: float
    speed_mps: float
    predecessor: str
    cooperating: bool


class ConnectedFleet:
    """Agents of all connected vehicles plus the V2V bus they share with the ego."""

    def __init__(self, cfg: ScenarioConfig, bus: V2VBus, ego_id: str) -> None:
        self.bus = bus
        self.ego_id = ego_id
        self.roles = {v.id: v.role for v in cfg.connected}
        self.agents = {
            v.id: ConnectedAgent(
                v.id,
                cfg.platoon,
                v.desired_speed_mps or v.speed_mps,
                cfg.v2v.response_delay_s,
                bus.responds(v.id),
            )
            for v in cfg.connected
        }
        self.adopted: set[str] = set()
        self.beacons: dict[str, StateBeacon] = {}
        self._beacon_every = max(round(cfg.v2v.beacon_period_s / cfg.sim.step_length_s), 1)
        self.observe_radius_m = min(cfg.sim.observe_radius_m, 150.0)

    @property
    def ids(self) -> frozenset[str]:
        return frozenset(self.agents)

    def adopt(self, sumo: SumoBackend, present: frozenset[str], takeovers: Takeovers) -> None:
        """Take over every connected vehicle that has entered: lane kept, speed ours."""
        # in the scenario's order (a set difference would iterate in hash order, and the
        # order of the subscriptions sets the order of the vehicles in every snapshot)
        for vid in [v for v in self.agents if v not in self.adopted]:
            if vid in present:
                takeovers.take(
                    sumo, vid, self.roles[vid], SpeedMode.controlled(), LaneChangeMode.none()
                )
                sumo.observe(vid, self.observe_radius_m)  # sees its predecessor anywhere
                self.adopted.add(vid)

    def exchange(self, now_s: float) -> list[Delivered]:
        """Deliver due messages; agents answer; returns what arrived for the ego."""
        for_ego: list[Delivered] = []
        # twice: a reply an agent sends in this step may already be due (short delays)
        for _ in range(2):
            delivered = self.bus.deliver(now_s)
            for item in delivered.get("*", []):
                if isinstance(item.message, StateBeacon):
                    self.beacons[item.message.sender] = item.message
            for vid, agent in self.agents.items():
                agent.receive(now_s, delivered.get(vid, []), self.bus.decide)
                for msg in agent.outbox(now_s):
                    self.bus.send(msg)
            for_ego.extend(delivered.get(self.ego_id, []))
        return for_ego

    def send(self, messages: tuple[Message, ...]) -> None:
        for msg in messages:
            self.bus.send(msg)

    def send_beacons(self, step: int, now_s: float, tracks: dict[str, ObjectObs]) -> None:
        if step % self._beacon_every:
            return
        for vid in (self.ego_id, *sorted(self.adopted)):
            o = tracks.get(vid)
            if o is not None:
                self.bus.send(
                    StateBeacon(vid, now_s, o.s_m, o.d_m, o.speed_mps, o.accel_mps2, o.lane)
                )

    def command(
        self, sumo: SumoBackend, now_s: float, tracks: dict[str, ObjectObs], dt_s: float
    ) -> dict[str, Command]:
        """One speed command per adopted vehicle (CACC/ACC plus any cooperation)."""
        out: dict[str, Command] = {}
        for vid in sorted(self.adopted):
            me = tracks.get(vid)
            if me is None:
                continue
            ahead = [
                o
                for o in tracks.values()
                if o.id != vid and o.s_m > me.s_m and (o.lane == me.lane or in_path(o, me))
            ]
            pred = min(ahead, key=lambda o: o.s_m) if ahead else None
            beacon = self.beacons.get(pred.id) if pred is not None else None
            agent = self.agents[vid]
            a = agent.accel(
                now_s,
                me.speed_mps,
                me.length_m,
                None if pred is None else pred.s_m - me.s_m,
                0.0 if pred is None else pred.speed_mps,
                None if beacon is None else beacon.accel_mps2,
                0.0 if pred is None else pred.length_m,
            )
            v_cmd = max(me.speed_mps + a * dt_s, 0.0)
            sumo.set_speed(vid, v_cmd)
            out[vid] = Command(a, v_cmd, pred.id if pred else "", agent.cooperation is not None)
        return out

    def events(self) -> list[dict[str, object]]:
        return [e for agent in self.agents.values() for e in agent.log]
