"""Figures of a study's table (docs/figures.md): ML and MT per planner over each swept
value (every run a point, n above each group, a box only from :data:`MIN_BOX_N` runs),
and the completed share against each swept value with its 95 % interval (none below
:data:`MIN_INTERVAL_N` runs). Axis labels from the metric registry; the axes a figure
pools are named on it (viz extra; the core never imports this)."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from sumo_erss.viz.labels import key_label, metric_label
from sumo_erss.viz.style import OKABE_ITO, FigureStyle, paper, pyplot, save

#: a share's interval (k of n -> low, high), e.g. Wilson's (studies/intervals.py)
ShareInterval = Callable[[int, int], tuple[float, float]]

#: a box (quartiles) is drawn over the points from this many runs on
MIN_BOX_N = 5
#: an interval is drawn from this many runs on (below it says nothing: n is shown)
MIN_INTERVAL_N = 3

_KPIS = ("merge_length_m", "merge_time_s")


def require_pyplot() -> None:
    """Raise InputError now when the viz extra (matplotlib) is missing."""
    pyplot()


def pooled_note(column: str | None, params: Sequence[str], labels: bool = False) -> str:
    """What a figure over ``column`` pools: the seeds, and every other swept axis (by its
    key, or its axis label with ``labels``)."""
    others = [key_label(p) if labels else p for p in params if p != column]
    return "pooled over seeds" + (" and " + ", ".join(others) if others else "")


def _colour(j: int) -> str:
    return OKABE_ITO[1 + j % (len(OKABE_ITO) - 1)]


def _points(ax: Any, data: list[Any], pos: list[float], width: float, colour: str) -> None:
    """Every run as a point (spread across the group's width), n above each group, and a
    box only where there are enough runs for quartiles to mean something."""
    big = [(x, p) for x, p in zip(data, pos, strict=True) if len(x) >= MIN_BOX_N]
    if big:
        bp = ax.boxplot([x for x, _ in big], positions=[p for _, p in big],
                        widths=width * 0.9, patch_artist=True, showfliers=False,
                        medianprops={"color": "black"}, manage_ticks=False)  # fmt: skip
        for patch in bp["boxes"]:
            patch.set_facecolor(colour)
            patch.set_alpha(0.3)
    for x, p in zip(data, pos, strict=True):
        spread = np.linspace(-0.3, 0.3, len(x)) * width if len(x) > 1 else np.zeros(1)
        ax.scatter(p + spread, x, s=9, color=colour, edgecolors="black", linewidths=0.3,
                   zorder=3)  # fmt: skip
        ax.annotate(f"n={len(x)}", (p, float(np.max(x))), textcoords="offset points",
                    xytext=(0, 3), ha="center", fontsize="x-small")  # fmt: skip


def _groups(runs: pd.DataFrame, column: str | None) -> tuple[list[Any], list[str]]:
    """The swept values (none: one group per planner) and their tick labels."""
    if column is None:
        return [None], [""]
    values = list(pd.unique(runs[column]))
    return values, [str(v) for v in values]


def _box_axes(ax: Any, runs: pd.DataFrame, column: str | None, kpi: str) -> None:
    planners = list(pd.unique(runs["planner"]))
    values, ticks = _groups(runs, column)
    width = 0.8 / max(len(planners), 1)
    for j, planner in enumerate(planners):
        data, pos = [], []
        for i, v in enumerate(values):
            sel = runs if column is None else runs[runs[column] == v]
            sel = sel[(sel["planner"] == planner) & (sel["status"] == "completed")]
            x = pd.to_numeric(sel[kpi], errors="coerce").dropna()
            if len(x):
                data.append(x.to_numpy())
                pos.append(i + (j - (len(planners) - 1) / 2) * width)
        if data:
            _points(ax, data, pos, width, _colour(j))
    if column is None:  # the planners are the groups: name them on the axis
        ax.set_xticks([(j - (len(planners) - 1) / 2) * width for j in range(len(planners))],
                      [str(p) for p in planners])  # fmt: skip
        ax.set_xlabel("planner")
    else:
        ax.set_xticks(range(len(values)), ticks)
        ax.set_xlabel(key_label(column))
    ax.set_ylabel(metric_label(kpi))
    ax.grid(alpha=0.3, axis="y")


def _planner_legend(fig: Any, planners: Sequence[Any]) -> None:
    handles = [pyplot().Line2D([], [], color=_colour(j), marker="o", ls="none", mec="black",
                               mew=0.3) for j in range(len(planners))]  # fmt: skip
    fig.legend(handles, [str(p) for p in planners], loc="outside upper center",
               ncol=min(len(planners), 5), frameon=False)  # fmt: skip


def _note(fig: Any, text: str) -> None:
    """The pooled axes, named on the figure (under it, not as a title)."""
    fig.supxlabel(text, fontsize="x-small", color="0.3")


def box_plots(
    runs: pd.DataFrame,
    column: str | None,
    out: Path,
    formats: Sequence[str],
    tag: str = "",
    params: Sequence[str] = (),
    style: FigureStyle | None = None,
) -> list[Path]:
    """ML and MT of the completed runs, per planner and swept value: the points, n, and a
    box from MIN_BOX_N runs (``tag``: a scenario's name, in the file name and the note,
    when a study has several; ``params``: the swept axes, those but ``column`` pooled)."""
    style = style or FigureStyle()
    with paper(style) as plt:
        fig, axes = plt.subplots(1, 2, figsize=style.size(0.42))
        for ax, kpi in zip(axes, _KPIS, strict=True):
            _box_axes(ax, runs, column, kpi)
        _planner_legend(fig, list(pd.unique(runs["planner"])))
        pooled = pooled_note(column, params, labels=True)
        _note(fig, f"{tag + ': ' if tag else ''}completed runs; {pooled}")
        if style.titles:
            over = "" if column is None else f" over {key_label(column)}"
            fig.suptitle(f"completed runs by planner{over}")
        stem = f"box_{(column or 'all').replace('.', '_')}{'_' + tag if tag else ''}"
        return save(plt, fig, out / stem, formats)


def _shares(
    runs: pd.DataFrame, column: str, planner: Any, values: list[Any], interval: ShareInterval
) -> tuple[list[float], list[int], list[tuple[float, float]]]:
    """Per swept value: the completed share, n, and its interval (NaN below the minimum)."""
    rates, counts, cis = [], [], []
    for v in values:
        sel = runs[(runs[column] == v) & (runs["planner"] == planner)]
        n, k = len(sel), int((sel["status"] == "completed").sum())
        rates.append(k / n if n else math.nan)
        counts.append(n)
        cis.append(interval(k, n) if n >= MIN_INTERVAL_N else (math.nan, math.nan))
    return rates, counts, cis


def completion_plot(
    runs: pd.DataFrame,
    column: str,
    out: Path,
    formats: Sequence[str],
    tag: str = "",
    params: Sequence[str] = (),
    *,
    interval: ShareInterval,
    style: FigureStyle | None = None,
) -> list[Path]:
    """The share of runs that completed, per planner, against one swept key, with its 95 %
    ``interval`` (Wilson's: inside [0, 1]) from MIN_INTERVAL_N runs on, and n; the other
    swept axes (``params`` but ``column``) pooled, as the figure says."""
    style = style or FigureStyle()
    values, ticks = _groups(runs, column)
    planners = list(pd.unique(runs["planner"]))
    with paper(style) as plt:
        fig, ax = plt.subplots(figsize=style.size(0.75 if style.column.value == "one" else 0.4))
        width = 0.3 / max(len(planners), 1)
        for j, planner in enumerate(planners):
            rates, counts, cis = _shares(runs, column, planner, values, interval)
            x = np.arange(len(values)) + (j - (len(planners) - 1) / 2) * width
            lo = [r - c[0] for r, c in zip(rates, cis, strict=True)]
            hi = [c[1] - r for r, c in zip(rates, cis, strict=True)]
            ax.errorbar(x, rates, yerr=[lo, hi], marker="o", ms=3.5, capsize=2, lw=0.9,
                        color=_colour(j), label=str(planner))  # fmt: skip
            for xi, rate, n in zip(x, rates, counts, strict=True):
                if n:
                    ax.annotate(f"n={n}", (xi, rate), textcoords="offset points", xytext=(3, -8),
                                fontsize="x-small")  # fmt: skip
        ax.set_xticks(range(len(values)), ticks)
        ax.set_ylim(-0.05, 1.08)
        ax.set_xlabel(key_label(column))
        ax.set_ylabel("completed share of runs [-]")
        ax.grid(alpha=0.3, axis="y")
        fig.legend(loc="outside upper center", ncol=min(len(planners), 5), frameon=False)
        _note(fig, f"{tag + ': ' if tag else ''}95 % Wilson intervals from n = "
                   f"{MIN_INTERVAL_N}; {pooled_note(column, params, labels=True)}")  # fmt: skip
        stem = f"completion_{column.replace('.', '_')}{'_' + tag if tag else ''}"
        return save(plt, fig, out / stem, formats)
