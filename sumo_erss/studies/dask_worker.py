"""What runs inside a Dask worker: a plugin holding one study worker process per Dask
worker thread (stopped with the Dask worker), and the task that runs one cell there.
Imported only when a study runs on Dask (the ``dask`` extra)."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

from distributed import WorkerPlugin, get_worker

from sumo_erss.studies.runner import RunnerProcess

#: each study registers its own plugin, named with this prefix and a nonce
PLUGIN_PREFIX = "sumo-erss-runners"


class RunnerPlugin(WorkerPlugin):  # type: ignore[misc]
    """One RunnerProcess per Dask worker thread, closed when the Dask worker stops."""

    def __init__(self, name: str) -> None:
        self.name = name
        # built on the worker (setup): the plugin is pickled to get there, a lock is not
        self._runners: dict[int, RunnerProcess] = {}
        self._lock: threading.Lock | None = None

    def setup(self, worker: Any) -> None:
        self._runners = {}
        self._lock = threading.Lock()

    def teardown(self, worker: Any) -> None:
        assert self._lock is not None
        with self._lock:
            for r in self._runners.values():
                r.close()
            self._runners = {}

    def runner(self) -> RunnerProcess:
        key = threading.get_ident()
        assert self._lock is not None
        with self._lock:
            if key not in self._runners:
                self._runners[key] = RunnerProcess()
            return self._runners[key]

    def interrupt(self) -> None:
        """Kill the simulations running now (the study is stopping)."""
        for r in list(self._runners.values()):
            r.interrupt()


def interrupt_runners(plugin_name: str, dask_worker: Any = None) -> None:
    """Run on every Dask worker by ``client.run`` when a study is interrupted."""
    plugin = (dask_worker or get_worker()).plugins.get(plugin_name)
    if plugin is not None:
        plugin.interrupt()


def run_on_dask_worker(
    payload: dict[str, Any], timeout_s: float, keep_dir: str | None, plugin_name: str
) -> dict[str, Any]:
    """The Dask task: run one cell in this Dask worker thread's own worker process."""
    plugin: RunnerPlugin = get_worker().plugins[plugin_name]
    keep = None if keep_dir is None else Path(keep_dir)
    return plugin.runner().run(payload, timeout_s, keep)
