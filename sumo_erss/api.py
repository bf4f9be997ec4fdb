"""The Python API: ``sumo_erss.run(scenario, planner=..., seed=..., overrides={...})``.

Works from a notebook and from a worker process (one SUMO per process at a
time, a libsumo limit). The CLI is a thin layer over it.
"""

from __future__ import annotations

import dataclasses
import platform
from collections.abc import Mapping
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_erss import __version__
from sumo_erss.errors import InputError
from sumo_erss.metrics.export import kpi_frame, write_run
from sumo_erss.metrics.kpis import compute_kpis
from sumo_erss.planning.registry import planner_names
from sumo_erss.scenario.catalogue import resolve
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.scenario.load import load_scenario
from sumo_erss.sim.cosim import CoSimulation


def _versions() -> dict[str, str]:
    out = {"sumo_erss": __version__, "python": platform.python_version()}
    for pkg in ("libsumo", "eclipse-sumo", "sumolib", "numpy", "pandas"):
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "missing"
    return out


@dataclass(frozen=True)
class RunResult:
    """One finished run: status, KPIs, history (DataFrame) and events."""

    scenario: str
    planner: str
    seed: int
    status: str
    reason: str
    kpis: Mapping[str, Any]
    history: pd.DataFrame = field(repr=False)
    events: tuple[Mapping[str, Any], ...] = field(repr=False, default=())
    config: ScenarioConfig | None = field(repr=False, default=None)
    timing: Mapping[str, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "completed"

    def kpi_row(self) -> pd.DataFrame:
        """The KPIs as a one-row DataFrame (id columns first)."""
        row = {
            "scenario": self.scenario,
            "planner": self.planner,
            "seed": self.seed,
            "status": self.status,
            **self.kpis,
        }
        return kpi_frame([row])

    def meta(self) -> dict[str, Any]:
        return {
            "scenario": self.scenario,
            "planner": self.planner,
            "seed": self.seed,
            "status": self.status,
            "reason": self.reason,
            "timing": dict(self.timing),
            "versions": _versions(),
            "config": dataclasses.asdict(self.config) if self.config is not None else None,
            "events": [dict(e) for e in self.events],
        }

    def write(self, out_dir: Path | str) -> Path:
        """Write kpis.csv, trajectory.csv and run.json into ``out_dir``."""
        out = Path(out_dir)
        write_run(out, self.kpi_row(), self.history, self.meta())
        return out


def load(
    scenario: str | Path | ScenarioConfig,
    *,
    planner: str | None = None,
    seed: int | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> ScenarioConfig:
    """Resolve a scenario (bundled name, TOML path or config) with overrides applied."""
    if isinstance(scenario, ScenarioConfig):
        if overrides:
            raise InputError("overrides: apply them when loading the TOML, not to a config")
        cfg = scenario
    else:
        ov = {k: str(v) for k, v in (overrides or {}).items()}
        if planner is not None:
            ov["planner.name"] = planner
        if seed is not None:
            ov["seed"] = str(seed)
        return load_scenario(resolve(scenario), ov)
    if planner is not None:
        cfg = dataclasses.replace(cfg, planner=dataclasses.replace(cfg.planner, name=planner))
    if seed is not None:
        cfg = dataclasses.replace(cfg, seed=seed)
    return cfg


def run(
    scenario: str | Path | ScenarioConfig,
    *,
    planner: str | None = None,
    seed: int | None = None,
    overrides: Mapping[str, Any] | None = None,
    backend: str = "libsumo",
    gui: bool = False,
) -> RunResult:
    """Run one scenario with one planner and return its :class:`RunResult`.

    Bad input raises :class:`InputError`; a failing simulation does not raise:
    its status (collision, merge_failed, timeout, error) and reason say why.
    """
    cfg = load(scenario, planner=planner, seed=seed, overrides=overrides)
    if cfg.planner.name not in planner_names():
        raise InputError(
            f"planner: unknown name {cfg.planner.name!r}; allowed: {', '.join(planner_names())}"
        )
    if backend not in ("libsumo", "traci"):
        raise InputError(f"--backend: must be libsumo or traci, got {backend!r}")
    if gui and backend != "traci":
        backend = "traci"
    sim = CoSimulation(cfg, cfg.planner.name, backend=backend, gui=gui)
    outcome = sim.run()
    kpis = compute_kpis(outcome.history, cfg.sim.step_length_s)
    wall = outcome.wall_time_s
    return RunResult(
        scenario=cfg.name,
        planner=cfg.planner.name,
        seed=cfg.seed,
        status=outcome.status,
        reason=outcome.reason,
        kpis=kpis,
        history=outcome.history,
        events=tuple(outcome.events),
        config=cfg,
        timing={
            "wall_s": wall,
            "sim_s": outcome.sim_time_s,
            "sumo_s": outcome.sumo_time_s,
            "sim_s_per_wall_s": outcome.sim_time_s / wall if wall > 0 else float("nan"),
        },
    )
