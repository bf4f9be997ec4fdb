"""eRSS rules of the paper, Definitions 1 and 3-4 (Definitions 2 and 5: ``erss_coop.py``).

Every rule takes the longitudinal states it needs and returns a
:class:`RuleResult`: whether the paper's inequality holds *now* (at the
vehicles' current speeds), the speed the rule implies (the ego's threshold
speed v_e*, or a connected vehicle's cooperative target speed v_o* / v_p*),
and whether such a speed exists within the stated acceleration limits.

Each rule has one definition, in Python floats, for one ego and one other vehicle. A
:class:`LongState` may also hold a column of vehicles (numpy arrays that broadcast, as
the gap search's target lane): the rule then answers for each row with that same
definition (:func:`rows`), so a vehicle's answer never depends on the others.

Positions are arc lengths s along a common reference line (m, increasing in
the driving direction), speeds m/s, times s. Equations are named by their
LaTeX labels (``ineq_1`` ... ``ineq_13``).

Only the forms the planner runs are here (``planning/eramp/``); the others are the same
functions with other vehicles:

* ``ineq_6`` / ``ineq_7`` / ``ineq_8`` (Definition 4) are ``ineq_1`` / ``ineq_2`` against
  the platoon members and the swerved c_fv as target-lane vehicles
  (:func:`merge_ahead_noncoop`, :func:`merge_behind_noncoop` in the gap search);
* ``ineq_3`` / ``ineq_9`` are ``erss_coop.coop_brake_target_at_cp`` (``ineq_9``: with
  the CTG spacing of ``erss_coop.ctg_spacing_m`` as ``extra_m``);
* ``ineq_4`` / ``ineq_11`` / ``ineq_12`` are ``erss_coop.merge_behind_coop`` (the last
  two with the CTG spacing as ``extra_m``);
* ``ineq_5`` is :func:`static_obstacles_max_speed`, ``ineq_13``
  ``erss_coop.emergency_swerve_ahead_coop``.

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

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_erss.safety.params import RssParams, VehicleSize
from sumo_erss.safety.rss import FloatArray, d_long_m

BoolArray = NDArray[np.bool_]

_BISECT_ITERATIONS = 42
SPEED_CAP_MPS = 100.0

#: (speed, feasible, holds) of a rule for one row
Answer = tuple[float, bool, bool]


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
        if isinstance(self.x_m, float | int) and isinstance(self.v_mps, float | int):
            # one vehicle (the planner's usual case): the same checks without numpy
            if not math.isfinite(self.x_m):
                raise ValueError(f"LongState.x_m: must be finite, got {self.x_m!r}")
            if not math.isfinite(self.v_mps) or self.v_mps < 0.0:
                raise ValueError(f"LongState.v_mps: must be finite and >= 0, got {self.v_mps!r}")
            return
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
        return np.asarray(self.lengths_m, dtype=np.float64)

    @property
    def lengths_m(self) -> ArrayLike:
        """The vehicle length(s), m: ``length_m`` when given, else the size's."""
        return self.size.length_m if self.length_m is None else self.length_m


@dataclass(frozen=True)
class RuleResult:
    """Outcome of one eRSS rule (0-d arrays for one vehicle, one entry per row of a column).

    Attributes:
        holds: the inequality holds at the current speeds (no action needed).
        speed_mps: the speed the rule implies (threshold or target), m/s,
            clipped to the admissible range; meaningful where ``feasible``.
        feasible: some admissible speed satisfies the rule.
    """

    holds: BoolArray
    speed_mps: FloatArray
    feasible: BoolArray


def check_time(name: str, value: float) -> None:
    if not math.isfinite(value) or value < 0.0:
        raise ValueError(f"{name}: must be a finite time >= 0 s, got {value!r}")


def rows(*values: ArrayLike) -> tuple[tuple[int, ...], list[Sequence[float]]]:
    """Each value as a sequence of Python floats, one per row: ``((), [[x], ...])`` when
    every value is one number, else the values broadcast to their common shape (the
    shape first, then each value flattened)."""
    if all(isinstance(v, float | int) for v in values):
        return (), [(float(v),) for v in values]  # type: ignore[arg-type]
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64) for v in values))
    return arrays[0].shape, [a.ravel().tolist() for a in arrays]


def result(shape: tuple[int, ...], answers: Sequence[Answer]) -> RuleResult:
    """The rows' answers as a :class:`RuleResult` of ``shape``."""
    speed, feasible, holds = zip(*answers, strict=True) if answers else ((), (), ())
    return RuleResult(
        holds=np.array(holds, dtype=np.bool_).reshape(shape),
        speed_mps=np.array(speed, dtype=np.float64).reshape(shape),
        feasible=np.array(feasible, dtype=np.bool_).reshape(shape),
    )


