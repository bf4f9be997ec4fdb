"""eRSS rules of the paper, Definitions 1-5, as pure vectorised functions.

Every rule takes the longitudinal states it needs and returns a
:class:`RuleResult`: whether the paper's inequality holds *now* (at the
vehicles' current speeds), the speed the rule implies (the ego's threshold
speed v_e*, or a connected vehicle's cooperative target speed v_o* / v_p*),
and whether such a speed exists within the stated acceleration limits.

Positions are arc lengths s along a common reference line (m, increasing in
the driving direction), speeds m/s, times s. Equations are named by their
LaTeX labels (``ineq_1`` ... ``ineq_13``).

Choices where the paper leaves something open (each is tested):

* D_rss^long is always Lemma 1 with the roles of who is behind: the rear
  vehicle's response/acceleration/braking and the front vehicle's maximum
  braking, plus the half-lengths.
* ``ineq_1`` / ``ineq_6``: D_rss^long is evaluated with the rear main-lane
  vehicle at its worst-case speed at T_LC^dec + rho_lc/2,
  ``v_o + a_accel^max,o rho_lc / 2``, and the ego (front) at v_e*.
  ``ineq_6`` prints ``X_p^j + v_p^1/2``; we read it as ``ineq_1`` with
  c_p^1 (``X_p^1 + v_p^1 rho_lc/2 + a rho_lc^2/8``).
* ``ineq_3`` / ``ineq_9``: D_rss^long,* (the safe distance at the sigmoid's
  centre point P_c) has the cooperating vehicle as the rear car at its
  target speed and the ego as the front car at its current speed.
* The cooperative speed change is assumed complete within rho_ct (the
  paper's ``(v + v*) / 2 * rho_ct`` term), so a target is *feasible* only if
  it is reachable within rho_ct at the stated bound (a_brake^min when
  braking, a_accel^max when accelerating), is >= 0 and <= the speed limit.
* ``ineq_4``: the ego's travel ``v_e rho_ct - a_brake^min rho_ct^2 / 2`` stops
  at standstill (no reversing), and D_rss^long uses the ego's speed after
  that braking.
* ``ineq_11`` / ``ineq_12`` print ``-(P_c - D*)``, which would loosen the
  constraint as the risk grows; we use the mirror of ``ineq_9``: the front
  platoon member must be ``D* + v_e tau + D_p,safe^min + half-lengths``
  ahead of P_c, with the ego as the rear car of D*. ``ineq_11`` prints
  ``(v_p^{j-1} + v_p^j)/2``; we read ``(v_p^{j-1} + v_p^{j-1,*})/2``.
* ``ineq_13`` prints ``X + v_e rho_ct + P_c``; we read P_c there as the
  distance covered from the start of the lane change to its centre point at
  the current speed, ``v_e rho_lc / 2``, so the ego's CP position
  ``X + v_e (rho_ct + rho_lc/2)`` must be D_rss^long,fv behind c_fv's
  position at that time.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_erss.safety.params import RssParams, VehicleSize
from sumo_erss.safety.rss import FloatArray, safe_longitudinal_distance

BoolArray = NDArray[np.bool_]

_BISECT_ITERATIONS = 42
_SPEED_CAP_MPS = 100.0


@dataclass(frozen=True)
class LongState:
    """A vehicle on the reference line: position s (m), speed (m/s), params, size.

    ``x_m`` is the centre of the vehicle. ``x_m`` and ``v_mps`` may be numpy
    arrays (they broadcast); when they describe several vehicles of different
    lengths, ``length_m`` gives the per-vehicle lengths (m) instead of ``size``.
    """

    x_m: ArrayLike
    v_mps: ArrayLike
    params: RssParams = field(default_factory=RssParams)
    size: VehicleSize = field(default_factory=VehicleSize)
    length_m: ArrayLike | None = None

    def __post_init__(self) -> None:
        v = np.asarray(self.v_mps, dtype=np.float64)
        x = np.asarray(self.x_m, dtype=np.float64)
        if not np.all(np.isfinite(x)):
            raise ValueError(f"LongState.x_m: must be finite, got {self.x_m!r}")
        if not np.all(np.isfinite(v)) or np.any(v < 0.0):
            raise ValueError(f"LongState.v_mps: must be finite and >= 0, got {self.v_mps!r}")

    @property
    def x(self) -> FloatArray:
        return np.asarray(self.x_m, dtype=np.float64)

    @property
    def v(self) -> FloatArray:
        return np.asarray(self.v_mps, dtype=np.float64)

    @property
    def length(self) -> FloatArray:
        if self.length_m is None:
            return np.asarray(self.size.length_m, dtype=np.float64)
        return np.asarray(self.length_m, dtype=np.float64)


@dataclass(frozen=True)
class RuleResult:
    """Outcome of one eRSS rule.

    Attributes:
        holds: the inequality holds at the current speeds (no action needed).
        speed_mps: the speed the rule implies (threshold or target), m/s,
            clipped to the admissible range; meaningful where ``feasible``.
        feasible: some admissible speed satisfies the rule.
    """

    holds: BoolArray
    speed_mps: FloatArray
    feasible: BoolArray


def _check_time(name: str, value: float) -> None:
    if not np.isfinite(value) or value < 0.0:
        raise ValueError(f"{name}: must be a finite time >= 0 s, got {value!r}")


def _d_long(v_rear: ArrayLike, v_front: ArrayLike, rear: LongState, front: LongState) -> FloatArray:
    return safe_longitudinal_distance(
        v_rear, v_front, rear.params, front.params, rear.length, front.length
    )


def _boundary(
    g: Callable[[FloatArray], FloatArray],
    lo: ArrayLike,
    hi: ArrayLike,
    *,
    increasing: bool,
) -> tuple[FloatArray, BoolArray]:
    """Edge of {v in [lo, hi] : g(v) >= 0} for monotone g (vectorised bisection).

    For increasing g returns the smallest such v, for decreasing g the
    largest. ``feasible`` is False where the set is empty (speed then is the
    end of the range closest to feasibility).
    """
    lo_a = np.asarray(lo, dtype=np.float64)
    hi_a = np.asarray(hi, dtype=np.float64)
    lo_a, hi_a = np.broadcast_arrays(lo_a, hi_a)
    lo_a, hi_a = lo_a.copy(), hi_a.copy()
    inner, outer = (hi_a, lo_a) if increasing else (lo_a, hi_a)
    feasible = np.asarray(g(inner) >= 0.0)
    already = np.asarray(g(outer) >= 0.0)
    a, b = lo_a.copy(), hi_a.copy()
    for _ in range(_BISECT_ITERATIONS):
        mid = 0.5 * (a + b)
        ok = g(mid) >= 0.0
        if increasing:
            b = np.where(ok, mid, b)
            a = np.where(ok, a, mid)
        else:
            a = np.where(ok, mid, a)
            b = np.where(ok, b, mid)
    edge = b if increasing else a
    speed = np.where(already, outer, np.where(feasible, edge, inner))
    return np.asarray(speed, dtype=np.float64), np.asarray(feasible, dtype=np.bool_)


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
# Definition 1: merging in non-cooperative driving
# --------------------------------------------------------------------------


def _min_front_speed(
    ego: LongState,
    x_rear_m: FloatArray,
    v_rear_mps: FloatArray,
    rear: LongState,
    horizon_s: float,
    v_max_mps: float,
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """Smallest ego speed v in [0, v_max] with ``X + v h - D_long(v_r, v) >= x_r`` (closed form).

    The ego is the *front* car of Lemma 1. With ``K0 = v_r rho + a rho^2/2 +
    (v_r + a rho)^2 / (2 b)`` (the rear car's terms) the kinematic part is
    ``K0 - v^2 / (2 B_ego)``, zero at ``v_k = sqrt(2 B_ego K0)``; below ``v_k``
    the condition is a quadratic in v, above it linear. Returns
    ``(speed, feasible, g(v_ego))``.
    """
    rp, ep = rear.params, ego.params
    rho, a, b, big_b = rp.total_delay_s, rp.accel_max_mps2, rp.brake_min_mps2, ep.brake_max_mps2
    h = horizon_s
    half = 0.5 * (rear.length + ego.length)
    k0 = v_rear_mps * rho + 0.5 * a * rho**2 + (v_rear_mps + a * rho) ** 2 / (2.0 * b)
    c = ego.x - x_rear_m - half
    v_k = np.sqrt(2.0 * big_b * np.maximum(k0, 0.0))

    def g(v: FloatArray) -> FloatArray:
        out: FloatArray = c + v * h - np.maximum(k0 - v**2 / (2.0 * big_b), 0.0)
        return out

    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        quad = big_b * (-h + np.sqrt(h * h - 2.0 * (c - k0) / big_b))
        lin = np.where(h > 0.0, -c / h, np.inf)
    root = np.where(g(np.zeros_like(c)) >= 0.0, 0.0, np.where(c + v_k * h >= 0.0, quad, lin))
    root = np.maximum(root, 0.0)
    feasible = np.asarray(root <= v_max_mps)
    speed = np.where(feasible, root, v_max_mps).astype(np.float64)
    now = g(np.broadcast_to(ego.v, speed.shape).astype(np.float64))
    return speed, feasible, now


def _max_rear_speed(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """Largest ego speed v in [0, v_max] with ``X + v h + D_long(v, v_f) <= X_f + v_f h``.

    The ego is the *rear* car of Lemma 1. With ``u = v + a rho`` the kinematic
    part is ``u^2 / (2 b) + u rho - a rho^2 / 2 - v_f^2 / (2 B_f)``, zero at
    ``u_k``; above ``v_k = u_k - a rho`` the condition is a quadratic in u, below
    it linear. Returns ``(speed, feasible, g(v_ego))`` (closed form).
    """
    ep, fp = ego.params, front.params
    rho, a, b, big_b = ep.total_delay_s, ep.accel_max_mps2, ep.brake_min_mps2, fp.brake_max_mps2
    h = horizon_s
    half = 0.5 * (ego.length + front.length)
    q = front.v**2 / (2.0 * big_b)
    c = front.x + front.v * h - ego.x - half

    def kin(v: FloatArray) -> FloatArray:
        out: FloatArray = v * rho + 0.5 * a * rho**2 + (v + a * rho) ** 2 / (2.0 * b) - q
        return out

    def g(v: FloatArray) -> FloatArray:
        out: FloatArray = c - v * h - np.maximum(kin(v), 0.0)
        return out

    u_k = b * (-rho + np.sqrt(rho**2 + 2.0 * (0.5 * a * rho**2 + q) / b))
    v_b = np.maximum(u_k - a * rho, 0.0)
    r = c + a * rho * h + 0.5 * a * rho**2 + q
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        quad = b * (-(rho + h) + np.sqrt((rho + h) ** 2 + 2.0 * r / b)) - a * rho
        lin = np.where(h > 0.0, c / h, np.where(c >= 0.0, v_b, -np.inf))
    root = np.where(g(v_b) >= 0.0, quad, lin)
    feasible = np.asarray(g(np.zeros_like(c)) >= 0.0)
    speed = np.where(feasible, np.clip(root, 0.0, v_max_mps), 0.0).astype(np.float64)
    now = g(np.broadcast_to(ego.v, speed.shape).astype(np.float64))
    return speed, feasible, now


def merge_ahead_noncoop(
    ego: LongState, rear: LongState, rho_lc_s: float, v_max_mps: float = _SPEED_CAP_MPS
) -> RuleResult:
    """Definition 1.1 (`ineq_1`): the ego merges ahead of the main-lane vehicle ``rear``.

    ``X_o + v_o rho_lc/2 + a_o rho_lc^2/8 <= X + v_e* rho_lc/2 - D_long(v_o', v_e*)``
    over [T_LC^dec, T_LC^dec + rho_lc/2], with ``v_o' = v_o + a_o rho_lc/2``.
    The left side is increasing in v_e*, so ``speed_mps`` is the *minimum*
    ego speed (threshold) in [0, v_max]; infeasible when even v_max fails.
    Solved in closed form (the condition is piecewise quadratic in v_e*).
    """
    _check_time("rho_lc_s", rho_lc_s)
    h = 0.5 * rho_lc_s
    a_o = rear.params.accel_max_mps2
    rear_pos = rear.x + rear.v * h + a_o * rho_lc_s**2 / 8.0
    v_rear_worst = rear.v + a_o * h
    speed, feasible, now = _min_front_speed(ego, rear_pos, v_rear_worst, rear, h, v_max_mps)
    return RuleResult(holds=np.asarray(now >= 0.0), speed_mps=speed, feasible=feasible)


def _max_speed_behind(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> RuleResult:
    """Largest v with ``X + v h + D_long(v, v_f) <= X_f + v_f h`` (``ineq_2`` form)."""
    _check_time("horizon_s", horizon_s)
    speed, feasible, now = _max_rear_speed(ego, front, horizon_s, v_max_mps)
    return RuleResult(holds=np.asarray(now >= 0.0), speed_mps=speed, feasible=feasible)


def merge_behind_noncoop(
    ego: LongState, front: LongState, rho_lc_s: float, v_max_mps: float = _SPEED_CAP_MPS
) -> RuleResult:
    """Definition 1.2 (`ineq_2`): the ego merges behind the main-lane vehicle ``front``.

    ``X + v_e* rho_lc <= X_o + v_o rho_lc - D_long(v_e*, v_o)``; the left side
    grows with v_e*, so ``speed_mps`` is the *maximum* ego speed in
    [0, v_max]; infeasible when even standstill fails.
    """
    return _max_speed_behind(ego, front, rho_lc_s, v_max_mps)


# --------------------------------------------------------------------------
# Definition 2: merging in cooperative driving
# --------------------------------------------------------------------------


def _coop_brake_target(
    ego: LongState,
    coop: LongState,
    p_c_m: ArrayLike,
    rho_ct_s: float,
    extra_m: Callable[[FloatArray], FloatArray],
    tail_s: float,
) -> RuleResult:
    """Largest target v* of a rear cooperating vehicle that brakes at most a_brake_min.

    Constraint: ``X_c + (v_c + v*)/2 rho_ct + v* tail <= P_c - D*(v*) - extra(v*)``
    where ``D* = D_long(rear=coop at v*, front=ego at v_e)``.
    """
    _check_time("rho_ct_s", rho_ct_s)
    p_c = np.asarray(p_c_m, dtype=np.float64)

    def g(v: FloatArray) -> FloatArray:
        d_star = _d_long(v, ego.v, coop, ego)
        lhs = coop.x + 0.5 * (coop.v + v) * rho_ct_s + v * tail_s
        out: FloatArray = p_c - d_star - extra_m(v) - lhs
        return out

    v_c = coop.v
    speed, _ = _boundary(g, 0.0, v_c, increasing=False)
    lowest = np.maximum(v_c - coop.params.brake_min_mps2 * rho_ct_s, 0.0)
    feasible = np.asarray((g(speed) >= -1e-9) & (speed >= lowest - 1e-12))
    holds = np.asarray(g(np.broadcast_to(v_c, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)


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
    _check_time("rho_ct_s", rho_ct_s)

    def g(v: FloatArray) -> FloatArray:
        d = _d_long(v_ego_at_cp, v, ego, coop)
        out: FloatArray = coop.x + 0.5 * (coop.v + v) * rho_ct_s - d - extra_m(v) - ego_pos_m
        return out

    v_c = coop.v
    hi = np.maximum(v_c, v_limit_mps)
    speed, _ = _boundary(g, v_c, hi, increasing=True)
    highest = np.minimum(v_c + coop.params.accel_max_mps2 * rho_ct_s, v_limit_mps)
    feasible = np.asarray((g(speed) >= -1e-9) & (speed <= highest + 1e-12))
    holds = np.asarray(g(np.broadcast_to(v_c, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)


def _zero(v: FloatArray) -> FloatArray:
    return np.zeros_like(v)


def merge_ahead_coop(
    ego: LongState, rear: LongState, p_c_m: ArrayLike, rho_ct_s: float, rho_lc_s: float
) -> RuleResult:
    """Definition 2.1.B (`ineq_3`): target speed v_o* of the rear main-lane vehicle.

    ``X_o + (v_o + v_o*)/2 rho_ct + v_o* rho_lc/2 <= P_c - D*`` where the ego
    (ahead) keeps its current speed and c_o brakes at most a_brake^min.
    ``speed_mps`` is the largest such v_o* <= v_o (c_o only slows down).
    """
    _check_time("rho_lc_s", rho_lc_s)
    return _coop_brake_target(ego, rear, p_c_m, rho_ct_s, _zero, 0.5 * rho_lc_s)


def merge_behind_coop(
    ego: LongState,
    front: LongState,
    rho_ct_s: float,
    v_limit_mps: float = _SPEED_CAP_MPS,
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
    _check_time("rho_ct_s", rho_ct_s)
    extra_arr = np.asarray(extra_m, dtype=np.float64)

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
# Definition 3: static, closely spaced obstacles
# --------------------------------------------------------------------------


def static_obstacles_max_speed(
    ego: LongState, first: LongState, second: LongState, v_max_mps: float = _SPEED_CAP_MPS
) -> RuleResult:
    """Definition 3 (`ineq_5`): ``D_long^{j+1} <= (X_o^{j+1} - X_o^j) / 2``.

    D_long^{j+1} is Lemma 1 with the ego behind the (stopped) second
    obstacle. ``speed_mps`` is the largest ego speed that satisfies it;
    infeasible when the gap is too small even at standstill.
    """
    half_gap = 0.5 * (second.x - first.x)
    zero = np.zeros_like(second.v)

    def g(v: FloatArray) -> FloatArray:
        out: FloatArray = half_gap - _d_long(v, zero, ego, second)
        return out

    speed, feasible = _boundary(g, 0.0, v_max_mps, increasing=False)
    holds = np.asarray(g(np.broadcast_to(ego.v, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)


# --------------------------------------------------------------------------
# Definition 4: emergency avoidance, non-cooperative
# --------------------------------------------------------------------------


def emergency_ahead_noncoop(
    ego: LongState, platoon_head: LongState, rho_lc_s: float, v_max_mps: float = _SPEED_CAP_MPS
) -> RuleResult:
    """Definition 4.1.A (`ineq_6`): change lanes ahead of c_p^1 (minimum ego speed)."""
    return merge_ahead_noncoop(ego, platoon_head, rho_lc_s, v_max_mps)


def emergency_behind_noncoop(
    ego: LongState, platoon_tail: LongState, rho_lc_s: float, v_max_mps: float = _SPEED_CAP_MPS
) -> RuleResult:
    """Definition 4.1.B (`ineq_7`): change lanes behind c_p^n (maximum ego speed)."""
    return merge_behind_noncoop(ego, platoon_tail, rho_lc_s, v_max_mps)


def emergency_swerve_ahead_noncoop(
    ego: LongState,
    platoon_head: LongState,
    front_vehicle: LongState,
    rho_lc_s: float,
    v_max_mps: float = _SPEED_CAP_MPS,
) -> RuleResult:
    """Definition 4.2.A (`ineq_6` and `ineq_8`): ahead of c_p^1 and behind the swerving c_fv.

    ``ineq_6`` bounds v_e* from below, ``ineq_8`` (``X + v_e* rho_lc <=
    X_fv + v_fv rho_lc - D_long^fv``) from above; ``speed_mps`` is the lower
    bound and ``feasible`` says the window is non-empty.
    """
    low = merge_ahead_noncoop(ego, platoon_head, rho_lc_s, v_max_mps)
    high = _max_speed_behind(ego, front_vehicle, rho_lc_s, v_max_mps)
    feasible = np.asarray(low.feasible & high.feasible & (low.speed_mps <= high.speed_mps))
    return RuleResult(
        holds=np.asarray(low.holds & high.holds), speed_mps=low.speed_mps, feasible=feasible
    )


# --------------------------------------------------------------------------
# Definition 5: emergency avoidance, cooperative (platoon with CTG spacing)
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class PlatoonSpacing:
    """CTG policy of the platoon: time gap tau (s) and D_p,safe^min (m)."""

    time_gap_s: float = 0.6
    d_min_m: float = 2.0

    def __post_init__(self) -> None:
        if not np.isfinite(self.time_gap_s) or not 0.0 <= self.time_gap_s <= 10.0:
            raise ValueError(
                f"PlatoonSpacing.time_gap_s: must be in [0, 10] s, got {self.time_gap_s!r}"
            )
        if not np.isfinite(self.d_min_m) or not 0.0 <= self.d_min_m <= 100.0:
            raise ValueError(f"PlatoonSpacing.d_min_m: must be in [0, 100] m, got {self.d_min_m!r}")


def emergency_ahead_coop(
    ego: LongState,
    member_behind: LongState,
    p_c_m: ArrayLike,
    rho_ct_s: float,
    spacing: PlatoonSpacing,
) -> RuleResult:
    """Definition 5.1.A (`ineq_9`): target v_p^{1,*} of the member that ends up behind the ego.

    ``P_c - D* - (X_p + (v_p + v_p*)/2 rho_ct) >= v_p tau + D_p,safe^min + (l_e + l_p)/2``;
    c_p brakes at a_brake^min. Also used for c_p^j in 5.1.B.
    """
    ctg = ctg_spacing_m(
        member_behind.v, spacing.time_gap_s, spacing.d_min_m, ego.length, member_behind.length
    )

    def extra(v: FloatArray) -> FloatArray:
        return np.broadcast_to(ctg, np.shape(v)).astype(np.float64)

    return _coop_brake_target(ego, member_behind, p_c_m, rho_ct_s, extra, 0.0)


def emergency_front_member_coop(
    ego: LongState,
    member_ahead: LongState,
    p_c_m: ArrayLike,
    rho_ct_s: float,
    spacing: PlatoonSpacing,
    v_limit_mps: float = _SPEED_CAP_MPS,
) -> RuleResult:
    """Definitions 5.1.B / 5.1.C (`ineq_11`, `ineq_12`): target of the member ahead of the gap.

    ``X_p + (v_p + v_p*)/2 rho_ct - (P_c + D*) >= v_e tau + D_p,safe^min + (l_e + l_p)/2``
    (see the module note on the sign of D*); c_p accelerates at most
    a_accel^max; ``speed_mps`` is the smallest v_p* >= v_p.
    """
    ctg = ctg_spacing_m(ego.v, spacing.time_gap_s, spacing.d_min_m, ego.length, member_ahead.length)
    pos = np.asarray(p_c_m, dtype=np.float64)

    def extra(v: FloatArray) -> FloatArray:
        return np.broadcast_to(ctg, np.shape(v)).astype(np.float64)

    return _coop_accel_target(ego, member_ahead, pos, ego.v, rho_ct_s, extra, v_limit_mps)


def emergency_middle_coop(
    ego: LongState,
    member_ahead: LongState,
    member_behind: LongState,
    p_c_m: ArrayLike,
    rho_ct_s: float,
    spacing: PlatoonSpacing,
    v_limit_mps: float = _SPEED_CAP_MPS,
) -> tuple[RuleResult, RuleResult]:
    """Definition 5.1.B (`ineq_9` for c_p^j, `ineq_11` for c_p^{j-1}).

    Returns ``(ahead, behind)``: c_p^{j-1}'s acceleration target and c_p^j's
    braking target; the gap opens when both are feasible.
    """
    return (
        emergency_front_member_coop(ego, member_ahead, p_c_m, rho_ct_s, spacing, v_limit_mps),
        emergency_ahead_coop(ego, member_behind, p_c_m, rho_ct_s, spacing),
    )


def emergency_swerve_ahead_coop(
    ego: LongState,
    front_vehicle: LongState,
    rho_ct_s: float,
    rho_lc_s: float,
    v_max_mps: float = _SPEED_CAP_MPS,
) -> RuleResult:
    """Definition 5.2.A (`ineq_13`): maximum ego speed to stay behind the swerving c_fv.

    ``X + v_e (rho_ct + rho_lc/2) <= X_fv + v_fv (rho_ct + rho_lc/2) - D_long^fv``
    (module note); to be combined with :func:`emergency_ahead_coop` (``ineq_9``).
    """
    _check_time("rho_ct_s", rho_ct_s)
    _check_time("rho_lc_s", rho_lc_s)
    return _max_speed_behind(ego, front_vehicle, rho_ct_s + 0.5 * rho_lc_s, v_max_mps)


def max_following_speed(
    ego: LongState, front: LongState, v_max_mps: float = _SPEED_CAP_MPS
) -> RuleResult:
    """RSS rule 1 (Lemma 1) now: the largest ego speed with ``X_f - X >= D_long(v, v_f)``.

    The proper response of a rear vehicle: above this speed it must brake
    (at least a_brake^min). Infeasible when the gap is unsafe even at
    standstill.
    """
    return _max_speed_behind(ego, front, 0.0, v_max_mps)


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
    _check_time("t_cp_s", t_cp_s)
    _check_time("delay_s", delay_s)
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
        out: FloatArray = p_c - x - _d_long(v_at_cp, ego.v, coop, ego) - extra
        return out

    speed, feasible = _boundary(g, 0.0, v_c, increasing=False)
    holds = np.asarray(g(np.broadcast_to(v_c, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)
