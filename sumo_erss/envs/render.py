"""``render_mode="rgb_array"``: a top view of the road around the ego, straightened along
the merge's reference line (s to the right, d up), drawn with numpy alone.

The ego is green, the vehicles the scenario commands (the platoon) blue, SUMO's traffic
grey; the acceleration lane is the lowest lane, ending where the lane ends.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from sumo_erss.road.merge import MergeGeometry
from sumo_erss.sim.step import StepState

WIDTH_PX = 600
HEIGHT_PX = 150
VIEW_M = 200.0  # the view's length along the road, the ego at its first third
_ROAD = (60, 60, 60)
_MARKING = (230, 230, 230)
_GRASS = (40, 110, 40)
_EGO = (40, 200, 60)
_PLATOON = (60, 110, 230)
_OTHER = (190, 190, 190)

Image = NDArray[np.uint8]


def _fill(
    img: Image,
    s0: float,
    s1: float,
    d0: float,
    d1: float,
    frame: tuple[float, float, float],
    colour: tuple[int, int, int],
) -> None:
    """Fill the rectangle [s0, s1] x [d0, d1] (m) of the view."""
    s_left, d_low, px_per_m = frame
    x0 = int(np.clip((s0 - s_left) * px_per_m, 0, WIDTH_PX))
    x1 = int(np.clip((s1 - s_left) * px_per_m, 0, WIDTH_PX))
    y0 = int(np.clip(HEIGHT_PX - (d1 - d_low) * px_per_m, 0, HEIGHT_PX))
    y1 = int(np.clip(HEIGHT_PX - (d0 - d_low) * px_per_m, 0, HEIGHT_PX))
    if x1 > x0 and y1 > y0:
        img[y0:y1, x0:x1] = colour


def top_view(step: StepState, geometry: MergeGeometry, left_lanes: int) -> Image:
    """The picture of one step, (HEIGHT_PX, WIDTH_PX, 3) uint8."""
    g = geometry
    img = np.empty((HEIGHT_PX, WIDTH_PX, 3), dtype=np.uint8)
    img[:] = _GRASS
    ego = step.ego
    s_ego = ego.s_m if ego is not None else g.merge_start_s_m
    w = g.lane_width_m
    d_low, d_high = g.merge_lane_d_m - 0.5 * w, (left_lanes + 0.5) * w
    px = min(WIDTH_PX / VIEW_M, HEIGHT_PX / (d_high - d_low + 2.0))
    frame = (s_ego - VIEW_M / 3.0, d_low - 1.0, px)
    s_left, s_right = frame[0], frame[0] + WIDTH_PX / px
    _fill(img, s_left, s_right, -0.5 * w, d_high, frame, _ROAD)
    _fill(img, g.merge_start_s_m, g.merge_end_s_m, d_low, -0.5 * w, frame, _ROAD)
    for k in range(left_lanes + 1):  # the markings between the lanes
        d = (k - 0.5) * w
        _fill(img, s_left, s_right, d - 0.08, d + 0.08, frame, _MARKING)
    for o in step.objects:
        colour = _PLATOON if o.platoon else _OTHER
        _box(img, o.s_m, o.d_m, o.length_m, o.width_m, frame, colour)
    if ego is not None:
        _box(img, ego.s_m, ego.d_m, ego.length_m, ego.width_m, frame, _EGO)
    return img


def _box(
    img: Image,
    s: float,
    d: float,
    length: float,
    width: float,
    frame: tuple[float, float, float],
    colour: tuple[int, int, int],
) -> None:
    _fill(img, s - 0.5 * length, s + 0.5 * length, d - 0.5 * width, d + 0.5 * width, frame, colour)
