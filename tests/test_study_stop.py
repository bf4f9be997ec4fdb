"""Ctrl-C never waits a whole run: a stop that comes just after a thread checked for it,
and a real study interrupted while its runs hang, both end within a second or two."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from sumo_erss.studies.engines import LocalEngine
from sumo_erss.studies.grid import StudySpec, resolve_cells
from sumo_erss.studies.runner import RunnerProcess

TESTS = Path(__file__).resolve().parent
BIN = Path(sys.executable).parent
HANG = "study_planners:HangingPlanner"


@pytest.fixture
def user_planners(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make tests/study_planners.py importable here and in the worker processes."""
    monkeypatch.syspath_prepend(str(TESTS))
    monkeypatch.setenv(
        "PYTHONPATH", os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")])
    )


def test_a_stop_just_after_the_check_starts_no_run(user_planners: None) -> None:
    cells = resolve_cells(StudySpec(("merge",), (HANG,), (1, 2), run_timeout_s=20.0))
    engine = LocalEngine(1, None, None)
    bound = engine._runner

    def runner_then_ctrl_c() -> RunnerProcess:
        """The thread passed the stop check; Ctrl-C comes now, before its run starts."""
        runner = bound()
        engine.stop()
        return runner

    engine._runner = runner_then_ctrl_c  # type: ignore[method-assign]
    t0 = time.perf_counter()
    try:
        answers = list(engine.results(cells))
    finally:
        engine.close()
    took = time.perf_counter() - t0
    assert answers == [] and took < 3.0, f"the stop waited {took:.1f} s"  # not 20 s


def _workers(pid: int) -> list[int]:
    ps = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout
    return [int(p) for p in ps.split()]


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_study_stops_within_a_second_or_two(
    tmp_path: Path, user_planners: None, sig: int
) -> None:
    out = tmp_path / "s"
    argv = [str(BIN / "sumo-erss"), "study", "run", "--scenario", "merge", "--planner", HANG,
            "--seeds", "1-6", "-j", "2", "--run-timeout", "60", "--out", str(out)]  # fmt: skip
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(4.0)  # both workers have started their (hanging) runs
    assert proc.poll() is None and len(_workers(proc.pid)) == 2
    t0 = time.perf_counter()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    took = time.perf_counter() - t0
    print(f"stop took {took:.2f} s")
    assert proc.returncode == 130, err
    assert "interrupted: 0 of 6 runs done" in err
    assert took < 3.0, f"the stop took {took:.1f} s"
