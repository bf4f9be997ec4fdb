"""``sumo-erss reproduce``: the paper's two studies in SUMO, next to the paper's numbers.

The merge study runs the bundled ``merge`` scenario and the emergency study
``emergency-brake`` with ``cmp``, ``gmp``, ``eramp-nc``, ``eramp-c`` and ``sumo``
(the SUMO baseline uses the sublane model so that its lane change is gradual).
Every run is written to ``DIR/runs/<study>/<planner>/seed<N>/``; the tables
(``table1.csv/.md``, ``emergency.csv/.md``) are built from those per-run
``kpis.csv`` files, and the figures from their trajectories.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.metrics.export import ensure_writable, replace_folder
from sumo_erss.reproduce.paper import EMERGENCY_COLUMNS, PLANNERS, TABLE1_COLUMNS, planner_overrides
from sumo_erss.reproduce.sensitivity import sensitivity, sensitivity_md
from sumo_erss.reproduce.tables import emergency_md, summarise, table1_md
from sumo_erss.runs import run
from sumo_erss.viz.figures import plot_study


def _run_all(
    scenario: str, study: str, planners: Sequence[str], seeds: Sequence[int], out: Path
) -> pd.DataFrame:
    rows = []
    for planner in planners:
        for seed in seeds:
            r = run(scenario, planner=planner, seed=seed, overrides=planner_overrides(planner))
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
    t1 = summarise(merge, TABLE1_COLUMNS)
    tp = summarise(paper, TABLE1_COLUMNS)
    te = summarise(emergency, EMERGENCY_COLUMNS)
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
    md = table1_md(t1) + "\n" + table1_md(tp, "merge-paper") + "\n" + sensitivity_md(sweep)
    files["table1.md"].write_text(md, encoding="utf-8")
    files["emergency.md"].write_text(emergency_md(te), encoding="utf-8")
    if figures:
        for study, kpis in (("merge", merge), ("emergency", emergency)):
            for path in plot_study(out, study, kpis):
                files[path.name] = path
    return files
