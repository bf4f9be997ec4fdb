"""Where a study's runs execute: a local pool of worker processes, or a Dask cluster.

Both engines hand each cell to a :class:`RunnerProcess` (one SUMO per worker process,
reused from run to run, replaced after a crash or a timeout) and yield the answers as the
runs end, so the study writes each row at once. Both give the same rows for the same
cells (the tests compare them).

- :class:`LocalEngine`: ``workers`` threads in this process, each driving its own worker
  process; the threads only wait on pipes.
- :class:`DaskEngine`: ``"local"`` starts a ``LocalCluster`` (one single-threaded Dask
  worker per requested worker, as threads of this process: the simulations run in the
  worker processes each Dask worker drives, so Dask worker processes would only add
  start-up and a core's share of overhead); ``"tcp://host:port"`` uses an existing
  scheduler, whose Dask workers are processes on any machines. Each
  Dask worker thread drives its own worker process (:mod:`sumo_erss.studies.dask_worker`).
  It lives in :mod:`sumo_erss.studies.dask_engine`, imported only when a study asks for
  Dask (the ``dask`` extra).
"""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from pathlib import Path
from typing import Any, Protocol

from sumo_erss.errors import InputError
from sumo_erss.studies.grid import ResolvedCell
from sumo_erss.studies.runner import RunnerProcess

Answer = dict[str, Any]


class Engine(Protocol):
    """Runs cells and yields ``(cell, answer)`` as each run ends."""

    description: str

    def results(self, cells: Sequence[ResolvedCell]) -> Iterator[tuple[ResolvedCell, Answer]]: ...

    def stop(self) -> None:
        """Interrupt: kill the runs in flight and start no new ones."""

    def close(self) -> None:
        """Release the workers."""


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


class LocalEngine:
    """A pool of ``workers`` worker processes on this machine."""

    def __init__(self, workers: int, keep_dir: Path | None, log_dir: Path | None) -> None:
        if workers < 1:
            raise InputError(f"-j: must be >= 1, got {workers}")
        self.workers = workers
        self.keep_dir = keep_dir
        self.log_dir = log_dir
        self.description = f"local process pool, {workers} worker(s)"
        self._stopping = threading.Event()
        self._local = threading.local()
        self._runners: list[RunnerProcess] = []
        self._idle: list[RunnerProcess] = []  # started by warm(), not yet bound to a thread
        self._lock = threading.Lock()
        self._pool: ThreadPoolExecutor | None = None
        self._pending: list[Future[Answer | None]] = []

    def _new_runner(self) -> RunnerProcess:
        """A runner with its own log (under the lock)."""
        index = len(self._runners)
        log = None if self.log_dir is None else self.log_dir / f"worker-{index}.log"
        runner = RunnerProcess(log, self._stopping)
        self._runners.append(runner)
        return runner

    def warm(self, runs: int) -> None:
        """Start the worker processes for ``runs`` runs now (at most ``workers``): their
        interpreter start and imports then overlap the study's validation."""
        with self._lock:
            for _ in range(min(self.workers, runs) - len(self._runners)):
                runner = self._new_runner()
                runner.warm()
                self._idle.append(runner)

    def log_files(self) -> list[Path]:
        """The workers' log files (those that have one)."""
        with self._lock:
            return [r.log_path for r in self._runners if r.log_path is not None]

    def _runner(self) -> RunnerProcess:
        runner: RunnerProcess | None = getattr(self._local, "runner", None)
        if runner is None:
            with self._lock:
                runner = self._idle.pop() if self._idle else self._new_runner()
            self._local.runner = runner
        return runner

    def _run_one(self, cell: ResolvedCell) -> Answer | None:
        """One cell's answer; None once the study stops. The runner shares the stop event:
        a Ctrl-C that comes after this check still starts no worker, and a run in flight
        notices it within 0.1 s (the worker is killed), so a stop never waits a run."""
        if self._stopping.is_set():
            return None
        answer = self._runner().run(cell.payload(), cell.run_timeout_s, self.keep_dir)
        return None if self._stopping.is_set() else answer

    def results(self, cells: Sequence[ResolvedCell]) -> Iterator[tuple[ResolvedCell, Answer]]:
        self._pool = ThreadPoolExecutor(self.workers, thread_name_prefix="sumo-erss-study")
        pending: dict[Future[Answer | None], ResolvedCell] = {
            self._pool.submit(self._run_one, c): c for c in cells
        }
        self._pending = list(pending)
        while pending:
            done, _ = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
            for fut in done:
                cell = pending.pop(fut)
                if fut.cancelled():  # the study stops
                    continue
                answer = fut.result()
                if answer is not None:
                    yield cell, answer

    def stop(self) -> None:
        self._stopping.set()
        for fut in self._pending:  # the cells not started yet are not started
            fut.cancel()
        with self._lock:
            for r in self._runners:
                r.interrupt()

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
        with self._lock:
            for r in self._runners:
                r.close()
