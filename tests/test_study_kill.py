"""Kill a real 40-run study half-way (kill -9, SIGINT, SIGTERM), resume it, and check that
the table holds every cell exactly once and that no worker process survives."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from sumo_erss.studies.grid import StudySpec, resolve_cells

BIN = Path(sys.executable).parent
SPEC = StudySpec(("merge",), ("eramp-nc", "eramp-c"), tuple(range(1, 21)))
ARGS = ["study", "run", "--scenario", "merge", "--planner", "eramp-nc,eramp-c", "--seeds", "1-20",
        "-j", "2"]  # fmt: skip


def _rows(out: Path) -> int:
    try:
        return max(0, (out / "runs.csv").read_text().count("\n") - 1)
    except FileNotFoundError:
        return 0


def _children(pid: int) -> list[int]:
    ps = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout
    return [int(p) for p in ps.split()]


def _alive(pids: list[int]) -> list[int]:
    """The processes still running (an exited one nobody reaped yet, a zombie, is not)."""
    out = []
    for p in pids:
        try:
            state = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except (FileNotFoundError, ProcessLookupError):
            continue
        if state not in ("Z", "X"):
            out.append(p)
    return out


def _kill_half_way(out: Path, sig: int) -> subprocess.CompletedProcess[str]:
    proc = subprocess.Popen(
        [str(BIN / "sumo-erss"), *ARGS, "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while _rows(out) < 20 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.02)
    assert proc.poll() is None, "the study ended before it was killed"
    workers = _children(proc.pid)
    assert workers, "the study runs its cells in worker processes"
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=60)
    time.sleep(1.5)  # the workers notice their parent is gone within 0.5 s
    assert not _alive(workers), "a worker process survived its study"
    return subprocess.CompletedProcess(proc.args, proc.returncode, stdout, stderr)


def _resume_and_check(out: Path) -> None:
    done = subprocess.run(
        [str(BIN / "sumo-erss"), *ARGS, "--out", str(out), "--quiet"], capture_output=True
    )
    assert done.returncode == 0, done.stderr
    runs = pd.read_csv(out / "runs.csv")
    expected = [c.run_id for c in resolve_cells(SPEC)]
    assert list(runs["run_id"]) == expected  # every cell once, in grid order
    assert (runs["status"] == "completed").all()
    summary = pd.read_csv(out / "summary.csv")
    assert list(summary["n"]) == [20, 20]


@pytest.mark.slow
def test_kill_9_half_way_then_resume(tmp_path: Path) -> None:
    out = tmp_path / "study"
    killed = _kill_half_way(out, signal.SIGKILL)
    assert killed.returncode == -signal.SIGKILL
    before = _rows(out)
    assert 20 <= before < 40
    _resume_and_check(out)


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_interrupt_half_way_exits_cleanly_then_resume(tmp_path: Path, sig: int) -> None:
    out = tmp_path / "study"
    stopped = _kill_half_way(out, sig)
    assert stopped.returncode == 130, stopped.stderr
    last = stopped.stderr.strip().splitlines()[-1]
    assert "Traceback" not in stopped.stderr
    assert last.startswith("sumo-erss: interrupted:") and "of 40 runs done" in last
    assert "resume with:" in last
    _resume_and_check(out)
