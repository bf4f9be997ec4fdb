"""``sumo-erss reproduce``: the paper's two studies in SUMO, next to the paper's numbers.

The merge study runs the bundled ``merge`` scenario and the emergency study
``emergency-brake`` with ``cmp``, ``gmp``, ``eramp-nc``, ``eramp-c`` and ``sumo``
(the SUMO baseline uses the sublane model so that its lane change is gradual).
Every run is written to ``DIR/runs/<study>/<planner>/seed<N>/``; the tables
(``table1.csv/.md``, ``emergency.csv/.md``) are built from those per-run
``kpis.csv`` files, and the figures from their trajectories.
"""

from __future__ import annotations

import itertools
import math
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.metrics.export import ensure_writable, replace_folder
from sumo_erss.road.merge import merge_geometry
from sumo_erss.runs import load, run
from sumo_erss.safety import erss
from sumo_erss.safety.params import RSS_PRESETS, VehicleSize, rss_preset
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.viz.figures import plot_study

PLANNERS: tuple[str, ...] = ("cmp", "gmp", "eramp-nc", "eramp-c", "sumo")

#: The paper's Table I (ML m, MT s, AMS m/s, C 1/m, PO).
PAPER_TABLE1: dict[str, tuple[float, float, float, float, bool]] = {
    "cmp": (300.49, 13.52, 22.22, 2.2e-2, True),
    "gmp": (160.23, 12.81, 12.50, 0.8e-2, True),
    "eramp-nc": (128.25, 4.80, 26.72, 0.2e-2, False),
    "eramp-c": (75.24, 3.39, 22.22, 0.4e-2, False),
}

TABLE1_COLUMNS: tuple[str, ...] = (
    "planner",
    "seeds",
    "completed",
    "merge_length_m",
    "merge_time_s",
    "avg_merge_speed_mps",
    "max_curvature_1pm",
    "path_oscillation",
    "collisions_geom",
    "collisions_sumo",
    "min_ttc_s",
    "min_rss_margin_m",
    "max_abs_steer_deg",
    "max_abs_sideslip_rad",
    "lateral_overshoot_m",
    "steer_sign_changes",
    "ego_min_speed_mps",
    "decision_branch",
    "sigmoid_kappa_1pm",
)
EMERGENCY_COLUMNS: tuple[str, ...] = (
    "planner",
    "seeds",
    "completed",
    "collisions_geom",
    "collisions_sumo",
    "ego_min_speed_mps",
    "platoon_max_speed_drop_mps",
    "platoon_first_brake_s",
    "platoon_max_decel_mps2",
    "max_abs_sideslip_rad",
    "max_abs_heading_rad",
    "max_abs_steer_deg",
    "steer_sign_changes",
)


def _overrides(planner: str) -> dict[str, Any]:
    return {"sim.lateral_resolution_m": 0.8} if planner == "sumo" else {}


def _run_all(
    scenario: str, study: str, planners: Sequence[str], seeds: Sequence[int], out: Path
) -> pd.DataFrame:
    rows = []
    for planner in planners:
        for seed in seeds:
            r = run(scenario, planner=planner, seed=seed, overrides=_overrides(planner))
            folder = out / "runs" / study / planner / f"seed{seed}"
            r.write(folder)
            rel = folder.relative_to(out).as_posix()  # relative: the folder moves into place
            facts = _decision_facts(r.events)
            rows.append(pd.read_csv(folder / "kpis.csv").assign(run_dir=rel, **facts))
    return pd.concat(rows, ignore_index=True)


