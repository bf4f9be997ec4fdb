"""Bad input is caught before SUMO starts: exit 2, one line naming the file and the field.

Each case here was accepted before (ran, hung, or failed only inside SUMO after the
warm-up); the numbers are those of the hardening issue.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import pytest

import sumo_erss
from sumo_erss.cli import main
from sumo_erss.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
MERGE = ROOT / "scenarios" / "merge.toml"


def _exit_2(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    t0 = time.perf_counter()
    code = main(list(argv))
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert time.perf_counter() - t0 < 5.0  # refused up front, not after a simulation
    return err


def _scenario(tmp_path: Path, old: str = "", new: str = "", name: str = "s.toml") -> Path:
    """merge.toml with absolute paths and one text replacement."""
    text = MERGE.read_text(encoding="utf-8").replace('"../', f'"{ROOT}/')
    if old:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


# 1. ranges a study could use
@pytest.mark.parametrize(
    ("setting", "field"),
    [
        ("sim.substep_s=1e-9", "sim.substep_s"),
        ("sim.duration_s=1e9", "sim.duration_s"),
        ("sim.step_length_s=5", "sim.step_length_s"),
        ("sim.warmup_s=1e7", "sim.warmup_s"),
        ("planner.sensor_range_m=1e6", "planner.sensor_range_m"),
        ("platoon.time_gap_s=1e3", "platoon.time_gap_s"),
        ("vehicles.ego.speed_mps=500", "vehicles.ego.speed_mps"),
    ],
)
def test_numbers_outside_a_usable_range(
    capsys: pytest.CaptureFixture[str], setting: str, field: str
) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", setting)
    assert field in err and "must be in" in err


# 2. positions against the lane's length
@pytest.mark.parametrize("vid", ["ego", "main"])
def test_a_position_past_the_lane_end(capsys: pytest.CaptureFixture[str], vid: str) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", f"vehicles.{vid}.pos_m=99999")
    assert f"vehicles.{vid}.pos_m" in err and "merge_" in err and "m long" in err
    assert str(MERGE) in err


# 3. what SUMO would reject only after the warm-up
def test_a_lane_beyond_the_edge(capsys: pytest.CaptureFixture[str]) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", "vehicles.main.lane=5")
    assert "vehicles.main.lane" in err and "lanes 0..2" in err


def test_a_speed_far_above_the_limit_and_the_type(capsys: pytest.CaptureFixture[str]) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", "vehicles.main.speed_mps=60")
    assert "vehicles.main.speed_mps" in err and "limit" in err
    # bg_car's maxSpeed is 38 m/s: 39 is within 1.5x the 33.3 m/s limit but above the type
    err = _exit_2(capsys, "run", "merge", "--set", "vehicles.main.speed_mps=39")
    assert "maxSpeed" in err and "bg_car" in err


def test_an_unknown_vehicle_type(capsys: pytest.CaptureFixture[str]) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", "vehicles.main.type_id=bg_bus")
    assert "vehicles.main.type_id" in err and "bg_bus" in err and "ego_car" in err


def test_unknown_and_disconnected_route_edges(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", "vehicles.main.route=merge,nowhere")
    assert "vehicles.main.route" in err and "'nowhere' is not in the network" in err
    err = _exit_2(capsys, "run", "merge", "--set", "vehicles.main.route=main_out,merge")
    assert "vehicles.main.route" in err and "does not follow 'main_out'" in err


@pytest.mark.parametrize(
    "content",
    ["", '<routes>\n    <route id="bg_main" edges="main_in merge'],
    ids=["empty", "truncated"],
)
def test_an_empty_or_truncated_route_file(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, content: str
) -> None:
    routes = tmp_path / "bad.rou.xml"
    routes.write_text(content, encoding="utf-8")
    toml = _scenario(
        tmp_path,
        f'none = "{ROOT}/routes/onramp_none.rou.xml"',
        f'none = "{routes}"',
    )
    err = _exit_2(capsys, "run", str(toml))
    assert str(routes) in err and "not well-formed XML" in err and "demand 'none'" in err


def test_a_truncated_additional_file(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    vtypes = tmp_path / "vtypes.add.xml"
    text = (ROOT / "routes" / "vtypes.add.xml").read_text(encoding="utf-8")
    vtypes.write_text(text[: len(text) // 2], encoding="utf-8")
    toml = _scenario(tmp_path, f'"{ROOT}/routes/vtypes.add.xml"', f'"{vtypes}"')
    err = _exit_2(capsys, "run", str(toml))
    assert str(vtypes) in err and "additional file" in err


# 4. scripted lanes against the road
def test_a_swerve_to_a_lane_that_does_not_exist(capsys: pytest.CaptureFixture[str]) -> None:
    err = _exit_2(capsys, "run", "emergency-swerve", "--set", "vehicles.fv.swerve_to_lane=9")
    assert "vehicles.fv.swerve_to_lane" in err and "lanes 0..1" in err


# 5. values accepted without a word
def test_rss_command_rejects_impossible_speeds(capsys: pytest.CaptureFixture[str]) -> None:
    assert "--v-rear" in _exit_2(capsys, "rss", "--v-rear", "nan")
    assert "--v-rear" in _exit_2(capsys, "rss", "--v-rear", "-5")
    assert "--v-front" in _exit_2(capsys, "rss", "--v-front", "inf")


@pytest.mark.parametrize(
    ("setting", "needle"),
    [
        ("name=", "name: must be a non-empty"),
        ("road.left_lanes=9", "road.left_lanes: the target lanes have at most 1"),
        ("v2v.non_responsive=ghost", "v2v.non_responsive: no vehicle 'ghost'"),
        ("vehicles.main.depart_s=1000", "vehicles.main.depart_s"),
    ],
)
def test_silently_accepted_values(
    capsys: pytest.CaptureFixture[str], setting: str, needle: str
) -> None:
    assert needle in _exit_2(capsys, "run", "merge", "--set", setting)


# 6. the documented V2V delay range is the one checked
def test_v2v_delay_range_is_one_thing(capsys: pytest.CaptureFixture[str]) -> None:
    err = _exit_2(capsys, "run", "merge", "--set", "v2v.delay_s=60")
    assert "v2v.delay_s: must be in [0, 10] s" in err and "comm_delay" not in err
    cfg = sumo_erss.api.load("merge", overrides={"v2v.delay_s": 10})
    assert cfg.v2v.delay_s == 10.0


# 7. the Python API raises InputError with the field named
@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"scenario": 123}, "scenario:"),
        ({"scenario": None}, "scenario:"),
        ({"scenario": "merge", "overrides": "sim.duration_s=5"}, "overrides:"),
        ({"scenario": "merge", "overrides": ["sim.duration_s=5"]}, "overrides:"),
        (
            {"scenario": "merge", "overrides": {"sim.duration_s": [5]}},
            "overrides['sim.duration_s']",
        ),
        ({"scenario": "merge", "gui": "no"}, "gui:"),
        ({"scenario": "merge", "seed": -5}, "seed:"),
        ({"scenario": "merge", "seed": 1.5}, "seed:"),
        ({"scenario": "merge", "planner": 7}, "planner:"),
    ],
)
def test_python_api_wrong_types(kwargs: dict[str, object], needle: str) -> None:
    scenario = kwargs.pop("scenario")
    with pytest.raises(InputError, match=None) as err:
        sumo_erss.run(scenario, **kwargs)  # type: ignore[arg-type]
    assert needle in str(err.value)


def test_a_list_value_sets_a_list_field() -> None:
    cfg = sumo_erss.api.load("merge", overrides={"v2v.non_responsive": ["main"]})
    assert cfg.v2v.non_responsive == ("main",)


# 8. atomic run folders
def test_a_run_folder_holds_one_run_or_the_previous_one(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import json

    import pandas as pd

    out = tmp_path / "run"
    first = sumo_erss.run("merge", planner="eramp-nc", seed=1)
    first.write(out)
    (out / "paths.png").write_bytes(b"old figure")
    second = sumo_erss.run("merge", planner="eramp-c", seed=2)

    def torn(self: pd.DataFrame, *args: object, **kwargs: object) -> None:
        raise OSError(28, "No space left on device")

    with monkeypatch.context() as m:  # the write fails half-way: the first run stays whole
        m.setattr(pd.DataFrame, "to_csv", torn)
        with pytest.raises(InputError, match="cannot be written"):
            second.write(out)
    meta = json.loads((out / "run.json").read_text())
    assert meta["seed"] == 1 and pd.read_csv(out / "kpis.csv")["seed"].iloc[0] == 1
    assert (out / "paths.png").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no temporary left
    second.write(out)  # the new run replaces the folder: no file of the old run is left,
    # but plot's figure (not a run's file) is kept as it was (issue 27, item 13 a)
    assert sorted(p.name for p in out.iterdir()) == [
        "kpis.csv", "merges.csv", "paths.png", "run.json", "trajectory.csv"
    ]  # fmt: skip
    assert (out / "paths.png").read_bytes() == b"old figure"
    assert json.loads((out / "run.json").read_text())["seed"] == 2


def test_a_folder_with_other_files_is_not_replaced(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    (tmp_path / "notes.txt").write_text("mine")
    err = _exit_2(capsys, "run", "merge", "--out", str(tmp_path))
    assert "notes.txt" in err and (tmp_path / "notes.txt").read_text() == "mine"


# 9. one folder, one writer
def test_a_second_writer_of_the_same_folder_is_refused(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    from sumo_erss.metrics.export import claim_folder

    out = tmp_path / "run"
    with claim_folder(out):
        err = _exit_2(capsys, "run", "merge", "--out", str(out))
    assert "another run is writing this folder" in err
    assert not out.exists()
    assert main(["run", "merge", "--out", str(out)]) == 0  # free again


# 10. interrupts: one line, nothing half-written, the earlier run intact
@pytest.mark.parametrize("sig", ["SIGINT", "SIGTERM"])
def test_an_interrupted_run_writes_nothing_and_keeps_the_earlier_run(
    tmp_path: Path, sig: str
) -> None:
    import os
    import signal
    import subprocess
    import sys

    out = tmp_path / "run"
    assert main(["run", "merge", "--seed", "7", "--out", str(out)]) == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    env = {**os.environ, "PYTHONPATH": str(ROOT / "tests")}
    cmd = [sys.executable, "-m", "sumo_erss", "run", "merge", "--out", str(out),
           "--planner", "study_planners:HangingPlanner"]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    time.sleep(3.0)  # the run has started and hangs in its planner
    proc.send_signal(getattr(signal, sig))
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 130, err
    assert err.strip().splitlines() == [f"sumo-erss: interrupted; nothing was written to {out}"]
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no lock left behind


# 12. plot on folders that are not a run's
@pytest.mark.parametrize(
    ("traj", "meta", "needle"),
    [
        ("a,b\n1,2\n", "{}", "missing columns"),
        (None, "[1, 2]", "expected a JSON object"),
        (None, '{"scenario": "merge", "seed"', "not a readable run.json"),
        ("HEADER", '{"status": "error", "reason": "SUMO did not start"}', "no ego rows"),
    ],
    ids=["foreign-trajectory", "json-array", "truncated-json", "error-run"],
)
def test_plot_refuses_folders_it_cannot_draw(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, traj: str | None, meta: str, needle: str
) -> None:
    pytest.importorskip("matplotlib")
    from sumo_erss.sim.recorder import TRAJECTORY_COLUMNS

    run = tmp_path / "run"
    sumo_erss.run("merge", overrides={"sim.duration_s": 3}).write(run)
    if traj == "HEADER":
        traj = ",".join(TRAJECTORY_COLUMNS) + "\n"
    if traj is not None:
        (run / "trajectory.csv").write_text(traj)
    (run / "run.json").write_text(meta)
    err = _exit_2(capsys, "plot", str(run))
    assert needle in err and str(run) in err
    assert not list(run.glob("*.png"))


# 13. reproduce twice into one folder
def test_reproduce_twice_leaves_nothing_of_the_first_call(tmp_path: Path) -> None:
    import pandas as pd

    from sumo_erss.reproduce import reproduce

    out = tmp_path / "repro"
    reproduce(out, seeds=(1, 2), planners=("eramp-nc",), figures=False)
    assert (out / "runs" / "merge" / "eramp-nc" / "seed2").is_dir()
    files = reproduce(out, seeds=(1,), planners=("eramp-nc",), figures=False)
    assert not (out / "runs" / "merge" / "eramp-nc" / "seed2").exists()
    assert sorted(p.name for p in (out / "runs" / "merge" / "eramp-nc").iterdir()) == ["seed1"]
    assert all(p.exists() and p.is_relative_to(out) for p in files.values())
    runs = pd.read_csv(out / "merge_runs.csv")
    assert list(runs["run_dir"]) == ["runs/merge/eramp-nc/seed1"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["repro"]
    (out / "mine.txt").write_text("x")
    with pytest.raises(InputError, match="mine.txt"):
        reproduce(out, seeds=(1,), planners=("eramp-nc",), figures=False)


# 14. --gui without a display fails at once
def test_gui_without_a_display_fails_fast(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    t0 = time.perf_counter()
    err = _exit_2(capsys, "run", "merge", "--gui")
    assert time.perf_counter() - t0 < 2.0
    assert "--gui: no display" in err


# 16. a controlled ego leaves at the end of its route
def test_the_ego_leaves_at_the_end_of_its_route() -> None:
    r = sumo_erss.run(
        "merge", planner="eramp-nc", overrides={"sim.post_merge_s": 300, "sim.duration_s": 400}
    )
    ego = r.history[r.history["role"] == "ego"]
    road_end = 698.5 + 3.14 + 248.36  # main_in, the junction, merge ... up to main_out's end
    assert r.status == "completed" and "end of its route" in r.reason
    assert "route_end" in [e["kind"] for e in r.events]
    # it drove on to s = 2709 m on this 1.7 km road before; now it stops at the road's end
    assert ego["s"].max() < 1705.0 and ego["s"].max() > road_end
    assert ego["t"].max() < 100.0


# 15. a delayed insertion starts RSS-safe
def _start_margin(r: sumo_erss.RunResult) -> float:
    ego = r.history[r.history["role"] == "ego"]
    return float(ego["lead_rss_margin_m"].iloc[0])


def test_a_delayed_ego_starts_rss_safe_behind_its_leader() -> None:
    """merge-dense seed 35: SUMO inserts the ego late, at 24 m/s, just behind a slower ramp
    car (the takeover began 52 m inside D_rss^long and braked hard); now it starts at the
    highest RSS-safe speed behind it and says so."""
    r = sumo_erss.run("merge-dense", planner="eramp-c", seed=35)
    limited = [e for e in r.events if e["kind"] == "insert_speed_limited"]
    assert len(limited) == 1 and limited[0]["to_mps"] < limited[0]["from_mps"]
    assert _start_margin(r) >= 0.0
    ego = r.history[r.history["role"] == "ego"]
    assert float(ego["speed"].iloc[0]) == pytest.approx(limited[0]["to_mps"], abs=0.3)
    assert r.kpis["collisions_geom"] == 0 and r.kpis["collisions_sumo"] == 0


@pytest.mark.slow
def test_no_merge_dense_run_starts_in_rss_violation() -> None:
    for planner in ("eramp-c", "eramp-nc"):
        for seed in range(1, 61):
            r = sumo_erss.run("merge-dense", planner=planner, seed=seed)
            assert _start_margin(r) >= 0.0 or math.isnan(_start_margin(r)), (planner, seed)


def test_a_users_figure_in_the_out_folder_is_never_deleted(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "thesis.pdf").write_bytes(b"%PDF")
    err = _exit_2(capsys, "run", "merge", "--out", str(tmp_path))
    assert "thesis.pdf" in err and (tmp_path / "thesis.pdf").exists()
    monkeypatch.chdir(tmp_path)
    assert "current folder" in _exit_2(capsys, "run", "merge", "--out", ".")
