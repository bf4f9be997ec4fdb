"""One SUMO release: the pins move together, libsumo and the sumo binary are checked
against each other before a command starts SUMO, and ``--version`` prints both."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest

from sumo_erss.cli import main
from sumo_erss.errors import SetupError
from sumo_erss.scenario.sumo_options import sumo_binary
from sumo_erss.sim import versions
from sumo_erss.sim.versions import check_sumo_versions, sumo_binary_version
from sumo_erss.version import __version__

SUMO_PACKAGES = ("libsumo", "traci", "eclipse-sumo", "sumolib", "sumo-data")


def test_the_sumo_packages_are_pinned_to_one_release(root: Path) -> None:
    deps = tomllib.loads((root / "pyproject.toml").read_text())["project"]["dependencies"]
    specs = {d.split("==")[0]: d.split("==")[1] for d in deps if "==" in d}
    assert set(SUMO_PACKAGES) <= set(specs), deps
    assert len({specs[p] for p in SUMO_PACKAGES}) == 1, specs
    release = specs["libsumo"].removesuffix(".*")
    for p in SUMO_PACKAGES:  # and this environment is installed as pinned
        assert metadata.version(p).startswith(release + "."), (p, metadata.version(p))


def test_mismatch_names_both_versions_and_the_fix() -> None:
    with pytest.raises(SetupError) as info:
        check_sumo_versions(libsumo="1.28.0", binary="1.29.0")
    text = str(info.value)
    assert "libsumo is 1.28.0 but the sumo binary" in text and "is 1.29.0" in text
    assert "pip install 'eclipse-sumo==1.28.0' 'sumolib==1.28.0' 'traci==1.28.0'" in text
    with pytest.raises(SetupError, match="does not run"):
        check_sumo_versions(libsumo="1.28.0", binary="")
    check_sumo_versions(libsumo="1.28.0", binary="1.28.0")


def test_this_install_agrees_and_the_binary_says_so() -> None:
    check_sumo_versions()
    said = subprocess.run([sumo_binary("sumo"), "--version"], capture_output=True, text=True)
    assert f"sumo {sumo_binary_version()}" in said.stdout.splitlines()[0]


def test_a_mismatch_stops_run_before_sumo(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    monkeypatch.setattr(versions, "sumo_binary_version", lambda: "1.29.0")
    assert main(["run", "merge", "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("sumo-erss: error: SUMO: libsumo is ") and "1.29.0" in err
    assert len(err.splitlines()) == 1 and not (tmp_path / "run").exists()


def test_version_prints_sumo_too() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "sumo_erss", "--version"], capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == [
        f"sumo-erss {__version__}",
        f"SUMO {metadata.version('libsumo')}",
    ]
