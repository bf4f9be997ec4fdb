"""eRSS-RAMP (eRAMP): the rule-adherence motion planner of the paper.

Non-cooperative mode (``eramp-nc``, Definition 1) for the lane merge:

1. **Approach.** For every gap of the target lane within the sensor range
   (rear vehicle c_o^j, front vehicle c_o^{j-1}, either may be missing) the
   ego's admissible speeds are ``[v_min, v_max]`` with v_min from ``ineq_1``
   (merge ahead of c_o^j) and v_max from ``ineq_2`` (merge behind c_o^{j-1}).
   The gap whose admissible speed is closest to the current speed (and can be
   reached before the lane end) is chosen and its v_e* becomes the speed
   target. Other vehicles are assumed to have the ego's RSS parameters.
2. **Decision T_LC^dec.** When the current speed satisfies the chosen gap's
   rules, a sigmoid is selected under (10a)-(10c) (``planning/sigmoid.py``):
   kappa by erratum 4 with bounds that make the change last at most rho_lc
   and keep the lateral acceleration comfortable; P_c is the earliest point
   at which the gap is RSS-safe at the predicted positions and from which the
   change ends before the lane drop. The potential field (erratum 3) along
   the planned path is the running risk check: the change is not started
   while the path enters any vehicle's RSS ellipse (field > eps), and is
   revoked before the ego crosses the marking once the field exceeds
   risk_factor * eps (the gap between the two stops decide/revoke chatter).
3. **Lane change.** The ego holds v_e* (the paper: keep the speed while
   changing lanes) unless RSS rule 1 to a vehicle ahead demands less. The
   rules are re-checked every period against the current neighbours; if
   (10c) or the rules become untenable before the ego crosses the marking,
   the change is revoked and the ego returns to the acceleration lane.
4. **No gap (Definition 1.3).** The speed target never exceeds the speed from
   which the ego can stop, braking comfortably, before the lane end; there
   it waits and re-merges when a gap opens.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from sumo_erss.comm.v2v import Message
from sumo_erss.planning.base import (
    EgoObs,
    ObjectObs,
    Observation,
    Plan,
    PlanEvent,
    PlannerContext,
)
from sumo_erss.planning.fields import FieldParams, FloatArray, Obstacles, obstacle_field
from sumo_erss.planning.paths import LaneKeepPath, LateralPath, SigmoidPath
from sumo_erss.planning.sigmoid import (
    SETTLE_LOGIT,
    Sigmoid,
    SigmoidConstraints,
    kappa_for_lateral_accel,
    select_sigmoid,
)
from sumo_erss.safety import erss
from sumo_erss.safety.erss import LongState
from sumo_erss.safety.params import VehicleSize
from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance

_INFEASIBLE_COST = 1000.0
_DONE_D_M = 0.2
_TRACKING_LAG_S = 1.0
_STOP_BUFFER_M = 3.0
_CREEP_MPS = 2.0
_LATERAL_CLEAR_M = 0.3
_DANGER_TOLERANCE_M = 1.0
_STATIC_SPEED_MPS = 0.1
_BACK_IN_LANE_M = 0.3
_PASS_MARGIN_M = 3.0  # (10c): laterally clear this far before _escape_speed's stop point
_RISK_SAMPLE_S = 0.2  # the risk check's time step along the path, s
_CP_SEARCH_STEPS = 13  # CPs tried across the (10c) window when the earliest is risky
_BEHIND_STANDING_COST = 50.0  # m/s-equivalent penalty of a gap behind a standing vehicle
_DONE_HEADING_RAD = math.radians(1.0)


def _sample(path: LateralPath, s_m: FloatArray) -> tuple[FloatArray, FloatArray]:
    """d(s) and dd/ds of a path at the points ``s_m`` (same shape), vectorised for the
    planner's own path types."""
    if isinstance(path, SigmoidPath):
        return path.sigmoid.lateral(s_m), path.sigmoid.slope(s_m)
    if isinstance(path, LaneKeepPath):
        return np.full_like(s_m, path.d_m), np.zeros_like(s_m)
    d = np.vectorize(path.d, otypes=[np.float64])(s_m)
    return d, np.vectorize(path.dd_ds, otypes=[np.float64])(s_m)


@dataclass(frozen=True, slots=True)
class GapChoice:
    """The gap the ego aims at: rear/front ids (None = open), v_e* window and target."""

    rear: str | None
    front: str | None
    v_min_mps: float
    v_max_mps: float
    v_star_mps: float
    feasible: bool
    cost: float

    @property
    def branch(self) -> str:
        if self.rear is None and self.front is None:
            return "free"
        return "ahead" if self.rear is not None else "behind"


