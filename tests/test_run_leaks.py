"""A run leaves no temporary folder behind on any path: SUMO's output folder when the KPIs
fail or Ctrl-C arrives while they are computed, the GUI's settings folder when a
simulation is built but never run (real SUMO runs of the bundled ``merge`` scenario)."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest

import sumo_erss
import sumo_erss.runs
import sumo_erss.sim.cosim
from sumo_erss.sim.cosim import CoSimulation

_SHORT = {"sim.duration_s": 4.0, "sim.sumo_outputs": "fcd,tripinfo"}


@pytest.fixture
def tmp_root(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The temporary folders of this process go into ``tmp_path``."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    return tmp_path


def _ours(root: Path) -> list[str]:
    return sorted(p.name for p in root.iterdir() if p.name.startswith("sumo-erss-"))


def test_ctrl_c_while_the_kpis_are_computed_leaves_no_sumo_folder(
    tmp_root: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def interrupted(*args: object, **kwargs: object) -> dict[str, object]:
        assert _ours(tmp_root), "SUMO's output folder exists while the KPIs are computed"
        raise KeyboardInterrupt

    monkeypatch.setattr(sumo_erss.runs, "compute_kpis", interrupted)
    with pytest.raises(KeyboardInterrupt):
        sumo_erss.run("merge", overrides=_SHORT)
    assert _ours(tmp_root) == []


def test_a_failing_kpi_hands_sumo_files_to_the_result_and_they_are_discarded(
    tmp_root: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def broken(*args: object, **kwargs: object) -> dict[str, object]:
        raise ArithmeticError("a KPI bug")

    monkeypatch.setattr(sumo_erss.runs, "compute_kpis", broken)
    r = sumo_erss.run("merge", overrides=_SHORT)
    assert r.status == "error" and "a KPI bug" in r.reason
    assert set(r.sumo_files) == {"fcd", "tripinfo"}
    assert all(p.is_file() for p in r.sumo_files.values())
    r.discard_sumo_files()
    assert _ours(tmp_root) == []


def test_a_gui_simulation_built_but_never_run_leaves_no_folder(tmp_root: Path) -> None:
    cfg = sumo_erss.runs.load("merge")
    sim = CoSimulation(cfg, "eramp-c", backend="traci", gui=True)
    assert sim.options.gui and sim.options.gui_settings is None
    assert _ours(tmp_root) == []


def test_the_gui_settings_are_written_when_the_run_starts_and_removed_after(
    tmp_root: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """sumo-gui itself is not started here (no display): SUMO's start fails after the
    settings were written (the run's status error); the folder goes on that path too."""
    seen: list[Path] = []
    cfg = sumo_erss.runs.load("merge", overrides={"sim.duration_s": 2.0})
    sim = CoSimulation(cfg, "eramp-c", backend="traci", gui=True)

    class NoDisplay(sumo_erss.sim.cosim.SumoBackend):
        def start(self) -> None:
            assert self.options.gui_settings is not None
            seen.append(self.options.gui_settings)
            assert "<viewsettings>" in self.options.gui_settings.read_text()
            raise RuntimeError("no display")

    monkeypatch.setattr(sumo_erss.sim.cosim, "SumoBackend", NoDisplay)
    outcome = sim.run()
    assert outcome.status == "error" and "no display" in outcome.reason
    assert seen and not seen[0].exists()
    assert _ours(tmp_root) == []
