"""The paper's figure set for one run, drawn from its output folder alone.

``paths.png``: the paths of the ego and the connected vehicles over the lane
geometry, the merge zone (the acceleration lane) shaded; ``motion.png``: the
ego's sideslip, heading error, front steering angle and heading rate over
time; ``speeds.png``: longitudinal speeds of the ego and the connected
vehicles. Units on every axis, a legend on every figure.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import sumolib

from sumo_erss.errors import InputError


def _pyplot() -> Any:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise InputError("plot: matplotlib is missing; install the 'viz' extra") from None
    return plt


def _lanes(meta: dict[str, Any]) -> tuple[list[np.ndarray], list[np.ndarray], float]:
    """(all lane polylines, merge-lane polylines, lane width) from the run's network."""
    cfg = meta.get("config") or {}
    net_file = Path(str(cfg.get("network", "")))
    if not net_file.is_file():
        return [], [], 3.5
    net = sumolib.net.readNet(str(net_file))
    merge_ids = set((cfg.get("road") or {}).get("merge_lanes", ()))
    lanes, merge = [], []
    width = 3.5
    for edge in net.getEdges():
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=float)
            lanes.append(shape)
            width = float(lane.getWidth())
            if lane.getID() in merge_ids:
                merge.append(shape)
    return lanes, merge, width


#: trajectory columns the figures read
_NEEDED = ("t", "id", "role", "x", "y", "speed", "sideslip", "heading_error", "steer", "yaw_rate")


def _read(run_dir: Path) -> tuple[pd.DataFrame, dict[str, Any]]:
    """The run's trajectory and metadata; InputError naming the file for anything that is
    not what ``run --out`` writes."""
    traj, meta_path = run_dir / "trajectory.csv", run_dir / "run.json"
    if not traj.is_file() or not meta_path.is_file():
        raise InputError(f"plot: {run_dir} holds no trajectory.csv / run.json (run with --out)")
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"plot: {meta_path}: not a readable run.json ({exc})") from None
    if not isinstance(meta, dict):
        raise InputError(f"plot: {meta_path}: expected a JSON object, got {type(meta).__name__}")
    try:
        hist = pd.read_csv(traj)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"plot: {traj}: not a readable trajectory ({exc})") from None
    rows = meta.get("trajectory_rows")
    if isinstance(rows, int) and len(hist) != rows:
        raise InputError(
            f"plot: {traj}: {len(hist)} rows, but {meta_path.name} says the run wrote {rows}: "
            "the file is truncated or was changed; run the scenario again with --out"
        )
    missing = [c for c in _NEEDED if c not in hist.columns]
    if missing:
        raise InputError(
            f"plot: {traj}: not a sumo-erss trajectory (missing columns {', '.join(missing)})"
        )
    if hist.empty or (hist["role"] == "ego").sum() == 0:
        status = meta.get("status", "?")
        raise InputError(
            f"plot: {traj}: no ego rows to draw (the run ended '{status}': "
            f"{meta.get('reason', '')})"
        )
    return hist, meta


# (trajectory column, axis label, scale): the paper's ego motion-state panels
_MOTION_SERIES: tuple[tuple[str, str, float], ...] = (
    ("sideslip", "sideslip [rad]", 1.0),
    ("heading_error", "heading (to lane) [rad]", 1.0),
    ("steer", "front steering [deg]", float(np.degrees(1.0))),
    ("yaw_rate", "heading rate [rad/s]", 1.0),
)


def _draw_road(
    ax: Any,
    lanes: list[np.ndarray],
    merge: list[np.ndarray],
    width: float,
    lane_label: str | None = None,
) -> None:
    """The merge zone shaded (one lane width around its centre line) and the lane centres."""
    for k, shape in enumerate(merge):
        ax.fill_between(
            shape[:, 0],
            shape[:, 1] - width / 2,
            shape[:, 1] + width / 2,
            color="0.85",
            label="merge zone" if k == 0 else None,
        )
    for k, shape in enumerate(lanes):
        ax.plot(
            shape[:, 0],
            shape[:, 1],
            color="0.6",
            lw=0.6,
            ls="--",
            label=lane_label if k == 0 else None,
        )


#: figure file formats ``plot_run`` can write
FIGURE_FORMATS: tuple[str, ...] = ("png", "pdf", "svg")


