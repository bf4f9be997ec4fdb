"""Writing a run to disk: kpis.csv, trajectory.csv, run.json (DESIGN section 3)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss.errors import InputError
from sumo_erss.metrics.kpis import KPI_COLUMNS

ID_COLUMNS: tuple[str, ...] = ("scenario", "planner", "seed", "status")


def kpi_frame(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """Tidy KPI table, id columns first."""
    return pd.DataFrame(rows, columns=[*ID_COLUMNS, *KPI_COLUMNS])


def ensure_writable(out_dir: Path) -> Path:
    """Create ``out_dir`` or raise InputError saying why it cannot be written."""
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write-test"
        probe.write_text("", encoding="utf-8")
        probe.unlink()
    except OSError as exc:
        raise InputError(f"--out {out_dir}: folder cannot be written ({exc.strerror})") from None
    return out_dir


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


def write_run(
    out_dir: Path, kpis: pd.DataFrame, history: pd.DataFrame, meta: dict[str, Any]
) -> None:
    """Write the three files of one run into ``out_dir``."""
    ensure_writable(out_dir)
    kpis.to_csv(out_dir / "kpis.csv", index=False, float_format="%.6g")
    history.to_csv(out_dir / "trajectory.csv", index=False, float_format="%.6f")
    (out_dir / "run.json").write_text(
        json.dumps(_jsonable(meta), indent=2, sort_keys=False) + "\n", encoding="utf-8"
    )
