"""The committed on-ramp network is what netconvert builds from the committed sources."""

import re
import shutil
import subprocess
from pathlib import Path

import sumolib

from sumo_erss.road.merge import merge_geometry
from sumo_erss.sim.backend import _binary

NET_DIR = Path(__file__).resolve().parents[1] / "networks" / "onramp"


def _strip_header(text: str) -> str:
    # netconvert writes the build date and the options into a leading comment
    return re.sub(r"<!--.*?-->", "", text, count=1, flags=re.S)


def test_rebuild_matches_committed(tmp_path: Path) -> None:
    for name in ("onramp.nod.xml", "onramp.edg.xml", "onramp.con.xml", "build.netccfg"):
        shutil.copy(NET_DIR / name, tmp_path / name)
    subprocess.run(
        [_binary("netconvert"), "-c", "build.netccfg"],
        cwd=tmp_path,
        check=True,
        capture_output=True,
    )
    built = (tmp_path / "onramp.net.xml").read_text(encoding="utf-8")
    committed = (NET_DIR / "onramp.net.xml").read_text(encoding="utf-8")
    assert _strip_header(built) == _strip_header(committed)


def test_network_has_a_realistic_acceleration_lane() -> None:
    net = sumolib.net.readNet(str(NET_DIR / "onramp.net.xml"))
    assert net.getEdge("main_in").getLaneNumber() == 2
    assert net.getEdge("merge").getLaneNumber() == 3
    assert net.getEdge("main_out").getLaneNumber() == 2
    taper_0 = net.getLane("taper_0")
    assert taper_0.getOutgoing() == []  # the lane drop
    geo = merge_geometry(
        NET_DIR / "onramp.net.xml",
        ["main_in_0", "merge_1", "taper_1", "main_out_0"],
        ["merge_0", "taper_0"],
    )
    parallel = net.getLane("merge_0").getLength()
    assert 200.0 <= parallel <= 300.0
    assert geo.merge_end_s_m - geo.merge_start_s_m > parallel  # plus the taper
    assert geo.merge_lane_d_m == -3.5 and geo.lane_width_m == 3.5


def test_sumocfg_points_at_existing_files() -> None:
    cfg = (NET_DIR / "onramp.sumocfg").read_text(encoding="utf-8")
    for value in re.findall(r'value="([^"]+\.xml)"', cfg):
        assert (NET_DIR / value).resolve().is_file(), value