def boundary(
    g: Callable[[float], float], lo: float, hi: float, *, increasing: bool
) -> tuple[float, bool]:
    """Edge of {v in [lo, hi] : g(v) >= 0} for monotone g, by bisection: (speed, feasible).

    For increasing g the smallest such v, for decreasing g the largest. ``feasible`` is
    False where the set is empty (the speed is then the end of the range closest to
    feasibility).
    """
    inner, outer = (hi, lo) if increasing else (lo, hi)
    feasible = g(inner) >= 0.0
    if g(outer) >= 0.0:
        return outer, feasible
    a, b = lo, hi
    for _ in range(_BISECT_ITERATIONS):
        mid = 0.5 * (a + b)
        if (g(mid) >= 0.0) == increasing:
            b = mid
        else:
            a = mid
    return ((b if increasing else a) if feasible else inner), feasible


def _sqrt(x: float) -> float:
    return math.sqrt(x) if x >= 0.0 else math.nan


# --------------------------------------------------------------------------
# The two closed forms: the ego as Lemma 1's front car, and as its rear car
# --------------------------------------------------------------------------


def min_speed_ahead(
    ego: tuple[float, float], rear: tuple[float, float], half_m: float, rp: RssParams,
    ep: RssParams, h_s: float, v_max_mps: float,
) -> Answer:  # fmt: skip
    """Smallest ego speed v in [0, v_max] with ``X + v h - D_long(v_r, v) >= x_r``, the ego
    as the *front* car of Lemma 1; ``ego`` and ``rear`` are (position, speed), ``half_m``
    the half-lengths (``holds``: the condition at the ego's speed).

    With ``K0`` the rear car's reach (:func:`~sumo_erss.safety.rss.rear_reach_m`) the
    kinematic part is ``K0 - v^2 / (2 B_ego)``, zero at ``v_k = sqrt(2 B_ego K0)``; below
    ``v_k`` the condition is a quadratic in v, above it linear.
    """
    (x_e, v_e), (x_r, v_r) = ego, rear
    rho, a, b, big_b = rp.total_delay_s, rp.accel_max_mps2, rp.brake_min_mps2, ep.brake_max_mps2
    u = v_r + a * rho
    k0 = v_r * rho + 0.5 * a * rho * rho + u * u / (2.0 * b)
    c = x_e - x_r - half_m
    v_k = _sqrt(2.0 * big_b * max(k0, 0.0))

    def g(v: float) -> float:
        return c + v * h_s - max(k0 - v * v / (2.0 * big_b), 0.0)

    if g(0.0) >= 0.0:
        root = 0.0
    elif c + v_k * h_s >= 0.0:
        root = big_b * (-h_s + _sqrt(h_s * h_s - 2.0 * (c - k0) / big_b))
    else:
        root = -c / h_s if h_s > 0.0 else math.inf
    root = max(root, 0.0)
    ok = root <= v_max_mps
    return (root if ok else v_max_mps), ok, g(v_e) >= 0.0


def max_speed_behind_one(
    ego: tuple[float, float], front: tuple[float, float], half_m: float, ep: RssParams,
    fp: RssParams, h_s: float, v_max_mps: float,
) -> Answer:  # fmt: skip
    """Largest ego speed v in [0, v_max] with ``X + v h + D_long(v, v_f) <= X_f + v_f h``,
    the ego as the *rear* car of Lemma 1; ``ego`` and ``front`` are (position, speed),
    ``half_m`` the half-lengths.

    With ``u = v + a rho`` the kinematic part is ``u^2 / (2 b) + u rho - a rho^2 / 2 -
    v_f^2 / (2 B_f)``, zero at ``u_k``; above ``v_k = u_k - a rho`` the condition is a
    quadratic in u, below it linear.
    """
    (x_e, v_e), (x_f, v_f) = ego, front
    rho, a, b, big_b = ep.total_delay_s, ep.accel_max_mps2, ep.brake_min_mps2, fp.brake_max_mps2
    q = v_f * v_f / (2.0 * big_b)
    c = x_f + v_f * h_s - x_e - half_m

    def g(v: float) -> float:
        u = v + a * rho
        kin = v * rho + 0.5 * a * rho * rho + u * u / (2.0 * b) - q
        return c - v * h_s - max(kin, 0.0)

    if not g(0.0) >= 0.0:
        return 0.0, False, g(v_e) >= 0.0
    u_k = b * (-rho + _sqrt(rho * rho + 2.0 * (0.5 * a * rho * rho + q) / b))
    v_b = max(u_k - a * rho, 0.0)
    if g(v_b) >= 0.0:
        r = c + a * rho * h_s + 0.5 * a * rho * rho + q
        root = b * (-(rho + h_s) + _sqrt((rho + h_s) * (rho + h_s) + 2.0 * r / b)) - a * rho
    else:
        root = c / h_s if h_s > 0.0 else v_b
    return min(max(root, 0.0), v_max_mps), True, g(v_e) >= 0.0


# --------------------------------------------------------------------------
# Definition 1: merging in non-cooperative driving
# --------------------------------------------------------------------------


