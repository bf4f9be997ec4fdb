"""The parent's handle on one study worker process (:mod:`sumo_erss.studies.worker`).

:meth:`RunnerProcess.run` sends one cell and waits for its row up to the cell's time
limit. A run past the limit kills the worker (row status ``time_limit``); a worker that dies
(a segfault in SUMO, an out-of-memory kill) gives a row with status ``error`` and the
signal. Either way the next run gets a fresh worker, and the study goes on. A worker runs
one SUMO at a time (a libsumo limit) and is reused for the next cell otherwise.
"""

from __future__ import annotations

import contextlib
import json
import os
import selectors
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Mapping
from pathlib import Path
from typing import IO, Any

from sumo_erss.studies.rows import make_row, versions

#: One BLAS / OpenMP thread per worker: a study runs in parallel over processes.
_SINGLE_THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMEXPR_NUM_THREADS": "1",
}


#: how often a run in flight checks whether the study stops (s)
_POLL_S = 0.1
_STOPPED = "the study was interrupted before this run ended"


def _signal_name(returncode: int) -> str:
    if returncode < 0:
        try:
            return signal.Signals(-returncode).name
        except ValueError:
            return f"signal {-returncode}"
    return f"exit code {returncode}"


class RunnerProcess:
    """One worker process, started on first use and again after a crash or a time-limit kill."""

    def __init__(self, log_path: Path | None = None, stop: threading.Event | None = None) -> None:
        self.log_path = log_path
        #: set when the study stops: no worker is started, a run in flight is killed
        self.stop = stop if stop is not None else threading.Event()
        self._proc: subprocess.Popen[bytes] | None = None
        self._log: IO[bytes] | None = None
        self._buffer = b""
        self._env = versions()

    def _start(self) -> subprocess.Popen[bytes]:
        env = {**os.environ, **_SINGLE_THREAD_ENV}
        # the worker must import this very package, also from a source checkout
        pkg_root = str(Path(__file__).resolve().parents[2])
        env["PYTHONPATH"] = os.pathsep.join(p for p in (pkg_root, env.get("PYTHONPATH")) if p)
        if self.log_path is not None and self._log is None:
            self.log_path.parent.mkdir(parents=True, exist_ok=True)
            self._log = open(self.log_path, "ab")  # noqa: SIM115 (kept open for the worker)
        proc = subprocess.Popen(
            [sys.executable, "-m", "sumo_erss.studies.worker"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self._log if self._log is not None else None,
            env=env,
            start_new_session=True,  # Ctrl-C reaches the study, which stops its workers
        )
        self._proc, self._buffer = proc, b""
        return proc

    def warm(self) -> None:
        """Start the worker now, so that its imports overlap the parent's own work."""
        if self._proc is None or self._proc.poll() is not None:
            self._start()

    @property
    def pid(self) -> int | None:
        return None if self._proc is None else self._proc.pid

    def run(
        self, payload: Mapping[str, Any], timeout_s: float, keep_dir: Path | None = None
    ) -> dict[str, Any]:
        """Run one cell: ``{"row": ..., "events": [...]}``, whatever happens to the run."""
        t0 = time.perf_counter()
        if self.stop.is_set():  # Ctrl-C came after the engine's own check: start nothing
            return self._failed(payload, "error", _STOPPED, t0)
        try:
            proc = self._proc if self._proc is not None and self._proc.poll() is None else None
            proc = proc or self._start()
        except OSError as exc:  # no process to run it in (EMFILE, EAGAIN, ...): a row
            return self._failed(payload, "error", f"could not start a worker process ({exc})", t0)
        job = {"cell": dict(payload), "keep_dir": None if keep_dir is None else str(keep_dir)}
        try:
            assert proc.stdin is not None
            proc.stdin.write((json.dumps(job) + "\n").encode("utf-8"))
            proc.stdin.flush()
            line = self._read_line(proc, t0 + timeout_s)
        except (BrokenPipeError, OSError):
            line = None
        if self.stop.is_set():  # the study stops: this run's answer is not wanted
            self.kill()
            return self._failed(payload, "error", _STOPPED, t0)
        if line is not None:
            try:
                answer: dict[str, Any] = json.loads(line)
                return answer
            except json.JSONDecodeError:
                self.kill()
                return self._failed(payload, "error", f"unreadable worker answer {line[:80]!r}", t0)
        wall = time.perf_counter() - t0
        timed_out = wall >= timeout_s
        if not timed_out:  # end of file: the worker is exiting; reap it
            try:
                proc.wait(timeout=10.0)
            except subprocess.TimeoutExpired:
                timed_out = True
        if timed_out:  # still running: past its time limit
            self.kill()
            reason = f"run exceeded its time limit of {timeout_s:.0f} s (worker killed)"
            status = "time_limit"
        else:
            code = proc.wait()
            self._proc = None
            reason = f"worker process died ({_signal_name(code)}) during the run"
            last = self._last_log_line()
            if last:
                reason += f"; its log ends: {last}"
            status = "error"
        return self._failed(payload, status, reason, t0)

    def _last_log_line(self) -> str:
        """The last line the worker wrote to its log (a traceback's error line), or ""."""
        if self.log_path is None or self._log is None:
            return ""
        with contextlib.suppress(OSError):
            self._log.flush()
            with open(self.log_path, "rb") as f:
                f.seek(max(f.seek(0, os.SEEK_END) - 4096, 0))
                lines = [x.strip() for x in f.read().decode("utf-8", "replace").splitlines()]
            return next((x for x in reversed(lines) if x), "")[:200]
        return ""

    def _failed(
        self, payload: Mapping[str, Any], status: str, reason: str, t0: float
    ) -> dict[str, Any]:
        wall = time.perf_counter() - t0
        row = make_row(payload, status, reason, None, wall, float("nan"), self._env)
        return {"row": row, "events": [{"t": None, "kind": f"run_{status}", "reason": reason}]}

    def _read_line(self, proc: subprocess.Popen[bytes], deadline: float) -> str | None:
        """The worker's next answer line, or None if it died or the deadline passed."""
        assert proc.stdout is not None
        fd = proc.stdout.fileno()
        with selectors.DefaultSelector() as sel:
            sel.register(fd, selectors.EVENT_READ)
            while b"\n" not in self._buffer:
                left = deadline - time.perf_counter()
                if left <= 0 or self.stop.is_set():
                    return None
                if not sel.select(timeout=min(left, _POLL_S)):
                    continue
                chunk = os.read(fd, 1 << 16)
                if not chunk:  # end of file: the worker died
                    return None
                self._buffer += chunk
        line, _, self._buffer = self._buffer.partition(b"\n")
        return line.decode("utf-8")

    def interrupt(self) -> None:
        """Kill the worker from another thread: the run waiting on it returns at once (its
        answer is dropped by the study, which is stopping)."""
        proc = self._proc
        if proc is not None and proc.poll() is None:
            with contextlib.suppress(OSError):
                proc.kill()

    def kill(self) -> None:
        """Stop the worker now (SIGKILL) and reap it."""
        proc, self._proc = self._proc, None
        if proc is not None and proc.poll() is None:
            proc.kill()
            proc.wait()
        if proc is not None:
            for stream in (proc.stdin, proc.stdout):
                if stream is not None:
                    with contextlib.suppress(OSError):
                        stream.close()

    def close(self) -> None:
        """Let the worker finish (stdin closes, it exits); kill it if it does not."""
        proc = self._proc
        if proc is not None and proc.poll() is None:
            try:
                assert proc.stdin is not None
                proc.stdin.close()
                proc.wait(timeout=5.0)
            except (OSError, subprocess.TimeoutExpired):
                pass
        self.kill()
        if self._log is not None:
            self._log.close()
            self._log = None
