"""Figures of a study's table: ML / MT per planner over each swept value (every run a
point, n above it, a box only from :data:`MIN_BOX_N` runs), and the completion rate
against each swept value. The title names the axes pooled in a figure (viz extra; the
core never imports this)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sumo_erss.viz.figures import _pyplot


def require_pyplot() -> None:
    """Raise InputError now when the viz extra (matplotlib) is missing."""
    _pyplot()


def pooled_note(column: str | None, params: Sequence[str]) -> str:
    """What a figure over ``column`` pools: the seeds, and every other swept axis."""
    others = [p for p in params if p != column]
    return "pooled over seeds" + (" and " + ", ".join(others) if others else "")


#: a box (quartiles) is drawn over the points from this many runs on
MIN_BOX_N = 5

_KPI_LABELS = {"merge_length_m": "merge length ML (m)", "merge_time_s": "merge time MT (s)"}


def _axis_values(runs: pd.DataFrame, column: str | None) -> list[Any]:
    if column is None:
        return ["all"]
    return list(pd.unique(runs[column]))


def _subset(runs: pd.DataFrame, column: str | None, value: Any) -> pd.DataFrame:
    return runs if column is None else runs[runs[column] == value]


def _points(ax: Any, data: list[Any], pos: list[float], width: float, colour: Any) -> None:
    """Every run as a point (spread across the box's width), n above each group, and a
    box only where there are enough runs for quartiles to mean something."""
    big = [(x, p) for x, p in zip(data, pos, strict=True) if len(x) >= MIN_BOX_N]
    if big:
        bp = ax.boxplot(
            [x for x, _ in big],
            positions=[p for _, p in big],
            widths=width * 0.9,
            patch_artist=True,
            medianprops={"color": "black"},
            showfliers=False,
        )
        for patch in bp["boxes"]:
            patch.set_facecolor(colour)
            patch.set_alpha(0.35)
    for x, p in zip(data, pos, strict=True):
        spread = np.linspace(-0.3, 0.3, len(x)) * width if len(x) > 1 else np.zeros(1)
        ax.scatter(p + spread, x, s=12, color=colour, edgecolors="black", linewidths=0.3, zorder=3)
        ax.annotate(f"n={len(x)}", (p, float(np.max(x))), textcoords="offset points",
                    xytext=(0, 4), ha="center", fontsize=7)  # fmt: skip


def box_plots(
    runs: pd.DataFrame,
    column: str | None,
    out: Path,
    formats: Sequence[str],
    tag: str = "",
    params: Sequence[str] = (),
) -> list[Path]:
    """ML and MT of the completed runs, per planner and swept value: the points, n, and a
    box from MIN_BOX_N runs (``tag``: a scenario's name, in the title and the file name,
    when a study has several; ``params``: the swept axes, those but ``column`` pooled)."""
    plt = _pyplot()
    planners = list(pd.unique(runs["planner"]))
    values = _axis_values(runs, column)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    width = 0.8 / max(len(planners), 1)
    colours = plt.get_cmap("tab10")
    for ax, kpi in zip(axes, _KPI_LABELS, strict=True):
        for j, planner in enumerate(planners):
            data, pos = [], []
            for i, v in enumerate(values):
                sel = _subset(runs, column, v)
                sel = sel[(sel["planner"] == planner) & (sel["status"] == "completed")]
                x = pd.to_numeric(sel[kpi], errors="coerce").dropna()
                if len(x):
                    data.append(x.to_numpy())
                    pos.append(i + (j - (len(planners) - 1) / 2) * width)
            if data:
                _points(ax, data, pos, width, colours(j))
            ax.plot([], [], color=colours(j), lw=6, alpha=0.6, label=planner)
        ax.set_xticks(range(len(values)), [str(v) for v in values])
        ax.set_xlabel(column or "")
        ax.set_ylabel(_KPI_LABELS[kpi])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    over = "" if column is None else " over " + column
    fig.suptitle(
        f"{tag + ': ' if tag else ''}completed runs by planner{over} "
        f"({pooled_note(column, params)})"
    )
    stem = f"box_{(column or 'all').replace('.', '_')}{'_' + tag if tag else ''}"
    return _save(plt, fig, out / stem, formats)


def completion_plot(
    runs: pd.DataFrame,
    column: str,
    out: Path,
    formats: Sequence[str],
    tag: str = "",
    params: Sequence[str] = (),
) -> list[Path]:
    """Share of runs that completed, per planner, against one swept key (the other swept
    axes, ``params`` but ``column``, pooled)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    values = _axis_values(runs, column)
    for planner in pd.unique(runs["planner"]):
        rates, counts = [], []
        for v in values:
            sel = runs[(runs[column] == v) & (runs["planner"] == planner)]
            rates.append(float((sel["status"] == "completed").mean()) if len(sel) else float("nan"))
            counts.append(len(sel))
        ax.plot(range(len(values)), rates, marker="o", label=str(planner))
        for i, (rate, n) in enumerate(zip(rates, counts, strict=True)):
            if n:
                ax.annotate(f"n={n}", (i, rate), textcoords="offset points", xytext=(0, 5),
                            ha="center", fontsize=7)  # fmt: skip
    ax.set_xticks(range(len(values)), [str(v) for v in values])
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel(column)
    ax.set_ylabel("completed share of runs (-)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{tag + ': ' if tag else ''}{pooled_note(column, params)}", fontsize=9)
    stem = f"completion_{column.replace('.', '_')}{'_' + tag if tag else ''}"
    return _save(plt, fig, out / stem, formats)


def _save(plt: Any, fig: Any, stem: Path, formats: Sequence[str]) -> list[Path]:
    """The figure in every format, next to each other; closed afterwards."""
    fig.tight_layout()
    paths = [stem.with_name(f"{stem.name}.{fmt}") for fmt in formats]
    for p in paths:
        fig.savefig(p, dpi=130)
    plt.close(fig)
    return paths
