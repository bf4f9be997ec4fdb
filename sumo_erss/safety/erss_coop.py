"""eRSS rules with cooperation: Definition 2 (a connected partner brakes or accelerates
for the merge) and Definition 5 (a connected platoon with constant-time-gap spacing).

Same conventions as :mod:`sumo_erss.safety.erss` (positions along a common reference
line, m; speeds m/s; times s; results as :class:`~sumo_erss.safety.erss.RuleResult`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from sumo_erss.checks import check_range
from sumo_erss.safety.erss import (
    SPEED_CAP_MPS,
    LongState,
    RuleResult,
    boundary,
    boundary_float,
    check_time,
    d_long,
    is_scalar_pair,
    max_speed_behind,
)
from sumo_erss.safety.rss import FloatArray


def ctg_spacing_m(
    v_follower_mps: ArrayLike,
    time_gap_s: float,
    d_min_m: float,
    length_a_m: ArrayLike,
    length_b_m: ArrayLike,
) -> FloatArray:
    """Constant-time-gap spacing ``v tau + D_p,safe^min + (l_a + l_b)/2`` (m)."""
    result: FloatArray = (
        np.asarray(v_follower_mps, dtype=np.float64) * time_gap_s
        + d_min_m
        + 0.5 * (np.asarray(length_a_m, dtype=np.float64) + np.asarray(length_b_m))
    )
    return result


# --------------------------------------------------------------------------
# Definition 2: merging in cooperative driving
# --------------------------------------------------------------------------


def _coop_accel_target(
    ego: LongState,
    coop: LongState,
    ego_pos_m: FloatArray,
    v_ego_at_cp: FloatArray,
    rho_ct_s: float,
    extra_m: Callable[[FloatArray], FloatArray],
    v_limit_mps: float,
) -> RuleResult:
    """Smallest target v* >= v_c of a front cooperating vehicle accelerating at most a_max.

    Constraint: ``ego_pos <= X_c + (v_c + v*)/2 rho_ct - D_long(ego, coop at v*) - extra``.
    """
    check_time("rho_ct_s", rho_ct_s)

    def g(v: FloatArray) -> FloatArray:
        d = d_long(v_ego_at_cp, v, ego, coop)
        out: FloatArray = coop.x + 0.5 * (coop.v + v) * rho_ct_s - d - extra_m(v) - ego_pos_m
        return out

    v_c = coop.v
    hi = np.maximum(v_c, v_limit_mps)
    speed, _ = boundary(g, v_c, hi, increasing=True)
    highest = np.minimum(v_c + coop.params.accel_max_mps2 * rho_ct_s, v_limit_mps)
    feasible = np.asarray((g(speed) >= -1e-9) & (speed <= highest + 1e-12))
    holds = np.asarray(g(np.broadcast_to(v_c, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)


def _coop_accel_target_float(
    ego: LongState,
    coop: LongState,
    ego_pos_m: float,
    v_ego_at_cp: float,
    rho_ct_s: float,
    extra_m: float,
    v_limit_mps: float,
) -> RuleResult:
    """:func:`_coop_accel_target` for one ego and one partner in Python floats (the same
    result bit for bit, tests/test_erss_fast_paths.py)."""
    ep, cp = ego.params, coop.params
    half = 0.5 * (float(ego.length) + float(coop.length))
    x_c, v_c = float(coop.x_m), float(coop.v_mps)  # type: ignore[arg-type]

    # d_long_float(v_ego_at_cp, v, ep, cp, half) with the terms that do not depend on v
    # computed once: the same operations in the same order, so the same floats
    rho, a = ep.total_delay_s, ep.accel_max_mps2
    v_after = v_ego_at_cp + a * rho
    rear_terms = v_ego_at_cp * rho + 0.5 * a * rho**2 + v_after**2 / (2.0 * ep.brake_min_mps2)
    two_b_front = 2.0 * cp.brake_max_mps2

    def g(v: float) -> float:
        d = half + max(rear_terms - v * v / two_b_front, 0.0)
        return x_c + 0.5 * (v_c + v) * rho_ct_s - d - extra_m - ego_pos_m

    hi = max(v_c, v_limit_mps)
    speed, _ = boundary_float(g, v_c, hi, increasing=True)
    highest = min(v_c + cp.accel_max_mps2 * rho_ct_s, v_limit_mps)
    feasible = (g(speed) >= -1e-9) and (speed <= highest + 1e-12)
    return RuleResult(
        holds=np.asarray(g(v_c) >= 0.0),
        speed_mps=np.asarray(speed, dtype=np.float64),
        feasible=np.asarray(feasible),
    )


def _merge_behind_coop_float(
    ego: LongState,
    front: LongState,
    rho_ct_s: float,
    v_limit_mps: float,
    ego_brakes: bool,
    extra_m: float,
) -> RuleResult:
    """:func:`merge_behind_coop` for one ego and one partner in Python floats."""
    x, v = float(ego.x_m), float(ego.v_mps)  # type: ignore[arg-type]
    if not ego_brakes:
        return _coop_accel_target_float(ego, front, x + v * rho_ct_s, v, rho_ct_s, extra_m,
                                        v_limit_mps)  # fmt: skip
    b = ego.params.brake_min_mps2
    t_stop = v / b
    travel = v * rho_ct_s - 0.5 * b * rho_ct_s**2 if t_stop >= rho_ct_s else v * v / (2.0 * b)
    v_after = max(v - b * rho_ct_s, 0.0)
    return _coop_accel_target_float(ego, front, x + travel, v_after, rho_ct_s, extra_m, v_limit_mps)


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
    extra_arr = np.asarray(extra_m, dtype=np.float64)
    if is_scalar_pair(ego, front) and extra_arr.ndim == 0:
        return _merge_behind_coop_float(
            ego, front, rho_ct_s, v_limit_mps, ego_brakes, float(extra_arr)
        )

    def extra(v: FloatArray) -> FloatArray:
        return np.broadcast_to(extra_arr, np.shape(v)).astype(np.float64)

    if not ego_brakes:
        travel = ego.v * rho_ct_s
        return _coop_accel_target(ego, front, ego.x + travel, ego.v, rho_ct_s, extra, v_limit_mps)
    b = ego.params.brake_min_mps2
    t_stop = ego.v / b
    travel = np.where(
        t_stop >= rho_ct_s, ego.v * rho_ct_s - 0.5 * b * rho_ct_s**2, ego.v**2 / (2.0 * b)
    )
    v_after = np.maximum(ego.v - b * rho_ct_s, 0.0)
    return _coop_accel_target(ego, front, ego.x + travel, v_after, rho_ct_s, extra, v_limit_mps)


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
    if is_scalar_pair(ego, coop) and np.ndim(p_c_m) == 0 and np.ndim(extra_m) == 0:
        pc_f, extra_f = float(np.asarray(p_c_m)), float(np.asarray(extra_m))
        return _coop_brake_target_float(ego, coop, pc_f, t_cp_s, extra_f, delay_s)
    b = coop.params.brake_min_mps2
    p_c = np.asarray(p_c_m, dtype=np.float64)
    extra = np.asarray(extra_m, dtype=np.float64)
    v_c = coop.v
    hold = min(delay_s, t_cp_s)
    t_brake = t_cp_s - hold  # time left for braking before the CP

    def g(v: FloatArray) -> FloatArray:
        t_b = np.maximum(v_c - v, 0.0) / b
        during = np.minimum(t_brake, t_b)
        x = (
            coop.x
            + v_c * (hold + during)
            - 0.5 * b * during**2
            + v * np.maximum(t_brake - t_b, 0.0)
        )
        v_at_cp = np.maximum(v, v_c - b * t_brake)
        out: FloatArray = p_c - x - d_long(v_at_cp, ego.v, coop, ego) - extra
        return out

    speed, feasible = boundary(g, 0.0, v_c, increasing=False)
    holds = np.asarray(g(np.broadcast_to(v_c, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)


def _coop_brake_target_float(
    ego: LongState, coop: LongState, p_c_m: float, t_cp_s: float, extra_m: float, delay_s: float
) -> RuleResult:
    """:func:`coop_brake_target_at_cp` for one ego and one partner in Python floats (the
    same result bit for bit, tests/test_erss_fast_paths.py)."""
    ep, cp = ego.params, coop.params
    b = cp.brake_min_mps2
    half = 0.5 * (float(coop.length) + float(ego.length))
    x_c, v_c, v_e = float(coop.x_m), float(coop.v_mps), float(ego.v_mps)  # type: ignore[arg-type]
    hold = min(delay_s, t_cp_s)
    t_brake = t_cp_s - hold

    # d_long_float(v_at_cp, v_e, cp, ep, half) with the terms that do not depend on v
    # computed once: the same operations in the same order, so the same floats
    rho, a = cp.total_delay_s, cp.accel_max_mps2
    accel_term = 0.5 * a * rho**2
    two_b_rear = 2.0 * cp.brake_min_mps2
    front_term = v_e * v_e / (2.0 * ep.brake_max_mps2)
    half_b = 0.5 * b
    v_floor = v_c - b * t_brake

    def g(v: float) -> float:
        t_b = max(v_c - v, 0.0) / b
        during = min(t_brake, t_b)
        x = x_c + v_c * (hold + during) - half_b * during**2 + v * max(t_brake - t_b, 0.0)
        v_at_cp = max(v, v_floor)
        v_after = v_at_cp + a * rho
        kin = v_at_cp * rho + accel_term + v_after**2 / two_b_rear - front_term
        return p_c_m - x - (half + max(kin, 0.0)) - extra_m

    speed, feasible = boundary_float(g, 0.0, v_c, increasing=False)
    return RuleResult(
        holds=np.asarray(g(v_c) >= 0.0),
        speed_mps=np.asarray(speed, dtype=np.float64),
        feasible=np.asarray(feasible),
    )
