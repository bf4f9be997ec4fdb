"""eRSS rules of the paper, Definitions 1-5, as pure vectorised functions.

Every rule takes the longitudinal states it needs and returns a
:class:`RuleResult`: whether the paper's inequality holds *now* (at the
vehicles' current speeds), the speed the rule implies (the ego's threshold
speed v_e*, or a connected vehicle's cooperative target speed v_o* / v_p*),
and whether such a speed exists within the stated acceleration limits.

Positions are arc lengths s along a common reference line (m, increasing in
the driving direction), speeds m/s, times s. Equations are named by their
LaTeX labels (``ineq_1`` ... ``ineq_13``).

Only the forms the planner runs are here (``planning/eramp/``); the others are the same
functions with other vehicles:

* ``ineq_6`` / ``ineq_7`` / ``ineq_8`` (Definition 4) are ``ineq_1`` / ``ineq_2`` against
  the platoon members and the swerved c_fv as target-lane vehicles
  (:func:`merge_ahead_noncoop`, :func:`merge_behind_noncoop` in the gap search);
* ``ineq_3`` / ``ineq_9`` are :func:`coop_brake_target_at_cp` (``ineq_9``: with the CTG
  spacing of :func:`ctg_spacing_m` as ``extra_m``);
* ``ineq_4`` / ``ineq_11`` / ``ineq_12`` are :func:`merge_behind_coop` (the last two with
  the CTG spacing as ``extra_m``);
* ``ineq_5`` is :func:`static_obstacles_max_speed`, ``ineq_13``
  :func:`emergency_swerve_ahead_coop`.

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
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_erss.safety.params import RssParams, VehicleSize
from sumo_erss.safety.rss import FloatArray, safe_longitudinal_distance

BoolArray = NDArray[np.bool_]

_BISECT_ITERATIONS = 42
SPEED_CAP_MPS = 100.0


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


def check_time(name: str, value: float) -> None:
    if not np.isfinite(value) or value < 0.0:
        raise ValueError(f"{name}: must be a finite time >= 0 s, got {value!r}")


def d_long(v_rear: ArrayLike, v_front: ArrayLike, rear: LongState, front: LongState) -> FloatArray:
    return safe_longitudinal_distance(
        v_rear, v_front, rear.params, front.params, rear.length, front.length
    )


def boundary(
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
    if lo_a.ndim == 0 and hi_a.ndim == 0 and np.ndim(g(lo_a)) == 0:
        # one speed range and a g of one vehicle (g may close over arrays: then the
        # vectorised bisection below)
        return _boundary_scalar(g, float(lo_a), float(hi_a), increasing)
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


def _boundary_scalar(
    g: Callable[[FloatArray], FloatArray], lo: float, hi: float, increasing: bool
) -> tuple[FloatArray, BoolArray]:
    """:func:`boundary` for one speed range: the same bisection in Python floats (the same
    IEEE arithmetic, so the same result), without numpy's per-call cost on 0-d arrays."""
    speed, feasible = boundary_float(
        lambda v: float(g(cast(FloatArray, np.float64(v)))), lo, hi, increasing=increasing
    )
    return np.asarray(speed, dtype=np.float64), np.asarray(feasible, dtype=np.bool_)


def boundary_float(
    g: Callable[[float], float], lo: float, hi: float, *, increasing: bool
) -> tuple[float, bool]:
    """:func:`boundary` for a g of one Python float: (speed, feasible)."""
    inner, outer = (hi, lo) if increasing else (lo, hi)
    feasible = g(inner) >= 0.0
    already = g(outer) >= 0.0
    a, b = lo, hi
    for _ in range(_BISECT_ITERATIONS):
        mid = 0.5 * (a + b)
        if g(mid) >= 0.0:
            if increasing:
                b = mid
            else:
                a = mid
        elif increasing:
            a = mid
        else:
            b = mid
    edge = b if increasing else a
    speed = outer if already else (edge if feasible else inner)
    return speed, feasible


