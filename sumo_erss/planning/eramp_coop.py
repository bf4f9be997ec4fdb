"""eRAMP in cooperative mode (``eramp-c``): Definitions 2 and 5 on top of eRAMP-NC.

At T_LC^dec the ego looks for a cooperative option before the non-cooperative
one: a connected vehicle it merges ahead of brakes to v_o* (``ineq_3`` /
``ineq_9``, checked at the CP with the partner's real braking profile), one it
merges behind accelerates (``ineq_4`` / ``ineq_11`` / ``ineq_12``), or two
partners open a gap inside a platoon. It sends the requests, waits up to rho_ct
for the replies and falls back to Definition 1 (Definition 2.3) on a decline, a
lost message or a non-responsive partner. While a cooperation is active the
partners and the vehicles they shield are exempt from the re-checks. In an
emergency Definition 5's braking floors and ``ineq_13`` apply (see
:class:`~sumo_erss.planning.eramp.ERampPlanner`). Extensions (README): a
connected car slightly ahead may be asked to let the ego in, and a waiting ego
may ask the connected car behind it to brake for a re-merge from standstill.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from sumo_erss.comm.v2v import CooperationEnd, CooperationReply, CooperationRequest, Message
from sumo_erss.planning.base import (
    EgoObs,
    ObjectObs,
    Plan,
    PlanEvent,
    PlannerContext,
)
from sumo_erss.planning.eramp import (
    ERampPlanner,
    GapChoice,
)
from sumo_erss.planning.paths import LaneKeepPath, SigmoidPath
from sumo_erss.planning.sigmoid import (
    Sigmoid,
)
from sumo_erss.safety import erss
from sumo_erss.safety.erss import LongState
from sumo_erss.safety.rss import safe_longitudinal_distance

#: Slack in the cooperative targets (m): v_o* is solved with P_c this much closer, so
#: step discretisation never leaves the partner inside D_rss^long,* at the CP.
_COOP_MARGIN_M = 2.0
_STANDSTILL_COOP_MIN_MPS = 2.0  # a cooperative re-merge from standstill aims at least this fast


@dataclass(frozen=True, slots=True)
class PartnerAsk:
    """What one connected vehicle is asked for (Definition 2 / 5.1.B)."""

    vehicle: str
    response: str  # "brake" (it ends up behind the ego) or "accelerate" (ahead of it)
    target_speed_mps: float
    d_rss_star_m: float
    accel_limit_mps2: float


@dataclass(frozen=True, slots=True)
class CoopOption:
    """A cooperative merge the ego can ask for: one or two partners and the sigmoid."""

    branch: str  # "ahead_coop", "behind_coop" or "inside_coop"
    asks: tuple[PartnerAsk, ...]
    shielded: frozenset[str]
    sigmoid: Sigmoid
    ego_speed_mps: float
    change_mps: float
    rear: str | None  # the vehicles either side of the gap (target-lane order)
    front: str | None
    splits_platoon: bool  # connected vehicles on both sides of the gap
    standstill: bool = False  # the ego starts from (near) standstill and accelerates


class ERampCooperativePlanner(ERampPlanner):
    """eRAMP in cooperative mode (``eramp-c``, Definition 2 with the Definition 1 fallback).

    When the non-cooperative rules do not allow a merge now, the ego looks for
    connected target-lane vehicles to cooperate with, at its current speed:

    * ``ahead_coop`` (2.1): the vehicle it merges ahead of brakes at most
      a_brake^min to v_o* (``ineq_3``);
    * ``behind_coop`` (2.2): the vehicle it merges behind accelerates at most
      a_accel^max to v_o* (``ineq_4``);
    * ``inside_coop``: between two platoon members, the one behind brakes
      (``ineq_3``) and the one ahead accelerates (``ineq_4``, evaluated for an
      ego that holds its speed) - the two-member opening of Definition 5.1.B
      applied to a merge, with Definition 2's distances.

    The sigmoid is planned from where the ego will be after rho_ct; requests go
    out at T_LC^dec and the ego keeps its lane until every partner has
    accepted, at most rho_ct. The partners and the vehicles they shield (behind
    a braking partner, ahead of an accelerating one) are left out of the
    re-checks because they follow the partners. A decline or no reply within
    rho_ct (lost message, non-responsive partner) falls back to Definition 1
    for the rest of the merge (Definition 2.3); accepted partners are released.
    """

    name = "eramp-c"

    def __init__(self, ctx: PlannerContext) -> None:
        super().__init__(ctx)
        self._fallback = False
        self._requests: tuple[CooperationRequest, ...] = ()
        self._accepted: set[int] = set()
        self._active = False
        self._shielded: frozenset[str] = frozenset()
        self._next_id = 1
        self._quiet_until_s = -math.inf

    # ----------------------------------------------------------------- options
    def _platoon_gap_m(self, v_mps: float, ego: EgoObs, partner: ObjectObs) -> float:
        """Definition 5's extra spacing to a platoon partner, m: the CTG term
        ``v tau + D_p,safe^min + (l_e + l_p)/2`` of ``ineq_9`` (v = v_p) and ``ineq_11`` /
        ``ineq_12`` (v = v_e). 0 under Definition 2 (a merge, or no platoon)."""
        spacing = self.ctx.platoon_spacing
        if spacing is None or self.ctx.config.lane_change_trigger != "danger":
            return 0.0
        if not partner.connected:
            return 0.0
        return float(
            erss.ctg_spacing_m(
                v_mps, spacing.time_gap_s, spacing.d_min_m, ego.length_m, partner.length_m
            )
        )

    def _brake_target_mps(
        self, ego: EgoObs, partner: ObjectObs, point_m: float, t_s: float, v_ego_mps: float
    ) -> float | None:
        """The braking partner's v_o* that keeps it D_rss^long (plus Definition 5's CTG
        term) behind the ego at ``point_m`` after ``t_s``, the ego then at ``v_ego_mps``;
        None if not reachable at a_brake^min (``erss.coop_brake_target_at_cp``)."""
        res = erss.coop_brake_target_at_cp(
            self._ego_state(ego, v_ego_mps),
            self._state(partner),
            point_m - _COOP_MARGIN_M,
            t_s,
            extra_m=self._platoon_gap_m(partner.speed_mps, ego, partner),
            delay_s=self.ctx.coop_reaction_s,
        )
        return float(res.speed_mps) if bool(res.feasible) else None

    def _brake_ask(
        self, ego: EgoObs, partner: ObjectObs, v_o: float, v_ego_mps: float
    ) -> PartnerAsk:
        """The request to brake to ``v_o`` with the D_rss^long,* it stands for."""
        d_star = float(
            safe_longitudinal_distance(
                v_o, v_ego_mps, self.ctx.rss, self.ctx.rss, partner.length_m, ego.length_m
            )
        )
        return PartnerAsk(partner.id, "brake", v_o, d_star, self.ctx.rss.brake_min_mps2)

    def _ask_brake(
        self, ego: EgoObs, partner: ObjectObs, sig: Sigmoid, start_s: float
    ) -> PartnerAsk | None:
        """ineq_3: the partner behind the CP brakes to v_o*; None if not reachable."""
        v = ego.speed_mps
        # ineq_3 at the CP with the partner's real braking profile (a_brake^min down to
        # v_o*, then constant); the paper's form needs v_o* within rho_ct, which leaves a
        # partner almost no authority at motorway speeds (see erss.coop_brake_target_at_cp)
        t_cp = (sig.center_m - ego.s_m) / v
        v_o = self._brake_target_mps(ego, partner, sig.center_m, t_cp, v)
        return None if v_o is None else self._brake_ask(ego, partner, v_o, v)

    def _ask_accelerate(
        self, ego: EgoObs, partner: ObjectObs, v_e: float, brakes: bool
    ) -> PartnerAsk | None:
        """ineq_4: the partner ahead accelerates to v_o*; None if not reachable."""
        shifted = LongState(ego.s_m + _COOP_MARGIN_M, ego.speed_mps, self.ctx.rss, self._ego_size)
        res = erss.merge_behind_coop(
            shifted,
            self._state(partner),
            self.ctx.config.rho_ct_s,
            self._v_limit(),
            ego_brakes=brakes,
            extra_m=self._platoon_gap_m(v_e, ego, partner),
        )
        if not bool(res.feasible):
            return None
        v_o = float(res.speed_mps)
        d_star = float(
            safe_longitudinal_distance(
                v_e, v_o, self.ctx.rss, self.ctx.rss, ego.length_m, partner.length_m
            )
        )
        return PartnerAsk(partner.id, "accelerate", v_o, d_star, self.ctx.rss.accel_max_mps2)

    def _coop_options(
        self, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> list[CoopOption]:
        c = self.ctx.config
        v = ego.speed_mps
        if v < 1.0:
            return self._standstill_coop_options(ego, objects, target)
        start = EgoObs(
            ego.s_m + v * c.rho_ct_s,
            ego.d_m,
            v,
            ego.accel_mps2,
            ego.heading_error_rad,
            ego.lane,
            ego.length_m,
            ego.width_m,
        )
        ids = [o.id for o in target]
        out: list[CoopOption] = []

        def consider(
            branch: str, rear: ObjectObs | None, front: ObjectObs | None, v_e: float, k_split: int
        ) -> None:
            """The gap between target[k_split - 1] and target[k_split]; rear / front are the
            partners (None: that side is checked by Definition 1)."""
            behind, ahead = target[:k_split], target[k_split:]
            shield = set()
            if rear is not None:
                shield |= set(ids[:k_split])
            if front is not None:
                shield |= set(ids[k_split:])
            rest = tuple(o for o in objects if o.id not in shield)
            nc_rear = None if rear is not None or not behind else behind[-1]
            nc_front = None if front is not None or not ahead else ahead[0]
            sig, _ = self._select(start, v_e, rest, nc_rear, nc_front)
            if sig is None:
                return
            asks: list[PartnerAsk] = []
            if rear is not None:
                ask = self._ask_brake(ego, rear, sig, start.s_m)
                if ask is None:
                    return
                asks.append(ask)
            if front is not None:
                ask = self._ask_accelerate(ego, front, v_e, brakes=rear is None)
                if ask is None:
                    return
                asks.append(ask)
            t_cp = (sig.center_m - ego.s_m) / v_e
            t_end = (sig.end_m - ego.s_m) / v_e
            unshielded = [o for o in target if o.id not in shield]
            if unshielded and self._recheck_split(ego, unshielded, behind, t_cp, t_end):
                return
            if self._too_risky(SigmoidPath(sig), ego, v_e, rest, t_end):
                return
            change = sum(
                abs(a.target_speed_mps - next(o.speed_mps for o in target if o.id == a.vehicle))
                for a in asks
            )
            splits = bool(behind and ahead and behind[-1].connected and ahead[0].connected)
            out.append(
                CoopOption(
                    branch,
                    tuple(asks),
                    frozenset(shield),
                    sig,
                    v_e,
                    change,
                    behind[-1].id if behind else None,
                    ahead[0].id if ahead else None,
                    splits,
                )
            )

        for k, o in enumerate(target):
            if not o.connected:
                continue
            # ego ahead of o: o brakes; also when o is still a little ahead of the ego
            # (alongside a platoon's leader): ineq_3 / the CP check then asks o to fall
            # behind by D_rss^long,* before the CP
            consider("ahead_coop", o, None, v, k + 1)
            if o.s_m <= ego.s_m + ego.length_m:
                nxt = target[k + 1] if k + 1 < len(target) else None
                if nxt is not None and nxt.connected:
                    consider("inside_coop", o, nxt, v, k + 1)
            else:
                v_e = max(v - self.ctx.rss.brake_min_mps2 * c.rho_ct_s, 0.5)
                consider("behind_coop", None, o, v_e, k)  # ego behind o
        return out

    def _standstill_coop_options(
        self, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> list[CoopOption]:
        """Definition 2.1 for an ego waiting at (nearly) standstill (Definition 1.3).

        The ego asks a connected vehicle approaching in the target lane to brake so
        that it can merge ahead of it: it waits for the reply (rho_ct), then
        accelerates at ``accel_mps2`` toward the standstill re-merge speed along a
        standstill sigmoid. The partner's target speed keeps it D_rss^long behind
        the ego at the CP and at the end of the change with the ego's real (slow)
        speeds there (:meth:`_ask_brake_standstill`); the vehicles ahead bound the
        ego's speed by ``ineq_2`` as in the non-cooperative re-merge.
        """
        c = self.ctx.config
        ids = [o.id for o in target]
        out: list[CoopOption] = []
        for k, o in enumerate(target):
            if not o.connected or o.s_m > ego.s_m + ego.length_m:
                continue
            shield = frozenset(ids[: k + 1])
            ahead = target[k + 1 :]
            rest = tuple(x for x in objects if x.id not in shield)
            v_go = self._standstill_speed(ego.s_m)
            if ahead:
                _, _, hi_i, hi_ok = self._thresholds(
                    self._ego_state(ego, v_go), ahead, c.rho_lc_s, c.rho_lc_s
                )
                if not bool(np.all(hi_ok)):
                    continue
                v_go = min(v_go, float(np.min(hi_i)))
            if v_go < _STANDSTILL_COOP_MIN_MPS:
                continue
            sig, _ = self._select(ego, v_go, rest, None, ahead[0] if ahead else None, True)
            if sig is None:
                continue
            ask = self._ask_brake_standstill(ego, o, sig, v_go)
            if ask is None:
                continue
            t_end = c.rho_ct_s + self._accel_time_s(sig.end_m - ego.s_m, v_go)
            if self._too_risky(SigmoidPath(sig), ego, v_go, rest, t_end):
                continue
            out.append(
                CoopOption(
                    "ahead_coop",
                    (ask,),
                    shield,
                    sig,
                    v_go,
                    abs(o.speed_mps - ask.target_speed_mps),
                    o.id,
                    ahead[0].id if ahead else None,
                    bool(ahead and ahead[0].connected),
                    standstill=True,
                )
            )
        return out

    def _accel_time_s(self, dist_m: float, v_top_mps: float) -> float:
        """Time to cover ``dist_m`` from standstill at ``accel_mps2`` up to ``v_top_mps``, s."""
        a = self.ctx.config.accel_mps2
        d_acc = v_top_mps**2 / (2.0 * a)
        if dist_m <= d_acc:
            return math.sqrt(2.0 * max(dist_m, 0.0) / a)
        return v_top_mps / a + (dist_m - d_acc) / v_top_mps

    def _ask_brake_standstill(
        self, ego: EgoObs, partner: ObjectObs, sig: Sigmoid, v_go: float
    ) -> PartnerAsk | None:
        """The braking partner's v_o* for a merge from standstill; None if not reachable.

        ``erss.coop_brake_target_at_cp`` at the CP and at the end of the change, each
        with the ego's speed there (after rho_ct of waiting and accelerating at
        ``accel_mps2`` toward ``v_go``); the lower target of the two.
        """
        c = self.ctx.config
        targets = []
        for point in (sig.center_m, sig.end_m):
            dist = point - ego.s_m
            t = c.rho_ct_s + self._accel_time_s(dist, v_go)
            v_there = min(math.sqrt(2.0 * c.accel_mps2 * max(dist, 0.0)), v_go)
            v_o = self._brake_target_mps(ego, partner, point, t, v_there)
            if v_o is None:
                return None
            targets.append(v_o)
        return self._brake_ask(ego, partner, min(targets), v_go)

    def _recheck_split(
        self,
        ego: EgoObs,
        vehicles: list[ObjectObs],
        behind: list[ObjectObs],
        t_cp: float,
        t_end: float,
    ) -> str:
        """Definition 1 for the vehicles no partner shields, each on its side of the gap."""
        rear_side = {o.id for o in behind}
        lo_ok = [o for o in vehicles if o.id in rear_side]
        hi_ok = [o for o in vehicles if o.id not in rear_side]
        ordered = lo_ok + hi_ok  # _recheck splits at the first vehicle of the front side
        saved = self.gap
        self.gap = GapChoice(
            lo_ok[-1].id if lo_ok else None,
            hi_ok[0].id if hi_ok else None,
            0.0,
            0.0,
            0.0,
            True,
            0.0,
        )
        try:
            return self._recheck(ego, ordered, t_cp, t_end)
        finally:
            self.gap = saved

    # ----------------------------------------------------------------- phases
    def _approach(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        base = super()._approach(t, ego, objects, target)
        if self._fallback or self.phase == "changing" or t < self._quiet_until_s:
            return base  # Definition 1 merges now, cooperation failed, or just revoked
        options = self._coop_options(ego, objects, target)
        if not options:
            return base
        # fewest partners first, then never cut a platoon in two if avoidable (the paper:
        # ahead of c_p^1 or behind c_p^n is safer), then the smallest speed change asked
        best = min(options, key=lambda o: (len(o.asks), o.splits_platoon, o.change_mps))
        self.gap = GapChoice(best.rear, best.front, 0.0, 0.0, best.ego_speed_mps, True, 0.0)
        reqs = []
        for ask in best.asks:
            reqs.append(
                CooperationRequest(
                    sender=self.ego_id,
                    receiver=ask.vehicle,
                    t_sent_s=t,
                    request_id=self._next_id,
                    p_c_m=best.sigmoid.center_m,
                    d_rss_star_m=ask.d_rss_star_m,
                    response="brake" if ask.response == "brake" else "accelerate",
                    target_speed_mps=ask.target_speed_mps,
                    accel_limit_mps2=ask.accel_limit_mps2,
                )
            )
            self._next_id += 1
        self._requests, self._accepted, self._active = tuple(reqs), set(), False
        self._shielded = best.shielded
        self.phase, self.sigmoid, self.v_star_mps = "changing", best.sigmoid, best.ego_speed_mps
        self._from_standstill = best.standstill
        events = [
            *base.events,
            PlanEvent(
                t,
                "lane_change_decision",
                (
                    ("branch", best.branch),
                    ("partners", [a.vehicle for a in best.asks]),
                    ("v_e_star_mps", round(best.ego_speed_mps, 4)),
                    ("p_c_m", round(best.sigmoid.center_m, 3)),
                    ("kappa_1pm", round(best.sigmoid.slope_1pm, 5)),
                    ("s_m", round(ego.s_m, 3)),
                ),
            ),
        ]
        for req in reqs:
            events.append(
                PlanEvent(
                    t,
                    "cooperation_request",
                    (
                        ("partner", req.receiver),
                        ("request_id", req.request_id),
                        ("response", req.response),
                        ("v_o_star_mps", round(req.target_speed_mps, 4)),
                        ("d_rss_star_m", round(req.d_rss_star_m, 3)),
                    ),
                )
            )
        return Plan(
            SigmoidPath(best.sigmoid),
            ego.speed_mps,
            self.phase,
            tuple(events),
            0.0,
            tuple(reqs),
            brake_limit_mps2=self.ctx.rss.brake_min_mps2,
        )

    def _changing(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        if self._requests and not self._active:
            ids = {r.request_id: r for r in self._requests}
            replies = [
                d.message
                for d in self._inbox
                if isinstance(d.message, CooperationReply) and d.message.request_id in ids
            ]
            declined = [r for r in replies if not r.accepted]
            self._accepted |= {r.request_id for r in replies if r.accepted}
            if declined:
                return self._fall_back(t, ego, objects, target, f"declined by {declined[0].sender}")
            if self._accepted == set(ids):
                self._active = True
                accepted = tuple(
                    PlanEvent(
                        t,
                        "cooperation_accepted",
                        (("partner", r.receiver), ("request_id", r.request_id)),
                    )
                    for r in self._requests
                )
                plan = self._cooperative_brakes(super()._changing(t, ego, objects, target))
                return dataclasses.replace(plan, events=(*accepted, *plan.events))
            if t - self._requests[0].t_sent_s > self.ctx.config.rho_ct_s + 1e-9:
                missing = [r.receiver for r in self._requests if r.request_id not in self._accepted]
                return self._fall_back(
                    t,
                    ego,
                    objects,
                    target,
                    f"no reply from {', '.join(missing)} within rho_ct (lost or non-responsive)",
                )
            # waiting for the replies: keep the lane (the sigmoid starts after rho_ct); from
            # standstill the ego stays put until the partner has agreed
            path = SigmoidPath(self.sigmoid) if self.sigmoid else LaneKeepPath(ego.d_m)
            v_wait = 0.0 if self._from_standstill else self.v_star_mps
            return Plan(path, v_wait, self.phase, brake_limit_mps2=self.ctx.rss.brake_min_mps2)
        return self._cooperative_brakes(super()._changing(t, ego, objects, target))

    def _cooperative_brakes(self, plan: Plan) -> Plan:
        """While the partner cooperates the ego brakes at most a_brake^min for a comfort
        target, but a safety floor of the base plan (the a_brake^max escape of Definitions
        4/5, brake_at_least_mps2) is kept as it is, with the vehicle's own brake limit."""
        if not self._active or plan.brake_at_least_mps2 is not None:
            return plan
        return dataclasses.replace(plan, brake_limit_mps2=self.ctx.rss.brake_min_mps2)

    def _fall_back(
        self,
        t: float,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        why: str,
    ) -> Plan:
        """Definition 2.3: merge by Definition 1 from here on."""
        outbox = self._release_messages(t)
        self._fallback = True
        self.phase, self.sigmoid = "approach", None
        ev = PlanEvent(t, "cooperation_fallback", (("reason", why),))
        plan = super()._approach(t, ego, objects, target)
        return dataclasses.replace(plan, events=(ev, *plan.events), outbox=outbox + plan.outbox)

    def _exempt_ids(self, target: list[ObjectObs]) -> frozenset[str]:
        """The partners and the vehicles they shield: every target-lane vehicle behind a
        braking partner or ahead of an accelerating one *now* (also those that came
        into sensor range after the decision: a car behind the braking partner cannot
        reach the ego without passing it)."""
        if not self._active:
            return frozenset()
        pos = {o.id: o.s_m for o in target}
        shielded = set(self._shielded)
        for r in self._requests:
            s_p = pos.get(r.receiver)
            if s_p is None:
                continue
            if r.response == "brake":
                shielded |= {o.id for o in target if o.s_m <= s_p}
            else:
                shielded |= {o.id for o in target if o.s_m >= s_p}
        return frozenset(shielded)

    def _cooperating(self) -> bool:
        return not self._fallback

    def _release_messages(self, t: float) -> tuple[Message, ...]:
        reqs = self._requests
        self._requests, self._accepted, self._active = (), set(), False
        self._shielded = frozenset()
        # after a revoked or finished cooperation, no new request for rho_ct
        self._quiet_until_s = t + self.ctx.config.rho_ct_s
        return tuple(CooperationEnd(self.ego_id, r.receiver, t, r.request_id) for r in reqs)
