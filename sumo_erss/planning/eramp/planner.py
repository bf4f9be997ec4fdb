"""eRSS-RAMP (eRAMP): the phase state machine that sequences the planner's parts.

Non-cooperative mode (``eramp-nc``, Definition 1) for the lane merge:

1. **Approach.** For every gap of the target lane the ego's admissible speeds come from
   ``ineq_1`` / ``ineq_2`` (:mod:`.gaps`); the gap whose admissible speed is closest to
   the current speed (and can be reached before the lane end) is chosen and its v_e*
   becomes the speed target. Other vehicles are assumed to have the ego's RSS parameters.
2. **Decision T_LC^dec.** When the current speed satisfies the chosen gap's rules, a
   sigmoid is selected under (10a)-(10c) (:mod:`.path_choice`), and the potential field
   along it is the risk check (:mod:`.risk`): the change is not started while the path
   enters any vehicle's RSS ellipse.
3. **Lane change.** The ego holds v_e* unless RSS rule 1 to a vehicle ahead demands less
   (:mod:`.speed`). The rules are re-checked every period; if (10c) or the rules become
   untenable before the ego crosses the marking, the change is revoked.
4. **No gap (Definition 1.3).** The speed target never exceeds the speed from which the
   ego can stop, braking comfortably, before the lane end; there it waits and re-merges
   when a gap opens.

Cooperative mode (``eramp-c``) composes a :class:`~.cooperation.Cooperation` (Definition
2); the emergency rules of Definitions 3-5 are in :mod:`.emergency`.

Phases: APPROACH -> CHANGING -> MERGED (CHANGING -> APPROACH on a revoke or a fallback);
with the ``danger`` trigger the ego is in CRUISE until T_DT^long.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from sumo_erss.comm.v2v import Message
from sumo_erss.planning.base import (
    EgoObs,
    ObjectObs,
    Observation,
    Phase,
    Plan,
    PlanEvent,
    PlannerContext,
    SpeedCommand,
)
from sumo_erss.planning.eramp.coop_options import CoopOptions
from sumo_erss.planning.eramp.cooperation import CoopDecision, Cooperation
from sumo_erss.planning.eramp.emergency import DANGER_TOLERANCE_M, EmergencyRules
from sumo_erss.planning.eramp.frame import STATIC_SPEED_MPS, MergeFrame
from sumo_erss.planning.eramp.gaps import GapChoice, GapSearch
from sumo_erss.planning.eramp.path_choice import PathChoice
from sumo_erss.planning.eramp.risk import RiskCheck
from sumo_erss.planning.eramp.speed import (
    SpeedCap,
    SpeedRule,
    binding,
    escape_speed,
    follow_speed,
    return_excursion_m,
    return_speed,
    stop_speed,
)
from sumo_erss.planning.fields import FieldParams
from sumo_erss.planning.paths import LaneKeepPath, SigmoidPath
from sumo_erss.planning.scene import lane_vehicles
from sumo_erss.planning.sigmoid import Sigmoid
from sumo_erss.road.merge import MERGE_DONE_D_M, MERGE_LANE, TARGET_LANE, is_merged


def _command(caps: list[SpeedCap], **brakes: float | None) -> SpeedCommand:
    cap = binding(caps)
    return SpeedCommand(cap.mps, rule=cap.rule, **brakes)


class ERampPlanner:
    """eRAMP, non-cooperative (``eramp-nc``) or, with ``cooperative``, ``eramp-c``."""

    name = "eramp-nc"

    def __init__(self, cooperative: bool = False) -> None:
        self.cooperative = cooperative

    def initialize(self, ctx: PlannerContext) -> None:
        self.ctx = ctx
        self.fields = FieldParams()
        self.frame = MergeFrame(ctx)
        self.risk = RiskCheck(self.frame, self.fields)
        self.paths = PathChoice(self.frame, self.risk)
        self.gaps = GapSearch(self.frame)
        self.emergency = EmergencyRules(self.frame)
        self.coop = (
            Cooperation(ctx, CoopOptions(self.frame, self.gaps, self.paths))
            if self.cooperative
            else None
        )
        self.phase = Phase.APPROACH
        self.sigmoid: Sigmoid | None = None
        self.v_star_mps = 0.0
        self.gap: GapChoice | None = None
        self._waiting = False
        self._from_standstill = False
        self._kept: Sigmoid | None = None  # the change kept past its point of no return
        self._danger = False
        self._inbox: tuple[object, ...] = ()

    # ----------------------------------------------------------------- the period
    def plan(self, obs: Observation) -> Plan:
        ego, em = obs.ego, self.emergency
        em.track_swerves(ego, obs.objects)
        plan = self._plan(obs)
        merged = self.phase == Phase.MERGED
        swerve = em.swerve_cap_mps(ego, obs.objects, self._cooperating(), merged)
        pair = em.static_pair_cap_mps(ego, obs.objects)
        cap = SpeedCap(SpeedRule.SWERVE, swerve) if swerve <= pair else None
        cap = cap or SpeedCap(SpeedRule.STATIC_PAIR, pair)
        if cap.mps < plan.speed.target_mps:
            speed = dataclasses.replace(plan.speed, target_mps=cap.mps, rule=cap.rule)
            plan = dataclasses.replace(plan, speed=speed)
        if self.phase != Phase.CHANGING and em.rss_unsafe_ahead(ego, obs.objects):
            # RSS rule 1 proper response: brake at least a_brake^min until safe again
            floor = em.proper_response_mps2(ego, obs.objects, self._cooperating())
            speed = dataclasses.replace(plan.speed, brake_limit_mps2=None, brake_floor_mps2=floor)
            return dataclasses.replace(plan, speed=speed)
        return plan

    def _cooperating(self) -> bool:
        """Definition 5 governs the emergency response (cooperative planner, no fallback)."""
        return self.coop is not None and not self.coop.fallback

    def _plan(self, obs: Observation) -> Plan:
        self._inbox = obs.messages
        ego = obs.ego
        self.emergency.update_lane_end(ego, obs.objects)
        c = self.ctx.config
        objects = tuple(o for o in obs.objects if abs(o.s_m - ego.s_m) <= c.sensor_range_m)
        target = lane_vehicles(objects, TARGET_LANE)
        if (
            self.phase == Phase.APPROACH
            and ego.lane == TARGET_LANE
            and abs(ego.d_m) < MERGE_DONE_D_M
        ):
            self.phase = Phase.MERGED
        if self.phase == Phase.APPROACH and c.lane_change_trigger == "danger" and not self._danger:
            if not self.emergency.in_danger(ego, objects):
                return self._cruise(ego, objects)
            self._danger = True  # T_DT^long: longitudinally dangerous from now on
            danger = PlanEvent(obs.time_s, "longitudinal_danger", (("s_m", round(ego.s_m, 3)),))
            plan = self._approach(obs.time_s, ego, objects, target)
            return dataclasses.replace(plan, events=(danger, *plan.events))
        if self.phase == Phase.APPROACH:
            return self._approach(obs.time_s, ego, objects, target)
        if self.phase == Phase.CHANGING:
            return self._changing(obs.time_s, ego, objects, target)
        return self._merged(ego, objects)

    def _cruise(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> Plan:
        """No danger yet (RSS rule 1 holds within the tracking tolerance): keep the lane,
        following with a small buffer so steady car-following never looks like a danger."""
        shifted = dataclasses.replace(ego, s_m=ego.s_m + DANGER_TOLERANCE_M)
        follow = follow_speed(self.frame, shifted, ego.lane, objects)
        caps = [
            SpeedCap(SpeedRule.SPEED_LIMIT, self.frame.v_limit()),
            SpeedCap(SpeedRule.RSS_FOLLOW, follow),
        ]
        return Plan(LaneKeepPath(self.ctx.geometry.merge_lane_d_m), _command(caps), Phase.CRUISE)

    def _merged(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> Plan:
        follow = follow_speed(self.frame, ego, TARGET_LANE, objects)
        caps = [
            SpeedCap(SpeedRule.SPEED_LIMIT, self.frame.v_limit()),
            SpeedCap(SpeedRule.RSS_FOLLOW, follow),
        ]
        return Plan(LaneKeepPath(0.0), _command(caps), self.phase)

    # ----------------------------------------------------------------- approach
    def _approach(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        """Definition 1 first; eRAMP-C then asks for a cooperation if Definition 1 does
        not merge now."""
        base = self._approach_nc(t, ego, objects, target)
        coop = self.coop
        if coop is None or self.phase == Phase.CHANGING or not coop.may_ask(t):
            return base
        decision = coop.decide(t, ego, objects, target)
        if decision is None:
            return base
        return self._commit_cooperative(ego, base, decision)

    def _commit_cooperative(self, ego: EgoObs, base: Plan, decision: CoopDecision) -> Plan:
        """T_LC^dec of a cooperative merge: the sigmoid starts once the partners accept."""
        best = decision.option
        self.gap = GapChoice(best.rear, best.front, 0.0, 0.0, best.ego_speed_mps, True, 0.0)
        self.phase, self.sigmoid, self.v_star_mps = Phase.CHANGING, best.sigmoid, best.ego_speed_mps
        self._from_standstill = best.standstill
        speed = SpeedCommand(
            ego.speed_mps, brake_limit_mps2=self.ctx.rss.brake_min_mps2, rule=SpeedRule.COOPERATION
        )
        return Plan(
            SigmoidPath(best.sigmoid),
            speed,
            self.phase,
            (*base.events, *decision.events),
            0.0,
            decision.requests,
        )

    def _approach_nc(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        """Definition 1: aim at the best gap, commit when its rules hold now."""
        best = min(self.gaps.gaps(ego, target), key=lambda gc: gc.cost)
        self.gap = best
        committed = self._try_commit(t, ego, objects, target, best)
        if isinstance(committed, Plan):
            return committed
        return self._approach_speed(t, ego, objects, target, best, committed)

    def _try_commit(
        self,
        t: float,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        best: GapChoice,
    ) -> Plan | str:
        """T_LC^dec when the gap's rules hold at the current speed (or, from standstill,
        at the re-merge speed), a sigmoid exists and its path is outside every RSS
        ellipse: the committing plan; otherwise the reason it does not commit ("" when
        the rules do not hold yet)."""
        by_id = {o.id: o for o in target}
        rear = by_id.get(best.rear) if best.rear else None
        front = by_id.get(best.front) if best.front else None
        v = ego.speed_mps
        holds = best.feasible and best.v_min_mps - 1e-6 <= v <= best.v_max_mps + 1e-6
        v_go: float | None = None
        standstill = False
        rear_parked = rear is not None and rear.speed_mps < STATIC_SPEED_MPS
        if holds and v < self.frame.standstill_speed() and (best.rear is None or rear_parked):
            # Definition 1.3 re-merge from (near) standstill: only behind a vehicle, ahead of a
            # parked one, or into a free lane, where a slower ego is never the less safe; the
            # ego accelerates to v_go (<= v_max, so the rules hold at every speed on the way)
            v_go = min(best.v_max_mps, self.frame.standstill_speed(ego.s_m))
            standstill = True
        elif holds and v > 0.5:
            v_go = v
        if v_go is None or v_go <= 0.5:
            return ""
        sig, reason = self.paths.select(
            ego, v_go, objects, rear, front, standstill, fit_before_obstacle=rear_parked
        )
        if sig is None:
            return reason
        path = SigmoidPath(sig)
        horizon = (sig.end_m - ego.s_m) / v_go
        risk = self.risk.risk(path, ego, v_go, objects, horizon)
        t_cp = max((sig.center_m - ego.s_m) / v_go, 0.0)
        broken = self.gaps.recheck(self.gap, ego, target, t_cp, horizon)
        if broken:
            return broken
        if risk > self.fields.eps:  # commit strictly outside every RSS ellipse
            return f"path enters an RSS ellipse (field {risk:.3f})"
        self.phase, self.sigmoid, self.v_star_mps = Phase.CHANGING, sig, v_go
        self._from_standstill = standstill
        self._waiting = False
        event = self._decision_event(t, ego, best, sig, v_go, standstill)
        follow = follow_speed(self.frame, ego, ego.lane, objects)
        caps = [SpeedCap(SpeedRule.GAP, v_go), SpeedCap(SpeedRule.RSS_FOLLOW, follow)]
        return Plan(path, _command(caps), self.phase, (event,), risk)

    @staticmethod
    def _decision_event(
        t: float, ego: EgoObs, best: GapChoice, sig: Sigmoid, v_go: float, standstill: bool
    ) -> PlanEvent:
        return PlanEvent(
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

    def _approach_speed(
        self,
        t: float,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        best: GapChoice,
        reason: str,
    ) -> Plan:
        """Not committing: track the chosen gap's v_e* in the acceleration lane.

        With no feasible gap the ego matches the target lane's speed (to find a gap) and
        the stop profile brings it to a halt before the lane end (Definition 1.3). It
        brakes comfortably toward a gap's v_e*, fully when RSS rule 1 or the stop before
        the lane end is what binds.
        """
        f = self.frame
        v = ego.speed_mps
        follow = follow_speed(f, ego, ego.lane, objects)
        stop = stop_speed(f, ego.s_m, ego.speed_mps)
        if best.feasible:
            aim = SpeedCap(SpeedRule.GAP, best.v_star_mps)
        elif target:
            aim = SpeedCap(SpeedRule.LANE_SPEED, float(np.mean([o.speed_mps for o in target])))
        else:
            aim = SpeedCap(SpeedRule.HOLD, v)
        caps = [
            aim,
            SpeedCap(SpeedRule.STOP_AT_LANE_END, stop),
            SpeedCap(SpeedRule.SPEED_LIMIT, f.v_limit()),
            SpeedCap(SpeedRule.RSS_FOLLOW, follow),
        ]
        cap = binding(caps)
        # a revoked change may leave the ego off its lane centre: roll on until it is back
        back = min(return_speed(f, ego), follow)
        if back > cap.mps:
            cap = SpeedCap(SpeedRule.RETURN_TO_LANE, back)
        critical = cap.mps >= min(follow, stop) - 1e-9
        brake = None if critical else self.ctx.config.brake_comfort_mps2
        events: tuple[PlanEvent, ...] = ()
        if v < 0.1 and not self._waiting and ego.s_m >= f.s_stop() - 2.0:
            self._waiting = True
            why = reason or "no gap satisfies Definition 1"
            events = (
                PlanEvent(t, "waiting_for_gap", (("s_m", round(ego.s_m, 3)), ("reason", why))),
            )
        speed = SpeedCommand(max(cap.mps, 0.0), brake_limit_mps2=brake, rule=cap.rule)
        return Plan(LaneKeepPath(self.ctx.geometry.merge_lane_d_m), speed, self.phase, events)

    # ----------------------------------------------------------------- changing
    def _changing(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        """Committed: wait for the partners' replies (eRAMP-C), then follow the sigmoid."""
        coop = self.coop
        if coop is None:
            return self._changing_nc(t, ego, objects, target)
        if not coop.awaiting_replies:
            return coop.cooperative_brakes(self._changing_nc(t, ego, objects, target))
        outcome = coop.read_replies(t, self._inbox)
        if outcome.fallback_reason:
            return self._fall_back(t, ego, objects, target, outcome.fallback_reason)
        if outcome.accepted:
            plan = coop.cooperative_brakes(self._changing_nc(t, ego, objects, target))
            return dataclasses.replace(plan, events=(*outcome.events, *plan.events))
        # waiting for the replies: keep the lane (the sigmoid starts after rho_ct); from
        # standstill the ego stays put until the partner has agreed
        path = SigmoidPath(self.sigmoid) if self.sigmoid else LaneKeepPath(ego.d_m)
        wait = SpeedCap(SpeedRule.STANDSTILL, 0.0) if self._from_standstill else None
        wait = wait or SpeedCap(SpeedRule.COOPERATION, self.v_star_mps)
        speed = SpeedCommand(wait.mps, brake_limit_mps2=self.ctx.rss.brake_min_mps2, rule=wait.rule)
        return Plan(path, speed, self.phase)

    def _fall_back(
        self,
        t: float,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        why: str,
    ) -> Plan:
        """Definition 2.3: merge by Definition 1 from here on."""
        outbox = self._release(t)
        assert self.coop is not None
        self.coop.fallback = True
        self.phase, self.sigmoid = Phase.APPROACH, None
        ev = PlanEvent(t, "cooperation_fallback", (("reason", why),))
        plan = self._approach_nc(t, ego, objects, target)
        return dataclasses.replace(plan, events=(ev, *plan.events), outbox=outbox + plan.outbox)

    def _release(self, t: float) -> tuple[Message, ...]:
        return () if self.coop is None else self.coop.release(t)

    def _changing_nc(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> Plan:
        """Follow the committed sigmoid; re-check it until the ego crosses the marking."""
        if self.sigmoid is None:  # nothing committed (cannot happen): plan afresh
            self.phase = Phase.APPROACH
            return self._approach(t, ego, objects, target)
        sig = self.sigmoid
        if is_merged(ego.d_m, ego.heading_error_rad):
            self.phase = Phase.MERGED
            ev = PlanEvent(t, "merge_complete", (("s_m", round(ego.s_m, 3)),))
            plan = self._merged(ego, objects)
            return dataclasses.replace(plan, events=(ev, *plan.events), outbox=self._release(t))
        path = SigmoidPath(sig)
        v = max(ego.speed_mps, 0.1)
        crossed = ego.d_m > self.ctx.geometry.marking_d_m
        horizon = max((sig.end_m - ego.s_m) / v, 0.0)
        exempt = frozenset() if self.coop is None else self.coop.exempt_ids(target)
        checked = [o for o in target if o.id not in exempt]
        risk = self.risk.risk(
            path, ego, v, tuple(o for o in objects if o.id not in exempt), horizon
        )
        kept: tuple[PlanEvent, ...] = ()
        if not crossed:
            bad, kept = self._still_tenable(t, ego, checked, sig, v, risk)
            if bad:
                return self._revoke(t, ego, objects, risk, bad)
        return self._changing_speed(ego, objects, path, checked, risk, kept, crossed)

    def _still_tenable(
        self, t: float, ego: EgoObs, checked: list[ObjectObs], sig: Sigmoid, v: float, risk: float
    ) -> tuple[str, tuple[PlanEvent, ...]]:
        """Why the change must be revoked ("" if it need not), and the event of a change
        kept past its point of no return."""
        g, c = self.ctx.geometry, self.ctx.config
        t_cp = max((sig.center_m - ego.s_m) / v, 0.0)
        t_end = max((sig.end_m - ego.s_m) / v, 0.0)
        bad = self.gaps.recheck(self.gap, ego, checked, t_cp, t_end)
        if sig.end_m > self.frame.s_drop() + 1e-6:
            bad = "(10c) untenable: the change would end after the lane drop"
        if risk > c.risk_factor * self.fields.eps:
            bad = f"path enters an RSS ellipse (field {risk:.3f})"
        kept: tuple[PlanEvent, ...] = ()
        if bad and ego.d_m + return_excursion_m(self.frame, ego) > g.marking_d_m:
            # past the point of no return: steering back now would still carry the
            # ego's centre over the marking, and a change abandoned half-way leaves it
            # across the lane at creep speed; it completes the change instead
            if self._kept is not sig:
                self._kept = sig
                details = (("reason", bad), ("s_m", round(ego.s_m, 3)))
                kept = (PlanEvent(t, "lane_change_kept", details),)
            bad = ""
        return bad, kept

    def _revoke(
        self, t: float, ego: EgoObs, objects: tuple[ObjectObs, ...], risk: float, why: str
    ) -> Plan:
        """Back to the acceleration lane: stop there if need be, creep back to its centre."""
        f = self.frame
        self.phase, self.sigmoid = Phase.APPROACH, None
        outbox = self._release(t)
        ev = PlanEvent(t, "lane_change_revoked", (("reason", why), ("s_m", round(ego.s_m, 3))))
        follow = follow_speed(f, ego, MERGE_LANE, objects)
        caps = [
            SpeedCap(SpeedRule.STOP_AT_LANE_END, stop_speed(f, ego.s_m, ego.speed_mps)),
            SpeedCap(SpeedRule.SPEED_LIMIT, f.v_limit()),
            SpeedCap(SpeedRule.RSS_FOLLOW, follow),
            SpeedCap(SpeedRule.HOLD, ego.speed_mps),
        ]
        cap = binding(caps)
        back = min(return_speed(f, ego), follow)
        if back > cap.mps:
            cap = SpeedCap(SpeedRule.RETURN_TO_LANE, back)
        speed = SpeedCommand(cap.mps, rule=cap.rule)
        return Plan(
            LaneKeepPath(self.ctx.geometry.merge_lane_d_m), speed, self.phase, (ev,), risk, outbox
        )

    def _changing_speed(
        self,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        path: SigmoidPath,
        checked: list[ObjectObs],
        risk: float,
        kept: tuple[PlanEvent, ...],
        crossed: bool,
    ) -> Plan:
        """Hold v_e* while changing; RSS rule 1 applies to the target lane once across.

        After a re-merge from standstill the ego accelerates toward the standstill speed as
        far as RSS rule 1 to the vehicles it merges behind allows now (that speed only
        grows as they pull away, and it keeps the ego outside their RSS ellipses). In the
        lane being left it never hits its vehicle ahead (able to stop at a_brake^max)
        until laterally clear of it.
        """
        f = self.frame
        v_hold = self.v_star_mps
        if self._from_standstill and checked:
            # (a cooperating partner and the vehicles it shields are exempt)
            _, _, hi_i, _ = self.gaps.thresholds(f.ego_state(ego), checked, 0.0, 0.0)
            v_hold = max(v_hold, min(f.standstill_speed(), float(np.min(hi_i))))
        elif self._from_standstill:
            v_hold = max(v_hold, f.standstill_speed())
        escape = escape_speed(f, ego, objects)
        caps = [
            SpeedCap(SpeedRule.GAP, v_hold),
            SpeedCap(SpeedRule.ESCAPE, escape),
            SpeedCap(SpeedRule.SPEED_LIMIT, f.v_limit()),
        ]
        if ego.lane != MERGE_LANE:
            caps.append(SpeedCap(SpeedRule.RSS_FOLLOW, follow_speed(f, ego, ego.lane, objects)))
        if escape < ego.speed_mps:  # about to run out of room behind the obstacle
            brake_max = self.ctx.rss.brake_max_mps2
            return Plan(path, _command(caps, brake_floor_mps2=brake_max), self.phase, kept, risk)
        if crossed:
            caps.append(SpeedCap(SpeedRule.RSS_FOLLOW, follow_speed(f, ego, TARGET_LANE, objects)))
        return Plan(path, _command(caps), self.phase, kept, risk)


class ERampCooperativePlanner(ERampPlanner):
    """eRAMP in cooperative mode (``eramp-c``, Definition 2 with the Definition 1 fallback,
    Definition 5 in an emergency): :class:`ERampPlanner` with a composed
    :class:`~.cooperation.Cooperation`."""

    name = "eramp-c"

    def __init__(self) -> None:
        super().__init__(cooperative=True)
