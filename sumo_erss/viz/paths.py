"""The paths figure: every recorded vehicle's trace over the road, in lane coordinates
(s along the target lane, d across it) by default, or world x/y (docs/figures.md).

A tick on every trace each full second, so that the gaps between vehicles can be read at
equal times; T_LC^dec, the merge end and a collision marked on the ego's trace; the
sigmoid the ego planned dashed, its centre P_c marked; one legend entry per kind of mark,
outside the axes.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Any

import numpy as np
import pandas as pd

from sumo_erss.viz.run_data import RunData, at_time
from sumo_erss.viz.style import MARK_COLOURS, OKABE_ITO, ROLE_COLOURS, ROLE_NAMES

#: the time between two ticks on a trace, s
TICK_EVERY_S = 1.0
#: the ego's ticks carry their time every this many ticks
TICK_LABEL_EVERY = 5
_MARKERS = {"T_LC^dec": "o", "merge end": "D", "collision": "X"}


class Frame(StrEnum):
    """The coordinates a path is drawn in: lane (s, d) or world (x, y)."""

    LANE = "lane"
    WORLD = "world"


def _cols(frame: Frame) -> tuple[str, str]:
    return ("s", "d") if frame is Frame.LANE else ("x", "y")


def draw_road(ax: Any, data: RunData, frame: Frame, legend: dict[str, Any]) -> None:
    """The corridor's lane boundaries, the merge lane shaded, the end of the merge lane."""
    for lane in data.lanes:
        pts = lane.sd if frame is Frame.LANE else lane.xy
        if frame is Frame.LANE:
            lo, hi = pts[:, 1] - lane.width_m / 2, pts[:, 1] + lane.width_m / 2
            for edge in (lo, hi):
                (h,) = ax.plot(pts[:, 0], edge, color="0.55", lw=0.5, zorder=1)
            if lane.merge:
                f = ax.fill_between(pts[:, 0], lo, hi, color="0.88", lw=0, zorder=0)
                legend.setdefault("merge lane", f)
        else:
            for edge in _offsets(pts, lane.width_m):
                (h,) = ax.plot(edge[:, 0], edge[:, 1], color="0.55", lw=0.5, zorder=1)
            if lane.merge:
                (f,) = ax.plot(pts[:, 0], pts[:, 1], color="0.85", lw=6.0, zorder=0)
                legend.setdefault("merge lane", f)
        legend.setdefault("lane boundary", h)
    g = data.geometry
    if g is not None:
        s_end = np.full(2, g.merge_end_s_m)
        d = np.array([g.road_low_d_m, g.road_high_d_m])
        x, y = (s_end, d) if frame is Frame.LANE else g.reference.to_xy(s_end, d)
        (h,) = ax.plot(x, y, color=OKABE_ITO[6], lw=1.0, ls=":", zorder=2)
        legend["end of the merge lane"] = h


