"""The committed on-ramp network is what netconvert builds from the committed sources."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest
import sumolib

from sumo_erss.road.merge import merge_geometry
from sumo_erss.sim.sumo_types import sumo_binary

NET_DIR = Path(__file__).resolve().parents[1] / "networks" / "onramp"


def _strip_header(text: str) -> str:
    # netconvert writes the build date and the options into a leading comment
    return re.sub(r"<!--.*?-->", "", text, count=1, flags=re.S)


@pytest.mark.parametrize("name", ["onramp", "highway2", "highway3"])
def test_rebuild_matches_committed(tmp_path: Path, name: str) -> None:
    src = NET_DIR.parent / name
    for f in src.iterdir():
        if f.name.endswith((".nod.xml", ".edg.xml", ".con.xml", ".netccfg")):
            shutil.copy(f, tmp_path / f.name)
    subprocess.run(
        [sumo_binary("netconvert"), "-c", "build.netccfg"],
        cwd=tmp_path,
        check=True,
        capture_output=True,
    )
    built = (tmp_path / f"{name}.net.xml").read_text(encoding="utf-8")
    committed = (src / f"{name}.net.xml").read_text(encoding="utf-8")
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


@pytest.mark.parametrize("name", ["onramp", "highway2", "highway3"])
def test_sumocfg_points_at_existing_files(name: str) -> None:
    folder = NET_DIR.parent / name
    cfg = (folder / f"{name}.sumocfg").read_text(encoding="utf-8")
    for value in re.findall(r'value="([^"]+\.xml)"', cfg):
        assert (folder / value).resolve().is_file(), value


@pytest.mark.parametrize(("name", "lanes"), [("highway2", 2), ("highway3", 3)])
def test_highways(name: str, lanes: int) -> None:
    net = sumolib.net.readNet(str(NET_DIR.parent / name / f"{name}.net.xml"))
    for edge in ("h1", "h2"):
        assert net.getEdge(edge).getLaneNumber() == lanes
    assert net.getEdge("h1").getLength() + net.getEdge("h2").getLength() >= 1990.0
