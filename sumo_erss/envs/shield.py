"""The eRSS shield: each command is checked with the planner's safety core before the
ego follows it, and what would make the situation unsafe is replaced (docs/gym.md,
"The shield").

The rules, in order, each one the planner's own (``safety/erss.py``,
``planning/eramp/``):

1. **Lateral** (Lemma 2 with ``ineq_1`` / ``ineq_2``). A vehicle with which the ego
   would not be longitudinally safe over the lane change (``ineq_1`` for one behind the
   ego, ``ineq_2`` for one ahead, both over ``planner.rho_lc_s``) *blocks* the side it
   is on: the ego's lateral target is clipped so that it stays Lemma 2's distance (with
   both lateral speeds, plus a margin) and at least a lane's width away from it - the
   nearest safe lateral target. An ego already closer than that holds its offset (it
   never moves toward the blocker).
2. **RSS rule 1** (Lemma 1). The target speed is at most the RSS-safe following speed
   behind every vehicle ahead that the ego overlaps laterally now or on its way to the
   target (``max_following_speed``).
3. **Proper response.** While the ego is in an RSS-dangerous situation with a vehicle
   ahead, as the monitor judges a pair (:meth:`EmergencyRules.dangerous_ahead`), or
   RSS rule 1 fails in its lane, it brakes at least ``a_brake^min``
   (:meth:`EmergencyRules.proper_response_mps2`) toward the safe following speed.
4. **Lane end** (Definition 1.3). In the acceleration lane the target speed is at most
   the speed from which a comfortable stop ends before the lane end (``stop_speed``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from sumo_erss.planning.base import EgoObs, ObjectObs, PlannerContext, SpeedCommand
from sumo_erss.planning.eramp.emergency import EmergencyRules
from sumo_erss.planning.eramp.frame import MergeFrame
from sumo_erss.planning.eramp.speed import follow_speed, stop_speed
from sumo_erss.road.merge import MERGE_LANE
from sumo_erss.safety import erss, rss

#: the lateral target keeps this much more than Lemma 2's distance from a blocker, m
LATERAL_MARGIN_M = 0.3


@dataclass(frozen=True, slots=True)
class Request:
    """What the ego is asked to do for one control period: a speed command and the
    lateral offset to steer to (m, lane coordinates)."""

    speed: SpeedCommand
    target_d_m: float

    def __post_init__(self) -> None:
        if not math.isfinite(self.target_d_m):
            raise ValueError(f"Request.target_d_m: must be finite, got {self.target_d_m!r}")


@dataclass(frozen=True, slots=True)
class Verdict:
    """The shield's answer: the request followed, and why it differs from the asked one
    (``reasons`` empty: not changed)."""

    request: Request
    reasons: tuple[str, ...] = ()

    @property
    def intervened(self) -> bool:
        return bool(self.reasons)


class ErssShield:
    """The shield of one ego (the planner's context: road, RSS parameters, limits)."""

    def __init__(self, ctx: PlannerContext) -> None:
        self.ctx = ctx
        self.frame = MergeFrame(ctx)
        self.emergency = EmergencyRules(self.frame)

    def check(self, ego: EgoObs, objects: tuple[ObjectObs, ...], req: Request) -> Verdict:
        """The request made safe (rules 1-4 of the module's docstring)."""
        reasons: list[str] = []
        c = self.ctx.config
        near = tuple(o for o in objects if abs(o.s_m - ego.s_m) <= c.sensor_range_m)
        target_d = self._lateral(ego, near, req.target_d_m)
        if abs(target_d - req.target_d_m) > 1e-6:
            reasons.append("lateral")
        else:
            target_d = req.target_d_m  # (a rounding's difference is none)
        speed = req.speed
        cap, rule = self._speed_cap(ego, near, target_d)
        if cap < speed.target_mps:
            speed = dataclasses.replace(speed, target_mps=cap, brake_limit_mps2=None)
            reasons.append(rule)
        dangerous = self.emergency.dangerous_ahead(ego, near)
        if dangerous or self.emergency.rss_unsafe_ahead(ego, near):
            floor = self.emergency.proper_response_mps2(ego, near, False)
            speed = dataclasses.replace(speed, brake_limit_mps2=None, brake_floor_mps2=floor)
            reasons.append("proper_response")
        return Verdict(Request(speed, target_d), tuple(reasons))

    # ----------------------------------------------------------------- lateral
    def _lat_speed(self, o: EgoObs | ObjectObs) -> float:
        return o.speed_mps * math.sin(o.heading_error_rad)

    def _lemma2_m(self, ego: EgoObs, o: ObjectObs) -> float:
        """Lemma 2's distance between the ego and ``o`` with their lateral speeds, m."""
        p, q = self.ctx.rss, self.ctx.assumed_rss
        v_e, v_o = self._lat_speed(ego), self._lat_speed(o)
        left_is_ego = ego.d_m >= o.d_m
        v_l, v_r = (v_e, v_o) if left_is_ego else (v_o, v_e)
        left, right = (p, q) if left_is_ego else (q, p)
        w_l, w_r = (ego.width_m, o.width_m) if left_is_ego else (o.width_m, ego.width_m)
        return float(rss.safe_lateral_distance(-v_l, -v_r, left, right, w_l, w_r))

    def _longitudinally_safe(self, ego: EgoObs, o: ObjectObs) -> bool:
        """``ineq_1`` (``o`` behind the ego) or ``ineq_2`` (ahead) holds at the ego's
        speed now, over the change's duration rho_lc."""
        f, rho_lc = self.frame, self.ctx.config.rho_lc_s
        me, other = f.ego_state(ego), f.state(o)
        if o.s_m <= ego.s_m:
            return bool(erss.merge_ahead_noncoop(me, other, rho_lc, f.v_limit()).holds)
        return bool(erss.merge_behind_noncoop(me, other, rho_lc, f.v_limit()).holds)

    def _lateral(self, ego: EgoObs, objects: tuple[ObjectObs, ...], target_d: float) -> float:
        """The lateral target clipped to what the blockers leave (rule 1), m."""
        low, high = -math.inf, math.inf
        for o in objects:
            gap = self._lemma2_m(ego, o)
            if abs(ego.d_m - o.d_m) <= gap:
                continue  # alongside in the lane already: rule 1 (RSS rule 1) governs
            if self._longitudinally_safe(ego, o):
                continue
            # Lemma 2's distance and a margin, and never into the blocker's lane
            bound = max(gap + LATERAL_MARGIN_M, self.ctx.geometry.lane_width_m)
            if o.d_m > ego.d_m:
                high = min(high, max(o.d_m - bound, ego.d_m))
            else:
                low = max(low, min(o.d_m + bound, ego.d_m))
        if low > high:
            return ego.d_m
        return min(max(target_d, low), high)

    # ----------------------------------------------------------------- longitudinal
    def _speed_cap(
        self, ego: EgoObs, objects: tuple[ObjectObs, ...], target_d: float
    ) -> tuple[float, str]:
        """The highest safe target speed (rules 2 and 4), m/s, and the rule that set it."""
        f = self.frame
        lo, hi = min(ego.d_m, target_d), max(ego.d_m, target_d)
        cap, rule = math.inf, ""
        for o in objects:
            if o.s_m <= ego.s_m:
                continue
            reach = self._lemma2_m(ego, o)
            if o.d_m < lo - reach or o.d_m > hi + reach:
                continue  # clear of the ego's lateral way
            v = follow_speed(f, ego, o.lane, (o,))
            if v < cap:
                cap, rule = v, "rss_follow"
        if ego.lane == MERGE_LANE:
            self.emergency.update_lane_end(ego, objects)
            v = stop_speed(f, ego.s_m, max(ego.speed_mps, 0.0))
            if v < cap:
                cap, rule = v, "lane_end"
        return cap, rule
