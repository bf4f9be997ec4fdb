"""Table I and the emergency table: the runs' KPIs per planner next to the paper's, and
each difference from the paper with its reason read off the runs."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import pandas as pd

from sumo_erss.reproduce.paper import PAPER_TABLE1, fmt, pct
from sumo_erss.reproduce.sensitivity import ahead_speed_needed, speed_cap_mps
from sumo_erss.runs import load


def summarise(kpis: pd.DataFrame, columns: Sequence[str]) -> pd.DataFrame:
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


#: a KPI this much off the paper's (relative) is listed with its reason
_DIFF_SHARE = 0.20
#: the merge interval (docs/kpis.md) runs from 0.2 m of lateral motion to |d| < 0.2 m: on a
#: sigmoid of width W = 3.5 m that is 2 ln((W - 0.2) / 0.2) / kappa of its length
INTERVAL_LOGIT = 2.0 * math.log((3.5 - 0.2) / 0.2)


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
                f"the merge interval is {INTERVAL_LOGIT:.2f}/kappa = "
                f"{INTERVAL_LOGIT / kappa:.1f} m of it, peak curvature W kappa^2 / (6 sqrt 3) "
                f"= {3.5 * kappa**2 / (6.0 * math.sqrt(3.0)):.2e} 1/m; the paper's ML would "
                f"need kappa = {INTERVAL_LOGIT / PAPER_TABLE1[name][0]:.4f}"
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
                    f"{name} {label} {fmt(float(ours))} vs {fmt(theirs)} "
                    f"({pct(ours, theirs)}): {_why(name, label, r, facts)}"
                )
        if int(r["collisions_geom"]) + int(r["collisions_sumo"]) > 0:
            diffs.append(f"{name} collided")
    return diffs


def table1_md(t: pd.DataFrame, scenario: str = "merge") -> str:
    cfg = load(scenario)
    v0 = cfg.ego.speed_mps
    facts = {
        "ahead_needs_mps": ahead_speed_needed(cfg, cfg.rss.preset or "erss-ramp-paper", v0),
        "cap_mps": speed_cap_mps(scenario),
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
            f"| {r['planner']} | {fmt(r['merge_length_m'])} | {fmt(ml)} | "
            f"{pct(r['merge_length_m'], ml) if paper else 'n/a'} | {fmt(r['merge_time_s'])} | "
            f"{fmt(mt)} | {pct(r['merge_time_s'], mt) if paper else 'n/a'} | "
            f"{fmt(r['avg_merge_speed_mps'])} | {fmt(ams)} | "
            f"{fmt(r['max_curvature_1pm'], 4)} | {fmt(c, 4)} | "
            f"{fmt(r['path_oscillation'])} | {fmt(po)} | {r['completed']}/{r['seeds']} | "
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


def emergency_md(t: pd.DataFrame) -> str:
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
            f"{fmt(r['ego_min_speed_mps'])} | {fmt(r['platoon_max_speed_drop_mps'])} | "
            f"{fmt(r['platoon_first_brake_s'])} | {fmt(r['platoon_max_decel_mps2'])} | "
            f"{fmt(r['max_abs_sideslip_rad'], 3)} | {fmt(r['max_abs_heading_rad'], 3)} | "
            f"{fmt(r['max_abs_steer_deg'])} | {fmt(r['steer_sign_changes'], 1)} |"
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
