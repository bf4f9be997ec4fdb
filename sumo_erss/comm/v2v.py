"""V2V messages and the bus that carries them.

Messages are frozen dataclasses stamped with the simulation time they were
sent (s). The :class:`V2VBus` delivers each message ``delay_s`` later (exact
simulation time, sub-step delays included: a message becomes visible at the
first step whose time has reached its delivery time), drops it with
probability ``loss_prob`` from its own seeded RNG, and keeps a list of
receivers that never answer (non-responsive vehicles still receive).
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from sumo_erss.checks import check_range


@dataclass(frozen=True, slots=True)
class StateBeacon:
    """Periodic state broadcast: position (s, d) in lane coordinates (m), speed, accel, lane."""

    sender: str
    t_sent_s: float
    s_m: float
    d_m: float
    speed_mps: float
    accel_mps2: float
    lane: int
    receiver: str = "*"


@dataclass(frozen=True, slots=True)
class CooperationRequest:
    """Definition 2 / 5: the ego asks ``receiver`` to brake or accelerate to a target speed.

    ``p_c_m``: the sigmoid's centre point P_c (m along the road); ``d_rss_star_m``:
    D_rss^long,* at P_c (m); ``response``: what the receiver must do;
    ``target_speed_mps``: its cooperative speed v_o* (m/s); ``accel_limit_mps2``:
    the bound it must respect (a_brake^min when braking, a_accel^max when
    accelerating).
    """

    sender: str
    receiver: str
    t_sent_s: float
    request_id: int
    p_c_m: float
    d_rss_star_m: float
    response: Literal["brake", "accelerate"]
    target_speed_mps: float
    accel_limit_mps2: float


@dataclass(frozen=True, slots=True)
class CooperationReply:
    """The answer to a :class:`CooperationRequest`."""

    sender: str
    receiver: str
    t_sent_s: float
    request_id: int
    accepted: bool
    reason: str = ""


@dataclass(frozen=True, slots=True)
class CooperationEnd:
    """The ego no longer needs the cooperation (merged, revoked or fallen back)."""

    sender: str
    receiver: str
    t_sent_s: float
    request_id: int


@dataclass(frozen=True, slots=True)
class PlatoonCommand:
    """Definition 5: a command to a platoon member (brake to / accelerate to / open a gap)."""

    sender: str
    receiver: str
    t_sent_s: float
    request_id: int
    kind: Literal["brake_to", "accelerate_to", "open_gap"]
    target_speed_mps: float
    accel_limit_mps2: float


Message = StateBeacon | CooperationRequest | CooperationReply | CooperationEnd | PlatoonCommand


@dataclass(frozen=True)
class V2VConfig:
    """V2V link and partner behaviour.

    Attributes:
        delay_s: rho_cd, one-way delivery delay, s.
        loss_prob: probability that a message is lost, in [0, 1].
        cooperation_prob: probability that a responsive partner accepts a request.
        response_delay_s: time a partner takes to decide before replying, s.
        non_responsive: ids of vehicles that never answer.
        beacon_period_s: period of state beacons, s.
    """

    delay_s: float = 0.0005
    loss_prob: float = 0.0
    cooperation_prob: float = 1.0
    response_delay_s: float = 0.1
    non_responsive: tuple[str, ...] = field(default_factory=tuple)
    beacon_period_s: float = 0.1

    def __post_init__(self) -> None:
        # the link delay also enters RSS (rho_cd, RssParams.comm_delay_s): one range
        check_range("v2v", "delay_s", self.delay_s, 0.0, 10.0, unit="s")
        check_range("v2v", "response_delay_s", self.response_delay_s, 0.0, 10.0, unit="s")
        check_range(
            "v2v", "beacon_period_s", self.beacon_period_s, 0.0, 10.0, low_open=True, unit="s"
        )
        for name in ("loss_prob", "cooperation_prob"):
            check_range("v2v", name, getattr(self, name), 0.0, 1.0)


@dataclass(frozen=True, slots=True)
class Delivered:
    """A message as received: what was sent and when it arrived (s)."""

    message: Message
    t_delivered_s: float


class V2VBus:
    """Delivers messages after a delay, with seeded loss. One bus per simulation."""

    def __init__(self, config: V2VConfig, seed: int) -> None:
        self.config = config
        self._rng = np.random.default_rng(seed)
        # (delivery time s, sequence number, message): heap order is delivery time, then
        # the order of sending (the sequence numbers are unique: messages never compare)
        self._queue: list[tuple[float, int, Message]] = []
        self._seq = 0
        self.sent = 0
        self.lost = 0

    def send(self, message: Message) -> None:
        """Queue ``message`` (stamped with its own ``t_sent_s``) unless it is lost."""
        self.sent += 1
        if self.config.loss_prob > 0.0 and self._rng.random() < self.config.loss_prob:
            self.lost += 1
            return
        self._seq += 1
        deliver = message.t_sent_s + self.config.delay_s
        heapq.heappush(self._queue, (deliver, self._seq, message))

    def deliver(self, now_s: float) -> dict[str, list[Delivered]]:
        """All messages due by ``now_s``, by receiver ("*" = broadcast), in delivery order."""
        out: dict[str, list[Delivered]] = {}
        while self._queue and self._queue[0][0] <= now_s + 1e-9:
            deliver_at_s, _, message = heapq.heappop(self._queue)
            out.setdefault(message.receiver, []).append(Delivered(message, deliver_at_s))
        return out

    def responds(self, vehicle_id: str) -> bool:
        return vehicle_id not in self.config.non_responsive

    def decide(self) -> bool:
        """A partner's seeded accept/decline draw (cooperation_prob)."""
        p = self.config.cooperation_prob
        return p >= 1.0 or (p > 0.0 and bool(self._rng.random() < p))