def _decision_facts(events: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """What the last lane-change decision chose: its branch and the committed sigmoid's
    slope (the one started on acceptance when eRAMP-C re-planned it); empty for the
    potential-field planners' kappa."""
    dec = [e for e in events if e["kind"] == "lane_change_decision"]
    last = dec[-1] if dec else {}
    kappa = last.get("kappa_1pm")
    for e in events:
        started = e["kind"] == "sigmoid_start" and e.get("kappa_1pm") is not None
        if started and dec and float(e["t"]) >= float(last["t"]):
            kappa = e["kappa_1pm"]
    return {
        "decision_branch": str(last.get("branch", "")),
        "sigmoid_kappa_1pm": float(kappa) if kappa is not None else float("nan"),
    }


def _summarise(kpis: pd.DataFrame, columns: Sequence[str]) -> pd.DataFrame:
    out = []
    for planner, g in kpis.groupby("planner", sort=False):
        row: dict[str, Any] = {
            "planner": planner,
            "seeds": len(g),
            "completed": int((g["status"] == "completed").sum()),
        }
        for col in columns:
            if col in row:
                continue
            if col in ("decision_branch",):
                vals = g[col].dropna().astype(str) if col in g else pd.Series(dtype=str)
                row[col] = vals.mode().iloc[0] if len(vals) else ""
            elif col == "path_oscillation":
                po = g[col].dropna()
                row[col] = bool(po.astype(bool).any()) if len(po) else None
            elif col.startswith("collisions"):
                row[col] = int(g[col].sum())
            else:
                row[col] = float(pd.to_numeric(g[col], errors="coerce").mean())
        out.append(row)
    return pd.DataFrame(out, columns=list(columns))


def _pct(ours: float, paper: float) -> str:
    if ours != ours or paper == 0:  # NaN
        return "n/a"
    return f"{100.0 * (ours - paper) / paper:+.1f} %"


def _fmt(v: Any, digits: int = 2) -> str:
    if v is None or (isinstance(v, float) and v != v):
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.{digits}f}" if abs(v) >= 0.01 or v == 0 else f"{v:.2e}"
    return str(v)


#: a KPI this much off the paper's (relative) is listed with its reason
_DIFF_SHARE = 0.20
#: the merge interval (docs/kpis.md) runs from 0.2 m of lateral motion to |d| < 0.2 m: on a
#: sigmoid of width W = 3.5 m that is 2 ln((W - 0.2) / 0.2) / kappa of its length
_INTERVAL_LOGIT = 2.0 * math.log((3.5 - 0.2) / 0.2)


def _why(name: str, metric: str, r: pd.Series, facts: dict[str, float]) -> str:
    """The reason, read off the run and the code, why ``metric`` of ``name`` differs."""
    kappa = float(r.get("sigmoid_kappa_1pm", float("nan")))
    branch = str(r.get("decision_branch", ""))
    if name.startswith("eramp"):
        why = []
        if name == "eramp-nc" and branch.startswith("behind"):
            needs, cap = facts["ahead_needs_mps"], facts["cap_mps"]
            if needs == math.inf:
                ahead = "no speed up to 100 m/s lets it merge ahead"
            elif needs > cap:
                ahead = f"needs v_e* >= {needs:.1f} m/s to merge ahead, above the {cap:.0f} m/s cap"
            else:
                ahead = (
                    f"would let it merge ahead from {needs:.1f} m/s (the cap is {cap:.0f}), but "
                    "the gap search preferred the gap behind"
                )
            why.append(
                f"it merges behind the main-lane car (branch {branch}): at the start ineq_1 "
                f"{ahead}, so it lets the car pass (the paper merges ahead at 26.7 m/s)"
            )
        if metric in ("ML", "MT", "C") and kappa == kappa:
            why.append(
                f"its sigmoid's slope is kappa = {kappa:.4f} 1/m ((10a)-(10c), erratum 4: "
                "D_long over the distance to the obstacle, clipped to [kappa_min, kappa_max]); "
                f"the merge interval is {_INTERVAL_LOGIT:.2f}/kappa = "
                f"{_INTERVAL_LOGIT / kappa:.1f} m of it, peak curvature W kappa^2 / (6 sqrt 3) "
                f"= {3.5 * kappa**2 / (6.0 * math.sqrt(3.0)):.2e} 1/m; the paper's ML would "
                f"need kappa = {_INTERVAL_LOGIT / PAPER_TABLE1[name][0]:.4f}"
            )
        return "; ".join(why) or "see docs/errata.md"
    if metric == "AMS" and name == "cmp":
        return f"CMP holds its initial speed ({r['ego_min_speed_mps']:.1f} m/s at the least)"
    if metric == "AMS":
        return (
            f"{name} slows only for a field on its own path at the look-ahead point; the "
            f"main-lane car stays behind or beside it (min speed {r['ego_min_speed_mps']:.1f} "
            "m/s), while the paper's GMP drops below 10 m/s, which takes a field on its path"
        )
    return (
        f"its path settles in the target lane without oscillating (lateral overshoot "
        f"{r['lateral_overshoot_m']:.2f} m, {r['steer_sign_changes']:.0f} steering sign "
        "changes): the paper's baselines oscillate because its main-lane car reacts to the "
        "ego's field ('the path of the obstacle vehicle still oscillates'), ours keeps its "
        "lane (docs/baselines.md)"
    )


