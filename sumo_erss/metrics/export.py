"""Writing a run to disk: kpis.csv, trajectory.csv, run.json (docs/running.md's output)."""

from __future__ import annotations

import ctypes
import json
import math
import os
import shutil
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.metrics.folder_lock import folder_lock
from sumo_erss.metrics.history_table import HistoryTable
from sumo_erss.metrics.kpis import KPI_COLUMNS
from sumo_erss.metrics.merge_sources import write_merges_csv

ID_COLUMNS: tuple[str, ...] = ("scenario", "planner", "seed", "status")


def kpi_frame(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """Tidy KPI table, id columns first."""
    return pd.DataFrame(rows, columns=[*ID_COLUMNS, *KPI_COLUMNS])


def history_frame(table: HistoryTable) -> pd.DataFrame:
    """A run's history (``trajectory.csv``) as a DataFrame: one row per step per
    controlled vehicle, the recorded values as they are."""
    return pd.DataFrame(list(table.rows), columns=list(table.columns))


def table_frame(rows: list[dict[str, Any]], columns: Sequence[str]) -> pd.DataFrame:
    """Rows of dicts as a DataFrame with these columns (even without a row): e.g.
    vehicles.csv's table (sim/automation_outputs.py's VEHICLE_COLUMNS)."""
    return pd.DataFrame(rows, columns=list(columns))


#: what a run folder holds: its three files and the figures ``plot`` draws into it
RUN_FILES: tuple[str, ...] = (
    "kpis.csv",
    "trajectory.csv",
    "run.json",
    "merges.csv",
    "vehicles.csv",
)
#: the folder of SUMO's own outputs inside a run folder (``sim.sumo_outputs``)
SUMO_DIR = "sumo"
#: the figures ``sumo-erss plot`` and ``animate`` draw into a run folder (exact names: any
#: other file, a figure of the user's included, makes the folder not a run's)
PLOT_FILES: tuple[str, ...] = (
    *(f"{stem}.{ext}" for stem in ("paths", "motion", "speeds") for ext in ("png", "pdf", "svg")),
    "animation.gif",  # sumo-erss animate
    "animation.mp4",
)


def ensure_writable(out_dir: Path, *, run_folder: bool = True) -> Path:
    """Check that ``out_dir`` can be created or written, without creating anything (an
    interrupted run leaves no empty folder); InputError says why not. A ``run_folder``
    may hold only a run's files (it is replaced as a whole)."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"--out {out_dir}: is a file, not a folder")
    here = Path.cwd().resolve()
    target = out_dir.resolve()
    if target == here or target in here.parents:
        raise InputError(
            f"--out {out_dir}: is the current folder or holds it; give a folder of its own"
        )
    probe = out_dir if out_dir.exists() else out_dir.parent
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir() or not os.access(probe, os.W_OK | os.X_OK):
        raise InputError(f"--out {out_dir}: folder cannot be written (no write access to {probe})")
    if run_folder and out_dir.is_dir():
        foreign = sorted(
            p.name
            for p in out_dir.iterdir()
            if p.name not in RUN_FILES and p.name not in PLOT_FILES and p.name != SUMO_DIR
        )
        if foreign:
            raise InputError(
                f"--out {out_dir}: holds files that are not a run's ({', '.join(foreign[:3])}"
                f"{', ...' if len(foreign) > 3 else ''}); give an empty or a run folder"
            )
    return out_dir


class RunInterrupted(KeyboardInterrupt):
    """A run stopped (SIGINT / SIGTERM) while it held its folder: ``written`` says whether
    the new run folder had already taken the place of ``out`` (then ``out`` holds the new
    run, whole), else ``out`` is as it was."""

    def __init__(self, out: Path, written: bool) -> None:
        super().__init__(f"{out}: {'written' if written else 'nothing written'}")
        self.out = out
        self.written = written


def _identity(path: Path) -> tuple[int, int] | None:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_dev, st.st_ino)


@contextmanager
def claim_folder(out_dir: Path) -> Iterator[None]:
    """Hold ``out_dir`` for one writer: a second run given the same folder while this one
    runs gets InputError (exit 2) instead of overwriting it silently. An interrupt in the
    block comes out as RunInterrupted, which says whether ``out_dir`` was replaced (told
    by the folder itself: only the holder replaces it)."""
    out_dir = Path(out_dir)
    ensure_writable(out_dir)
    parent = out_dir.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"--out {out_dir}: folder cannot be written ({exc.strerror})") from None
    with folder_lock(out_dir):
        before = _identity(out_dir)
        try:
            yield
        except KeyboardInterrupt:
            after = _identity(out_dir)
            raise RunInterrupted(out_dir, after is not None and after != before) from None


def figures_in(out_dir: Path) -> tuple[Path, ...]:
    """The figures of ``sumo-erss plot`` in a run folder (after a run: those it kept from
    the previous run, which it does not draw itself)."""
    return tuple(Path(out_dir) / name for name in PLOT_FILES if (Path(out_dir) / name).is_file())


def _exchange(new: Path, old: Path) -> bool:
    """Swap two paths atomically (Linux renameat2 RENAME_EXCHANGE); False if unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    res = renameat2(at_fdcwd, os.fsencode(new), at_fdcwd, os.fsencode(old), rename_exchange)
    return bool(res == 0)


def _jsonable(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, Path):
        return str(value)
    if hasattr(value, "item"):
        return _jsonable(value.item())
    return value


def replace_folder(new: Path, out: Path) -> None:
    """Put the finished folder ``new`` (beside ``out``) in the place of ``out``: in one
    atomic exchange where the system has it, so a reader sees the old or the new one.
    ``out`` is a resolved path (a symlinked folder is replaced where it points)."""
    os.chmod(new, 0o755)
    if not out.exists():
        os.rename(new, out)
    elif _exchange(new, out):
        shutil.rmtree(new)  # now the previous folder
    else:  # no atomic exchange here: the old folder is moved away first, put back on failure
        old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
        os.rename(out, old / "previous")
        try:
            os.rename(new, out)
        except OSError:
            os.rename(old / "previous", out)
            shutil.rmtree(old, ignore_errors=True)
            raise
        shutil.rmtree(old)


def write_run(
    out_dir: Path,
    kpis: pd.DataFrame,
    history: pd.DataFrame,
    meta: dict[str, Any],
    sumo_files: Mapping[str, Path] | None = None,
    merges: Sequence[Mapping[str, object]] = (),
    vehicles: pd.DataFrame | None = None,
) -> None:
    """Write the three files of one run (and with ``[automation]``, vehicles.csv: one row
    per automated vehicle) into ``out_dir``, atomically: they are written into
    a folder beside it, which then takes its place, so a reader sees the previous run or
    this one, never a mix, and no file of another run is left next to these. SUMO's own
    output files (``sumo_files``, by kind) are copied into ``out_dir/sumo/``. The figures
    ``plot`` drew into the previous run folder are kept (copied into the new one): they
    show the previous run until ``plot`` draws them again. ``merges``: merges.csv's rows
    (metrics/merges.py), one per merging vehicle."""
    ensure_writable(Path(out_dir))
    out = Path(out_dir).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=out.parent))
    try:
        kpis.to_csv(tmp / "kpis.csv", index=False, float_format="%.6g")
        history.to_csv(tmp / "trajectory.csv", index=False, float_format="%.6f")
        write_merges_csv(merges, tmp / "merges.csv")
        if vehicles is not None:
            vehicles.to_csv(tmp / "vehicles.csv", index=False, float_format="%.6g")
        (tmp / "run.json").write_text(
            json.dumps(_jsonable(meta), indent=2, sort_keys=False) + "\n", encoding="utf-8"
        )
        if sumo_files:
            (tmp / SUMO_DIR).mkdir()
            for path in sumo_files.values():
                shutil.copy2(path, tmp / SUMO_DIR / path.name)
        for figure in figures_in(out):  # plot's figures are not the run's: kept
            shutil.copy2(figure, tmp / figure.name, follow_symlinks=False)
        replace_folder(tmp, out)
    except OSError as exc:
        raise InputError(f"--out {out}: folder cannot be written ({exc.strerror or exc})") from None
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
