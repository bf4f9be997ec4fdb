"""The study worker: a child process that runs one study cell at a time, for many cells.

Started by :class:`sumo_erss.studies.runner.RunnerProcess` as
``python -m sumo_erss.studies.worker``. It reads one JSON job per line on stdin and
answers one JSON line per job on its protocol pipe (the original stdout; everything the
simulation prints goes to stderr). Imports and the first SUMO start are paid once per
worker, not once per run; libsumo is restarted in the same process between runs (the
co-simulation steps once more before it closes; docs/studies.md).

A Python exception in a run becomes a row with status ``error`` (a broken libsumo among
them: the backend loads it when SUMO starts, so every row says why); a crash of the
process itself (a segfault in SUMO, or a package it cannot import at all) or a run past
its time limit is turned into a row by the parent, naming the worker's last log line.
The worker exits when its parent dies, when stdin closes, or on SIGTERM; it ignores
SIGINT, which the parent handles for the whole study.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any, TextIO

from sumo_erss.runs import RunResult, run
from sumo_erss.studies.rows import make_row, versions


def _watch_parent(parent_pid: int) -> None:
    """Exit at once when the parent is gone (kill -9 of the study leaves no worker)."""
    while True:
        if os.getppid() != parent_pid:
            os._exit(3)
        time.sleep(0.5)


def _write_run_folder(result: RunResult, keep_dir: Path, run_id: str) -> None:
    """``keep_dir/run_id`` holds this run's three files, or the previous ones (the run is
    written beside the folder and takes its place)."""
    try:
        result.write(keep_dir / run_id)
    finally:
        result.discard_sumo_files()


def execute(job: dict[str, Any], env: dict[str, str]) -> dict[str, Any]:
    """Run one cell; every outcome of the run itself is a row (never raises)."""
    payload = job["cell"]
    t0 = time.perf_counter()
    try:
        result = run(
            payload["scenario"],
            planner=payload["planner"],
            seed=int(payload["seed"]),
            overrides=payload["overrides"],
        )
        keep = job.get("keep_dir")
        if keep:
            _write_run_folder(result, Path(keep), payload["run_id"])
        else:
            result.discard_sumo_files()  # SUMO's files are kept only with the run folders
        row = make_row(
            payload,
            result.status,
            result.reason,
            result.kpis,
            time.perf_counter() - t0,
            float(result.timing.get("sim_s", float("nan"))),
            env,
        )
        events = [dict(e) for e in result.events]
    except Exception as exc:  # a failing run is a row with its reason, never a stop
        reason = f"{type(exc).__name__}: {exc}"
        row = make_row(payload, "error", reason, None, time.perf_counter() - t0, float("nan"), env)
        events = [{"t": None, "kind": "run_error", "reason": reason}]
    return {"row": row, "events": events}


def serve(jobs: TextIO, answers: TextIO) -> None:
    env = versions()
    for line in jobs:
        if not line.strip():
            continue
        answer = execute(json.loads(line), env)
        answers.write(json.dumps(answer, default=str) + "\n")
        answers.flush()


def main() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_watch_parent, args=(os.getppid(),), daemon=True).start()
    answers = os.fdopen(os.dup(1), "w", buffering=1, encoding="utf-8")
    os.dup2(2, 1)  # whatever SUMO or a planner prints goes to stderr, not the protocol
    sys.stdout = sys.stderr
    serve(sys.stdin, answers)


if __name__ == "__main__":
    main()