def merge_ahead_noncoop(
    ego: LongState, rear: LongState, rho_lc_s: float, v_max_mps: float = SPEED_CAP_MPS
) -> RuleResult:
    """Definition 1.1 (`ineq_1`): the ego merges ahead of the main-lane vehicle ``rear``.

    ``X_o + v_o rho_lc/2 + a_o rho_lc^2/8 <= X + v_e* rho_lc/2 - D_long(v_o', v_e*)``
    over [T_LC^dec, T_LC^dec + rho_lc/2], with ``v_o' = v_o + a_o rho_lc/2``.
    The left side is increasing in v_e*, so ``speed_mps`` is the *minimum*
    ego speed (threshold) in [0, v_max]; infeasible when even v_max fails.
    Solved in closed form (the condition is piecewise quadratic in v_e*).
    """
    check_time("rho_lc_s", rho_lc_s)
    h = 0.5 * rho_lc_s
    rp, ep = rear.params, ego.params
    a_o = rp.accel_max_mps2
    shape, (xe, ve, le, xr, vr, lr) = rows(
        ego.x_m, ego.v_mps, ego.lengths_m, rear.x_m, rear.v_mps, rear.lengths_m
    )
    shift = a_o * rho_lc_s * rho_lc_s / 8.0
    answers = [
        min_speed_ahead(
            (x_e, v_e),
            (x_r + v_r * h + shift, v_r + a_o * h),
            0.5 * (l_r + l_e),
            rp,
            ep,
            h,
            v_max_mps,
        )
        for x_e, v_e, l_e, x_r, v_r, l_r in zip(xe, ve, le, xr, vr, lr, strict=True)
    ]
    return result(shape, answers)


def max_speed_behind(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> RuleResult:
    """Largest v with ``X + v h + D_long(v, v_f) <= X_f + v_f h`` (``ineq_2`` form)."""
    check_time("horizon_s", horizon_s)
    ep, fp = ego.params, front.params
    shape, (xe, ve, le, xf, vf, lf) = rows(
        ego.x_m, ego.v_mps, ego.lengths_m, front.x_m, front.v_mps, front.lengths_m
    )
    answers = [
        max_speed_behind_one(
            (x_e, v_e), (x_f, v_f), 0.5 * (l_e + l_f), ep, fp, horizon_s, v_max_mps
        )
        for x_e, v_e, l_e, x_f, v_f, l_f in zip(xe, ve, le, xf, vf, lf, strict=True)
    ]
    return result(shape, answers)


def merge_behind_noncoop(
    ego: LongState, front: LongState, rho_lc_s: float, v_max_mps: float = SPEED_CAP_MPS
) -> RuleResult:
    """Definition 1.2 (`ineq_2`): the ego merges behind the main-lane vehicle ``front``.

    ``X + v_e* rho_lc <= X_o + v_o rho_lc - D_long(v_e*, v_o)``; the left side
    grows with v_e*, so ``speed_mps`` is the *maximum* ego speed in
    [0, v_max]; infeasible when even standstill fails.
    """
    return max_speed_behind(ego, front, rho_lc_s, v_max_mps)


# --------------------------------------------------------------------------
# Definition 3: static, closely spaced obstacles
# --------------------------------------------------------------------------


def static_obstacles_max_speed(
    ego: LongState, first: LongState, second: LongState, v_max_mps: float = SPEED_CAP_MPS
) -> RuleResult:
    """Definition 3 (`ineq_5`): ``D_long^{j+1} <= (X_o^{j+1} - X_o^j) / 2``.

    D_long^{j+1} is Lemma 1 with the ego behind the (stopped) second
    obstacle. ``speed_mps`` is the largest ego speed that satisfies it;
    infeasible when the gap is too small even at standstill.
    """
    ep, sp = ego.params, second.params
    shape, (ve, le, x1, x2, l2) = rows(
        ego.v_mps, ego.lengths_m, first.x_m, second.x_m, second.lengths_m
    )
    answers: list[Answer] = []
    for v_e, l_e, x_1, x_2, l_2 in zip(ve, le, x1, x2, l2, strict=True):
        half_gap = 0.5 * (x_2 - x_1)

        def g(v: float, half_gap: float = half_gap, l_e: float = l_e, l_2: float = l_2) -> float:
            return half_gap - d_long_m(v, 0.0, ep, sp, l_e, l_2)

        speed, ok = boundary(g, 0.0, v_max_mps, increasing=False)
        answers.append((speed, ok, g(v_e) >= 0.0))
    return result(shape, answers)


# --------------------------------------------------------------------------
# Definition 4: emergency avoidance, non-cooperative
# --------------------------------------------------------------------------


def max_following_speed(
    ego: LongState, front: LongState, v_max_mps: float = SPEED_CAP_MPS
) -> RuleResult:
    """RSS rule 1 (Lemma 1) now: the largest ego speed with ``X_f - X >= D_long(v, v_f)``.

    The proper response of a rear vehicle: above this speed it must brake
    (at least a_brake^min). Infeasible when the gap is unsafe even at
    standstill.
    """
    return max_speed_behind(ego, front, 0.0, v_max_mps)
