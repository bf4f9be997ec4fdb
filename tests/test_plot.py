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


def test_plot_formats_lanes_and_markers(tmp_path: Path) -> None:
    sumo_erss.run("merge", planner="eramp-c").write(tmp_path / "c")
    paths = plot_run(tmp_path / "c", ("pdf", "svg"))
    assert sorted(p.name for p in paths) == sorted(
        f"{s}.{f}" for s in ("paths", "motion", "speeds") for f in ("pdf", "svg")
    )
    assert all(p.read_bytes()[:4] == b"%PDF" for p in paths if p.suffix == ".pdf")
    svg = (tmp_path / "c" / "paths.svg").read_text()
    for label in ("lane boundary", "end of the merge lane", "T_LC^dec", "merge end"):
        assert label in svg, label
    assert "T_LC^dec" in (tmp_path / "c" / "speeds.svg").read_text()


def test_no_empty_panels_for_a_sumo_driven_ego(tmp_path: Path) -> None:
    sumo_erss.run("merge", planner="sumo").write(tmp_path / "s")
    (motion,) = [p for p in plot_run(tmp_path / "s", ("svg",)) if p.stem == "motion"]
    text = motion.read_text()
    assert "front steering" not in text and "sideslip" not in text  # SUMO has neither
    assert "heading rate" in text


def test_plot_cli_refuses_an_unknown_format(tmp_path: Path) -> None:
    sumo_erss.run("merge", overrides={"sim.duration_s": 10.0}).write(tmp_path / "r")
    out = subprocess.run(
        [sys.executable, "-m", "sumo_erss", "plot", str(tmp_path / "r"), "--format", "png,gif"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2 and "png, pdf, svg" in out.stderr


def test_plot_refuses_a_truncated_trajectory(tmp_path: Path) -> None:
    sumo_erss.run("merge", planner="eramp-nc", overrides={"sim.duration_s": 5}).write(tmp_path)
    traj = tmp_path / "trajectory.csv"
    lines = traj.read_text(encoding="utf-8").splitlines(keepends=True)
    traj.write_text("".join(lines[: len(lines) // 2]), encoding="utf-8")  # cut mid-way
    out = subprocess.run(
        [sys.executable, "-m", "sumo_erss", "plot", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2, out.stderr
    assert "truncated" in out.stderr and "trajectory.csv" in out.stderr
    assert not (tmp_path / "paths.png").exists()
