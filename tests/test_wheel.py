"""The built wheel is a working tool: data files included, found with importlib.resources.

Builds the wheel, installs it (not editable) into a fresh virtual environment, and runs the
tool from a folder outside the repository.
"""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run(cmd: list[str], cwd: Path, timeout: float = 900) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)


@pytest.mark.slow
def test_the_wheel_runs_from_anywhere(tmp_path: Path) -> None:
    dist = tmp_path / "dist"
    built = _run([sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "-w", str(dist)],
                 tmp_path)  # fmt: skip
    assert built.returncode == 0, built.stderr
    assert "SetuptoolsDeprecationWarning" not in built.stdout + built.stderr
    (wheel,) = dist.glob("sumo_erss-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    for needed in (
        "scenarios/merge.toml",
        "studies/merge-demand.toml",
        "networks/onramp/onramp.net.xml",
        "routes/vtypes.add.xml",
    ):
        assert f"sumo_erss/_data/{needed}" in names, needed
    venv = tmp_path / "venv"
    assert _run([sys.executable, "-m", "venv", str(venv)], tmp_path).returncode == 0
    pip = _run([str(venv / "bin" / "python"), "-m", "pip", "install", "-q", str(wheel)], tmp_path)
    assert pip.returncode == 0, pip.stderr
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    tool = str(venv / "bin" / "sumo-erss")
    listed = _run([tool, "scenarios"], elsewhere)
    assert listed.returncode == 0 and "merge-dense" in listed.stdout, listed.stderr
    for scenario in ("merge", "merge-dense"):
        out = elsewhere / scenario
        ran = _run([tool, "run", scenario, "--out", str(out)], elsewhere)
        assert ran.returncode in (0, 1), ran.stderr
        assert (out / "kpis.csv").is_file()
        assert str(ROOT) not in (out / "run.json").read_text()  # nothing from the checkout
    study = _run([tool, "study", "run", "merge-demand", "--seeds", "1", "--planner", "eramp-nc",
                  "--out", str(elsewhere / "study"), "--quiet"], elsewhere)  # fmt: skip
    assert study.returncode in (0, 1), study.stderr
