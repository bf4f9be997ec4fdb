"""The cooperative merges eRAMP-C can ask for (Definitions 2 and 5.1.B).

When the non-cooperative rules do not allow a merge now, the ego looks for connected
target-lane vehicles to cooperate with, at its current speed:

* ``ahead_coop`` (2.1): the vehicle it merges ahead of brakes at most a_brake^min to
  v_o* (``ineq_3`` / ``ineq_9``, checked at the CP with the partner's real braking
  profile);
* ``behind_coop`` (2.2): the vehicle it merges behind accelerates at most a_accel^max to
  v_o* (``ineq_4`` / ``ineq_11`` / ``ineq_12``);
* ``inside_coop``: between two platoon members, the one behind brakes (``ineq_3``) and
  the one ahead accelerates (``ineq_4``, for an ego that holds its speed) - the
  two-member opening of Definition 5.1.B applied to a merge, with Definition 2's
  distances.

The sigmoid is planned from where the ego will be after rho_ct; once every partner has
accepted (usually well before rho_ct) :meth:`CoopOptions.restart` moves its start to the
ego's position then, when the same gap with the same partners still holds from there and
asks no more of them than they agreed to. A waiting ego (at
standstill, Definition 1.3) may ask the connected car behind it to brake for a re-merge
from standstill (an extension, docs/errata.md).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from sumo_erss.planning.base import EgoObs, ObjectObs, PlannerContext
from sumo_erss.planning.eramp.coop_asks import PartnerAsk, PartnerAsks
from sumo_erss.planning.eramp.frame import MergeFrame
from sumo_erss.planning.eramp.gaps import Branch, GapSearch
from sumo_erss.planning.eramp.occlusion import OccludedRear, change_times_s
from sumo_erss.planning.eramp.path_choice import PathChoice
from sumo_erss.planning.paths import SigmoidPath
from sumo_erss.planning.sigmoid import Sigmoid

_STANDSTILL_COOP_MIN_MPS = 2.0  # a cooperative re-merge from standstill aims at least this fast


@dataclass(frozen=True, slots=True)
class CoopOption:
    """A cooperative merge the ego can ask for: one or two partners and the sigmoid."""

    branch: Branch
    asks: tuple[PartnerAsk, ...]
    shielded: frozenset[str]
    sigmoid: Sigmoid
    ego_speed_mps: float
    change_mps: float
    rear: str | None  # the vehicles either side of the gap (target-lane order)
    front: str | None
    splits_platoon: bool  # connected vehicles on both sides of the gap
    standstill: bool = False  # the ego starts from (near) standstill and accelerates
    # the centre point the asks are solved for when they cover a change started at once
    # (:meth:`CoopOptions.covering`): earlier than ``sigmoid``'s
    asked_p_c_m: float | None = None

    @property
    def p_c_m(self) -> float:
        """The centre point the partners are told (the one their targets are for), m."""
        return self.sigmoid.center_m if self.asked_p_c_m is None else self.asked_p_c_m

    @property
    def restartable(self) -> bool:
        """A change that may start once the partners accept: only braking partners, whose
        target is solved at the centre point (an accelerating partner's ineq_4 holds
        rho_ct after T_LC^dec, which an earlier start would not wait for), and not a
        re-merge from standstill (planned from the ego's position already)."""
        return not self.standstill and all(a.response == "brake" for a in self.asks)


def _harder(a: PartnerAsk, b: PartnerAsk) -> PartnerAsk:
    """The harder of two asks of one partner: a braking partner's lower target speed, an
    accelerating partner's higher (``a`` when they are equal)."""
    if a.response == "brake":
        return b if b.target_speed_mps < a.target_speed_mps else a
    return b if b.target_speed_mps > a.target_speed_mps else a


class CoopOptions:
    """Finds the cooperative options of one ego (uses the planner's parts, read-only)."""

    def __init__(self, frame: MergeFrame, gaps: GapSearch, paths: PathChoice) -> None:
        self.frame = frame
        self.gaps = gaps
        self.paths = paths
        self.asks = PartnerAsks(frame)

    @property
    def ctx(self) -> PlannerContext:
        return self.frame.ctx

    # ----------------------------------------------------------------- options
    def options(
        self, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
    ) -> list[CoopOption]:
        """Every cooperative merge open now (``target``: the target lane, rear to front)."""
        c = self.ctx.config
        v = ego.speed_mps
        if v < 1.0:
            return self.standstill_options(ego, objects, target)
        start = dataclasses.replace(ego, s_m=ego.s_m + v * c.rho_ct_s)
        out: list[CoopOption | None] = []
        for k, o in enumerate(target):
            if not o.connected:
                continue
            # ego ahead of o: o brakes; also when o is still a little ahead of the ego
            # (alongside a platoon's leader): ineq_3 / the CP check then asks o to fall
            # behind by D_rss^long,* before the CP
            out.append(
                self._consider(ego, start, objects, target, Branch.AHEAD_COOP, o, None, v, k + 1)
            )
            if o.s_m <= ego.s_m + ego.length_m:
                nxt = target[k + 1] if k + 1 < len(target) else None
                if nxt is not None and nxt.connected:
                    out.append(
                        self._consider(
                            ego, start, objects, target, Branch.INSIDE_COOP, o, nxt, v, k + 1
                        )
                    )
            else:
                v_e = max(v - self.ctx.rss.brake_min_mps2 * c.rho_ct_s, 0.5)
                # ego behind o
                out.append(
                    self._consider(ego, start, objects, target, Branch.BEHIND_COOP, None, o, v_e, k)
                )
        return [o for o in out if o is not None]

    def _here(
        self,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        option: CoopOption,
    ) -> CoopOption | None:
        """``option``'s gap and partners planned from the ego's position now (the sigmoid
        chosen afresh under (10a)-(10c), the unshielded vehicles and the risk field
        re-checked); None if that fails, a partner has gone, or the option is not
        :attr:`CoopOption.restartable`."""
        if not option.restartable:
            return None
        ids = [o.id for o in target]
        brake = next((a.vehicle for a in option.asks if a.response == "brake"), None)
        accel = next((a.vehicle for a in option.asks if a.response == "accelerate"), None)
        if any(p is not None and p not in ids for p in (brake, accel)):
            return None
        rear = target[ids.index(brake)] if brake is not None else None
        front = target[ids.index(accel)] if accel is not None else None
        if rear is not None:
            k_split = ids.index(rear.id) + 1
        elif front is not None:
            k_split = ids.index(front.id)
        else:
            return None
        v_e = option.ego_speed_mps
        return self._consider(ego, ego, objects, target, option.branch, rear, front, v_e, k_split)

    def covering(
        self,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        option: CoopOption,
    ) -> CoopOption:
        """``option`` with asks that also cover a sigmoid started at once: where the same
        merge planned from the ego's position now is open, each partner is asked for the
        harder of the two targets (a braking partner the lower speed, an accelerating one
        the higher), so that :meth:`restart` can start the change as soon as the partners
        accept; otherwise ``option`` unchanged (the sigmoid then starts after rho_ct)."""
        now = self._here(ego, objects, target, option)
        if now is None:
            return option
        harder = {a.vehicle: a for a in now.asks}
        asks = tuple(
            _harder(a, harder[a.vehicle]) if a.vehicle in harder else a for a in option.asks
        )
        if asks == option.asks:
            return option
        speed = {o.id: o.speed_mps for o in target}
        change = sum(abs(a.target_speed_mps - speed[a.vehicle]) for a in asks)
        return dataclasses.replace(
            option, asks=asks, change_mps=change, asked_p_c_m=now.sigmoid.center_m
        )

    def restart(
        self,
        ego: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        agreed: CoopOption,
    ) -> CoopOption | None:
        """``agreed`` re-planned from the ego's position now (the partners have accepted);
        None when that fails or it would ask a partner for more than it agreed to."""
        new = self._here(ego, objects, target, agreed)
        if new is None:
            return None
        old = {a.vehicle: a for a in agreed.asks}
        if any(_harder(old[a.vehicle], a) is not old[a.vehicle] for a in new.asks):
            return None
        return new

    def _consider(
        self,
        ego: EgoObs,
        start: EgoObs,
        objects: tuple[ObjectObs, ...],
        target: list[ObjectObs],
        branch: Branch,
        rear: ObjectObs | None,
        front: ObjectObs | None,
        v_e: float,
        k_split: int,
    ) -> CoopOption | None:
        """The gap between target[k_split - 1] and target[k_split]; rear / front are the
        partners (None: that side is checked by Definition 1)."""
        ids = [o.id for o in target]
        behind, ahead = target[:k_split], target[k_split:]
        shield = set()
        if rear is not None:
            shield |= {o.id for o in v2v_chain(behind)}
        if front is not None:
            shield |= set(ids[k_split:])
        rest = tuple(o for o in objects if o.id not in shield)
        nc_rear = None if rear is not None or not behind else behind[-1]
        nc_front = None if front is not None or not ahead else ahead[0]
        sig, _ = self.paths.select(start, v_e, rest, nc_rear, nc_front)
        if sig is None:
            return None
        asks = self._asks(ego, sig, rear, front, v_e)
        if asks is None:
            return None
        t_cp, t_end = change_times_s(
            ego, sig.center_m, sig.end_m, v_e, self.frame.ctx.config.accel_mps2
        )
        unshielded = [o for o in target if o.id not in shield]
        if unshielded and self.gaps.recheck_split(ego, unshielded, behind, t_cp, t_end):
            return None
        if not behind and OccludedRear(self.frame).check(ego, target, sig.center_m, v_e):
            return None
        if self.paths.risk.too_risky(SigmoidPath(sig), ego, v_e, rest, t_end):
            return None
        change = sum(
            abs(a.target_speed_mps - next(o.speed_mps for o in target if o.id == a.vehicle))
            for a in asks
        )
        splits = bool(behind and ahead and behind[-1].platoon and ahead[0].platoon)
        return CoopOption(
            branch,
            asks,
            frozenset(shield),
            sig,
            v_e,
            change,
            behind[-1].id if behind else None,
            ahead[0].id if ahead else None,
            splits,
        )

    def _asks(
        self,
        ego: EgoObs,
        sig: Sigmoid,
        rear: ObjectObs | None,
        front: ObjectObs | None,
        v_e: float,
    ) -> tuple[PartnerAsk, ...] | None:
        """The rear partner's braking and the front partner's acceleration asks; None if
        either cannot be met."""
        asks: list[PartnerAsk] = []
        if rear is not None:
            ask = self.asks.ask_brake(ego, rear, sig)
            if ask is None:
                return None
            asks.append(ask)
        if front is not None:
            ask = self.asks.ask_accelerate(ego, front, v_e, brakes=rear is None)
            if ask is None:
                return None
            asks.append(ask)
        return tuple(asks)

    def standstill_options(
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
        out: list[CoopOption] = []
        for k, o in enumerate(target):
            if not o.connected or o.s_m > ego.s_m + ego.length_m:
                continue
            option = self._standstill_option(ego, objects, target, k)
            if option is not None:
                out.append(option)
        return out

    def _standstill_option(
        self, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs], k: int
    ) -> CoopOption | None:
        """The re-merge from standstill ahead of the connected ``target[k]``, if open."""
        f = self.frame
        c = self.ctx.config
        o = target[k]
        shield = frozenset(o2.id for o2 in target[: k + 1])
        ahead = target[k + 1 :]
        rest = tuple(x for x in objects if x.id not in shield)
        v_go = f.standstill_speed(ego.s_m)
        if ahead:
            hi_i, hi_ok = self.gaps.behind(f.ego_state(ego, v_go), ahead, c.rho_lc_s)
            if not bool(np.all(hi_ok)):
                return None
            v_go = min(v_go, float(np.min(hi_i)))
        if v_go < _STANDSTILL_COOP_MIN_MPS:
            return None
        sig, _ = self.paths.select(ego, v_go, rest, None, ahead[0] if ahead else None, True)
        if sig is None:
            return None
        ask = self.asks.ask_brake_standstill(ego, o, sig, v_go)
        if ask is None:
            return None
        t_end = c.rho_ct_s + f.accel_time_s(sig.end_m - ego.s_m, v_go)
        if self.paths.risk.too_risky(SigmoidPath(sig), ego, v_go, rest, t_end):
            return None
        return CoopOption(
            Branch.AHEAD_COOP,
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


def v2v_chain(behind: list[ObjectObs]) -> list[ObjectObs]:
    """A braking partner (the last of ``behind``, ordered by s) and the connected vehicles
    that follow it by CACC without a gap in the chain (the scenario's platoon; SUMO's
    V2V-equipped cars follow by SUMO's model): the vehicles its agreement covers
    (docs/responsibility.md, "Cooperation"). A vehicle that is not connected ends the
    chain; it and those behind it are checked by the ego's own rules."""
    chain: list[ObjectObs] = []
    for o in reversed(behind):
        if chain and not o.platoon:  # (a V2V-equipped car SUMO drives does not follow by CACC)
            break
        chain.append(o)
    return chain
