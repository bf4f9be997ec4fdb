"""Replacing a run folder (review issue 27): an interrupt says whether the new run
folder had already taken the old one's place (item 8), and the figures ``plot`` drew
into the previous run folder are kept (item 13 a)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

import sumo_erss
from sumo_erss.cli import main
from sumo_erss.metrics import export
from sumo_erss.metrics.export import RunInterrupted, claim_folder, figures_in
from sumo_erss.runs import RunResult


@pytest.fixture(scope="module")
def result() -> RunResult:
    return sumo_erss.run("merge", seed=2)


def _earlier_run(out: Path) -> dict[str, bytes]:
    assert main(["run", "merge", "--seed", "7", "--out", str(out)]) == 0
    return {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}


@pytest.mark.parametrize("when", ["before", "after"])
def test_an_interrupt_says_whether_the_folder_was_replaced(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, result: RunResult, when: str
) -> None:
    """SIGTERM (the CLI turns it into KeyboardInterrupt) just before or just after the
    new folder took the old one's place."""
    out = tmp_path / "run"
    before = _earlier_run(out)
    real = export._exchange

    def interrupted_exchange(new: Path, old: Path) -> bool:
        if when == "after":
            real(new, old)
        raise KeyboardInterrupt

    monkeypatch.setattr(export, "_exchange", interrupted_exchange)
    with pytest.raises(RunInterrupted) as caught, claim_folder(out):
        result.write(out)
    assert caught.value.written is (when == "after")
    assert caught.value.out == out
    meta: dict[str, Any] = json.loads((out / "run.json").read_text())
    assert meta["seed"] == (2 if when == "after" else 7)
    if when == "before":
        assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # nothing half-made left


def test_an_interrupt_of_a_first_run_after_its_folder_appeared(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, result: RunResult
) -> None:
    out = tmp_path / "run"
    real = export.os.rename

    def interrupted_rename(src: Any, dst: Any) -> None:
        real(src, dst)
        raise KeyboardInterrupt

    monkeypatch.setattr(export.os, "rename", interrupted_rename)
    with pytest.raises(RunInterrupted) as caught, claim_folder(out):
        result.write(out)
    monkeypatch.undo()
    assert caught.value.written and (out / "run.json").is_file()


def test_an_interrupt_before_writing_says_nothing_was_written(tmp_path: Path) -> None:
    out = tmp_path / "run"
    with pytest.raises(RunInterrupted) as caught, claim_folder(out):
        raise KeyboardInterrupt
    assert not caught.value.written and not out.exists()
    assert isinstance(caught.value, KeyboardInterrupt)  # the CLI's handler still catches it


def test_a_new_run_keeps_the_figures_plot_drew(tmp_path: Path, result: RunResult) -> None:
    pytest.importorskip("matplotlib")
    out = tmp_path / "run"
    _earlier_run(out)
    assert main(["plot", str(out), "--format", "png"]) == 0
    figures = {p.name: p.read_bytes() for p in figures_in(out)}
    assert set(figures) == {"paths.png", "motion.png", "speeds.png"}
    with claim_folder(out):
        result.write(out)
    assert json.loads((out / "run.json").read_text())["seed"] == 2  # the new run
    assert {p.name: p.read_bytes() for p in figures_in(out)} == figures  # kept as they were


def test_the_cli_does_not_say_nothing_was_written_after_the_replace(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    _earlier_run(out)
    capsys.readouterr()
    real = export._exchange

    def interrupted_exchange(new: Path, old: Path) -> bool:
        real(new, old)
        raise KeyboardInterrupt  # as SIGTERM just after the new folder took the old's place

    monkeypatch.setattr(export, "_exchange", interrupted_exchange)
    assert main(["run", "merge", "--seed", "2", "--out", str(out)]) == 130
    err = capsys.readouterr().err
    assert json.loads((out / "run.json").read_text())["seed"] == 2
    assert "nothing was written" not in err and str(out) in err, err


def test_an_interrupt_while_the_kpis_are_printed_says_the_run_was_written(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import sumo_erss.cli.run as cli

    out = tmp_path / "run"

    def interrupted(row: dict[str, object]) -> str:
        raise KeyboardInterrupt  # SIGTERM after the folder was written, while printing

    monkeypatch.setattr(cli, "_format_kpis", interrupted)
    assert main(["run", "merge", "--seed", "2", "--out", str(out)]) == 130
    err = capsys.readouterr().err
    assert (out / "run.json").exists()
    assert "the new run was written to" in err and "nothing was written" not in err, err