class ERampPlanner:
    """eRAMP in non-cooperative mode (Definition 1); see the module docstring."""

    name = "eramp-nc"

    def __init__(self, ctx: PlannerContext) -> None:
        self.ctx = ctx
        self.fields = FieldParams()
        self.phase = "approach"
        self.sigmoid: Sigmoid | None = None
        self.v_star_mps = 0.0
        self.gap: GapChoice | None = None
        self._waiting = False
        self._from_standstill = False
        self._kept: Sigmoid | None = None  # the change kept past its point of no return
        self._danger = False
        self._front_ids: set[str] = set()  # vehicles seen ahead in the ego's lane
        self._swerved: set[str] = set()  # of those, the ones now in the target lane
        self._lane_end_s = ctx.geometry.merge_end_s_m
        self._ego_size = ctx.ego_size
        self._inbox: tuple[Any, ...] = ()
        self.ego_id = ctx.ego_id

    # ----------------------------------------------------------------- helpers
    def _state(self, o: ObjectObs) -> LongState:
        return LongState(
            o.s_m, max(o.speed_mps, 0.0), self.ctx.rss, VehicleSize(o.length_m, o.width_m)
        )

    def _ego_state(self, ego: EgoObs, speed: float | None = None) -> LongState:
        v = ego.speed_mps if speed is None else speed
        return LongState(ego.s_m, max(v, 0.0), self.ctx.rss, self._ego_size)

    def _v_limit(self) -> float:
        return min(self.ctx.geometry.speed_limit_mps, self.ctx.config.desired_speed_mps)

    def _s_drop(self) -> float:
        """The ego's centre must be back in a through lane before this s (lane drop), m."""
        return self._end_before(self.ctx.geometry.merge_end_s_m)

    def _end_before(self, end_s: float) -> float:
        c = self.ctx.config
        return end_s - c.lane_end_margin_m - 0.5 * self._ego_size.length_m

    def _s_hold(self) -> float:
        """Like :meth:`_s_drop`, but an obstacle standing in the lane ends it too, m."""
        return self._end_before(self._lane_end_s)

    def _s_stop(self) -> float:
        """Where a waiting ego stops: the shortest lane change (kappa_max) still fits, m."""
        return self._s_hold() - 2.0 * SETTLE_LOGIT / self.ctx.config.kappa_max_1pm - _STOP_BUFFER_M

    def _standstill_kappa(self, s_m: float) -> float:
        """Slope of a re-merge from standstill at ``s_m``: kappa_max, or steeper (up to
        kappa_standstill_max) when less room than the kappa_max change is left, 1/m."""
        c = self.ctx.config
        room = max(self._s_hold() - s_m, 1e-6)
        return min(max(c.kappa_max_1pm, 2.0 * SETTLE_LOGIT / room), c.kappa_standstill_max_1pm)

    def _standstill_speed(self, s_m: float | None = None) -> float:
        """Speed a re-merge from standstill aims at, m/s: reachable within the change and
        within the comfortable lateral acceleration at the change's slope."""
        c, g = self.ctx.config, self.ctx.geometry
        kappa = c.kappa_max_1pm if s_m is None else self._standstill_kappa(s_m)
        reach = math.sqrt(2.0 * c.accel_mps2 * 2.0 * SETTLE_LOGIT / kappa)
        width = abs(g.merge_lane_d_m)
        lateral = math.sqrt(c.lat_accel_max_mps2 * 6.0 * math.sqrt(3.0) / (width * kappa**2))
        return min(reach, lateral)

    def _stop_speed(self, s: float, v: float) -> float:
        """Highest speed from which a comfortable stop ends at s_stop, m/s.

        The distance covered during ``_TRACKING_LAG_S`` (the speed tracker's lag)
        is taken off first, so the tracked speed really stops in time.
        """
        room = max(self._s_stop() - s - v * _TRACKING_LAG_S, 0.0)
        return math.sqrt(2.0 * self.ctx.config.brake_comfort_mps2 * room)

    def _return_speed(self, ego: EgoObs) -> float:
        """Creep speed (m/s) that lets the ego steer back to the acceleration-lane centre
        after a revoked change (a car cannot move sideways at standstill); 0 when it is
        back, and never more than lets it stop before the lane drop."""
        if abs(ego.d_m - self.ctx.geometry.merge_lane_d_m) <= _BACK_IN_LANE_M:
            return 0.0
        # still clear of the target lane (its body does not reach the marking): it may
        # stand where it is; creeping on would only eat up the lane a re-merge needs
        g = self.ctx.geometry
        if ego.d_m + 0.5 * ego.width_m <= g.marking_d_m - _LATERAL_CLEAR_M:
            return 0.0
        # up to the physical end of the lane (the margin before the drop is for merging)
        end = self.ctx.geometry.merge_end_s_m - 0.5 * self._ego_size.length_m - 0.5
        room = max(end - ego.s_m, 0.0)
        return min(_CREEP_MPS, math.sqrt(2.0 * self.ctx.config.brake_comfort_mps2 * room))

    def _return_excursion_m(self, ego: EgoObs) -> float:
        """How much further the ego's centre moves toward the target lane if it steers back
        now, m: the wheels swing over (steer_reversal_s at the current heading), then the
        tightest turn takes the heading back to the lane's."""
        psi = max(ego.heading_error_rad, 0.0)
        st = self.ctx.steering
        swing = max(ego.speed_mps, 0.0) * st.steer_reversal_s * math.sin(psi)
        return swing + (1.0 - math.cos(psi)) / st.turn_curvature_max_1pm

    def _follow_speed(self, ego: EgoObs, lane: int, objects: tuple[ObjectObs, ...]) -> float:
        ahead = [o for o in objects if o.lane == lane and o.s_m > ego.s_m]
        if not ahead:
            return math.inf
        front = min(ahead, key=lambda o: o.s_m)
        r = erss.max_following_speed(self._ego_state(ego), self._state(front), self._v_limit())
        return float(r.speed_mps)

    # ----------------------------------------------------------------- gaps
    def _column(self, objs: list[ObjectObs]) -> LongState:
        """Several vehicles as one vectorised LongState (they share the assumed RSS params)."""
        return LongState(
            np.array([o.s_m for o in objs]),
            np.array([max(o.speed_mps, 0.0) for o in objs]),
            self.ctx.rss,
            self._ego_size,
            length_m=np.array([o.length_m for o in objs]),
        )

    def _thresholds(
        self, ego_st: LongState, target: list[ObjectObs], rho_ahead_s: float, rho_behind_s: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per target-lane vehicle: v_min if the ego merges ahead of it (ineq_1) with its
        feasibility, and v_max if the ego merges behind it (ineq_2) with its feasibility."""
        col = self._column(target)
        v_lim = self._v_limit()
        ahead = erss.merge_ahead_noncoop(ego_st, col, rho_ahead_s, v_lim)
        behind = erss.merge_behind_noncoop(ego_st, col, rho_behind_s, v_lim)
        lo, lo_ok = np.atleast_1d(ahead.speed_mps).copy(), np.atleast_1d(ahead.feasible).copy()
        static = np.array([o.speed_mps < _STATIC_SPEED_MPS for o in target])
        if static.any():
            # Definition 3's static objects do not accelerate behind the ego: ineq_1 without
            # the rear's worst-case acceleration (a parked car cannot close a gap)
            parked = LongState(
                col.x[static],
                col.v[static],
                self.ctx.rss.with_(accel_max_mps2=0.0),
                self._ego_size,
                length_m=col.length[static],
            )
            still = erss.merge_ahead_noncoop(ego_st, parked, rho_ahead_s, v_lim)
            lo[static] = np.atleast_1d(still.speed_mps)
            lo_ok[static] = np.atleast_1d(still.feasible)
        return (
            lo,
            lo_ok,
            np.atleast_1d(behind.speed_mps),
            np.atleast_1d(behind.feasible),
        )

    def _gaps(self, ego: EgoObs, target: list[ObjectObs]) -> list[GapChoice]:
        """Every gap i (between target[i-1] and target[i]): the ego must be ahead of all
        vehicles behind the gap (ineq_1) and behind all vehicles ahead of it (ineq_2)."""
        c = self.ctx.config
        v = ego.speed_mps
        v_lim = self._v_limit()
        width = abs(self.ctx.geometry.merge_lane_d_m)
        room = self._s_hold() - _STOP_BUFFER_M - ego.s_m
        n = len(target)
        if n:
            lo_i, lo_ok, hi_i, hi_ok = self._thresholds(
                self._ego_state(ego), target, c.rho_lc_s, c.rho_lc_s
            )
            # a standing vehicle the ego has still to pass: ineq_1's fixed rho_lc/2 to the
            # CP does not apply (the ego may reach the CP later); the CP window in _select
            # (P_c >= X_o + D_long) and the re-check at the planned timing enforce it
            passing = np.array([self._to_pass(o, ego) for o in target])
            lo_i = np.where(passing, 0.0, lo_i)
            lo_ok = lo_ok | passing
        out = []
        for i in range(n + 1):
            lo = float(np.max(lo_i[:i])) if i > 0 else 0.0
            hi = float(np.min(hi_i[i:])) if i < n else v_lim
            ok = (i == 0 or bool(np.all(lo_ok[:i]))) and (i == n or bool(np.all(hi_ok[i:])))
            ok = ok and lo <= hi
            v_star = min(max(v, lo), hi) if ok else (lo if i > 0 else hi)
            cost = abs(v_star - v)
            # reaching v_e*, then the shortest change allowed at v_e* must fit before the
            # lane ends (the lane drop, or a vehicle standing in the lane); _select checks
            # the chosen sigmoid exactly
            k_hi = min(
                c.kappa_max_1pm, kappa_for_lateral_accel(width, v_star, c.lat_accel_max_mps2)
            )
            need = abs(v_star**2 - v**2) / (2.0 * c.accel_mps2) + 2.0 * SETTLE_LOGIT / k_hi
            # a waiting ego re-merges from standstill behind a vehicle or ahead of a parked
            # one (checked in _select)
            parked_rear = i > 0 and target[i - 1].speed_mps < _STATIC_SPEED_MPS
            reachable = need <= room or ((i == 0 or parked_rear) and v < self._standstill_speed())
            if not ok or not reachable:
                cost += _INFEASIBLE_COST
            if i < n and self._to_pass(target[i], ego):
                cost += _BEHIND_STANDING_COST  # into a lane a parked car blocks: last resort
            out.append(
                GapChoice(
                    target[i - 1].id if i > 0 else None,
                    target[i].id if i < n else None,
                    lo,
                    hi,
                    v_star,
                    ok and reachable,
                    cost,
                )
            )
        return out

    def _risk(
        self,
        path: LateralPath,
        ego: EgoObs,
        speed: float,
        objects: tuple[ObjectObs, ...],
        horizon_s: float,
    ) -> float:
        """Max obstacle potential along the path over the horizon (constant speeds).

        Vehicles ahead in the ego's own lane are left to RSS rule 1 (the speed
        target always respects them): the ego is leaving that lane, and a field
        around a stopped obstacle just ahead would otherwise forbid every escape.
        Vehicles behind the ego in the lane it is leaving are left out too: by
        RSS responsibility the follower keeps its distance to the vehicle ahead in
        its lane (the ego does not cut in front of it), and a fast follower on the
        acceleration lane would otherwise forbid every merge ahead of it.
        """
        obs = [
            o
            for o in objects
            if abs(o.s_m - ego.s_m) < self.ctx.config.sensor_range_m
            and not (o.lane == ego.lane and o.s_m > ego.s_m)
            and not (o.lane == -1 and ego.lane == -1 and o.s_m < ego.s_m)
        ]
        if not obs or horizon_s <= 0.0:
            return 0.0
        # samples <= 0.2 s apart (16 at least, 150 at most): a fast vehicle passing a slow
        # ego must not slip between two samples
        n = min(max(math.ceil(horizon_s / _RISK_SAMPLE_S) + 1, 16), 150)
        tau = np.linspace(0.0, horizon_s, n)[:, None]  # (k, 1)
        s_e = ego.s_m + speed * tau
        d_e, slope = _sample(path, s_e)  # (k, 1) each
        rss_p = self.ctx.rss
        v_o = np.array([max(o.speed_mps, 0.0) for o in obs])
        lengths = np.array([o.length_m for o in obs])
        widths = np.array([o.width_m for o in obs])
        ego_len = self._ego_size.length_m
        # lateral RSS distance (Lemma 2) with the ego's lateral speed at each sample,
        # signed toward each obstacle; the obstacles are assumed to hold their lanes
        v_lat = slope * speed
        # the yawed ego's lateral extent: its corners reach (L |sin psi| + W cos psi) / 2 from
        # the centre (a steep re-merge from standstill yaws ~0.3 rad: +0.7 m at the front)
        psi = np.arctan(slope)
        ego_w = ego_len * np.abs(np.sin(psi)) + self._ego_size.width_m * np.cos(psi)
        d_o = np.array([o.d_m for o in obs])
        toward = np.where(d_o[None, :] >= d_e, v_lat, -v_lat)  # (k, m)
        # A vehicle beyond the path's lateral envelope by half a lane or more (e.g. in the
        # lane beyond the target lane) is never approached past that envelope: the path
        # itself brakes the ego's lateral motion to zero at the envelope edge (its own plan,
        # not a worst case), so Lemma 2 is taken from the edge with no lateral speed toward
        # that vehicle. Without this, RSS's worst-case lateral response (accelerate for rho,
        # then brake at lat_brake_min) with the ego's peak lateral speed asks ~5 m of a car
        # 3.5 m beyond the target lane centre, and fast cars there revoke merges.
        d_hi, d_lo = float(np.max(d_e)), float(np.min(d_e))
        half_lane = 0.5 * self.ctx.geometry.lane_width_m
        beyond_hi = d_o >= d_hi + half_lane
        beyond_lo = d_o <= d_lo - half_lane
        beyond = (beyond_hi | beyond_lo)[None, :]
        edge = np.where(beyond_hi, d_hi, d_lo)[None, :]
        toward = np.where(beyond, 0.0, toward)
        d_e_rel = np.where(beyond, edge, d_e)  # (k, m): the ego's d, or the envelope edge
        # (from the envelope edge, where the path runs straight again, the plain width)
        ego_w = np.where(beyond, self._ego_size.width_m, ego_w)  # (k, m)
        d_lat = safe_lateral_distance(toward, 0.0, rss_p, rss_p, ego_w, widths)
        field = Obstacles(
            x_m=np.array([o.s_m for o in obs]),
            y_m=np.array([o.d_m for o in obs]),
            yaw_rad=np.zeros(len(obs)),
            d_long_behind_m=safe_longitudinal_distance(speed, v_o, rss_p, rss_p, ego_len, lengths),
            d_long_ahead_m=safe_longitudinal_distance(v_o, speed, rss_p, rss_p, lengths, ego_len),
            d_lat_m=d_lat.max(axis=0),
        )
        # the ego at time tau seen against each obstacle predicted to tau (shift by -v_o tau)
        x_rel = s_e - v_o[None, :] * tau
        y_rel = np.broadcast_to(d_e_rel, x_rel.shape)
        p, _, _ = obstacle_field(x_rel, y_rel, field, self.fields, per_obstacle=True, d_lat_m=d_lat)
        return float(np.max(p))

    def _too_risky(
        self,
        path: LateralPath,
        ego: EgoObs,
        speed: float,
        objects: tuple[ObjectObs, ...],
        horizon_s: float,
    ) -> bool:
        """The risk check before committing: the path enters some vehicle's RSS ellipse
        (field > eps). Revoking needs risk_factor * eps, so the two never chatter."""
        return self._risk(path, ego, speed, objects, horizon_s) > self.fields.eps

    def _cp_window(
        self,
        ego: EgoObs,
        speed: float,
        kappa: float,
        rear: ObjectObs | None,
        front: ObjectObs | None,
        lane_front: ObjectObs | None = None,
    ) -> tuple[float, float]:
        """(P_c min, P_c max): RSS-safe at the predicted CP and ending before the lane drop.

        ``lane_front`` is the vehicle ahead in the lane being left (an obstacle):
        the ego must be laterally clear of it before reaching it even if it brakes
        at a_brake^max from now ((10c) with X_o^{j+1} the obstacle).
        """
        half = SETTLE_LOGIT / kappa
        lo = ego.s_m + half
        hi = self._s_drop() - half
        if hi < lo or speed <= 0.0:
            return lo, hi
        # 0.5 m apart within the sensor range (a CP beyond it is never needed): a pair of
        # parked cars can leave a window of a few metres only
        hi_seen = min(hi, ego.s_m + self.ctx.config.sensor_range_m + half)
        cands = np.linspace(lo, hi_seen, max(math.ceil((hi_seen - lo) / 0.5) + 1, 2))
        t_c = (cands - ego.s_m) / speed
        ok = np.ones_like(cands, dtype=bool)
        rss_p = self.ctx.rss
        if rear is not None:
            d = safe_longitudinal_distance(
                rear.speed_mps, speed, rss_p, rss_p, rear.length_m, self._ego_size.length_m
            )
            ok &= cands >= rear.s_m + rear.speed_mps * t_c + d
        if front is not None:
            d = safe_longitudinal_distance(
                speed, front.speed_mps, rss_p, rss_p, self._ego_size.length_m, front.length_m
            )
            ok &= cands <= front.s_m + front.speed_mps * t_c - d
        if lane_front is not None:
            width = 0.0 - ego.d_m
            d_clear = lane_front.d_m + 0.5 * (ego.width_m + lane_front.width_m) + _LATERAL_CLEAR_M
            frac = (d_clear - ego.d_m) / width if width > 0.0 else 1.0
            if not 0.0 < frac < 1.0:
                ok &= False
            else:
                x_clear = cands + math.log(frac / (1.0 - frac)) / kappa
                t_cl = np.maximum(x_clear - ego.s_m, 0.0) / speed
                b = self.ctx.rss.brake_max_mps2
                v_f = max(lane_front.speed_mps, 0.0)
                travel = np.where(t_cl < v_f / b, v_f * t_cl - 0.5 * b * t_cl**2, v_f**2 / (2 * b))
                # clear _PASS_MARGIN_M before the point where _escape_speed would stop the
                # ego (1 m short of the obstacle): it passes without braking to a halt
                rear_end = lane_front.s_m + travel - 0.5 * lane_front.length_m - 1.0
                rear_end -= _PASS_MARGIN_M
                ok &= x_clear + 0.5 * self._ego_size.length_m <= rear_end
        if not np.any(ok):
            return hi + 1.0, hi  # empty: (10c) untenable
        first = int(np.argmax(ok))
        last = first
        while last + 1 < ok.size and ok[last + 1]:
            last += 1
        return float(cands[first]), float(cands[last])

    def _select(
        self,
        ego: EgoObs,
        speed: float,
        objects: tuple[ObjectObs, ...],
        rear: ObjectObs | None,
        front: ObjectObs | None,
        standstill: bool = False,
        fit_before_obstacle: bool = False,
    ) -> tuple[Sigmoid | None, str]:
        """The sigmoid for a change at ``speed`` or the reason there is none.

        kappa is bounded below so the change lasts at most rho_lc (dropped for a
        re-merge from standstill behind a vehicle: a longer change only ends further
        behind it) and fits before the lane drop, and above by kappa_max and the
        comfortable lateral acceleration.
        """
        g, c = self.ctx.geometry, self.ctx.config
        width = 0.0 - ego.d_m
        # the whole change must fit before the lane drop - and, from standstill, before an
        # obstacle that ends the lane (moving, the (10c) window checks the obstacle itself)
        end = self._s_hold() if fit_before_obstacle else self._s_drop()
        room = max(end - ego.s_m, 1e-6)
        k_lo = max(
            c.kappa_min_1pm,
            0.0 if standstill else 2.0 * SETTLE_LOGIT / max(speed * c.rho_lc_s, 1e-6),
            2.0 * SETTLE_LOGIT / room,
        )
        k_cap = self._standstill_kappa(ego.s_m) if standstill else c.kappa_max_1pm
        k_hi = min(k_cap, kappa_for_lateral_accel(width, speed, c.lat_accel_max_mps2))
        if k_lo > k_hi:
            return None, (
                f"no slope meets rho_lc and the lateral-acceleration bound "
                f"({k_lo:.3f} > {k_hi:.3f} 1/m)"
            )
        # the obstacle ahead for the slope rule: the target-lane front vehicle, else the lane
        # end; a vehicle standing (or braking to a stand) in the ego's own lane ends that lane
        # earlier and binds when its ratio D_long / (X_o - X) is the larger one
        rss_p, ego_len = self.ctx.rss, self._ego_size.length_m
        if front is not None:
            x_o = front.s_m
            d_long = float(
                safe_longitudinal_distance(
                    speed, front.speed_mps, rss_p, rss_p, ego_len, front.length_m
                )
            )
        else:
            x_o = self.ctx.geometry.merge_end_s_m
            d_long = float(safe_longitudinal_distance(speed, 0.0, rss_p, rss_p, ego_len, 0.0))
        if self._lane_end_s < self.ctx.geometry.merge_end_s_m - 1e-6:
            d_end = float(safe_longitudinal_distance(speed, 0.0, rss_p, rss_p, ego_len, 0.0))
            gap_now = max(x_o - ego.s_m, 1e-6)
            gap_end = max(self._lane_end_s - ego.s_m, 1e-6)
            if d_end / gap_end > d_long / gap_now:
                x_o, d_long = self._lane_end_s, d_end
        probe = SigmoidConstraints(
            x_start_m=ego.s_m,
            y_start_m=ego.d_m,
            y_target_m=0.0,
            y_lane_m=g.marking_d_m,
            y_low_m=g.road_low_d_m,
            y_high_m=g.road_high_d_m,
            half_width_m=0.5 * self._ego_size.width_m,
            d_long_m=d_long,
            x_obstacle_m=x_o,
            kappa_min_1pm=k_lo,
            kappa_max_1pm=k_hi,
        )
        kappa = probe.slope_rule()
        own = [o for o in objects if o.lane == ego.lane and o.s_m > ego.s_m]
        lane_front = min(own, key=lambda o: o.s_m) if own else None
        p_lo, p_hi = self._cp_window(ego, speed, kappa, rear, front, lane_front)
        cons = dataclasses.replace(probe, p_c_min_m=p_lo, p_c_max_m=p_hi)
        res = select_sigmoid(cons)
        sig = res.sigmoid
        if (
            sig is not None
            and self.ctx.config.lane_change_trigger == "danger"
            and p_hi - sig.center_m > 0.5
            and self._path_risk(sig, ego, speed, objects) > self.fields.eps
        ):
            # the earliest CP runs through some vehicle's RSS ellipse (e.g. alongside a car
            # parked in the target lane): of the later CPs in the window that do not, take
            # the middle one (margin to the ellipse behind and to (10c) ahead). Only with
            # the danger trigger: at a ramp a later CP means merging in further down an
            # acceleration lane that SUMO traffic keeps filling (measured on merge-dense:
            # eramp-nc completed 5 of 20 with the search, 9 without)
            clear = []
            for p_c in np.linspace(sig.center_m, p_hi, _CP_SEARCH_STEPS)[1:]:
                later = select_sigmoid(dataclasses.replace(cons, p_c_preferred_m=float(p_c)))
                if later.sigmoid is not None and (
                    self._path_risk(later.sigmoid, ego, speed, objects) <= self.fields.eps
                ):
                    clear.append(later.sigmoid)
            if clear:
                return clear[len(clear) // 2], ""
        return sig, res.reason

    def _path_risk(
        self, sig: Sigmoid, ego: EgoObs, speed: float, objects: tuple[ObjectObs, ...]
    ) -> float:
        """:meth:`_risk` of the sigmoid over its whole length at ``speed``."""
        return self._risk(
            SigmoidPath(sig), ego, speed, objects, (sig.end_m - ego.s_m) / max(speed, 1e-6)
        )

    def _neighbours(
        self, ego: EgoObs, target: list[ObjectObs]
    ) -> tuple[ObjectObs | None, ObjectObs | None]:
        rear = [o for o in target if o.s_m <= ego.s_m]
        front = [o for o in target if o.s_m > ego.s_m]
        return (
            max(rear, key=lambda o: o.s_m) if rear else None,
            min(front, key=lambda o: o.s_m) if front else None,
        )

    def _recheck(self, ego: EgoObs, target: list[ObjectObs], t_cp_s: float, t_end_s: float) -> str:
        """Check Definition 1 for the chosen gap against the planned sigmoid's timing.

        ``ineq_1`` covers [now, CP] (rho_lc/2 -> the time to P_c, t_cp) and ``ineq_2``
        [now, end of the change] (rho_lc -> t_end). Used before committing and
        every period while changing, so a decision is never undone by its own check.

        Vehicles keep their side of the chosen gap (by order along the lane);
        a vehicle that was not seen at the decision is placed by its position.
        Returns the reason the rules fail, or "".
        """
        if not target:
            return ""
        gap = self.gap
        ids = [o.id for o in target]
        if gap is not None and gap.front in ids:
            split = ids.index(gap.front)
        elif gap is not None and gap.rear in ids:
            split = ids.index(gap.rear) + 1
        else:
            split = sum(1 for o in target if o.s_m <= ego.s_m)
        lo_i, lo_ok, hi_i, hi_ok = self._thresholds(
            self._ego_state(ego), target, 2.0 * t_cp_s, t_end_s
        )
        v = ego.speed_mps
        for k in range(split):
            if self._to_pass(target[k], ego):
                continue  # still to be passed: the sigmoid's CP lies D_long beyond it
            if not (lo_ok[k] and v >= lo_i[k] - 1e-6):
                return f"rule ineq_1 fails against {target[k].id}"
        for k in range(split, len(target)):
            if not (hi_ok[k] and v <= hi_i[k] + 1e-6):
                return f"rule ineq_2 fails against {target[k].id}"
        return ""

    # ----------------------------------------------------------------- phases
    # ----------------------------------------------------------------- hooks (eRAMP-C)
    def _exempt_ids(self, target: list[ObjectObs]) -> frozenset[str]:
        """Vehicles the lane-change re-check skips (cooperating ones, in eRAMP-C)."""
        return frozenset()

    def _release_messages(self, t: float) -> tuple[Message, ...]:
        """Messages to send when a change is revoked or completed."""
        return ()

    def _track_swerves(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> None:
        """Definitions 4.2 / 5.2: a vehicle once ahead in the ego's lane that is now ahead
        in the target lane has switched lanes for steering avoidance (c_fv swerves)."""
        if ego.lane != -1 or self.ctx.config.lane_change_trigger != "danger":
            return  # a merge: ramp cars ahead that merge first are not swerving c_fv
        for o in objects:
            if o.s_m <= ego.s_m:
                continue
            if o.lane == -1:
                self._front_ids.add(o.id)
            elif o.lane == 0 and o.id in self._front_ids:
                self._swerved.add(o.id)

    def plan(self, obs: Observation) -> Plan:
        self._track_swerves(obs.ego, obs.objects)
        plan = self._plan(obs)
        cap = min(
            self._swerve_cap_mps(obs.ego, obs.objects),
            self._static_pair_cap_mps(obs.ego, obs.objects),
        )
        if cap < plan.target_speed_mps:
            plan = dataclasses.replace(plan, target_speed_mps=cap)
        if self.phase != "changing" and self._rss_unsafe_ahead(obs.ego, obs.objects):
            # RSS rule 1 proper response: brake at least a_brake^min until safe again
            return dataclasses.replace(
                plan,
                brake_limit_mps2=None,
                brake_at_least_mps2=self._proper_response_mps2(obs.ego, obs.objects),
            )
        return plan

    def _cooperating(self) -> bool:
        """Definition 5 governs the emergency response (cooperative planner, no fallback)."""
        return False

    def _to_pass(self, o: ObjectObs, ego: EgoObs) -> bool:
        """A standing vehicle ahead that the ego will drive past (Definition 3's static
        objects). Only with the ``danger`` trigger (obstacles on a highway): at an on-ramp
        a standing main-lane car is a queue the ego merges into, not an object to pass."""
        return (
            self.ctx.config.lane_change_trigger == "danger"
            and o.speed_mps < _STATIC_SPEED_MPS
            and o.s_m > ego.s_m
        )

    def _static_pair_cap_mps(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> float:
        """Definition 3 (``ineq_5``): passing two closely spaced standing vehicles, m/s.

        For each pair of consecutive standing vehicles ahead (any lane) the ego may
        pass at most the speed with ``D_long^{j+1} <= (X_o^{j+1} - X_o^j) / 2``; it
        brakes comfortably toward that speed so it has it when it reaches the first
        of them (never below the 2 m/s creep speed: RSS rule 1 and the (10c)
        clearance still govern a tighter pair). inf when no such pair is in sensor
        range (or ineq_5 cannot be met even at a crawl: then RSS rule 1 and the stop
        before the lane end govern), and without the ``danger`` trigger.
        """
        c = self.ctx.config
        if c.lane_change_trigger != "danger":
            return math.inf  # see _to_pass: queues at a ramp are not static objects
        standing = sorted(
            (
                o
                for o in objects
                if o.speed_mps < _STATIC_SPEED_MPS and abs(o.s_m - ego.s_m) <= c.sensor_range_m
            ),
            key=lambda o: o.s_m,
        )
        cap = math.inf
        for first, second in itertools.pairwise(standing):
            if second.s_m + 0.5 * (second.length_m + ego.length_m) < ego.s_m:
                continue  # both passed
            r = erss.static_obstacles_max_speed(
                self._ego_state(ego), self._state(first), self._state(second), self._v_limit()
            )
            if not bool(r.feasible):
                continue
            v3 = max(float(r.speed_mps), _CREEP_MPS)
            room = first.s_m - 0.5 * (first.length_m + ego.length_m) - ego.s_m
            room = max(room - ego.speed_mps * _TRACKING_LAG_S, 0.0)  # the tracker's lag
            cap = min(cap, math.sqrt(v3**2 + 2.0 * c.brake_comfort_mps2 * room))
        return cap

    def _swerve_cap_mps(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> float:
        """Definition 5.2.A (``ineq_13``): a cooperating ego ahead of c_p^1 stays behind the
        swerved c_fv until the CP, ``X + v_e (rho_ct + rho_lc/2) <= X_fv + v_fv (rho_ct +
        rho_lc/2) - D_long^fv``; inf when it does not apply or cannot be met (then the
        Definition 1 check against c_fv as a target-lane vehicle governs), m/s."""
        if not self._swerved or not self._cooperating() or self.phase == "merged":
            return math.inf
        if self._behind_platoon_head(ego, objects) is not False:
            return math.inf
        c = self.ctx.config
        cap = math.inf
        for o in objects:
            if o.id in self._swerved and o.lane == 0 and o.s_m > ego.s_m:
                r = erss.emergency_swerve_ahead_coop(
                    self._ego_state(ego), self._state(o), c.rho_ct_s, c.rho_lc_s, self._v_limit()
                )
                if bool(r.feasible):
                    cap = min(cap, float(r.speed_mps))
        return cap

    def _behind_platoon_head(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> bool | None:
        """The ego is behind or alongside c_p^1 (its rear not past c_p^1's front); None
        when no platoon member is in sensor range."""
        members = [
            o
            for o in objects
            if o.connected
            and o.lane != ego.lane
            and abs(o.s_m - ego.s_m) <= self.ctx.config.sensor_range_m
        ]
        if not members:
            return None
        head = max(members, key=lambda o: o.s_m)
        return ego.s_m - 0.5 * ego.length_m <= head.s_m + 0.5 * head.length_m

    def _proper_response_mps2(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> float:
        """The braking floor while RSS rule 1 is violated, m/s^2.

        a_brake^min, except in an emergency (``danger`` trigger) next to a platoon:

        * Definition 4.1.B: c_fv brakes in lane and the ego is behind or alongside
          c_p^1 -> at least a_brake^max, "even a complete stop if necessary" (it can
          only leave behind c_p^n); 4.1.A (ego ahead of c_p^1) keeps a_brake^min;
        * Definition 4.2.A / 4.2.B: c_fv has swerved into the adjacent lane -> at
          least a_brake^max wherever the ego is;
        * Definition 5 (cooperating): 5.1 keeps a_brake^min; 5.2.B (c_fv swerved,
          ego behind or alongside c_p^1) follows 4.1.B, a_brake^max.
        """
        rss = self.ctx.rss
        if self.ctx.platoon_spacing is None or self.ctx.config.lane_change_trigger != "danger":
            return rss.brake_min_mps2
        behind = self._behind_platoon_head(ego, objects)
        if behind is None:
            return rss.brake_min_mps2
        swerved = bool(self._swerved)
        hard = (swerved and behind) if self._cooperating() else (swerved or behind)
        return rss.brake_max_mps2 if hard else rss.brake_min_mps2

    def _escape_speed(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> float:
        """Speed cap while leaving the acceleration / current lane, m/s.

        Against the nearest vehicle ahead in that lane that the ego still overlaps
        laterally: the speed from which the ego stops 1 m short of it at
        a_brake^max. (Holding RSS rule 1 there would freeze an ego that is
        escaping a stopped obstacle right ahead: it must move to get out.)
        """
        ahead = [
            o
            for o in objects
            if o.lane == -1
            and o.s_m > ego.s_m
            and abs(ego.d_m - o.d_m) < 0.5 * (ego.width_m + o.width_m) + _LATERAL_CLEAR_M
        ]
        if not ahead:
            return math.inf
        front = min(ahead, key=lambda o: o.s_m)
        gap = front.s_m - ego.s_m - 0.5 * (ego.length_m + front.length_m) - 1.0
        stop = front.speed_mps**2 / (2.0 * self.ctx.rss.brake_max_mps2)
        return math.sqrt(2.0 * self.ctx.rss.brake_max_mps2 * max(gap + stop, 0.0))

    def _rss_unsafe_ahead(
        self, ego: EgoObs, objects: tuple[ObjectObs, ...], tolerance_m: float = 0.0
    ) -> bool:
        """The gap to the vehicle ahead in the ego's lane is below D_rss^long now (by more
        than ``tolerance_m``)."""
        ahead = [o for o in objects if o.lane == ego.lane and o.s_m > ego.s_m]
        if not ahead:
            return False
        front = min(ahead, key=lambda o: o.s_m)
        me = LongState(ego.s_m - tolerance_m, max(ego.speed_mps, 0.0), self.ctx.rss, self._ego_size)
        return not bool(erss.max_following_speed(me, self._state(front)).holds)

    def _update_lane_end(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> None:
        """Where the ego's lane ends for planning, m: the lane drop, or a vehicle ahead in
        the lane that is stopped or braking hard (where it will stand), whichever is first.

        This is Definition 1.3 applied to an obstacle: the ego then stops early enough
        to leave room for a gentle lane change instead of creeping up to the obstacle.
        """
        end = self.ctx.geometry.merge_end_s_m
        ahead = [o for o in objects if o.lane == ego.lane == -1 and o.s_m > ego.s_m]
        if ahead:
            f = min(ahead, key=lambda o: o.s_m)
            if f.speed_mps < 1.0 or f.accel_mps2 < -2.0:
                decel = max(-f.accel_mps2, 2.0)
                end = min(end, f.s_m + f.speed_mps**2 / (2.0 * decel) - 0.5 * f.length_m)
        self._lane_end_s = end

    def _plan(self, obs: Observation) -> Plan:
        self._inbox = obs.messages
        self._update_lane_end(obs.ego, obs.objects)
        ego = obs.ego
        c = self.ctx.config
        objects = tuple(o for o in obs.objects if abs(o.s_m - ego.s_m) <= c.sensor_range_m)
        target = sorted((o for o in objects if o.lane == 0), key=lambda o: o.s_m)
        if self.phase == "approach" and ego.lane == 0 and abs(ego.d_m) < _DONE_D_M:
            self.phase = "merged"
        if self.phase == "approach" and c.lane_change_trigger == "danger" and not self._danger:
            # RSS rule 1 holds (within the tracking tolerance): keep the lane, following
            # with a small buffer so steady car-following never looks like a danger
            ahead = [o for o in objects if o.lane == ego.lane and o.s_m > ego.s_m]
            front = min(ahead, key=lambda o: o.s_m) if ahead else None
            braking_ahead = front is not None and front.accel_mps2 < -1.0
            # a vehicle standing in the lane blocks it for good (Definition 3's static
            # objects): following it would end in a stop behind it, never in a violation,
            # so the danger starts as soon as it is seen
            blocked = front is not None and front.speed_mps < _STATIC_SPEED_MPS
            unsafe_now = self._rss_unsafe_ahead(ego, objects)
            if not (
                self._rss_unsafe_ahead(ego, objects, _DANGER_TOLERANCE_M)
                or (unsafe_now and braking_ahead)
                or blocked
            ):
                shifted = EgoObs(
                    ego.s_m + _DANGER_TOLERANCE_M,
                    ego.d_m,
                    ego.speed_mps,
                    ego.accel_mps2,
                    ego.heading_error_rad,
                    ego.lane,
                    ego.length_m,
                    ego.width_m,
                )
                follow = self._follow_speed(shifted, ego.lane, objects)
                return Plan(
                    LaneKeepPath(self.ctx.geometry.merge_lane_d_m),
                    min(self._v_limit(), follow),
                    "cruise",
                )
            self._danger = True  # T_DT^long: longitudinally dangerous from now on
            danger = PlanEvent(obs.time_s, "longitudinal_danger", (("s_m", round(ego.s_m, 3)),))
            plan = self._approach(obs.time_s, ego, objects, target)
            return dataclasses.replace(plan, events=(danger, *plan.events))
        if self.phase == "approach":
            return self._approach(obs.time_s, ego, objects, target)
        if self.phase == "changing":
            return self._changing(obs.time_s, ego, objects, target)
        return self._merged(ego, objects)

    def _approach(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        g = self.ctx.geometry
        gaps = self._gaps(ego, target)
        best = min(gaps, key=lambda gc: gc.cost)
        self.gap = best
        lane_keep = LaneKeepPath(g.merge_lane_d_m)
        by_id = {o.id: o for o in target}
        rear = by_id.get(best.rear) if best.rear else None
        front = by_id.get(best.front) if best.front else None
        v = ego.speed_mps
        events: list[PlanEvent] = []
        holds = best.feasible and best.v_min_mps - 1e-6 <= v <= best.v_max_mps + 1e-6
        reason = ""
        v_go: float | None = None
        slow = v < self._standstill_speed()
        standstill = False
        rear_parked = rear is not None and rear.speed_mps < _STATIC_SPEED_MPS
        if holds and slow and (best.rear is None or rear_parked):
            # Definition 1.3 re-merge from (near) standstill: only behind a vehicle, ahead of a
            # parked one, or into a free lane, where a slower ego is never the less safe; the
            # ego accelerates to v_go (<= v_max, so the rules hold at every speed on the way)
            v_go = min(best.v_max_mps, self._standstill_speed(ego.s_m))
            standstill = True
        elif holds and v > 0.5:
            v_go = v
        if v_go is not None and v_go > 0.5:
            sig, reason = self._select(
                ego, v_go, objects, rear, front, standstill, fit_before_obstacle=rear_parked
            )
            if sig is not None:
                path = SigmoidPath(sig)
                horizon = (sig.end_m - ego.s_m) / v_go
                risk = self._risk(path, ego, v_go, objects, horizon)
                t_cp = max((sig.center_m - ego.s_m) / v_go, 0.0)
                broken = self._recheck(ego, target, t_cp, horizon)
                if broken:
                    reason = broken
                elif risk <= self.fields.eps:  # commit strictly outside every RSS ellipse
                    self.phase, self.sigmoid, self.v_star_mps = "changing", sig, v_go
                    self._from_standstill = standstill
                    self._waiting = False
                    events.append(
                        PlanEvent(
                            t,
                            "lane_change_decision",
                            (
                                ("branch", best.branch),
                                ("rear", best.rear),
                                ("front", best.front),
                                ("v_e_star_mps", round(v_go, 4)),
                                ("from_standstill", standstill),
                                ("v_min_mps", round(best.v_min_mps, 4)),
                                ("v_max_mps", round(best.v_max_mps, 4)),
                                ("p_c_m", round(sig.center_m, 3)),
                                ("kappa_1pm", round(sig.slope_1pm, 5)),
                                ("rho_lc_s", round((sig.end_m - sig.start_m) / v_go, 3)),
                                ("s_m", round(ego.s_m, 3)),
                            ),
                        )
                    )
                    target_v = min(v_go, self._follow_speed(ego, ego.lane, objects))
                    return Plan(path, target_v, self.phase, tuple(events), risk)
                if not broken:
                    reason = f"path enters an RSS ellipse (field {risk:.3f})"
        follow = self._follow_speed(ego, ego.lane, objects)
        stop = self._stop_speed(ego.s_m, ego.speed_mps)
        # toward the chosen gap's v_e*; with no feasible gap, match the target lane's speed
        # (to find a gap) and let the stop profile bring the ego to a halt before the lane
        # end (Definition 1.3)
        if best.feasible:
            aim = best.v_star_mps
        elif target:
            aim = float(np.mean([o.speed_mps for o in target]))
        else:
            aim = v
        v_target = min(aim, stop, self._v_limit(), follow)
        # a revoked change may leave the ego off its lane centre: roll on until it is back
        v_target = max(v_target, min(self._return_speed(ego), follow))
        # comfortable braking toward a gap's v_e*; full braking when RSS rule 1
        # or the stop before the lane end (Definition 1.3) is what binds
        critical = v_target >= min(follow, stop) - 1e-9
        brake = None if critical else self.ctx.config.brake_comfort_mps2
        if v < 0.1 and not self._waiting and ego.s_m >= self._s_stop() - 2.0:
            self._waiting = True
            events.append(
                PlanEvent(
                    t,
                    "waiting_for_gap",
                    (
                        ("s_m", round(ego.s_m, 3)),
                        ("reason", reason or "no gap satisfies Definition 1"),
                    ),
                )
            )
        return Plan(
            lane_keep, max(v_target, 0.0), self.phase, tuple(events), brake_limit_mps2=brake
        )

    def _changing(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        g, c = self.ctx.geometry, self.ctx.config
        if self.sigmoid is None:  # nothing committed (cannot happen): plan afresh
            self.phase = "approach"
            return self._approach(t, ego, objects, target)
        sig = self.sigmoid
        path = SigmoidPath(sig)
        v = max(ego.speed_mps, 0.1)
        if abs(ego.d_m) < _DONE_D_M and abs(ego.heading_error_rad) < _DONE_HEADING_RAD:
            self.phase = "merged"
            ev = PlanEvent(t, "merge_complete", (("s_m", round(ego.s_m, 3)),))
            plan = self._merged(ego, objects)
            return dataclasses.replace(
                plan, events=(ev, *plan.events), outbox=self._release_messages(t)
            )
        crossed = ego.d_m > g.marking_d_m
        kept: tuple[PlanEvent, ...] = ()
        horizon = max((sig.end_m - ego.s_m) / v, 0.0)
        exempt = self._exempt_ids(target)
        checked = [o for o in target if o.id not in exempt]
        risk = self._risk(path, ego, v, tuple(o for o in objects if o.id not in exempt), horizon)
        if not crossed:
            t_cp = max((sig.center_m - ego.s_m) / v, 0.0)
            t_end = max((sig.end_m - ego.s_m) / v, 0.0)
            bad = self._recheck(ego, checked, t_cp, t_end)
            if sig.end_m > self._s_drop() + 1e-6:
                bad = "(10c) untenable: the change would end after the lane drop"
            if risk > c.risk_factor * self.fields.eps:
                bad = f"path enters an RSS ellipse (field {risk:.3f})"
            if bad and ego.d_m + self._return_excursion_m(ego) > g.marking_d_m:
                # past the point of no return: steering back now would still carry the
                # ego's centre over the marking, and a change abandoned half-way leaves it
                # across the lane at creep speed; it completes the change instead
                if self._kept is not sig:
                    self._kept = sig
                    kept = (
                        PlanEvent(
                            t,
                            "lane_change_kept",
                            (("reason", bad), ("s_m", round(ego.s_m, 3))),
                        ),
                    )
                bad = ""
            if bad:
                self.phase, self.sigmoid = "approach", None
                outbox = self._release_messages(t)
                ev = PlanEvent(
                    t, "lane_change_revoked", (("reason", bad), ("s_m", round(ego.s_m, 3)))
                )
                follow = self._follow_speed(ego, -1, objects)
                v_target = min(
                    self._stop_speed(ego.s_m, ego.speed_mps),
                    self._v_limit(),
                    follow,
                    ego.speed_mps,
                )
                v_target = max(v_target, min(self._return_speed(ego), follow))
                return Plan(
                    LaneKeepPath(g.merge_lane_d_m), v_target, self.phase, (ev,), risk, outbox
                )
        # hold v_e* while changing; RSS rule 1 applies to the target lane once across.
        # After a re-merge from standstill the ego accelerates toward the standstill speed as
        # far as RSS rule 1 to the vehicles it merges behind allows now (that speed only
        # grows as they pull away, and it keeps the ego outside their RSS ellipses).
        v_hold = self.v_star_mps
        if self._from_standstill and checked:
            # (a cooperating partner and the vehicles it shields are exempt)
            _, _, hi_i, _ = self._thresholds(self._ego_state(ego), checked, 0.0, 0.0)
            v_hold = max(v_hold, min(self._standstill_speed(), float(np.min(hi_i))))
        elif self._from_standstill:
            v_hold = max(v_hold, self._standstill_speed())
        # the lane being left: never hit its vehicle ahead (able to stop at a_brake^max) until
        # laterally clear of it; RSS rule 1 governs the lane the ego is in once across
        escape = self._escape_speed(ego, objects)
        v_target = min(v_hold, escape, self._v_limit())
        if ego.lane != -1:
            v_target = min(v_target, self._follow_speed(ego, ego.lane, objects))
        if escape < ego.speed_mps:  # about to run out of room behind the obstacle
            return Plan(
                path,
                v_target,
                self.phase,
                kept,
                risk,
                brake_at_least_mps2=self.ctx.rss.brake_max_mps2,
            )
        if crossed:
            v_target = min(v_target, self._follow_speed(ego, 0, objects))
        return Plan(path, v_target, self.phase, kept, risk)

    def _merged(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> Plan:
        v_target = min(self._v_limit(), self._follow_speed(ego, 0, objects))
        return Plan(LaneKeepPath(0.0), v_target, self.phase)
