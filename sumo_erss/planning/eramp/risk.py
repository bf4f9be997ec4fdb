"""The running risk check of eRAMP: the RSS-shaped potential field (erratum 3, docs/errata.md)
sampled along a planned lateral path at constant speeds. A change is not started while the
path enters any vehicle's RSS ellipse (field > eps) and is revoked before the ego crosses
the marking once the field exceeds ``risk_factor * eps``.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_erss.planning.base import EgoObs, ObjectObs
from sumo_erss.planning.eramp.frame import MergeFrame
from sumo_erss.planning.fields import FieldParams, FloatArray, obstacle_potential_unrotated
from sumo_erss.planning.paths import LaneKeepPath, LateralPath, SigmoidPath
from sumo_erss.planning.sigmoid import Sigmoid
from sumo_erss.road.merge import MERGE_LANE
from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance

_RISK_SAMPLE_S = 0.2  # the risk check's time step along the path, s


def _sample(path: LateralPath, s_m: FloatArray) -> tuple[FloatArray, FloatArray]:
    """d(s) and dd/ds of a path at the points ``s_m`` (same shape), vectorised for the
    planner's own path types."""
    if isinstance(path, SigmoidPath):
        return path.sigmoid.lateral(s_m), path.sigmoid.slope(s_m)
    if isinstance(path, LaneKeepPath):
        return np.full_like(s_m, path.d_m), np.zeros_like(s_m)
    d = np.vectorize(path.d, otypes=[np.float64])(s_m)
    return d, np.vectorize(path.dd_ds, otypes=[np.float64])(s_m)


