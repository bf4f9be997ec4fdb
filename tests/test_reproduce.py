"""A short `sumo-erss reproduce`: files, complete columns, numbers equal to the per-run KPIs."""

from pathlib import Path

import pandas as pd
import pytest

from sumo_erss.reproduce import reproduce
from sumo_erss.reproduce.paper import EMERGENCY_COLUMNS, TABLE1_COLUMNS


def test_short_reproduce(tmp_path: Path) -> None:
    files = reproduce(tmp_path, seeds=(1,), planners=("eramp-nc", "eramp-c"), figures=True)
    for name in (
        "table1.csv",
        "table1.md",
        "emergency.csv",
        "emergency.md",
        "merge_paths.png",
        "merge_motion.png",
        "merge_speeds.png",
        "emergency_paths.png",
        "emergency_motion.png",
        "emergency_speeds.png",
    ):
        assert files[name].is_file() and files[name].stat().st_size > 0, name
    t1 = pd.read_csv(tmp_path / "table1.csv")
    te = pd.read_csv(tmp_path / "emergency.csv")
    assert list(t1.columns) == list(TABLE1_COLUMNS)
    assert list(te.columns) == list(EMERGENCY_COLUMNS)
    for planner in ("eramp-nc", "eramp-c"):
        run = pd.read_csv(tmp_path / "runs" / "merge" / planner / "seed1" / "kpis.csv").iloc[0]
        row = t1[t1["planner"] == planner].iloc[0]
        for col in ("merge_length_m", "merge_time_s", "avg_merge_speed_mps", "min_ttc_s"):
            assert row[col] == pytest.approx(run[col], rel=1e-5), (planner, col)
        run_e = pd.read_csv(tmp_path / "runs" / "emergency" / planner / "seed1" / "kpis.csv")
        row_e = te[te["planner"] == planner].iloc[0]
        assert row_e["ego_min_speed_mps"] == pytest.approx(
            run_e.iloc[0]["ego_min_speed_mps"], rel=1e-5
        )
    md = (tmp_path / "table1.md").read_text(encoding="utf-8")
    assert "75.24" in md and "128.25" in md  # the paper's values stand next to ours


def test_eramp_c_merges_fastest_and_eramp_does_not_oscillate(tmp_path: Path) -> None:
    """On our reproduction of the paper's merge: of the four potential-field planners
    eRAMP-C has the shortest MT; the eRAMP planners show no path oscillation. (With one
    geometric merge interval for all, eRAMP-NC's ML is the shortest: it changes lanes
    slower, behind the main-lane car; table1.md says so.) The headline is computed from
    the table."""
    pf = ("cmp", "gmp", "eramp-nc", "eramp-c")
    reproduce(tmp_path, seeds=(1,), planners=pf, figures=False)
    t1 = pd.read_csv(tmp_path / "table1.csv").set_index("planner")
    assert set(t1.index) == set(pf)
    assert t1["merge_time_s"].idxmin() == "eramp-c", t1["merge_time_s"]
    for planner in ("eramp-nc", "eramp-c"):
        assert not bool(t1.loc[planner, "path_oscillation"]), planner
    md = (tmp_path / "table1.md").read_text(encoding="utf-8")
    ml, mt = t1["merge_length_m"], t1["merge_time_s"]
    dl = 100.0 * (1.0 - ml["eramp-c"] / ml["gmp"])
    dt = 100.0 * (1.0 - mt["eramp-c"] / mt["gmp"])
    assert f"eRAMP-C vs GMP: {dl:.1f} % shorter merge length and {dt:.1f} % less" in md
    agrees = ml.idxmin() == mt.idxmin() == "eramp-c"
    assert ("DIFFERS from the paper" in md) is not agrees


