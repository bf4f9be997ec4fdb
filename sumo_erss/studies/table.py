"""A study folder: ``runs.csv`` (one row per run), ``events.jsonl``, ``study.json``.

``runs.csv`` is append-only while the study runs: each row is written, flushed and
fsync'ed as soon as its run ends, so a kill at any moment (``kill -9`` included) loses at
most the runs in flight. On the next start a torn last line is cut off, the run ids
already in the table are skipped, and at the end the table is rewritten in grid order
(beside it, then renamed into place). A row that cannot be read back (a wrong number of
cells, a second row of the same run) is moved to ``runs.rejected.csv``, never dropped. One
study process writes a folder at a time (an exclusive lock on ``.lock``, never through a
symbolic link).
"""

from __future__ import annotations

import csv
import fcntl
import io
import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import IO, Any

from sumo_erss.errors import InputError
from sumo_erss.studies.rows import read_status

RUNS_CSV = "runs.csv"
EVENTS_LOG = "events.jsonl"
STUDY_JSON = "study.json"
REJECTED_CSV = "runs.rejected.csv"
#: the files of a single run's folder (``sumo-erss run --out``)
_RUN_FILES = ("run.json", "kpis.csv", "trajectory.csv")


def _cell_text(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "True" if value else "False"
    if isinstance(value, float):
        if math.isnan(value):
            return ""
        return repr(value)
    return str(value)


def _fsync_append(f: IO[str], text: str) -> None:
    f.write(text)
    f.flush()
    os.fsync(f.fileno())


def _cut_torn_tail(path: Path) -> None:
    """Drop a last line without its newline (a write cut by a kill)."""
    if not path.exists():
        return
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        keep = data.rfind(b"\n") + 1
        with open(path, "r+b") as f:
            f.truncate(keep)


class StudyFolder:
    """The output folder of one study, opened for writing (use as a context manager)."""

    def __init__(self, out: Path, columns: Sequence[str], meta: Mapping[str, Any]) -> None:
        self.out = Path(out)
        self.columns = tuple(columns)
        self.meta = dict(meta)
        self._lock: IO[str] | None = None
        self._runs: IO[str] | None = None
        self._events: IO[str] | None = None
        self.done: dict[str, dict[str, str]] = {}
        self.rejected = 0  # rows moved to runs.rejected.csv when the folder was opened

    # -- opening ---------------------------------------------------------------------------
    def __enter__(self) -> StudyFolder:
        check_out(self.out)
        try:
            self.out.mkdir(parents=True, exist_ok=True)
            self._lock = _open_lock(self.out / ".lock")
        except OSError as exc:
            raise InputError(
                f"--out {self.out}: folder cannot be written ({exc.strerror})"
            ) from None
        try:
            fcntl.flock(self._lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._lock.close()
            self._lock = None
            raise InputError(
                f"--out {self.out}: another study is writing this folder; wait for it or "
                "use another --out"
            ) from None
        try:
            self._open_files()
        except BaseException:
            self.close()
            raise
        return self

    def _open_files(self) -> None:
        runs = self.out / RUNS_CSV
        _cut_torn_tail(runs)
        _cut_torn_tail(self.out / EVENTS_LOG)
        if runs.exists() and runs.stat().st_size > 0:
            with open(runs, newline="", encoding="utf-8") as f:
                reader = csv.reader(f)
                header = tuple(next(reader, ()))
                if header != self.columns:
                    raise InputError(
                        f"{runs}: holds a study with other columns ({', '.join(header[:8])}, "
                        "...); resume it with its own grid or use another --out"
                    )
                rejected = self._read_rows(reader)
            self._set_aside(rejected)
            self._runs = open(runs, "a", newline="", encoding="utf-8")  # noqa: SIM115
        else:
            self._runs = open(runs, "w", newline="", encoding="utf-8")  # noqa: SIM115
            _fsync_append(self._runs, self._csv_line(self.columns))
        self._events = open(self.out / EVENTS_LOG, "a", encoding="utf-8")  # noqa: SIM115
        (self.out / STUDY_JSON).write_text(
            json.dumps({**self.meta, "columns": list(self.columns)}, indent=2) + "\n",
            encoding="utf-8",
        )

    def _read_rows(self, reader: Iterable[list[str]]) -> list[list[str]]:
        """Fill ``done`` from the table's rows; the rows it cannot keep (a wrong number of
        cells, an earlier row of a run recorded again)."""
        rejected: list[list[str]] = []
        for values in reader:
            if len(values) != len(self.columns):
                rejected.append(values)
                continue
            row = dict(zip(self.columns, values, strict=True))
            row["status"] = read_status(row["status"], row["reason"])
            earlier = self.done.get(row["run_id"])
            if earlier is not None:
                rejected.append([earlier[c] for c in self.columns])
            self.done[row["run_id"]] = row
        return rejected

    def _set_aside(self, rejected: Sequence[Sequence[str]]) -> None:
        """Append the rows runs.csv cannot keep to runs.rejected.csv (made durable before
        finalize rewrites the table without them)."""
        self.rejected = len(rejected)
        if not rejected:
            return
        with open(self.out / REJECTED_CSV, "a", newline="", encoding="utf-8") as f:
            _fsync_append(f, "".join(self._csv_line(v) for v in rejected))

    def _csv_line(self, values: Iterable[Any]) -> str:
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerow([_cell_text(v) for v in values])
        return buf.getvalue()

    # -- writing ---------------------------------------------------------------------------
    def record(self, row: Mapping[str, Any], events: Sequence[Mapping[str, Any]]) -> None:
        """Make one finished run durable: its events first, then its row."""
        assert self._runs is not None and self._events is not None
        run_id = str(row["run_id"])
        # in memory first: an interrupt between the two appends still leaves the row in
        # the table that finalize() writes
        self.done[run_id] = {c: _cell_text(row.get(c)) for c in self.columns}
        line = json.dumps({"run_id": run_id, "events": list(events)}, default=str)
        _fsync_append(self._events, line + "\n")
        _fsync_append(self._runs, self._csv_line(row.get(c) for c in self.columns))

    def finalize(self, order: Sequence[str]) -> None:
        """Rewrite runs.csv with one row per run id, in grid order (atomically)."""
        assert self._runs is not None
        position = {rid: i for i, rid in enumerate(order)}
        rows = sorted(self.done.values(), key=lambda r: position.get(r["run_id"], len(order)))
        tmp = self.out / f".{RUNS_CSV}.tmp-{os.getpid()}"
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            f.write(self._csv_line(self.columns))
            for r in rows:
                f.write(self._csv_line(r[c] for c in self.columns))
            f.flush()
            os.fsync(f.fileno())
        self._runs.close()
        os.replace(tmp, self.out / RUNS_CSV)
        self._runs = open(self.out / RUNS_CSV, "a", newline="", encoding="utf-8")  # noqa: SIM115

    def close(self) -> None:
        for f in (self._runs, self._events):
            if f is not None:
                f.close()
        self._runs = self._events = None
        if self._lock is not None:
            self._lock.close()
            self._lock = None

    def __exit__(self, *exc: object) -> None:
        self.close()


def _open_lock(path: Path) -> IO[str]:
    """``DIR/.lock``, created if need be, never through a symbolic link planted there."""
    if path.is_symlink():
        raise InputError(
            f"--out {path.parent}: {path} is a symbolic link; a study locks a file of its "
            "own there (remove the link)"
        )
    fd = os.open(path, os.O_CREAT | os.O_RDWR | os.O_NOFOLLOW, 0o600)
    return os.fdopen(fd, "r+")


def check_out(out: Path) -> None:
    """Refuse an ``--out`` that holds one run's folder (``sumo-erss run --out``) rather
    than a study's: the study would write its files among that run's."""
    out = Path(out)
    if (out / RUNS_CSV).exists() or (out / STUDY_JSON).exists():
        return
    found = [name for name in _RUN_FILES if (out / name).exists()]
    if found:
        raise InputError(
            f"--out {out}: holds a single run's files ({', '.join(found)}), not a study; "
            "use another --out"
        )
