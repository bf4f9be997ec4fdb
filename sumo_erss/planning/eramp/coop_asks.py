"""What eRAMP-C asks of a connected partner (Definition 2 / 5.1.B): brake to v_o*
(``ineq_3`` / ``ineq_9``, checked at the CP with the partner's real braking profile) or
accelerate to v_o* (``ineq_4`` / ``ineq_11`` / ``ineq_12``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_erss.planning.base import EgoObs, ObjectObs, PlannerContext
from sumo_erss.planning.config import LaneChangeTrigger
from sumo_erss.planning.eramp.frame import MergeFrame
from sumo_erss.planning.sigmoid import Sigmoid
from sumo_erss.safety import erss_coop
from sumo_erss.safety.erss import LongState
from sumo_erss.safety.rss import safe_longitudinal_distance

#: Slack in the cooperative targets (m): v_o* is solved with P_c this much closer, so
#: step discretisation never leaves the partner inside D_rss^long,* at the CP.
_COOP_MARGIN_M = 2.0


@dataclass(frozen=True, slots=True)
class PartnerAsk:
    """What one connected vehicle is asked for (Definition 2 / 5.1.B)."""

    vehicle: str
    response: str  # "brake" (it ends up behind the ego) or "accelerate" (ahead of it)
    target_speed_mps: float
    d_rss_star_m: float
    accel_limit_mps2: float


class PartnerAsks:
    """The asks of one ego (``frame``: its road and RSS states)."""

    def __init__(self, frame: MergeFrame) -> None:
        self.frame = frame

    @property
    def ctx(self) -> PlannerContext:
        return self.frame.ctx

    def _platoon_gap_m(self, v_mps: float, ego: EgoObs, partner: ObjectObs) -> float:
        """Definition 5's extra spacing to a platoon partner, m: the CTG term
        ``v tau + D_p,safe^min + (l_e + l_p)/2`` of ``ineq_9`` (v = v_p) and ``ineq_11`` /
        ``ineq_12`` (v = v_e). 0 under Definition 2 (a merge, or no platoon)."""
        spacing = self.ctx.platoon_spacing
        if spacing is None or self.ctx.config.lane_change_trigger != LaneChangeTrigger.DANGER:
            return 0.0
        if not partner.platoon:  # (an equipped background car keeps no CTG to the ego)
            return 0.0
        return float(
            erss_coop.ctg_spacing_m(
                v_mps, spacing.time_gap_s, spacing.d_min_m, ego.length_m, partner.length_m
            )
        )

    def _brake_target_mps(
        self, ego: EgoObs, partner: ObjectObs, point_m: float, t_s: float, v_ego_mps: float
    ) -> float | None:
        """The braking partner's v_o* that keeps it D_rss^long (plus Definition 5's CTG
        term) behind the ego at ``point_m`` after ``t_s``, the ego then at ``v_ego_mps``;
        None if not reachable at a_brake^min (``erss_coop.coop_brake_target_at_cp``)."""
        res = erss_coop.coop_brake_target_at_cp(
            self.frame.ego_state(ego, v_ego_mps),
            self.frame.state(partner),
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
        rss = self.ctx.rss
        d_star = float(
            safe_longitudinal_distance(v_o, v_ego_mps, rss, rss, partner.length_m, ego.length_m)
        )
        return PartnerAsk(partner.id, "brake", v_o, d_star, rss.brake_min_mps2)

    def ask_brake(self, ego: EgoObs, partner: ObjectObs, sig: Sigmoid) -> PartnerAsk | None:
        """ineq_3: the partner behind the CP brakes to v_o*; None if not reachable.

        ineq_3 at the CP with the partner's real braking profile (a_brake^min down to
        v_o*, then constant); the paper's form needs v_o* within rho_ct, which leaves a
        partner almost no authority at motorway speeds (see erss_coop.coop_brake_target_at_cp).
        """
        v = ego.speed_mps
        t_cp = (sig.center_m - ego.s_m) / v
        v_o = self._brake_target_mps(ego, partner, sig.center_m, t_cp, v)
        return None if v_o is None else self._brake_ask(ego, partner, v_o, v)

    def ask_accelerate(
        self, ego: EgoObs, partner: ObjectObs, v_e: float, brakes: bool
    ) -> PartnerAsk | None:
        """ineq_4: the partner ahead accelerates to v_o*; None if not reachable."""
        f = self.frame
        shifted = LongState(ego.s_m + _COOP_MARGIN_M, ego.speed_mps, self.ctx.rss, f.ego_size)
        res = erss_coop.merge_behind_coop(
            shifted,
            f.state(partner),
            self.ctx.config.rho_ct_s,
            f.v_limit(),
            ego_brakes=brakes,
            extra_m=self._platoon_gap_m(v_e, ego, partner),
        )
        if not bool(res.feasible):
            return None
        v_o = float(res.speed_mps)
        rss = self.ctx.rss
        d_star = float(
            safe_longitudinal_distance(v_e, v_o, rss, rss, ego.length_m, partner.length_m)
        )
        return PartnerAsk(partner.id, "accelerate", v_o, d_star, rss.accel_max_mps2)

    def ask_brake_standstill(
        self, ego: EgoObs, partner: ObjectObs, sig: Sigmoid, v_go: float
    ) -> PartnerAsk | None:
        """The braking partner's v_o* for a merge from standstill; None if not reachable.

        ``erss_coop.coop_brake_target_at_cp`` at the CP and at the end of the change, each
        with the ego's speed there (after rho_ct of waiting and accelerating at
        ``accel_mps2`` toward ``v_go``); the lower target of the two.
        """
        c = self.ctx.config
        targets = []
        for point in (sig.center_m, sig.end_m):
            dist = point - ego.s_m
            t = c.rho_ct_s + self.frame.accel_time_s(dist, v_go)
            v_there = min(math.sqrt(2.0 * c.accel_mps2 * max(dist, 0.0)), v_go)
            v_o = self._brake_target_mps(ego, partner, point, t, v_there)
            if v_o is None:
                return None
            targets.append(v_o)
        return self._brake_ask(ego, partner, min(targets), v_go)