def test_merge_paper_and_the_sensitivity_sweep(tmp_path: Path) -> None:
    """reproduce also runs `merge-paper` and sweeps it over every RSS preset and both initial
    ego speeds. Where ineq_1 (computed by the code) needs more than the planner's speed cap
    to merge ahead of the main-lane car, eRAMP-NC must have merged behind it."""
    from sumo_erss.reproduce.sensitivity import SWEEP_SPEEDS_MPS, speed_cap_mps
    from sumo_erss.safety.params import RSS_PRESETS

    reproduce(tmp_path, seeds=(1,), planners=("eramp-nc", "eramp-c"), figures=False)
    tp = pd.read_csv(tmp_path / "table1_paper.csv")
    assert set(tp["planner"]) == {"eramp-nc", "eramp-c"}
    run = pd.read_csv(tmp_path / "runs" / "merge-paper" / "eramp-c" / "seed1" / "kpis.csv")
    assert tp.set_index("planner").loc["eramp-c", "merge_time_s"] == pytest.approx(
        run.iloc[0]["merge_time_s"]
    )
    sweep = pd.read_csv(tmp_path / "sensitivity.csv")
    assert len(sweep) == len(RSS_PRESETS) * len(SWEEP_SPEEDS_MPS)
    cap = speed_cap_mps()
    for _, r in sweep.iterrows():
        if r["ahead_needs_mps"] > cap:
            assert r["eramp_nc_branch"] == "behind", r
    # the presets differ: the conservative one needs a much faster ego to merge ahead
    needs = sweep.groupby("rss_preset")["ahead_needs_mps"].first()
    assert needs["ieee9304756-conservative"] > needs["ieee9304756-aggressive"] + 10.0
    md = (tmp_path / "table1.md").read_text(encoding="utf-8")
    assert "# Table I - lane merge (`merge-paper`)" in md and "# Sensitivity" in md


def test_every_difference_from_table_i_says_why(tmp_path: Path) -> None:
    """table1.md lists each KPI more than 20 % off the paper's with a reason read off the
    run: eRAMP-NC's branch and the ineq_1 speed it would need to merge ahead, the
    sigmoid's slope and the merge length it implies, the baselines' overshoot."""
    import math

    from sumo_erss.reproduce.paper import PAPER_TABLE1
    from sumo_erss.reproduce.tables import INTERVAL_LOGIT

    pf = ("cmp", "eramp-nc", "eramp-c")
    reproduce(tmp_path, seeds=(1,), planners=pf, figures=False)
    t1 = pd.read_csv(tmp_path / "table1.csv").set_index("planner")
    md = (tmp_path / "table1.md").read_text(encoding="utf-8").split("# Table I")[1]
    listed = [ln for ln in md.splitlines() if ln.startswith("- ")]
    cols = {"ML": "merge_length_m", "MT": "merge_time_s", "AMS": "avg_merge_speed_mps"}
    for planner in pf:
        paper = dict(zip(("ML", "MT", "AMS"), PAPER_TABLE1[planner][:3], strict=True))
        for label, col in cols.items():
            off = abs(t1.loc[planner, col] - paper[label]) > 0.2 * paper[label]
            line = [ln for ln in listed if ln.startswith(f"- {planner} {label} ")]
            assert bool(line) == bool(off), (planner, label, line)
            if line:
                reason = line[0].split("): ", 1)[1]
                assert len(reason) > 40, line[0]
    kappa = float(t1.loc["eramp-c", "sigmoid_kappa_1pm"])
    assert math.isfinite(kappa) and f"kappa = {kappa:.4f}" in md
    # the merge interval of that sigmoid is the ML measured, within a step of travel
    ml = float(t1.loc["eramp-c", "merge_length_m"])
    assert abs(INTERVAL_LOGIT / kappa - ml) < 0.1 * ml
    if str(t1.loc["eramp-nc", "decision_branch"]).startswith("behind"):
        assert "ineq_1 needs v_e* >=" in md


def test_no_seeds_is_bad_input_before_any_run(tmp_path: Path) -> None:
    from sumo_erss.errors import InputError

    with pytest.raises(InputError, match="--seeds: reproduce needs at least one seed"):
        reproduce(tmp_path / "r", seeds=[])
    assert not (tmp_path / "r").exists()
