"""A study on a Dask cluster (the ``dask`` extra): :class:`DaskEngine`, the engine
``study run --dask`` uses (:mod:`sumo_erss.studies.engines` holds the local one).

``"local"`` starts a ``LocalCluster`` (one single-threaded Dask worker per requested
worker, as threads of this process: the simulations run in the worker processes each
Dask worker drives, so Dask worker processes would only add start-up and a core's share
of overhead); ``"tcp://host:port"`` uses an existing scheduler, whose Dask workers are
processes on any machines. Each Dask worker thread drives its own worker process
(:mod:`sumo_erss.studies.dask_worker`). This module imports dask at its top: the study
imports it only when it asks for Dask (studies/batch.py), and says which extra is
missing when it cannot.
"""

from __future__ import annotations

import contextlib
import logging
import math
import uuid
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import dask
from distributed import Client, LocalCluster, as_completed

from sumo_erss.errors import InputError
from sumo_erss.studies.dask_worker import (
    PLUGIN_PREFIX,
    RunnerPlugin,
    interrupt_runners,
    run_on_dask_worker,
)
from sumo_erss.studies.engines import Answer
from sumo_erss.studies.grid import ResolvedCell
from sumo_erss.studies.rows import make_row, versions


class DaskEngine:
    """Runs on a Dask cluster: ``"local"`` (a LocalCluster) or a scheduler address."""

    def __init__(self, address: str, workers: int, keep_dir: Path | None) -> None:
        self.keep_dir = keep_dir
        self._cluster: Any = None
        self._config: Any = None
        if address == "local":
            if workers < 1:
                raise InputError(f"-j: must be >= 1, got {workers}")
            # the tasks only wait on a pipe: the workers' 10 ms statistical profiler, the
            # 20 ms event-loop tick and the 100 ms memory poll would take CPU from the
            # simulations themselves (the cluster lives in this process)
            self._config = dask.config.set(
                {
                    "distributed.worker.profile.enabled": False,
                    "distributed.admin.tick.interval": "500ms",
                    "distributed.worker.memory.monitor-interval": "1s",
                }
            )
            self._cluster = LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=False,
                dashboard_address=None,
                silence_logs=40,
            )
            self.client: Any = Client(self._cluster)
            self.description = f"Dask LocalCluster, {workers} worker(s)"
        else:
            if not address.startswith(("tcp://", "tls://", "ucx://", "inproc://")):
                raise InputError(
                    f"--dask: {address!r} is neither 'local' nor a scheduler address "
                    "such as tcp://HOST:8786"
                )
            try:
                self.client = Client(address, timeout="10s")
            except OSError as exc:
                raise InputError(f"--dask {address}: cannot reach the scheduler ({exc})") from None
            n = len(self.client.scheduler_info().get("workers", {}))
            self.description = f"Dask scheduler {address}, {n} worker(s)"
        # this study's own plugin and task keys: another study on the same scheduler keeps
        # its worker processes and its keys
        self._nonce = uuid.uuid4().hex[:8]
        self._plugin = f"{PLUGIN_PREFIX}-{self._nonce}"
        self.client.register_plugin(RunnerPlugin(self._plugin), name=self._plugin)
        self._futures: list[Any] = []
        self._env = versions()

    def results(self, cells: Sequence[ResolvedCell]) -> Iterator[tuple[ResolvedCell, Answer]]:
        keep = None if self.keep_dir is None else str(self.keep_dir)
        by_key: dict[str, ResolvedCell] = {}
        for c in cells:
            fut = self.client.submit(
                run_on_dask_worker,
                c.payload(),
                c.run_timeout_s,
                keep,
                self._plugin,
                key=f"sumo-erss-run-{c.run_id}-{self._nonce}",
                pure=False,
                retries=0,
            )
            by_key[fut.key] = c
            self._futures.append(fut)
        for fut in as_completed(self._futures):
            cell = by_key[fut.key]
            try:
                answer: Answer = fut.result()
            except Exception as exc:  # the cluster lost the task: a row, not a stop
                reason = f"Dask task failed: {type(exc).__name__}: {exc}"
                row = make_row(cell.payload(), "error", reason, None, 0.0, math.nan, self._env)
                answer = {
                    "row": row,
                    "events": [{"t": None, "kind": "run_error", "reason": reason}],
                }
            yield cell, answer

    def stop(self) -> None:
        """Cancel what has not started and kill the simulations that run (Dask itself
        cannot stop a running task)."""
        if self._futures:
            self.client.cancel(self._futures, force=True)
        with contextlib.suppress(Exception):
            self.client.run(interrupt_runners, self._plugin)

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.client.unregister_worker_plugin(self._plugin)
        # a message still in flight when the in-process cluster shuts down is logged by
        # distributed as a traceback (CommClosedError); nothing is lost, the rows are written
        quiet = logging.getLogger("distributed")
        level = quiet.level
        quiet.setLevel(logging.CRITICAL)
        try:
            self.client.close()
            if self._cluster is not None:
                self._cluster.close()
        finally:
            quiet.setLevel(level)
        if self._config is not None:
            self._config.__exit__(None, None, None)
