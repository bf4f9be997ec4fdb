"""Figures of several runs side by side (``reproduce``: one run per planner) as small
multiples: one panel per planner on shared axes, one legend for the figure with one
entry per kind of line (not one per vehicle and planner) (docs/figures.md)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.viz.paths import Frame, outside_legend, paths_axes
from sumo_erss.viz.run_data import RunData
from sumo_erss.viz.series import MOTION_SERIES, speeds_axes
from sumo_erss.viz.style import OKABE_ITO, FigureStyle, check_formats, paper, save

Runs = list[tuple[str, RunData]]


def plot_study(
    out: Path,
    study: str,
    kpis: pd.DataFrame,
    formats: tuple[str, ...] = ("png",),
    style: FigureStyle | None = None,
) -> list[Path]:
    """Figures across planners (the first seed of each): paths and speeds as one panel
    per planner, the ego's motion states one line per planner."""
    formats = check_formats(formats)
    style = style or FigureStyle()
    first = kpis.drop_duplicates("planner")
    runs = [(str(r["planner"]), RunData(out / str(r["run_dir"]))) for _, r in first.iterrows()]
    if not runs:
        return []
    made: list[Path] = []
    with paper(style) as plt:
        for stem, draw in (("paths", _study_paths), ("motion", _study_motion),
                           ("speeds", _study_speeds)):  # fmt: skip
            fig = draw(plt, runs, style)
            if style.titles:
                fig.suptitle(f"{study}: {stem} per planner")
            made += save(plt, fig, out / f"{study}_{stem}", formats)
    return made


def _grid(plt: Any, n: int, style: FigureStyle, aspect: float) -> tuple[Any, list[Any]]:
    """``n`` panels, two columns from four panels on, sharing both axes."""
    cols = 1 if n < 4 else 2
    rows = math.ceil(n / cols)
    w, _ = style.size(1.0)
    fig, axes = plt.subplots(rows, cols, figsize=(w, w * aspect * rows / cols + 0.5),
                             sharex=True, sharey=True, squeeze=False)  # fmt: skip
    flat = list(axes.flat)
    for ax in flat[n:]:
        ax.set_visible(False)
    return fig, flat[:n]


def _panel_title(ax: Any, planner: str) -> None:
    ax.set_title(planner, loc="left", fontsize="small")


def _only_outer(axes: list[Any]) -> None:
    for ax in axes:
        if not ax.get_subplotspec().is_last_row():
            ax.set_xlabel("")
        if not ax.get_subplotspec().is_first_col():
            ax.set_ylabel("")


def _study_paths(plt: Any, runs: Runs, style: FigureStyle) -> Any:
    fig, axes = _grid(plt, len(runs), style, 0.3)
    legend: dict[str, Any] = {}
    for ax, (planner, data) in zip(axes, runs, strict=True):
        for k, h in paths_axes(ax, data, Frame.LANE, names=False).items():
            legend.setdefault(k, h)
        _panel_title(ax, planner)
    lo = min(float(d.hist["s"].min()) for _, d in runs) - 20.0
    hi = max(float(d.hist["s"].max()) for _, d in runs) + 20.0
    axes[0].set_xlim(lo, hi)
    _only_outer(axes)
    outside_legend(fig, legend, ncol=5)
    return fig


def _study_motion(plt: Any, runs: Runs, style: FigureStyle) -> Any:
    w, _ = style.size(1.0)
    fig, axs = plt.subplots(len(MOTION_SERIES), 1, figsize=(w, 0.28 * w * len(MOTION_SERIES)),
                            sharex=True)  # fmt: skip
    legend: dict[str, Any] = {}
    for ax, (col, label, scale) in zip(axs, MOTION_SERIES, strict=True):
        for k, (planner, data) in enumerate(runs):
            ego = data.ego
            (h,) = ax.plot(ego["t"], ego[col] * scale, color=OKABE_ITO[k % len(OKABE_ITO)])
            legend.setdefault(planner, h)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axs[-1].set_xlabel("time [s]")
    outside_legend(fig, legend, ncol=min(len(legend), 5))
    return fig


def _study_speeds(plt: Any, runs: Runs, style: FigureStyle) -> Any:
    fig, axes = _grid(plt, len(runs), style, 0.45)
    legend: dict[str, Any] = {}
    for ax, (planner, data) in zip(axes, runs, strict=True):
        for k, h in speeds_axes(ax, data).items():
            legend.setdefault(k, h)
        _panel_title(ax, planner)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("speed [m/s]")
        ax.grid(alpha=0.3)
    _only_outer(axes)
    outside_legend(fig, legend)
    return fig
