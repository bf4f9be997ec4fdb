"""A study's table in real SUMO: no row is ever lost, ids stay text, the lock never
follows a link, a run's folder or a missing extra is refused before anything is written."""

from __future__ import annotations

import io
import os
import sys
from pathlib import Path

import pandas as pd
import pytest

import sumo_erss
from sumo_erss.cli import main
from sumo_erss.errors import InputError
from sumo_erss.studies.batch import run_study
from sumo_erss.studies.frames import read_runs
from sumo_erss.studies.grid import StudySpec
from sumo_erss.studies.table import REJECTED_CSV, StudyFolder

ONE = StudySpec(("merge",), ("eramp-nc",), (1, 2))


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A real two-run study folder; tests copy its files."""
    out = tmp_path_factory.mktemp("t") / "study"
    run_study(ONE, out, workers=1, quiet=True)
    return out


def _copy(src: Path, dst: Path) -> Path:
    dst.mkdir(parents=True)
    for name in ("runs.csv", "study.json", "events.jsonl"):
        (dst / name).write_bytes((src / name).read_bytes())
    return dst


def test_a_row_with_a_wrong_cell_count_is_kept_aside_counted_and_run_again(
    study: Path, tmp_path: Path
) -> None:
    out = _copy(study, tmp_path / "s")
    header, first, second = (out / "runs.csv").read_text().splitlines()
    broken = second + ",an extra cell"
    (out / "runs.csv").write_text("\n".join([header, first, broken]) + "\n")
    stream = io.StringIO()
    res = run_study(ONE, out, workers=1, stream=stream)
    assert res.rejected == 1 and res.ran == 1  # the run without a row is run again
    assert (out / REJECTED_CSV).read_text() == broken + "\n"  # nothing lost
    notes = [x for x in stream.getvalue().splitlines() if x.startswith("note:")]
    assert len(notes) == 1 and "1 row(s)" in notes[0] and REJECTED_CSV in notes[0]
    assert len(pd.read_csv(out / "runs.csv")) == 2


def test_a_run_recorded_twice_keeps_its_earlier_row_aside(study: Path, tmp_path: Path) -> None:
    out = _copy(study, tmp_path / "s")
    lines = (out / "runs.csv").read_text().splitlines()
    earlier = lines[1].replace(",completed,", ",merge_failed,", 1)
    (out / "runs.csv").write_text("\n".join([lines[0], earlier, *lines[1:]]) + "\n")
    res = run_study(ONE, out, workers=1, quiet=True)
    assert res.rejected == 1 and res.ran == 0
    assert (out / REJECTED_CSV).read_text() == earlier + "\n"


def test_ids_are_read_as_text(study: Path, tmp_path: Path) -> None:
    out = _copy(study, tmp_path / "s")
    runs = pd.read_csv(out / "runs.csv", dtype=str, keep_default_na=False)
    runs.loc[0, "run_id"], runs.loc[1, "run_id"] = "123e4567", "NA"
    runs.to_csv(out / "runs.csv", index=False)
    back = read_runs(out)
    assert list(back["run_id"]) == ["123e4567", "NA"]
    assert back["merge_length_m"].dtype == float


def test_a_table_that_is_not_a_studys_is_bad_input(tmp_path: Path) -> None:
    out = tmp_path / "s"
    r = sumo_erss.run("merge", planner="eramp-nc", overrides={"sim.duration_s": 5})
    r.write(out)
    (out / "kpis.csv").rename(out / "runs.csv")  # a run's table where a study's goes
    (out / "study.json").write_text('{"grid": {}}')
    with pytest.raises(InputError, match=r"runs.csv: not a study table; missing columns: run_id"):
        read_runs(out)
    assert main(["study", "report", str(out)]) == 2


def test_the_lock_never_follows_a_planted_link(tmp_path: Path) -> None:
    out = tmp_path / "s"
    out.mkdir()
    victim = tmp_path / "victim"
    victim.write_text("precious\n")
    os.symlink(victim, out / ".lock")
    with (
        pytest.raises(InputError, match=r"\.lock is a symbolic link"),
        StudyFolder(out, ("run_id",), {}),
    ):
        pass
    os.unlink(out / ".lock")
    os.symlink(tmp_path / "absent", out / ".lock")  # a dangling one would be created
    with pytest.raises(InputError, match="symbolic link"):
        run_study(ONE, out, quiet=True)
    assert victim.read_text() == "precious\n" and not (tmp_path / "absent").exists()
    assert not (out / "runs.csv").exists()
    assert sorted(p.name for p in out.iterdir()) == [".lock"]  # no workers' logs/ left


def test_a_single_runs_folder_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    argv = ["run", "merge", "--planner", "eramp-nc", "--set", "sim.duration_s=5"]
    main([*argv, "--out", str(out)])
    before = sorted(p.name for p in out.iterdir())
    capsys.readouterr()
    argv = ["study", "run", "--scenario", "merge", "--planner", "eramp-nc", "--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and str(out) in err and "single run" in err
    assert sorted(p.name for p in out.iterdir()) == before  # nothing written there


def test_a_refused_dask_study_writes_nothing(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # the dask extra is not installed (nor, then, the module of the Dask engine)
    for module in ("dask", "distributed", "sumo_erss.studies.dask_engine"):
        monkeypatch.setitem(sys.modules, module, None)
    out = tmp_path / "s"
    with pytest.raises(InputError, match="needs the dask extra"):
        run_study(ONE, out, dask="local", quiet=True)
    assert not out.exists() or not any(out.iterdir())


def test_the_final_line_counts_the_rows_kept_aside(
    study: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = _copy(study, tmp_path / "s")
    header, first, second = (out / "runs.csv").read_text().splitlines()
    (out / "runs.csv").write_text("\n".join([header, first, second + ",x"]) + "\n")
    code = main(["study", "run", "--scenario", "merge", "--planner", "eramp-nc",
                 "--seeds", "1-2", "-j", "1", "--out", str(out)])  # fmt: skip
    assert code == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    assert "1 unreadable row(s) kept in runs.rejected.csv" in last
