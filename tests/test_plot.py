"""`sumo-erss plot RUN_DIR` draws the figure set from a run folder alone."""

import subprocess
import sys
from pathlib import Path

import sumo_erss
from sumo_erss.viz.figures import plot_run


def test_plot_writes_the_three_figures(tmp_path: Path) -> None:
    sumo_erss.run("emergency-brake", planner="eramp-c").write(tmp_path)
    paths = plot_run(tmp_path)
    assert [p.name for p in paths] == ["paths.png", "motion.png", "speeds.png"]
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 10_000


def test_plot_cli_bad_folder(tmp_path: Path) -> None:
    out = subprocess.run(
        [sys.executable, "-m", "sumo_erss", "plot", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2 and "holds no trajectory.csv" in out.stderr