def d_long_float(
    v_rear: float, v_front: float, rear: RssParams, front: RssParams, half_m: float
) -> float:
    """:func:`d_long` of one pair in Python floats, bit for bit what the numpy path gives
    the rules' scalar callers: there the rear's speed after rho is a numpy scalar, squared
    by ``pow`` (as Python's ``**``), and the front's a 0-d array, squared as ``x * x``."""
    rho = rear.total_delay_s
    a = rear.accel_max_mps2
    v_after = v_rear + a * rho
    kin = (
        v_rear * rho
        + 0.5 * a * rho**2
        + v_after**2 / (2.0 * rear.brake_min_mps2)
        - v_front * v_front / (2.0 * front.brake_max_mps2)
    )
    return half_m + max(kin, 0.0)


#: the float paths square with Python's ``**``, which raises where numpy overflows to
#: inf: beyond these (no road vehicle) the numpy paths run
_FLOAT_PATH_MAX_SPEED_MPS = 1e6
_FLOAT_PATH_MAX_POS_M = 1e12


def is_scalar_pair(*states: LongState) -> bool:
    """Every state is one vehicle with its own RssParams (the planner's usual case), at
    speeds and positions the float paths take."""
    return all(
        np.ndim(st.x_m) == 0
        and np.ndim(st.v_mps) == 0
        and (st.length_m is None or np.ndim(st.length_m) == 0)
        and isinstance(st.params, RssParams)
        and abs(float(st.v_mps)) <= _FLOAT_PATH_MAX_SPEED_MPS  # type: ignore[arg-type]
        and abs(float(st.x_m)) <= _FLOAT_PATH_MAX_POS_M  # type: ignore[arg-type]
        for st in states
    )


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
    if is_scalar_pair(ego, rear) and np.ndim(x_rear_m) == 0 and np.ndim(v_rear_mps) == 0:
        return _min_front_speed_float(
            ego, float(x_rear_m), float(v_rear_mps), rear, horizon_s, v_max_mps
        )
    if _few_rows(ego, rear, x_rear_m, v_rear_mps):
        return _min_front_speed_rows(ego, x_rear_m, v_rear_mps, rear, horizon_s, v_max_mps)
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


#: up to this many other vehicles a rule runs per vehicle in Python floats (numpy's cost
#: per call exceeds the arithmetic on a few elements); more go through numpy
_ROWS_MAX = 16


def _few_rows(ego: LongState, other: LongState, x_m: ArrayLike, v_mps: ArrayLike) -> bool:
    """One ego against a column of a few vehicles (1-D positions and speeds, the lengths
    per vehicle or one size), all with RssParams, at speeds the float paths take."""
    xs, vs = np.asarray(x_m), np.asarray(v_mps)
    if not (xs.ndim == 1 and xs.shape == vs.shape and 0 < xs.size <= _ROWS_MAX):
        return False
    if other.length_m is not None and np.shape(other.length_m) not in ((), xs.shape):
        return False
    return (
        is_scalar_pair(ego)
        and isinstance(other.params, RssParams)
        and bool(np.all(np.abs(vs) <= _FLOAT_PATH_MAX_SPEED_MPS))
        and bool(np.all(np.abs(xs) <= _FLOAT_PATH_MAX_POS_M))
    )


def _rows(values: ArrayLike, n: int) -> list[float]:
    return np.broadcast_to(np.asarray(values, dtype=np.float64), (n,)).tolist()  # type: ignore[no-any-return]


