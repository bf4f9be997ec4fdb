"""Figures of a study's table: ML / MT box plots per planner over each swept value, and the
completion rate against each swept value (viz extra; the core never imports this)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.viz.figures import _pyplot

_KPI_LABELS = {"merge_length_m": "merge length ML (m)", "merge_time_s": "merge time MT (s)"}


def _axis_values(runs: pd.DataFrame, column: str | None) -> list[Any]:
    if column is None:
        return ["all"]
    return list(pd.unique(runs[column]))


def _subset(runs: pd.DataFrame, column: str | None, value: Any) -> pd.DataFrame:
    return runs if column is None else runs[runs[column] == value]


def box_plots(
    runs: pd.DataFrame, column: str | None, out: Path, formats: Sequence[str], tag: str = ""
) -> list[Path]:
    """ML and MT of the completed runs, one box per planner and swept value (``tag``: a
    scenario's name, in the title and the file name, when a study has several)."""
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
                bp = ax.boxplot(
                    data,
                    positions=pos,
                    widths=width * 0.9,
                    patch_artist=True,
                    medianprops={"color": "black"},
                )
                for patch in bp["boxes"]:
                    patch.set_facecolor(colours(j))
                    patch.set_alpha(0.6)
            ax.plot([], [], color=colours(j), lw=6, alpha=0.6, label=planner)
        ax.set_xticks(range(len(values)), [str(v) for v in values])
        ax.set_xlabel(column or "")
        ax.set_ylabel(_KPI_LABELS[kpi])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    over = "" if column is None else " over " + column
    fig.suptitle(f"{tag + ': ' if tag else ''}completed runs by planner{over}")
    stem = f"box_{(column or 'all').replace('.', '_')}{'_' + tag if tag else ''}"
    return _save(plt, fig, out / stem, formats)


def completion_plot(
    runs: pd.DataFrame, column: str, out: Path, formats: Sequence[str], tag: str = ""
) -> list[Path]:
    """Share of runs that completed, per planner, against one swept key."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    values = _axis_values(runs, column)
    for planner in pd.unique(runs["planner"]):
        rates = []
        for v in values:
            sel = runs[(runs[column] == v) & (runs["planner"] == planner)]
            rates.append(float((sel["status"] == "completed").mean()) if len(sel) else float("nan"))
        ax.plot(range(len(values)), rates, marker="o", label=str(planner))
    ax.set_xticks(range(len(values)), [str(v) for v in values])
    ax.set_ylim(-0.05, 1.05)
    ax.set_xlabel(column)
    ax.set_ylabel("completed share of runs (-)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if tag:
        ax.set_title(tag)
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
