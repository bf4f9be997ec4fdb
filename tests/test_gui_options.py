"""sumo-gui options: --delay, --gui-stay, a view zoomed to the merge zone (no display
needed: the command line and the settings file are checked, not the window)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from sumo_erss.road.merge import merge_geometry
from sumo_erss.sim.cosim import gui_settings_xml
from sumo_erss.sim.sumo_types import SumoOptions

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "onramp" / "onramp.net.xml"


def test_the_gui_command_line() -> None:
    settings = Path("view.xml")
    stay = SumoOptions(NET, backend="traci", gui=True, gui_delay_ms=50.0, gui_stay=True,
                       gui_settings=settings).command()  # fmt: skip
    assert stay[0].endswith("sumo-gui")
    assert stay[stay.index("--delay") + 1] == "50.0"
    assert stay[stay.index("--gui-settings-file") + 1] == "view.xml"
    assert "--quit-on-end" not in stay and "--start" in stay
    closes = SumoOptions(NET, backend="traci", gui=True).command()
    assert "--quit-on-end" in closes and "--gui-settings-file" not in closes
    assert "--delay" not in SumoOptions(NET).command()


def test_the_view_is_centred_on_the_merge_zone() -> None:
    g = merge_geometry(NET, ("main_in_0", "merge_1", "taper_1", "main_out_0"),
                       ("merge_0", "taper_0"))  # fmt: skip
    xml = gui_settings_xml(g, 20.0)
    m = re.search(r'viewport zoom="([\d.]+)" x="([-\d.]+)" y="([-\d.]+)"', xml)
    assert m is not None and 'delay value="20"' in xml
    zoom, x, y = (float(v) for v in m.groups())
    s, d = g.reference.to_frenet(x, y)
    assert g.merge_start_s_m < float(s) < g.merge_end_s_m  # over the acceleration lane
    assert g.merge_lane_d_m < float(d) < 0.0
    assert zoom > 100.0  # closer than the whole network


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    env = {"PATH": "/usr/bin:/bin"}  # no DISPLAY
    return subprocess.run([sys.executable, "-m", "sumo_erss", *args], capture_output=True,
                          text=True, env=env, cwd=ROOT)  # fmt: skip


def test_gui_options_without_gui_or_display_fail_fast() -> None:
    p = _cli("run", "merge", "--delay", "50")
    assert p.returncode == 2 and "only with --gui" in p.stderr
    p = _cli("run", "merge", "--gui", "--delay", "50", "--gui-stay")
    assert p.returncode == 2 and "no display" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
    p = _cli("run", "merge", "--gui", "--delay", "-5")
    assert p.returncode == 2 and "--delay" in p.stderr