def _boundaries(shape: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    """The two edges of a lane (its centre polyline offset by half its width)."""
    d = np.gradient(shape, axis=0)
    norm = np.hypot(d[:, 0], d[:, 1])
    norm[norm == 0.0] = 1.0
    n = np.column_stack((-d[:, 1] / norm, d[:, 0] / norm))
    return shape + 0.5 * width * n, shape - 0.5 * width * n


def _marks(hist: pd.DataFrame, meta: dict[str, Any]) -> list[tuple[float, str, str]]:
    """(time, label, colour) of T_LC^dec, the merge end and each collision of the ego."""
    out: list[tuple[float, str, str]] = []
    events = meta.get("events") or []
    for e in events:
        if e.get("kind") == "lane_change_decision" and e.get("vehicle") == "ego":
            out.append((float(e["t"]), "T_LC^dec", "tab:blue"))
        elif e.get("kind") == "merge_complete" and e.get("vehicle") == "ego":
            out.append((float(e["t"]), "merge end", "tab:green"))
    ego = hist[hist["role"] == "ego"]
    for col in ("collision_geom", "collision_sumo"):
        if col in ego.columns:
            hit = ego[ego[col].astype("string").fillna("") != ""]
            if not hit.empty:
                out.append((float(hit["t"].iloc[0]), "collision", "tab:red"))
    return out


def _at(ego: pd.DataFrame, t: float) -> tuple[float, float] | None:
    rows = ego[np.isclose(ego["t"].to_numpy(dtype=float), t, atol=1e-6)]
    if rows.empty:
        return None
    return float(rows["x"].iloc[0]), float(rows["y"].iloc[0])


def _colours(ids: list[str]) -> dict[str, Any]:
    """A distinct colour per vehicle (tab10, then tab20 for more than ten)."""
    plt = _pyplot()
    cmap = plt.get_cmap("tab10" if len(ids) <= 10 else "tab20")
    return {vid: cmap(k % cmap.N) for k, vid in enumerate(ids)}


def plot_run(run_dir: Path, formats: tuple[str, ...] = ("png",)) -> list[Path]:
    """Draw the three figures into ``run_dir`` in each of ``formats``; their paths."""
    bad = [f for f in formats if f not in FIGURE_FORMATS]
    if bad or not formats:
        raise InputError(f"plot --format: must be among {', '.join(FIGURE_FORMATS)}, got {bad}")
    hist, meta = _read(run_dir)
    title = f"{meta.get('scenario')} / {meta.get('planner')} / seed {meta.get('seed')}"
    marks = _marks(hist, meta)
    others = hist[hist["role"] != "ego"]
    colours = _colours(sorted(str(v) for v in others["id"].unique()))
    figures = (
        ("paths", _paths_figure(hist, meta, title, marks, colours)),
        ("motion", _motion_figure(hist, title, marks)),
        ("speeds", _speeds_figure(hist, title, marks, colours)),
    )
    out = []
    plt = _pyplot()
    for stem, fig in figures:
        for fmt in formats:
            out.append(run_dir / f"{stem}.{fmt}")
            fig.savefig(out[-1], dpi=120)
        plt.close(fig)
    return out


def _paths_figure(
    hist: pd.DataFrame,
    meta: dict[str, Any],
    title: str,
    marks: list[tuple[float, str, str]],
    colours: dict[str, Any],
) -> Any:
    plt = _pyplot()
    ego, others = hist[hist["role"] == "ego"], hist[hist["role"] != "ego"]
    lanes, merge, width = _lanes(meta)
    fig, ax = plt.subplots(figsize=(12, 3.5))
    _draw_road(ax, lanes, merge, width, lane_label="lane centres")
    for k, shape in enumerate(lanes):
        for j, edge in enumerate(_boundaries(shape, width)):
            ax.plot(edge[:, 0], edge[:, 1], color="0.35", lw=0.7,
                    label="lane boundaries" if k == j == 0 else None)  # fmt: skip
    if merge:
        end = merge[-1][-1]
        ax.axvline(end[0], color="tab:orange", lw=1.2, ls=":", label="end of the merge lane")
    for vid, rows in others.groupby("id"):
        style = "-." if rows["role"].iloc[0] == "platoon" else "-"
        ax.plot(rows["x"], rows["y"], lw=1.2, ls=style, color=colours[str(vid)],
                label=f"{vid} ({rows['role'].iloc[0]})")  # fmt: skip
    ax.plot(ego["x"], ego["y"], color="black", lw=2.0, label="ego")
    for t, label, colour in marks:
        at = _at(ego, t)
        if at is not None:
            ax.plot(*at, marker="o" if label != "collision" else "X", ms=8, color=colour,
                    ls="none", label=label)  # fmt: skip
    x0, x1 = ego["x"].min() - 30.0, ego["x"].max() + 30.0
    ax.set_xlim(x0, x1)
    ys = np.concatenate([ego["y"].to_numpy(), others["y"].to_numpy()])
    ax.set_ylim(float(np.min(ys)) - 4.0, float(np.max(ys)) + 4.0)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"Paths - {title}")
    ax.legend(loc="upper left", fontsize=7, ncol=3)
    fig.tight_layout()
    return fig


def _time_marks(ax: Any, marks: list[tuple[float, str, str]], legend: bool) -> None:
    for t, label, colour in marks:
        ax.axvline(t, color=colour, lw=1.0, ls=":", label=label if legend else None)


def _motion_figure(hist: pd.DataFrame, title: str, marks: list[tuple[float, str, str]]) -> Any:
    """The ego's motion states; a state the run has no values for (the SUMO-driven ego has
    no steering or sideslip) gets no panel."""
    plt = _pyplot()
    ego = hist[hist["role"] == "ego"]
    series = [m for m in _MOTION_SERIES if ego[m[0]].notna().any()]
    fig, axes = plt.subplots(max(len(series), 1), 1, figsize=(9, 2.25 * max(len(series), 1)),
                             sharex=True, squeeze=False)  # fmt: skip
    for k, (ax, (col, label, scale)) in enumerate(zip(axes[:, 0], series, strict=False)):
        ax.plot(ego["t"], ego[col] * scale, color="black", label="ego")
        _time_marks(ax, marks, legend=k == 0)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("time [s]")
    axes[0, 0].set_title(f"Ego motion states - {title}")
    fig.tight_layout()
    return fig