def _results(
    speed: object, feasible: object, now: object
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """The float paths' answers (one value each, or a list per vehicle) as the numpy
    paths' arrays."""
    return (
        np.array(speed, dtype=np.float64),
        np.array(feasible, dtype=np.bool_),
        np.array(now, dtype=np.float64),
    )


def _min_front_one(
    ego: tuple[float, float, float],
    rear: tuple[float, float, float],
    rp: RssParams,
    ep: RssParams,
    h: float,
    v_max_mps: float,
    pow_square: bool,
) -> tuple[float, bool, float]:
    """:func:`_min_front_speed` for one rear vehicle in Python floats: ``ego`` and
    ``rear`` are (x, v, length). The rear's speed after rho squares by ``pow`` where the
    numpy path held it as a numpy scalar (``pow_square``), as ``x * x`` where it was an
    array element; the results are then the numpy path's bit for bit."""
    (x_e, v_e, l_e), (x_r, v_r, l_r) = ego, rear
    rho, a, b, big_b = rp.total_delay_s, rp.accel_max_mps2, rp.brake_min_mps2, ep.brake_max_mps2
    half = 0.5 * (l_r + l_e)
    u = v_r + a * rho
    k0 = v_r * rho + 0.5 * a * rho**2 + (u**2 if pow_square else u * u) / (2.0 * b)
    c = x_e - x_r - half
    v_k = _sqrt(2.0 * big_b * max(k0, 0.0))

    def g(v: float) -> float:
        return c + v * h - max(k0 - v * v / (2.0 * big_b), 0.0)

    quad = big_b * (-h + _sqrt(h * h - 2.0 * (c - k0) / big_b))
    lin = -c / h if h > 0.0 else math.inf
    root = 0.0 if g(0.0) >= 0.0 else (quad if c + v_k * h >= 0.0 else lin)
    root = max(root, 0.0)
    ok = root <= v_max_mps
    return (root if ok else v_max_mps), ok, g(v_e)


def _max_rear_one(
    ego: tuple[float, float, float],
    front: tuple[float, float, float],
    ep: RssParams,
    fp: RssParams,
    h: float,
    v_max_mps: float,
    pow_square: bool,
) -> tuple[float, bool, float]:
    """:func:`_max_rear_speed` for one front vehicle in Python floats: ``ego`` and
    ``front`` are (x, v, length); ``pow_square`` as in :func:`_min_front_one`, for the
    ego's speed after rho."""
    (x_e, v_e, l_e), (x_f, v_f, l_f) = ego, front
    rho, a, b, big_b = ep.total_delay_s, ep.accel_max_mps2, ep.brake_min_mps2, fp.brake_max_mps2
    half = 0.5 * (l_e + l_f)
    q = v_f * v_f / (2.0 * big_b)
    c = x_f + v_f * h - x_e - half

    def g(v: float) -> float:
        u = v + a * rho
        kin = v * rho + 0.5 * a * rho**2 + (u**2 if pow_square else u * u) / (2.0 * b) - q
        return c - v * h - max(kin, 0.0)

    u_k = b * (-rho + _sqrt(rho**2 + 2.0 * (0.5 * a * rho**2 + q) / b))
    v_b = max(u_k - a * rho, 0.0)
    r = c + a * rho * h + 0.5 * a * rho**2 + q
    quad = b * (-(rho + h) + _sqrt((rho + h) ** 2 + 2.0 * r / b)) - a * rho
    lin = c / h if h > 0.0 else (v_b if c >= 0.0 else -math.inf)
    root = quad if g(v_b) >= 0.0 else lin
    ok = g(0.0) >= 0.0
    return (min(max(root, 0.0), v_max_mps) if ok else 0.0), ok, g(v_e)


def _ego_row(ego: LongState) -> tuple[float, float, float]:
    return float(ego.x_m), float(ego.v_mps), float(ego.length)  # type: ignore[arg-type]


def _min_front_speed_rows(
    ego: LongState,
    x_rear_m: ArrayLike,
    v_rear_mps: ArrayLike,
    rear: LongState,
    horizon_s: float,
    v_max_mps: float,
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """:func:`_min_front_speed` against a column of rear vehicles, element by element in
    Python floats, bit for bit the numpy path: there every speed is an array element, so
    it squares as ``x * x`` (tests/test_erss_fast_paths.py)."""
    n = int(np.size(x_rear_m))
    rows = zip(_rows(x_rear_m, n), _rows(v_rear_mps, n), _rows(rear.length, n), strict=True)
    e = _ego_row(ego)
    v_max = float(v_max_mps)
    out = [_min_front_one(e, r, rear.params, ego.params, horizon_s, v_max, False) for r in rows]
    return _results(*zip(*out, strict=True))


def _max_rear_speed_rows(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """:func:`_max_rear_speed` against a column of front vehicles, element by element in
    Python floats, bit for bit the numpy path (array elements square as ``x * x``)."""
    n = int(np.size(front.x_m))
    rows = zip(_rows(front.x_m, n), _rows(front.v_mps, n), _rows(front.length, n), strict=True)
    e = _ego_row(ego)
    v_max = float(v_max_mps)
    out = [_max_rear_one(e, f, ego.params, front.params, horizon_s, v_max, False) for f in rows]
    return _results(*zip(*out, strict=True))


def _min_front_speed_float(
    ego: LongState,
    x_rear_m: float,
    v_rear_mps: float,
    rear: LongState,
    horizon_s: float,
    v_max_mps: float,
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """:func:`_min_front_speed` for one ego and one rear vehicle in Python floats, bit for
    bit the numpy path (tests/test_erss_fast_paths.py). ``v_rear_mps`` is squared with
    ``**`` (``pow``), as the numpy path squares the numpy scalar its callers pass; a caller
    passing a 0-d array there would have numpy square it as ``x * x``."""
    r = (x_rear_m, v_rear_mps, float(rear.length))
    one = _min_front_one(_ego_row(ego), r, rear.params, ego.params, horizon_s, v_max_mps, True)
    return _results(*one)


def _max_rear_speed(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """Largest ego speed v in [0, v_max] with ``X + v h + D_long(v, v_f) <= X_f + v_f h``.

    The ego is the *rear* car of Lemma 1. With ``u = v + a rho`` the kinematic
    part is ``u^2 / (2 b) + u rho - a rho^2 / 2 - v_f^2 / (2 B_f)``, zero at
    ``u_k``; above ``v_k = u_k - a rho`` the condition is a quadratic in u, below
    it linear. Returns ``(speed, feasible, g(v_ego))`` (closed form).
    """
    if is_scalar_pair(ego, front):
        return _max_rear_speed_float(ego, front, horizon_s, v_max_mps)
    if _few_rows(ego, front, front.x_m, front.v_mps):
        return _max_rear_speed_rows(ego, front, horizon_s, v_max_mps)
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


def _sqrt(x: float) -> float:
    return math.sqrt(x) if x >= 0.0 else math.nan


def _max_rear_speed_float(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> tuple[FloatArray, BoolArray, FloatArray]:
    """:func:`_max_rear_speed` for one ego and one front vehicle in Python floats, bit for
    bit the numpy path (tests/test_erss_fast_paths.py)."""
    one = _max_rear_one(
        _ego_row(ego), _ego_row(front), ego.params, front.params, horizon_s, v_max_mps, True
    )
    return _results(*one)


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
    a_o = rear.params.accel_max_mps2
    rear_pos = rear.x + rear.v * h + a_o * rho_lc_s**2 / 8.0
    v_rear_worst = rear.v + a_o * h
    speed, feasible, now = _min_front_speed(ego, rear_pos, v_rear_worst, rear, h, v_max_mps)
    return RuleResult(holds=np.asarray(now >= 0.0), speed_mps=speed, feasible=feasible)


def max_speed_behind(
    ego: LongState, front: LongState, horizon_s: float, v_max_mps: float
) -> RuleResult:
    """Largest v with ``X + v h + D_long(v, v_f) <= X_f + v_f h`` (``ineq_2`` form)."""
    check_time("horizon_s", horizon_s)
    speed, feasible, now = _max_rear_speed(ego, front, horizon_s, v_max_mps)
    return RuleResult(holds=np.asarray(now >= 0.0), speed_mps=speed, feasible=feasible)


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
    half_gap = 0.5 * (second.x - first.x)
    zero = np.zeros_like(second.v)

    def g(v: FloatArray) -> FloatArray:
        out: FloatArray = half_gap - d_long(v, zero, ego, second)
        return out

    speed, feasible = boundary(g, 0.0, v_max_mps, increasing=False)
    holds = np.asarray(g(np.broadcast_to(ego.v, speed.shape).astype(np.float64)) >= 0.0)
    return RuleResult(holds=holds, speed_mps=speed, feasible=feasible)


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
