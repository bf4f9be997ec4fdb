"""The observation: a ``V x F`` kinematics array of the ego and its nearest vehicles in
the ego's lane frame, and the road features (docs/gym.md, "Observation").

Features (``FEATURES``), in the lane coordinates of the merge's reference line (s along
the road, d to the left, from the target lane's centre):

==============  ======  =========================================================
``presence``    1       1 for a vehicle, 0 for an empty row
``s``           m       along the road; the ego's row 0, the others' relative to it
``d``           m       across the road; the ego's its offset, the others' relative
``v_s``         m/s     speed along the road (the others' relative to the ego's)
``v_d``         m/s     speed across the road, to the left (relative, as ``v_s``)
``heading``     rad     yaw relative to the road (each vehicle's own)
==============  ======  =========================================================

Row 0 is the ego, rows 1.. the nearest others (by distance in (s, d)) within
``sim.observe_radius_m``, empty rows last. ``road`` is ``[lane_end_m, lane]``: how far
the acceleration lane's end is ahead of the ego's centre (m, negative past it) and the
ego's lane index (-1 the acceleration lane, 0 the target lane, 1.. further left). With
``normalize`` every value is divided by its scale (``SCALES``) and clipped to [-1, 1].
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from sumo_erss.planning.base import EgoObs, ObjectObs
from sumo_erss.road.merge import MergeGeometry

FEATURES = ("presence", "s", "d", "v_s", "v_d", "heading")
#: the normalisation's scale of each feature (presence, s m, d m, v m/s, v m/s, rad)
SCALES = np.array([1.0, 100.0, 10.0, 40.0, 10.0, math.pi / 4.0])
#: ... and of the road features (lane_end m, lane)
ROAD_SCALES = np.array([500.0, 4.0])

FloatObs = NDArray[np.float32]


def _kinematics(speed_mps: float, heading_rad: float) -> tuple[float, float]:
    return speed_mps * math.cos(heading_rad), speed_mps * math.sin(heading_rad)


def observe(
    ego: EgoObs,
    objects: tuple[ObjectObs, ...],
    geometry: MergeGeometry,
    rows: int,
    radius_m: float,
    normalize: bool,
) -> dict[str, FloatObs]:
    """The observation of one step."""
    out = np.zeros((rows, len(FEATURES)), dtype=np.float64)
    psi = ego.heading_error_rad
    ego_vd = ego.speed_mps * math.tan(psi)
    out[0] = (1.0, 0.0, ego.d_m, ego.speed_mps, ego_vd, psi)
    near = [o for o in objects if math.hypot(o.s_m - ego.s_m, o.d_m - ego.d_m) <= radius_m]
    near.sort(key=lambda o: (math.hypot(o.s_m - ego.s_m, o.d_m - ego.d_m), o.id))
    for i, o in enumerate(near[: rows - 1], start=1):
        vs, vd = _kinematics(o.speed_mps, o.heading_error_rad)
        out[i] = (
            1.0,
            o.s_m - ego.s_m,
            o.d_m - ego.d_m,
            vs - ego.speed_mps,
            vd - ego_vd,
            o.heading_error_rad,
        )
    road = np.array([geometry.merge_end_s_m - ego.s_m, float(ego.lane)])
    if normalize:
        out = np.clip(out / SCALES, -1.0, 1.0)
        road = np.clip(road / ROAD_SCALES, -1.0, 1.0)
    return {"vehicles": out.astype(np.float32), "road": road.astype(np.float32)}