def _speeds_figure(
    hist: pd.DataFrame, title: str, marks: list[tuple[float, str, str]], colours: dict[str, Any]
) -> Any:
    plt = _pyplot()
    ego, others = hist[hist["role"] == "ego"], hist[hist["role"] != "ego"]
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(ego["t"], ego["speed"], color="black", lw=2.0, label="ego")
    for vid, rows in others.groupby("id"):
        style = "-." if rows["role"].iloc[0] == "platoon" else "-"
        ax.plot(rows["t"], rows["speed"], lw=1.0, ls=style, color=colours[str(vid)],
                label=f"{vid} ({rows['role'].iloc[0]})")  # fmt: skip
    _time_marks(ax, marks, legend=True)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("longitudinal speed [m/s]")
    ax.set_title(f"Speeds - {title}")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8, ncol=2)
    fig.tight_layout()
    return fig


Runs = list[tuple[str, pd.DataFrame, Any]]


def plot_study(out: Path, study: str, kpis: pd.DataFrame) -> list[Path]:
    """Figures across planners (first seed of each): paths (one panel per planner),
    ego motion states, and speeds of the ego and the other controlled vehicles."""
    first = kpis.drop_duplicates("planner")
    runs = [(str(r["planner"]), *_read(out / str(r["run_dir"]))) for _, r in first.iterrows()]
    if not runs:
        return []
    return [
        _study_paths(out, study, runs),
        _study_motion(out, study, runs),
        _study_speeds(out, study, runs),
    ]


def _study_paths(out: Path, study: str, runs: Runs) -> Path:
    plt = _pyplot()
    road = _lanes(runs[0][2])
    fig, axes = plt.subplots(
        len(runs), 1, figsize=(12, 2.4 * len(runs)), sharex=True, squeeze=False
    )
    for ax, (planner, hist, _) in zip(axes[:, 0], runs, strict=True):
        _draw_road(ax, *road)
        ego = hist[hist["role"] == "ego"]
        for vid, rows in hist[hist["role"] != "ego"].groupby("id"):
            ax.plot(rows["x"], rows["y"], lw=1.0, label=f"{vid}")
        ax.plot(ego["x"], ego["y"], color="black", lw=2.0, label="ego")
        ax.set_ylim(float(hist["y"].min()) - 4.0, float(hist["y"].max()) + 4.0)
        ax.set_ylabel("y [m]")
        ax.set_title(planner, fontsize=9)
        ax.legend(loc="upper right", fontsize=6, ncol=4)
    ego_x = pd.concat([h[h["role"] == "ego"]["x"] for _, h, _ in runs])
    axes[-1, 0].set_xlim(float(ego_x.min()) - 30.0, float(ego_x.max()) + 30.0)
    axes[-1, 0].set_xlabel("x [m]")
    fig.suptitle(f"{study}: paths per planner")
    return _save(fig, out / f"{study}_paths.png")


def _study_motion(out: Path, study: str, runs: Runs) -> Path:
    plt = _pyplot()
    fig, axs = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    for ax, (col, label, scale) in zip(axs, _MOTION_SERIES, strict=True):
        for planner, hist, _ in runs:
            ego = hist[hist["role"] == "ego"]
            ax.plot(ego["t"], ego[col] * scale, lw=1.2, label=planner)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7, ncol=3)
    axs[-1].set_xlabel("time [s]")
    axs[0].set_title(f"{study}: ego motion states")
    return _save(fig, out / f"{study}_motion.png")


def _study_speeds(out: Path, study: str, runs: Runs) -> Path:
    plt = _pyplot()
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for planner, hist, _ in runs:
        ego = hist[hist["role"] == "ego"]
        a1.plot(ego["t"], ego["speed"], lw=1.5, label=planner)
        for role, ax in (("obstacle", a2), ("main", a2), ("platoon", a3)):
            group = hist[hist["role"] == role]
            for vid, rows in group.groupby("id"):
                ax.plot(rows["t"], rows["speed"], lw=1.0, label=f"{planner}: {vid}")
    a1.set_ylabel("ego speed [m/s]")
    a2.set_ylabel("obstacle / main-lane speed [m/s]")
    a3.set_ylabel("platoon speeds [m/s]")
    a3.set_xlabel("time [s]")
    for ax in (a1, a2, a3):
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(loc="lower right", fontsize=6, ncol=3)
        else:
            ax.text(
                0.5,
                0.5,
                "no such vehicles in this study",
                ha="center",
                va="center",
                transform=ax.transAxes,
                color="grey",
            )
    a1.set_title(f"{study}: longitudinal speeds")
    return _save(fig, out / f"{study}_speeds.png")


def _save(fig: Any, path: Path, dpi: int = 110) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    _pyplot().close(fig)
    return path
