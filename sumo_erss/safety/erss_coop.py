"""eRSS rules with cooperation: Definition 2 (a connected partner brakes or accelerates
for the merge) and Definition 5 (a connected platoon with constant-time-gap spacing).

Same conventions as :mod:`sumo_erss.safety.erss` (positions along a common reference
line, m; speeds m/s; times s; results as :class:`~sumo_erss.safety.erss.RuleResult`;
one definition per rule in Python floats, asked once per row of a column).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sumo_erss.checks import check_range
from sumo_erss.safety.erss import (
    SPEED_CAP_MPS,
    Answer,
    LongState,
    RuleResult,
    boundary,
    check_time,
    max_speed_behind,
    result,
    rows,
)
from sumo_erss.safety.params import RssParams
from sumo_erss.safety.rss import FloatArray, front_stop_m, rear_reach_m


def ctg_spacing_m(
    v_follower_mps: ArrayLike,
    time_gap_s: float,
    d_min_m: float,
    length_a_m: ArrayLike,
    length_b_m: ArrayLike,
) -> FloatArray:
    """Constant-time-gap spacing ``v tau + D_p,safe^min + (l_a + l_b)/2`` (m)."""
    result_m: FloatArray = (
        np.asarray(v_follower_mps, dtype=np.float64) * time_gap_s
        + d_min_m
        + 0.5 * (np.asarray(length_a_m, dtype=np.float64) + np.asarray(length_b_m))
    )
    return result_m


# --------------------------------------------------------------------------
# Definition 2: merging in cooperative driving
# --------------------------------------------------------------------------


def coop_accel_target(
    ego_pos_m: float, v_ego_at_cp_mps: float, coop: tuple[float, float], half_m: float,
    ep: RssParams, cp: RssParams, rho_ct_s: float, extra_m: float, v_limit_mps: float,
) -> Answer:  # fmt: skip
    """Smallest target v* >= v_c of a front cooperating vehicle accelerating at most a_max
    (``coop``: its position and speed), with the constraint
    ``ego_pos <= X_c + (v_c + v*)/2 rho_ct - D_long(ego at v_ego_at_cp, coop at v*) - extra``.
    """
    x_c, v_c = coop
    reach = rear_reach_m(v_ego_at_cp_mps, ep)

    def g(v: float) -> float:
        d = half_m + max(reach - front_stop_m(v, cp), 0.0)
        return x_c + 0.5 * (v_c + v) * rho_ct_s - d - extra_m - ego_pos_m

    speed, _ = boundary(g, v_c, max(v_c, v_limit_mps), increasing=True)
    highest = min(v_c + cp.accel_max_mps2 * rho_ct_s, v_limit_mps)
    feasible = (g(speed) >= -1e-9) and (speed <= highest + 1e-12)
    return speed, feasible, g(v_c) >= 0.0


def merge_behind_coop(
    ego: LongState,
    front: LongState,
    rho_ct_s: float,
    v_limit_mps: float = SPEED_CAP_MPS,
    ego_brakes: bool = True,
    extra_m: ArrayLike = 0.0,
) -> RuleResult:
    """Definition 2.2.B (`ineq_4`): target speed v_o* of the front main-lane vehicle.

    ``X + v_e rho_ct - a_brake^min rho_ct^2/2 <= X_o + (v_o* + v_o)/2 rho_ct - D_long``
    with the ego braking at most a_brake^min (stopping at 0) and c_o
    accelerating at most a_accel^max; ``speed_mps`` is the smallest v_o* >= v_o.
    The paper's form assumes the ego brakes the full a_brake^min during rho_ct;
    ``ego_brakes=False`` evaluates the worst case of "at most", an ego that
    holds its speed (travel ``v_e rho_ct``, D_long at ``v_e``).
    ``extra_m``: spacing added to D_long, the CTG term ``v_e tau + D_p,safe^min +
    (l_e + l_p)/2`` of ``ineq_11`` / ``ineq_12`` when the partner is a platoon
    member (Definition 5.1.B / 5.1.C); 0 for Definition 2.
    """
    check_time("rho_ct_s", rho_ct_s)
    ep, fp = ego.params, front.params
    b = ep.brake_min_mps2
    shape, (xe, ve, le, xf, vf, lf, extra) = rows(
        ego.x_m, ego.v_mps, ego.lengths_m, front.x_m, front.v_mps, front.lengths_m, extra_m
    )
    answers: list[Answer] = []
    for x, v, l_e, x_f, v_f, l_f, ex in zip(xe, ve, le, xf, vf, lf, extra, strict=True):
        if not ego_brakes:
            travel, v_after = v * rho_ct_s, v
        else:
            stops = v / b < rho_ct_s
            travel = v * v / (2.0 * b) if stops else v * rho_ct_s - 0.5 * b * rho_ct_s * rho_ct_s
            v_after = max(v - b * rho_ct_s, 0.0)
        half = 0.5 * (l_e + l_f)
        target = coop_accel_target(
            x + travel, v_after, (x_f, v_f), half, ep, fp, rho_ct_s, ex, v_limit_mps
        )
        answers.append(target)
    return result(shape, answers)


# --------------------------------------------------------------------------
# Definition 5: emergency avoidance, cooperative (platoon with CTG spacing)
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class PlatoonSpacing:
    """CTG policy of the platoon: time gap tau (s) and D_p,safe^min (m)."""

    time_gap_s: float = 0.6
    d_min_m: float = 2.0

    def __post_init__(self) -> None:
        check_range("PlatoonSpacing", "time_gap_s", self.time_gap_s, 0.0, 10.0, unit="s")
        check_range("PlatoonSpacing", "d_min_m", self.d_min_m, 0.0, 100.0, unit="m")


def emergency_swerve_ahead_coop(
    ego: LongState,
    front_vehicle: LongState,
    rho_ct_s: float,
    rho_lc_s: float,
    v_max_mps: float = SPEED_CAP_MPS,
) -> RuleResult:
    """Definition 5.2.A (`ineq_13`): maximum ego speed to stay behind the swerving c_fv.

    ``X + v_e (rho_ct + rho_lc/2) <= X_fv + v_fv (rho_ct + rho_lc/2) - D_long^fv``
    (module note); the planner combines it with ``ineq_9`` (:func:`coop_brake_target_at_cp`
    with the CTG spacing as ``extra_m``).
    """
    check_time("rho_ct_s", rho_ct_s)
    check_time("rho_lc_s", rho_lc_s)
    return max_speed_behind(ego, front_vehicle, rho_ct_s + 0.5 * rho_lc_s, v_max_mps)


def coop_brake_target_at_cp(
    ego: LongState,
    coop: LongState,
    p_c_m: ArrayLike,
    t_cp_s: float,
    extra_m: ArrayLike = 0.0,
    delay_s: float = 0.0,
) -> RuleResult:
    """The braking partner's target v* with its actual braking profile (``ineq_3``/``ineq_9``).

    ``ineq_3`` and ``ineq_9`` assume the partner reaches v* within rho_ct. Here the
    partner brakes at a_brake^min from v_c down to v* and then holds v*; the
    condition is checked where it matters, when the ego reaches the sigmoid's
    centre P_c after ``t_cp_s``:
    ``X_c(t_cp) + D_long(rear=coop at v_c(t_cp), front=ego at v_e) + extra <= P_c``
    with ``v_c(t_cp) = max(v*, v_c - a_brake^min (t_cp - delay))``, the speed the partner
    really has at the CP (v* only once it has got there; ``extra``: the CTG spacing of
    ``ineq_9``, or 0 for ``ineq_3``). The partner holds v_c for ``delay_s`` before it
    starts braking (the request's way over the link, its response delay, the control
    period), s.
    ``speed_mps`` is the largest such v* <= v_c; infeasible when even a stop
    at a_brake^min is not enough. ``holds``: no braking needed.
    """
    check_time("t_cp_s", t_cp_s)
    check_time("delay_s", delay_s)
    ep, cp = ego.params, coop.params
    shape, (ve, le, xc, vc, lc, pc, extra) = rows(
        ego.v_mps, ego.lengths_m, coop.x_m, coop.v_mps, coop.lengths_m, p_c_m, extra_m
    )
    answers = [
        _brake_target(v_e, (x_c, v_c), 0.5 * (l_c + l_e), ep, cp, (p_c, ex), t_cp_s, delay_s)
        for v_e, l_e, x_c, v_c, l_c, p_c, ex in zip(ve, le, xc, vc, lc, pc, extra, strict=True)
    ]
    return result(shape, answers)


def _brake_target(
    v_e: float, coop: tuple[float, float], half_m: float, ep: RssParams, cp: RssParams,
    at_m: tuple[float, float], t_cp_s: float, delay_s: float,
) -> Answer:  # fmt: skip
    """:func:`coop_brake_target_at_cp` for one partner (``coop``: its position and speed;
    ``at_m``: P_c and the extra spacing): the largest v* <= v_c with the partner's CP
    position plus D_long plus the spacing at most P_c."""
    x_c, v_c = coop
    p_c, extra = at_m
    b = cp.brake_min_mps2
    hold = min(delay_s, t_cp_s)
    t_brake = t_cp_s - hold  # time left for braking before the CP
    stop_e = front_stop_m(v_e, ep)

    def g(v: float) -> float:
        t_b = max(v_c - v, 0.0) / b
        during = min(t_brake, t_b)
        x = x_c + v_c * (hold + during) - 0.5 * b * during * during + v * max(t_brake - t_b, 0.0)
        v_at_cp = max(v, v_c - b * t_brake)
        return p_c - x - (half_m + max(rear_reach_m(v_at_cp, cp) - stop_e, 0.0)) - extra

    speed, feasible = boundary(g, 0.0, v_c, increasing=False)
    return speed, feasible, g(v_c) >= 0.0
