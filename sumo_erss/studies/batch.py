"""Run a study: validate the grid, skip what is done, run the rest, keep every row.

Read top to bottom: resolve every cell (bad input stops here, before any run), open the
study folder (lock, resume), hand the missing cells to an engine, record each answer as
it arrives, and at the end write the table in grid order and ``summary.csv``. An
interrupt (SIGINT, SIGTERM) stops the runs in flight, keeps every finished row, and
raises :class:`StudyInterrupted` saying how to resume. docs/studies.md.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
import time
from collections import Counter
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

from sumo_erss.errors import InputError
from sumo_erss.studies.engines import Engine, LocalEngine, default_workers
from sumo_erss.studies.frames import write_summary
from sumo_erss.studies.grid import Part, ResolvedCell, StudySpec, resolve_cells
from sumo_erss.studies.rows import columns, is_failure
from sumo_erss.studies.table import REJECTED_CSV, RUNS_CSV, StudyFolder, check_out
from sumo_erss.version import __version__


class StudyInterrupted(Exception):
    """The study was stopped by SIGINT / SIGTERM; the finished rows are kept."""

    def __init__(self, done: int, total: int, out: Path) -> None:
        super().__init__(f"interrupted: {done} of {total} runs done in {out}")
        self.done, self.total, self.out = done, total, out


@dataclass(frozen=True)
class StudyOutcome:
    """What a finished study did: counts, and the paths it wrote."""

    total: int
    skipped: int
    ran: int
    failed: int  # runs of this grid the tool failed: error, time_limit (earlier calls too)
    runs_csv: Path
    summary_csv: Path
    engine: str
    run_ids: tuple[str, ...] = ()  # this grid's runs, in grid order
    rejected: int = 0  # unreadable rows moved to runs.rejected.csv when the folder opened


class Progress:
    """Runs done / total with the count of every status (resumed rows included), the
    tool failures among them, and an ETA: a tqdm bar on a terminal, one plain line per
    run otherwise, nothing when quiet."""

    def __init__(
        self,
        total: int,
        done: int,
        quiet: bool,
        stream: TextIO | None = None,
        counts: Mapping[str, int] | None = None,
    ) -> None:
        self.total, self.done = total, done
        self.counts: Counter[str] = Counter(counts or {})
        self.stream = stream if stream is not None else sys.stderr
        self.quiet = quiet
        self._t0 = time.perf_counter()
        self._start_done = done
        self._bar: Any = None
        if not quiet and self.stream.isatty():
            try:
                from tqdm import tqdm

                self._bar = tqdm(total=total, initial=done, file=self.stream, unit="run")
            except ImportError:
                self._bar = None

    @property
    def failed(self) -> int:
        """Runs the tool failed (error, time_limit)."""
        return sum(n for s, n in self.counts.items() if is_failure(s))

    @property
    def completed(self) -> int:
        return self.counts["completed"]

    def _eta(self) -> str:
        ran = self.done - self._start_done
        if ran <= 0:
            return "?"
        left = (time.perf_counter() - self._t0) / ran * (self.total - self.done)
        return f"{int(left // 60)}m{int(left % 60):02d}s"

    def update(self, label: str, status: str, wall_s: float) -> None:
        self.done += 1
        self.counts[status] += 1
        if self.quiet:
            return
        if self._bar is not None:
            self._bar.set_postfix(**self.counts, failed=self.failed, refresh=False)
            self._bar.update(1)
            return
        width = len(str(self.total))
        tally = " ".join(f"{s} {n}" for s, n in self.counts.items())
        print(
            f"[{self.done:>{width}}/{self.total}] {status:<16} {label} ({wall_s:.1f} s) "
            f"{tally}; failed {self.failed} ETA {self._eta()}",
            file=self.stream,
            flush=True,
        )

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """SIGTERM stops a study the way Ctrl-C does (in the main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def make_engine(
    workers: int | None, dask: str | None, keep_dir: Path | None, log_dir: Path
) -> Engine:
    n = default_workers() if workers is None else workers
    if dask is None:
        return LocalEngine(n, keep_dir, log_dir)
    try:  # the Dask engine imports dask at its top: only a study on Dask loads it
        from sumo_erss.studies.dask_engine import DaskEngine
    except ImportError:
        raise InputError("--dask: needs the dask extra (pip install 'sumo-erss[dask]')") from None
    return DaskEngine(dask, n, keep_dir)


@dataclass(frozen=True)
class _Warm:
    """A local engine started before the grid is validated, and the folders it made."""

    engine: LocalEngine
    made: tuple[Path, ...]  # folders created for its logs, deepest first

    def discard(self) -> None:
        """Stop the workers and remove what they created: their empty log files and the
        folders made for them, only while empty (another study may write there now)."""
        self.engine.close()
        for log in self.engine.log_files():
            with contextlib.suppress(OSError):
                if log.stat().st_size == 0:
                    log.unlink()
        for path in self.made:
            with contextlib.suppress(OSError):
                path.rmdir()  # only an empty folder


@contextlib.contextmanager
def _opened(folder: StudyFolder, warm: _Warm | None) -> Iterator[StudyFolder]:
    """The study folder, held; a folder that refuses this study (another writer holds it,
    a link is planted at its lock) leaves nothing behind: the warmed workers' logs go."""
    try:
        folder.__enter__()
    except BaseException:
        if warm is not None:
            warm.discard()
        raise
    try:
        yield folder
    finally:
        folder.__exit__(*sys.exc_info())


def _warm_local_engine(
    make: Callable[[], Engine], dask: str | None, runs: int, out: Path
) -> _Warm | None:
    """Start the local workers before validating the grid: their interpreter start and
    imports (about 0.4 s each) then overlap the validation (``resolve_cells``, about 20 ms
    a cell) instead of following it. Dask clusters start only when there is work. Best
    effort: if a worker or its log cannot be started here, the study starts them later
    (and reports what stops them there)."""
    if dask is not None:
        return None
    logs = out / "logs"
    made = tuple(p for p in (logs, out) if not p.exists())
    engine = make()
    assert isinstance(engine, LocalEngine)
    warm = _Warm(engine, made)
    try:
        engine.warm(runs)
    except OSError:
        warm.discard()
        return None
    return warm


def _study_meta(spec: StudySpec, cells: int) -> dict[str, object]:
    """What ``study.json`` says about the study."""
    return {
        "name": spec.name,
        "description": spec.description,
        "scenarios": list(spec.scenarios),
        "planners": list(spec.planners),
        "seeds": list(spec.seeds),
        "grid": {a.key: list(a.values) for a in spec.axes},
        "set": dict(spec.fixed),
        "params": list(spec.param_columns),
        **({"parts": [_part_meta(p) for p in spec.parts]} if spec.parts else {}),
        **({"only_scenarios": list(spec.only_scenarios)} if spec.only_scenarios else {}),
        "cells": cells,
        "sumo_erss_version": __version__,
    }


def _part_meta(part: Part) -> dict[str, object]:
    """What ``study.json`` says about one ``[[part]]`` (empty planners / seeds: the study's)."""
    return {
        "name": part.name,
        "scenarios": list(part.scenarios),
        "planners": list(part.planners),
        "seeds": list(part.seeds),
        "grid": {a.key: list(a.values) for a in part.axes},
        "set": dict(part.fixed),
    }


def _run_cells(
    todo: list[ResolvedCell],
    folder: StudyFolder,
    progress: Progress,
    out: Path,
    engine: Engine | None,
    make: Callable[[], Engine],
) -> Engine | None:
    """Run the cells still to do on ``engine`` (made by ``make`` when None), recording
    each row as it arrives; the engine used (None: nothing to run). SIGINT / SIGTERM stop
    it: StudyInterrupted."""
    with _sigterm_as_interrupt():
        try:
            if todo:
                engine = engine or make()
                for cell, answer in engine.results(todo):
                    row = answer["row"]
                    folder.record(row, answer.get("events", []))
                    progress.update(cell.cell.label(), row["status"], row["wall_s"])
        except KeyboardInterrupt:
            if engine is not None:
                engine.stop()
            raise StudyInterrupted(progress.done, progress.total, out) from None
        finally:
            progress.close()
            if engine is not None:
                engine.close()
    return engine


def run_study(
    spec: StudySpec,
    out: Path,
    *,
    workers: int | None = None,
    dask: str | None = None,
    keep_runs: bool = False,
    quiet: bool = False,
    stream: TextIO | None = None,
) -> StudyOutcome:
    """Run (or resume) ``spec`` into ``out``; raises InputError before any run on bad
    input and StudyInterrupted on SIGINT / SIGTERM."""
    out = Path(out)
    check_out(out)
    keep = (out / "runs").resolve() if keep_runs else None

    def make() -> Engine:
        return make_engine(workers, dask, keep, out / "logs")

    warm = _warm_local_engine(make, dask, spec.size(), out)
    cells = _cells(spec, warm)
    # a Dask engine is made (and refused: no extra, no scheduler) before the folder is
    engine: Engine | None = warm.engine if warm is not None else None
    engine = make() if dask is not None else engine
    cols = columns(spec.param_columns)
    meta = _study_meta(spec, len(cells))
    order = [c.run_id for c in cells]
    try:
        with _opened(StudyFolder(out, cols, meta), warm) as folder:
            todo = [c for c in cells if c.run_id not in folder.done]
            skipped = len(cells) - len(todo)
            resumed = Counter(
                folder.done[c.run_id]["status"] for c in cells if c.run_id in folder.done
            )
            progress = Progress(len(cells), skipped, quiet, stream, resumed)
            try:
                engine = _run_cells(todo, folder, progress, out, engine, make)
            finally:
                folder.finalize(order)
            description = engine.description if todo and engine else "nothing to run"
            mine = set(order)
            failed = sum(is_failure(folder.done[r]["status"]) for r in mine & folder.done.keys())
            others = len(folder.done.keys() - mine)
            rejected = folder.rejected
            summary = write_summary(out, spec, mine)  # under the lock: no other writer now
    finally:
        if engine is not None:
            engine.close()  # also a warmed engine that had nothing to run
    _notes(out, others, rejected, quiet, stream)
    return StudyOutcome(
        total=len(cells),
        skipped=skipped,
        ran=len(todo),
        failed=failed,
        runs_csv=out / RUNS_CSV,
        summary_csv=summary,
        engine=description,
        run_ids=tuple(order),
        rejected=rejected,
    )


def _cells(spec: StudySpec, warm: _Warm | None) -> list[ResolvedCell]:
    """The study's cells; the warmed workers go when the grid cannot be resolved."""
    try:
        return resolve_cells(spec)
    except BaseException:
        if warm is not None:
            warm.discard()
        raise


def _notes(out: Path, others: int, rejected: int, quiet: bool, stream: TextIO | None) -> None:
    """One line each: rows of another grid kept in the table, rows moved aside."""
    if quiet:
        return
    err = stream if stream is not None else sys.stderr
    if others:
        print(
            f"note: {out / RUNS_CSV} also holds {others} run(s) of another grid (other "
            "values, seeds or files); summary.csv covers this grid only",
            file=err,
        )
    if rejected:
        print(
            f"note: {rejected} row(s) of {out / RUNS_CSV} could not be read back (wrong "
            f"number of cells, or a run recorded twice); kept in {out / REJECTED_CSV}, "
            "a run left without a row is run again",
            file=err,
        )
