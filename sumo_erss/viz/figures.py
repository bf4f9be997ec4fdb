"""The figure set of one run, drawn from its output folder alone (docs/figures.md).

``paths``: every recorded vehicle's trace over the road in lane coordinates (s, d), or
world x/y (:mod:`.paths`); ``motion``: the ego's sideslip, heading error, front steering
angle and heading rate over time; ``speeds``: the longitudinal speeds of the ego and the
vehicles we command. Units on every axis; one legend entry per kind of line or mark,
outside the axes; no titles unless asked for (:class:`~.style.FigureStyle`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sumo_erss.viz.paths import Frame, outside_legend, paths_axes
from sumo_erss.viz.run_data import RunData
from sumo_erss.viz.series import MOTION_SERIES, speeds_axes
from sumo_erss.viz.study_runs import plot_study
from sumo_erss.viz.style import (
    FIGURE_FORMATS,
    MARK_COLOURS,
    ROLE_COLOURS,
    FigureStyle,
    check_formats,
    paper,
    pyplot,
    save,
)

__all__ = ["FIGURE_FORMATS", "Frame", "plot_run", "plot_study", "pyplot"]


def plot_run(
    run_dir: Path,
    formats: tuple[str, ...] = ("png",),
    frame: Frame = Frame.LANE,
    style: FigureStyle | None = None,
) -> list[Path]:
    """Draw the three figures into ``run_dir`` in each of ``formats``; their paths."""
    formats = check_formats(formats)
    style = style or FigureStyle()
    data = RunData(run_dir)
    out: list[Path] = []
    with paper(style) as plt:
        for stem, draw in (("paths", _paths_figure), ("motion", _motion_figure),
                           ("speeds", _speeds_figure)):  # fmt: skip
            fig = draw(plt, data, style, frame)
            out += save(plt, fig, run_dir / stem, formats)
    return out


def _title(fig: Any, style: FigureStyle, what: str, data: RunData) -> None:
    if style.titles:
        fig.suptitle(f"{what} - {data.label}")


def _paths_figure(plt: Any, data: RunData, style: FigureStyle, frame: Frame) -> Any:
    aspect = 0.38 if style.column.value == "two" else 0.75
    if frame is Frame.WORLD:
        aspect = 0.6 if style.column.value == "two" else 1.0
    fig, ax = plt.subplots(figsize=style.size(aspect))
    legend = paths_axes(ax, data, frame)
    outside_legend(fig, legend, ncol=5 if style.column.value == "two" else 3)
    _title(fig, style, "Paths", data)
    return fig


def _time_marks(ax: Any, data: RunData, legend: dict[str, Any]) -> None:
    for mark in data.marks:
        h = ax.axvline(mark.t_s, color=MARK_COLOURS[mark.kind], lw=0.9, ls=":")
        legend.setdefault(mark.kind, h)


def _motion_figure(plt: Any, data: RunData, style: FigureStyle, frame: Frame) -> Any:
    """The ego's motion states; a state the run has no values for (the SUMO-driven ego has
    no steering or sideslip) gets no panel."""
    ego = data.ego
    series = [m for m in MOTION_SERIES if ego[m[0]].notna().any()]
    n = max(len(series), 1)
    w, _ = style.size(1.0)
    fig, axes = plt.subplots(n, 1, figsize=(w, 0.3 * w * n + 0.4), sharex=True, squeeze=False)
    legend: dict[str, Any] = {}
    for ax, (col, label, scale) in zip(axes[:, 0], series, strict=False):
        (h,) = ax.plot(ego["t"], ego[col] * scale, color=ROLE_COLOURS["ego"])
        legend.setdefault("ego", h)
        _time_marks(ax, data, legend)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    outside_legend(fig, legend)
    _title(fig, style, "Ego motion states", data)
    return fig


def _speeds_figure(plt: Any, data: RunData, style: FigureStyle, frame: Frame) -> Any:
    fig, ax = plt.subplots(figsize=style.size(0.45 if style.column.value == "two" else 0.8))
    legend = speeds_axes(ax, data)
    _time_marks(ax, data, legend)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("longitudinal speed [m/s]")
    ax.grid(alpha=0.3)
    outside_legend(fig, legend)
    _title(fig, style, "Speeds", data)
    return fig
