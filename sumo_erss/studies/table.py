"""A study folder: ``runs.csv`` (one row per run), ``events.jsonl``, ``study.json``.

``runs.csv`` is append-only while the study runs: each row is written, flushed and
fsync'ed as soon as its run ends, so a kill at any moment (``kill -9`` included) loses at
most the runs in flight. On the next start a torn last line is cut off, the run ids
already in the table are skipped, and at the end the table is rewritten in grid order
(beside it, then renamed into place). One study process writes a folder at a time (an
exclusive lock on ``.lock``).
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

RUNS_CSV = "runs.csv"
EVENTS_LOG = "events.jsonl"
STUDY_JSON = "study.json"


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

    # -- opening ---------------------------------------------------------------------------
    def __enter__(self) -> StudyFolder:
        try:
            self.out.mkdir(parents=True, exist_ok=True)
            self._lock = open(self.out / ".lock", "a")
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
                for values in reader:
                    if len(values) == len(header):
                        row = dict(zip(header, values, strict=True))
                        self.done[row["run_id"]] = row
            self._runs = open(runs, "a", newline="", encoding="utf-8")  # noqa: SIM115
        else:
            self._runs = open(runs, "w", newline="", encoding="utf-8")  # noqa: SIM115
            _fsync_append(self._runs, self._csv_line(self.columns))
        self._events = open(self.out / EVENTS_LOG, "a", encoding="utf-8")  # noqa: SIM115
        (self.out / STUDY_JSON).write_text(
            json.dumps({**self.meta, "columns": list(self.columns)}, indent=2) + "\n",
            encoding="utf-8",
        )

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


def read_runs(out: Path) -> Any:
    """The study's table as a DataFrame (pandas is imported here, not in the run path)."""
    import pandas as pd

    path = Path(out) / RUNS_CSV
    if not path.is_file():
        raise InputError(f"{path}: no runs.csv here; run 'sumo-erss study run ... --out {out}'")
    try:
        return pd.read_csv(path, keep_default_na=True)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not a study table ({exc})") from None
