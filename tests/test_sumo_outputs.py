"""SUMO's own outputs from a run (sim.sumo_outputs, --sumo-output) and sim.sumo_args."""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd
import pytest
import sumolib

import sumo_erss
from sumo_erss.errors import InputError

_SHORT = {"sim.duration_s": 20.0}


def _sumo_tmp_folders() -> set[Path]:
    return set(Path(tempfile.gettempdir()).glob("sumo-erss-sumo-*"))


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "sumo_erss", *args], cwd=cwd, capture_output=True, text=True
    )


def test_fcd_tripinfo_and_ssm_files_that_sumolib_reads(tmp_path: Path) -> None:
    out = tmp_path / "run"
    before = _sumo_tmp_folders()
    p = _cli("run", "merge-dense", "--seed", "2", "--set", "sim.duration_s=20",
             "--sumo-output", "fcd,tripinfo,ssm", "--out", str(out), cwd=tmp_path)  # fmt: skip
    assert p.returncode in (0, 1), p.stderr
    sumo = out / "sumo"
    assert sorted(f.name for f in sumo.iterdir()) == ["fcd.xml", "ssm.xml", "tripinfo.xml"]
    traj = pd.read_csv(out / "trajectory.csv")
    ego = traj[traj["id"] == "ego"]
    # fcd: a timestep per SUMO step, with the ego (moved by moveToXY) in each step we drove it
    steps = list(sumolib.xml.parse(str(sumo / "fcd.xml"), "timestep"))
    ego_times = {
        round(float(ts.time), 3) for ts in steps for v in (ts.vehicle or []) if v.id == "ego"
    }
    assert len(steps) >= len(ego)
    ours = sorted({round(float(t), 3) for t in ego["t"]})
    # (SUMO has not written the very last step when the run closes it)
    assert set(ours[:-1]) <= ego_times and len(ours) > 50
    # tripinfo: every vehicle, the ego too (still driving at the end: written unfinished)
    trips = {t.id: t for t in sumolib.output.parse(str(sumo / "tripinfo.xml"), "tripinfo")}
    assert "ego" in trips and len(trips) > 5
    # the SSM device rode in every vehicle
    assert all("ssm_" in str(t.devices) for t in trips.values())
    root = sumolib.xml.parse(str(sumo / "ssm.xml"), "SSMLog")
    assert next(root) is not None
    # the temporary folder SUMO wrote into is gone
    assert _sumo_tmp_folders() <= before


def test_csv_format(tmp_path: Path) -> None:
    r = sumo_erss.run(
        "merge",
        overrides={**_SHORT, "sim.sumo_outputs": "fcd,tripinfo", "sim.sumo_output_format": "csv"},
    )
    try:
        out = r.write(tmp_path / "run")
    finally:
        r.discard_sumo_files()
    fcd = pd.read_csv(out / "sumo" / "fcd.csv", sep=";")
    assert {"timestep_time", "vehicle_id", "vehicle_x", "vehicle_angle"} <= set(fcd.columns)
    assert (fcd["vehicle_id"] == "ego").any()
    assert not any(p.exists() for p in r.sumo_files.values())  # discarded


def test_sumo_args_pass_through(tmp_path: Path) -> None:
    stats = tmp_path / "stats.xml"
    sumo_erss.run("merge", overrides={**_SHORT, "sim.sumo_args": f"--statistic-output,{stats}"})
    assert stats.is_file() and "vehicles" in stats.read_text()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        ("--step-length,0.2", "--step-length is set by the co-simulation"),
        ("--collision.action,teleport", "--collision.action is set by the co-simulation"),
        ("--emision-output,x.xml", "did you mean --emission-output"),
        ("x.xml", "must start with an option"),
    ],
)
def test_bad_sumo_args_are_refused_before_sumo_starts(args: str, message: str) -> None:
    with pytest.raises(InputError, match=message):
        sumo_erss.run("merge", overrides={"sim.sumo_args": args})


def test_cli_refusals_exit_2_with_one_line(tmp_path: Path) -> None:
    no_out = _cli("run", "merge", "--sumo-output", "fcd", cwd=tmp_path)
    assert no_out.returncode == 2 and "--out" in no_out.stderr
    assert len(no_out.stderr.strip().splitlines()) == 1
    bad = _cli("run", "merge", "--sumo-output", "fcd,emissions", "--out", "x", cwd=tmp_path)
    assert bad.returncode == 2 and "sim.sumo_outputs: must be among fcd" in bad.stderr
    fmt = _cli("run", "merge", "--sumo-output", "fcd", "--sumo-output-format", "json",
               "--out", "x", cwd=tmp_path)  # fmt: skip
    assert fmt.returncode == 2 and "xml, csv, parquet" in fmt.stderr
    assert not (tmp_path / "x").exists()


def test_a_study_refuses_bad_sumo_args_before_any_run(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="did you mean --emission-output"):
        sumo_erss.study(
            scenarios="merge", planners="eramp-nc", seeds="1-2",
            overrides={"sim.sumo_args": "--emision-output,x.xml"}, out=tmp_path / "s",
        )  # fmt: skip
    assert not (tmp_path / "s" / "runs.csv").exists()