def _offsets(shape: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    """The two edges of a lane (its centre polyline offset by half its width)."""
    d = np.gradient(shape, axis=0)
    norm = np.hypot(d[:, 0], d[:, 1])
    norm[norm == 0.0] = 1.0
    n = np.column_stack((-d[:, 1] / norm, d[:, 0] / norm))
    return shape + 0.5 * width * n, shape - 0.5 * width * n


def ticks(rows: pd.DataFrame) -> pd.DataFrame:
    """The rows of a trace at each full second (every :data:`TICK_EVERY_S`)."""
    t = rows["t"].to_numpy(dtype=float)
    phase = np.abs(t / TICK_EVERY_S - np.round(t / TICK_EVERY_S))
    out: pd.DataFrame = rows[phase < 1e-6]
    return out


def draw_traces(
    ax: Any, data: RunData, frame: Frame, legend: dict[str, Any], names: bool = True
) -> None:
    """Every vehicle's trace coloured by role, a tick each second, ids at the trace ends."""
    cx, cy = _cols(frame)
    tick = "|" if frame is Frame.LANE else "."
    for vid, rows in data.hist.groupby("id", sort=True):
        role = str(rows["role"].iloc[0])
        colour = ROLE_COLOURS.get(role, OKABE_ITO[7])
        ego = role == "ego"
        (h,) = ax.plot(rows[cx], rows[cy], color=colour, lw=1.6 if ego else 0.9,
                       ls="-" if role != "platoon" else "-.", zorder=4 if ego else 3)  # fmt: skip
        legend.setdefault(ROLE_NAMES.get(role, role), h)
        tk = ticks(rows)
        (t,) = ax.plot(tk[cx], tk[cy], ls="none", marker=tick, ms=4, mew=0.8, color=colour,
                       zorder=5)  # fmt: skip
        legend.setdefault(f"{TICK_EVERY_S:g} s ticks", t)
        if ego:
            for k, (_, r) in enumerate(tk.iterrows()):
                if k % TICK_LABEL_EVERY == 0:
                    ax.annotate(f"{r['t']:g} s", (r[cx], r[cy]), textcoords="offset points",
                                xytext=(0, -9), ha="center", fontsize=5, color="0.3")  # fmt: skip
        elif names:
            last = rows.iloc[-1]
            ax.annotate(str(vid), (last[cx], last[cy]), textcoords="offset points",
                        xytext=(2, 2), fontsize=5, color=colour)  # fmt: skip


def draw_marks(ax: Any, data: RunData, frame: Frame, legend: dict[str, Any]) -> None:
    """T_LC^dec, merge end, collision on the ego's trace; the planned sigmoids and P_c."""
    cols = _cols(frame)
    ego = data.ego
    for mark in data.marks:
        at = at_time(ego, mark.t_s, cols)
        if at is not None:
            (h,) = ax.plot(*at, ls="none", marker=_MARKERS[mark.kind], ms=5, mec="black",
                           mew=0.5, color=MARK_COLOURS[mark.kind], zorder=6)  # fmt: skip
            legend.setdefault(mark.kind, h)
    g = data.geometry
    for plan in data.plans():
        sig = plan.sigmoid
        s, d = plan.points()
        x, y = (s, d) if frame is Frame.LANE or g is None else g.reference.to_xy(s, d)
        (h,) = ax.plot(x, y, color=OKABE_ITO[2], lw=1.0, ls="--", zorder=3)
        legend.setdefault("planned sigmoid", h)
        pc = (sig.center_m, float(sig.lateral(sig.center_m)))
        p = pc if frame is Frame.LANE or g is None else g.reference.to_xy(*pc)
        (h,) = ax.plot(p[0], p[1], ls="none", marker="+", ms=7, mew=1.2, color=OKABE_ITO[2],
                       zorder=6)  # fmt: skip
        legend.setdefault("P_c (sigmoid centre)", h)


def frame_limits(ax: Any, data: RunData, frame: Frame) -> None:
    """Around the traces along the road; the whole road across it (lane frame)."""
    cx, cy = _cols(frame)
    h = data.hist
    ax.set_xlim(float(h[cx].min()) - 20.0, float(h[cx].max()) + 20.0)
    g = data.geometry
    if frame is Frame.LANE and g is not None:
        ax.set_ylim(g.road_low_d_m - 0.8, g.road_high_d_m + 0.8)
    elif frame is Frame.LANE:
        ax.set_ylim(float(h[cy].min()) - 3.0, float(h[cy].max()) + 3.0)
    else:  # a square metre is square: the road's bends as they are
        ax.set_ylim(float(h[cy].min()) - 20.0, float(h[cy].max()) + 20.0)
        ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("s along the target lane [m]" if frame is Frame.LANE else "x [m]")
    ax.set_ylabel("d across it [m]" if frame is Frame.LANE else "y [m]")


def paths_axes(ax: Any, data: RunData, frame: Frame, names: bool = True) -> dict[str, Any]:
    """Draw one run's paths into ``ax``; the legend's handles by entry (one per kind)."""
    legend: dict[str, Any] = {}
    draw_road(ax, data, frame, legend)
    draw_traces(ax, data, frame, legend, names)
    draw_marks(ax, data, frame, legend)
    frame_limits(ax, data, frame)
    return legend


def outside_legend(fig: Any, legend: dict[str, Any], ncol: int = 4) -> Any:
    """One legend for the figure, above the axes (off the road)."""
    return fig.legend(list(legend.values()), list(legend), loc="outside upper center",
                      ncol=ncol, frameon=False)  # fmt: skip
