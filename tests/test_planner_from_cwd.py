"""``--planner mypkg.planners:MyPlanner`` finds ``mypkg`` in the current folder, as
``python -m`` users expect, also from the ``sumo-erss`` console script (which leaves the
current folder off ``sys.path``)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

PLANNER = '''
from pathlib import Path

from sumo_erss.planning.base import Observation, Phase, Plan, PlannerContext, SpeedCommand
from sumo_erss.planning.paths import LaneKeepPath


class MyPlanner:
    """keeps its lane at 15 m/s and counts its calls"""

    def initialize(self, ctx: PlannerContext) -> None:
        self.calls = 0

    def plan(self, obs: Observation) -> Plan:
        self.calls += 1
        Path("calls.txt").write_text(str(self.calls))
        return Plan(LaneKeepPath(obs.ego.d_m), SpeedCommand(15.0), Phase.APPROACH)
'''


def test_console_script_imports_a_planner_from_the_current_folder(tmp_path: Path) -> None:
    (tmp_path / "mypkg").mkdir()
    (tmp_path / "mypkg" / "__init__.py").write_text("", encoding="utf-8")
    (tmp_path / "mypkg" / "planners.py").write_text(PLANNER, encoding="utf-8")
    script = Path(sys.executable).parent / "sumo-erss"
    out = subprocess.run(
        [str(script), "run", "merge", "--planner", "mypkg.planners:MyPlanner", "--set",
         "sim.duration_s=1"],
        capture_output=True, text=True, cwd=tmp_path, timeout=300,
    )  # fmt: skip
    assert out.returncode in (0, 1), out.stderr
    assert "merge / mypkg.planners:MyPlanner / seed 1" in out.stdout
    assert int((tmp_path / "calls.txt").read_text()) >= 5  # 1 s at 0.1 s control periods
    assert str(tmp_path) not in sys.path  # (this process: untouched)


def test_the_current_folder_is_on_the_path_for_that_import_only(
    tmp_path: Path, monkeypatch: object
) -> None:
    import pytest

    from sumo_erss.planning.registry import planner_entry

    assert isinstance(monkeypatch, pytest.MonkeyPatch)
    (tmp_path / "cwdpkg_x").mkdir()
    (tmp_path / "cwdpkg_x" / "__init__.py").write_text("class P:\n    'a planner'\n")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p not in ("", str(tmp_path))])
    before = list(sys.path)
    assert planner_entry("cwdpkg_x:P").summary == "a planner"
    assert sys.path == before