class RiskCheck:
    """The potential field along a path (``fields``: its parameters, eps among them)."""

    def __init__(self, frame: MergeFrame, fields: FieldParams) -> None:
        self.frame = frame
        self.fields = fields

    def _in_view(self, ego: EgoObs, objects: tuple[ObjectObs, ...]) -> list[ObjectObs]:
        """The vehicles the field is built from.

        Vehicles ahead in the ego's own lane are left to RSS rule 1 (the speed
        target always respects them): the ego is leaving that lane, and a field
        around a stopped obstacle just ahead would otherwise forbid every escape.
        Vehicles behind the ego in the lane it is leaving are left out too: by
        RSS responsibility the follower keeps its distance to the vehicle ahead in
        its lane (the ego does not cut in front of it), and a fast follower on the
        acceleration lane would otherwise forbid every merge ahead of it.
        """
        return [
            o
            for o in objects
            if abs(o.s_m - ego.s_m) < self.frame.ctx.config.sensor_range_m
            and not (o.lane == ego.lane and o.s_m > ego.s_m)
            and not (o.lane == MERGE_LANE and ego.lane == MERGE_LANE and o.s_m < ego.s_m)
        ]

    def risk(
        self,
        path: LateralPath,
        ego: EgoObs,
        speed: float,
        objects: tuple[ObjectObs, ...],
        horizon_s: float,
    ) -> float:
        """Max obstacle potential along the path over the horizon (constant speeds)."""
        return self.evaluate(path, ego, speed, objects, horizon_s)[0]

    def evaluate(
        self,
        path: LateralPath,
        ego: EgoObs,
        speed: float,
        objects: tuple[ObjectObs, ...],
        horizon_s: float,
    ) -> tuple[float, bool]:
        """:meth:`risk`, and whether the path, at constant speeds, puts the ego into an
        RSS-dangerous situation with some vehicle: at a sample both longitudinally (Lemma
        1, whichever is behind) and laterally (Lemma 2, the path's lateral speed) unsafe.
        The field's ellipses lie inside that rectangle, so a path outside every ellipse
        can still cross its corners (a car just ahead in the target lane pulling away, one
        closing from behind): a lane change started there is the ego's cut-in by RSS
        (docs/responsibility.md)."""
        obs = self._in_view(ego, objects)
        if not obs or horizon_s <= 0.0:
            return 0.0, False
        # samples <= 0.2 s apart (16 at least, 150 at most): a fast vehicle passing a slow
        # ego must not slip between two samples
        n = min(max(math.ceil(horizon_s / _RISK_SAMPLE_S) + 1, 16), 150)
        tau = np.linspace(0.0, horizon_s, n)[:, None]  # (k, 1)
        s_e = ego.s_m + speed * tau
        d_e, slope = _sample(path, s_e)  # (k, 1) each
        rss_p = self.frame.ctx.rss
        v_o = np.array([max(o.speed_mps, 0.0) for o in obs])
        lengths = np.array([o.length_m for o in obs])
        widths = np.array([o.width_m for o in obs])
        ego_len = self.frame.ego_size.length_m
        d_o = np.array([o.d_m for o in obs])
        d_e_rel, toward, ego_w = self._lateral_view(d_e, slope * speed, np.arctan(slope), d_o)
        d_lat = safe_lateral_distance(toward, 0.0, rss_p, rss_p, ego_w, widths)
        d_behind = safe_longitudinal_distance(speed, v_o, rss_p, rss_p, ego_len, lengths)
        d_ahead = safe_longitudinal_distance(v_o, speed, rss_p, rss_p, lengths, ego_len)
        s_o = np.array([o.s_m for o in obs])
        # the ego at time tau seen against each obstacle predicted to tau (shift by -v_o tau)
        x_rel = s_e - v_o[None, :] * tau
        y_rel = np.broadcast_to(d_e_rel, x_rel.shape)
        p = obstacle_potential_unrotated(
            x_rel, y_rel, (s_o, d_o), (d_behind, d_ahead), d_lat, self.fields
        )
        positive = (d_behind > 0.0).all() and (d_ahead > 0.0).all() and (d_lat > 0.0).all()
        if not (positive and np.isfinite(p).all()):  # (a NaN would read as no risk)
            raise ValueError("RiskCheck: the RSS distances or the field are not finite and > 0")
        gap = s_o[None, :] - x_rel  # obstacle centre - ego's, m
        lon_unsafe = np.where(gap >= 0.0, gap < d_behind[None, :], -gap < d_ahead[None, :])
        lat_unsafe = np.abs(y_rel - d_o[None, :]) < d_lat
        return float(np.max(p)), bool(np.any(lon_unsafe & lat_unsafe))

    def _lateral_view(
        self, d_e: FloatArray, v_lat: FloatArray, psi: FloatArray, d_o: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Per sample and obstacle (k, m): the ego's d as seen by Lemma 2, its lateral speed
        toward the obstacle, and its lateral extent.

        Lemma 2 uses the ego's lateral speed at each sample, signed toward each obstacle;
        the obstacles are assumed to hold their lanes. The yawed ego's corners reach
        (L |sin psi| + W cos psi) / 2 from its centre (a steep re-merge from standstill
        yaws ~0.3 rad: +0.7 m at the front).

        A vehicle beyond the path's lateral envelope by half a lane or more (e.g. in the
        lane beyond the target lane) is never approached past that envelope: the path
        itself brakes the ego's lateral motion to zero at the envelope edge (its own plan,
        not a worst case), so Lemma 2 is taken from the edge with no lateral speed toward
        that vehicle. Without this, RSS's worst-case lateral response (accelerate for rho,
        then brake at lat_brake_min) with the ego's peak lateral speed asks ~5 m of a car
        3.5 m beyond the target lane centre, and fast cars there revoke merges.
        """
        size = self.frame.ego_size
        ego_w = size.length_m * np.abs(np.sin(psi)) + size.width_m * np.cos(psi)
        toward = np.where(d_o[None, :] >= d_e, v_lat, -v_lat)  # (k, m)
        d_hi, d_lo = float(np.max(d_e)), float(np.min(d_e))
        half_lane = 0.5 * self.frame.ctx.geometry.lane_width_m
        beyond_hi = d_o >= d_hi + half_lane
        beyond_lo = d_o <= d_lo - half_lane
        beyond = (beyond_hi | beyond_lo)[None, :]
        edge = np.where(beyond_hi, d_hi, d_lo)[None, :]
        toward = np.where(beyond, 0.0, toward)
        d_e_rel = np.where(beyond, edge, d_e)  # the ego's d, or the envelope edge
        # (from the envelope edge, where the path runs straight again, the plain width)
        ego_w = np.where(beyond, size.width_m, ego_w)
        return d_e_rel, toward, ego_w

    def too_risky(
        self,
        path: LateralPath,
        ego: EgoObs,
        speed: float,
        objects: tuple[ObjectObs, ...],
        horizon_s: float,
    ) -> bool:
        """The risk check before committing: the path enters some vehicle's RSS ellipse
        (field > eps) or an RSS-dangerous situation (:meth:`evaluate`). Revoking
        needs risk_factor * eps, so the two never chatter."""
        risk, danger = self.evaluate(path, ego, speed, objects, horizon_s)
        return danger or risk > self.fields.eps

    def sigmoid_risk(
        self, sig: Sigmoid, ego: EgoObs, speed: float, objects: tuple[ObjectObs, ...]
    ) -> float:
        """:meth:`risk` of the sigmoid over its whole length at ``speed``."""
        return self.risk(
            SigmoidPath(sig), ego, speed, objects, (sig.end_m - ego.s_m) / max(speed, 1e-6)
        )