def _table1_differences(t: pd.DataFrame, facts: dict[str, float]) -> list[str]:
    """Where our Table I differs from the paper: PO, or ML, MT, AMS or C more than 20 %
    off, each with its reason; collisions."""
    diffs = []
    for _, r in t.iterrows():
        paper = PAPER_TABLE1.get(str(r["planner"]))
        if paper is None:
            continue
        name = str(r["planner"])
        po = r["path_oscillation"]
        if po is not None and po == po and bool(po) != paper[4]:
            diffs.append(
                f"{name} {'shows' if bool(po) else 'shows no'} path oscillation "
                f"(the paper: {'yes' if paper[4] else 'no'}): {_why(name, 'PO', r, facts)}"
            )
        for label, ours, theirs in (
            ("ML", r["merge_length_m"], paper[0]),
            ("MT", r["merge_time_s"], paper[1]),
            ("AMS", r["avg_merge_speed_mps"], paper[2]),
            ("C", r["max_curvature_1pm"], paper[3]),
        ):
            if ours == ours and abs(ours - theirs) > _DIFF_SHARE * theirs:
                diffs.append(
                    f"{name} {label} {_fmt(float(ours))} vs {_fmt(theirs)} "
                    f"({_pct(ours, theirs)}): {_why(name, label, r, facts)}"
                )
        if int(r["collisions_geom"]) + int(r["collisions_sumo"]) > 0:
            diffs.append(f"{name} collided")
    return diffs


def _table1_md(t: pd.DataFrame, scenario: str = "merge") -> str:
    cfg = load(scenario)
    v0 = cfg.ego.speed_mps
    facts = {
        "ahead_needs_mps": _ahead_speed_needed(cfg, cfg.rss.preset or "erss-ramp-paper", v0),
        "cap_mps": _speed_cap_mps(scenario),
    }
    lines = [
        f"# Table I - lane merge (`{scenario}`), ours next to the paper",
        "",
        "| planner | ML ours | ML paper | diff | MT ours | MT paper | diff | AMS ours | AMS paper "
        "| C ours | C paper | PO ours | PO paper | completed | collisions |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for _, r in t.iterrows():
        paper = PAPER_TABLE1.get(str(r["planner"]))
        ml, mt, ams, c, po = paper if paper else (float("nan"),) * 4 + (None,)  # type: ignore[assignment]
        lines.append(
            f"| {r['planner']} | {_fmt(r['merge_length_m'])} | {_fmt(ml)} | "
            f"{_pct(r['merge_length_m'], ml) if paper else 'n/a'} | {_fmt(r['merge_time_s'])} | "
            f"{_fmt(mt)} | {_pct(r['merge_time_s'], mt) if paper else 'n/a'} | "
            f"{_fmt(r['avg_merge_speed_mps'])} | {_fmt(ams)} | "
            f"{_fmt(r['max_curvature_1pm'], 4)} | {_fmt(c, 4)} | "
            f"{_fmt(r['path_oscillation'])} | {_fmt(po)} | {r['completed']}/{r['seeds']} | "
            f"{r['collisions_geom']} geom / {r['collisions_sumo']} sumo |"
        )
    ml_of = {str(p): float(v) for p, v in zip(t["planner"], t["merge_length_m"], strict=True)}
    mt_of = {str(p): float(v) for p, v in zip(t["planner"], t["merge_time_s"], strict=True)}
    lines += ["", "## Headline"]
    if "eramp-c" in ml_of and "gmp" in ml_of:
        dl = 100.0 * (1.0 - ml_of["eramp-c"] / ml_of["gmp"])
        dt = 100.0 * (1.0 - mt_of["eramp-c"] / mt_of["gmp"])
        lines.append(
            f"eRAMP-C vs GMP: {dl:.1f} % shorter merge length and {dt:.1f} % less merge time "
            "(the paper: 53.0 % and 73.5 %)."
        )
    diffs = _table1_differences(t, facts)
    pf = [p for p in ("cmp", "gmp", "eramp-nc", "eramp-c") if p in ml_of]
    if pf:
        best_ml = min(pf, key=lambda p: ml_of[p] if ml_of[p] == ml_of[p] else float("inf"))
        best_mt = min(pf, key=lambda p: mt_of[p] if mt_of[p] == mt_of[p] else float("inf"))
        verdict = "agrees" if best_ml == best_mt == "eramp-c" else "DIFFERS from the paper"
        lines.append(
            f"Shortest ML among the four potential-field planners: {best_ml}; shortest MT: "
            f"{best_mt} - this {verdict} (the paper: eRAMP-C for both)."
        )
    if diffs:
        lines += [
            "",
            f"## Differs from the paper (by more than {100 * _DIFF_SHARE:.0f} %), and why",
            *[f"- {d}" for d in diffs],
        ]
    return "\n".join(lines) + "\n"


#: the initial ego speeds of the sensitivity sweep: ``merge``'s and the paper's (CMP's)
SWEEP_SPEEDS_MPS: tuple[float, ...] = (20.0, 22.22)
_PF = ("cmp", "gmp", "eramp-nc", "eramp-c")
#: the paper's Table I order, shortest / fastest first
_PAPER_ORDER = ("eramp-c", "eramp-nc", "gmp", "cmp")


def _ahead_speed_needed(cfg: ScenarioConfig, preset: str, ego_speed_mps: float) -> float:
    """ineq_1 at the start of ``cfg`` (``merge`` / ``merge-paper``): the least v_e* that
    lets the ego merge ahead of the main-lane car (``safety.erss.merge_ahead_noncoop``;
    rho_lc and positions from the scenario), m/s; inf if no speed up to 100 m/s does."""
    ego, main = cfg.ego, next(v for v in cfg.vehicles if v.id == "main")
    rss = rss_preset(preset)
    size = VehicleSize()
    e = erss.LongState(ego.pos_m - 0.5 * size.length_m, ego_speed_mps, rss, size)
    o = erss.LongState(main.pos_m - 0.5 * size.length_m, main.speed_mps, rss, size)
    r = erss.merge_ahead_noncoop(e, o, cfg.planner.rho_lc_s, 100.0)
    return float(r.speed_mps) if bool(r.feasible) else float("inf")


def _speed_cap_mps(scenario: str = "merge-paper") -> float:
    """``scenario``'s speed cap: the desired speed, at most the target lane's limit."""
    cfg = load(scenario)
    g = merge_geometry(
        cfg.network, cfg.road.target_lanes, cfg.road.merge_lanes, cfg.road.left_lanes
    )
    return min(cfg.planner.desired_speed_mps, g.speed_limit_mps)


def sensitivity(planners: Sequence[str], seed: int) -> pd.DataFrame:
    """merge-paper under every RSS preset and both initial ego speeds: ML, MT and AMS of
    each potential-field planner, eRAMP-NC's branch, and the speed ineq_1 would need."""
    cfg = load("merge-paper")
    rows = []
    for preset in RSS_PRESETS:
        for v0 in SWEEP_SPEEDS_MPS:
            row: dict[str, Any] = {"rss_preset": preset, "ego_speed_mps": v0}
            for planner in (p for p in _PF if p in planners):
                ov = {"rss.preset": preset, "vehicles.ego.speed_mps": v0, **_overrides(planner)}
                r = run("merge-paper", planner=planner, seed=seed, overrides=ov)
                row[f"{planner}_ml_m"] = r.kpis["merge_length_m"]
                row[f"{planner}_mt_s"] = r.kpis["merge_time_s"]
                row[f"{planner}_ams_mps"] = r.kpis["avg_merge_speed_mps"]
                if planner == "eramp-nc":
                    dec = [e for e in r.events if e["kind"] == "lane_change_decision"]
                    row["eramp_nc_branch"] = str(dec[-1]["branch"]) if dec else ""
            row["ahead_needs_mps"] = _ahead_speed_needed(cfg, preset, v0)
            rows.append(row)
    return pd.DataFrame(rows)


def _paper_order(row: pd.Series, metric: str) -> bool:
    """eRAMP-C < eRAMP-NC < GMP < CMP in ``metric`` (``ml_m`` or ``mt_s``)."""
    vals = [row.get(f"{p}_{metric}", float("nan")) for p in _PAPER_ORDER]
    return all(a == a and b == b and a < b for a, b in itertools.pairwise(vals))


def _sensitivity_md(sweep: pd.DataFrame) -> str:
    lines = [
        "# Sensitivity: `merge-paper` over the RSS presets and the initial ego speed",
        "",
        "The paper's ordering is eRAMP-C < eRAMP-NC < GMP < CMP in both ML and MT, with",
        "eRAMP-NC merging *ahead* of the main-lane car (AMS 26.72 m/s). `ahead needs` is the",
        "least ego speed at which `ineq_1` (Definition 1.1) lets it merge ahead at the start,",
        f"from the code; the planner's speed cap is {_speed_cap_mps():.0f} m/s",
        "(`planner.desired_speed_mps`, at most the lane's limit).",
        "",
        "| preset | v0 m/s | ML e-C / e-NC / GMP / CMP | MT e-C / e-NC / GMP / CMP | "
        "e-NC branch | ahead needs m/s | paper's ML order | paper's MT order |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in sweep.iterrows():
        ml = " / ".join(_fmt(r.get(f"{p}_ml_m"), 1) for p in _PAPER_ORDER)
        mt = " / ".join(_fmt(r.get(f"{p}_mt_s"), 1) for p in _PAPER_ORDER)
        lines.append(
            f"| {r['rss_preset']} | {r['ego_speed_mps']:.2f} | {ml} | {mt} | "
            f"{r.get('eramp_nc_branch', '')} | {_fmt(float(r['ahead_needs_mps']), 1)} | "
            f"{_fmt(_paper_order(r, 'ml_m'))} | {_fmt(_paper_order(r, 'mt_s'))} |"
        )
    lines += [
        "",
        "Where `ahead needs` is above the cap, Definition 1 cannot merge ahead of the",
        "main-lane car at the start and eRAMP-NC merges behind it, slower and shorter than",
        "the paper's: that, not the comfort bounds, sets its ML and MT here.",
    ]
    return "\n".join(lines) + "\n"


def _emergency_md(t: pd.DataFrame) -> str:
    lines = [
        "# Emergency study (`emergency-brake`)",
        "",
        "The paper: the platoon drops from 22.22 to 8.31 m/s under CMP; GMP stops the ego;",
        "eRAMP-NC slows the ego to 4.92 m/s, eRAMP-C only to 16.59 m/s; eRAMP sideslip within",
        "+/-0.012 rad, heading within 0.08 rad.",
        "",
        "| planner | completed | collisions | ego min speed m/s | platoon drop m/s | "
        "platoon first braking s | platoon max decel m/s^2 | "
        "max sideslip rad | max heading rad | max steer deg | steer sign changes |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for _, r in t.iterrows():
        lines.append(
            f"| {r['planner']} | {r['completed']}/{r['seeds']} | "
            f"{r['collisions_geom']} geom / {r['collisions_sumo']} sumo | "
            f"{_fmt(r['ego_min_speed_mps'])} | {_fmt(r['platoon_max_speed_drop_mps'])} | "
            f"{_fmt(r['platoon_first_brake_s'])} | {_fmt(r['platoon_max_decel_mps2'])} | "
            f"{_fmt(r['max_abs_sideslip_rad'], 3)} | {_fmt(r['max_abs_heading_rad'], 3)} | "
            f"{_fmt(r['max_abs_steer_deg'])} | {_fmt(r['steer_sign_changes'], 1)} |"
        )
    crashed = [
        str(r["planner"])
        for _, r in t.iterrows()
        if int(r["collisions_geom"]) + int(r["collisions_sumo"]) > 0
    ]
    if crashed:
        lines += [
            "",
            f"Differs from the paper: {', '.join(crashed)} collided in our SUMO "
            "reproduction (the paper shows no collision for any planner).",
        ]
    return "\n".join(lines) + "\n"


#: what ``reproduce`` writes into its folder (and may therefore replace there)
_OWNED = frozenset(
    {"runs", "merge_runs.csv", "merge_paper_runs.csv", "emergency_runs.csv", "table1.csv",
     "table1_paper.csv", "sensitivity.csv", "table1.md", "emergency.csv", "emergency.md"}
)  # fmt: skip


def reproduce(
    out: Path, seeds: Sequence[int] = (1,), planners: Sequence[str] = PLANNERS, figures: bool = True
) -> dict[str, Path]:
    """Run both studies, write the tables (and the figures); returns the files written.

    Everything is written into a folder beside ``out`` that then takes its place, so a
    second call leaves nothing of the first (no stale ``runs/*/seed2``) and an interrupted
    one leaves the previous results whole. A folder holding other files is refused."""
    if not seeds:
        raise InputError("--seeds: reproduce needs at least one seed (--seeds N runs seeds 1-N)")
    if not planners:
        raise InputError("reproduce: needs at least one planner")
    ensure_writable(Path(out), run_folder=False)
    out = Path(out).resolve()
    if out.is_dir():
        foreign = sorted(
            p.name
            for p in out.iterdir()
            if p.name not in _OWNED
            and not (p.suffix == ".png" and p.name.startswith(("merge_", "emergency_")))
        )
        if foreign:
            raise InputError(
                f"--out {out}: holds files reproduce does not write ({', '.join(foreign[:3])}); "
                "give an empty folder or a previous reproduce folder"
            )
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        files = _reproduce_into(tmp, seeds, planners, figures)
        replace_folder(tmp, out)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return {name: out / path.relative_to(tmp) for name, path in files.items()}


def _reproduce_into(
    out: Path, seeds: Sequence[int], planners: Sequence[str], figures: bool
) -> dict[str, Path]:
    merge = _run_all("merge", "merge", planners, seeds, out)
    paper = _run_all("merge-paper", "merge-paper", planners, seeds, out)
    emergency = _run_all("emergency-brake", "emergency", planners, seeds, out)
    merge.to_csv(out / "merge_runs.csv", index=False)
    paper.to_csv(out / "merge_paper_runs.csv", index=False)
    emergency.to_csv(out / "emergency_runs.csv", index=False)
    t1 = _summarise(merge, TABLE1_COLUMNS)
    tp = _summarise(paper, TABLE1_COLUMNS)
    te = _summarise(emergency, EMERGENCY_COLUMNS)
    sweep = sensitivity(planners, seeds[0])
    files = {
        "table1.csv": out / "table1.csv",
        "table1_paper.csv": out / "table1_paper.csv",
        "sensitivity.csv": out / "sensitivity.csv",
        "table1.md": out / "table1.md",
        "emergency.csv": out / "emergency.csv",
        "emergency.md": out / "emergency.md",
    }
    t1.to_csv(files["table1.csv"], index=False, float_format="%.6g")
    tp.to_csv(files["table1_paper.csv"], index=False, float_format="%.6g")
    sweep.to_csv(files["sensitivity.csv"], index=False, float_format="%.6g")
    te.to_csv(files["emergency.csv"], index=False, float_format="%.6g")
    md = _table1_md(t1) + "\n" + _table1_md(tp, "merge-paper") + "\n" + _sensitivity_md(sweep)
    files["table1.md"].write_text(md, encoding="utf-8")
    files["emergency.md"].write_text(_emergency_md(te), encoding="utf-8")
    if figures:
        for study, kpis in (("merge", merge), ("emergency", emergency)):
            for path in plot_study(out, study, kpis):
                files[path.name] = path
    return files
