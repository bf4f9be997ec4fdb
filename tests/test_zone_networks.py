"""The networks users have, built with netconvert: a right-hand on-ramp, the same with
--lefthand, a left-side on-ramp, a zipper drop (two lanes into one). `net inspect` lists
every zone, and `run --network --zone` runs each one it lists: the ego is taken over in
the merge lane and merges (to the right, too: the reference line is mirrored)."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import sumo_erss
from sumo_erss.road.zones import ZoneKind, zones_of
from sumo_erss.scenario.zone_scenario import zone_scenario

_NODES = """<nodes>
 <node id="a" x="0" y="0"/><node id="b" x="500" y="0"/><node id="c" x="750" y="0"{c}/>
 <node id="d" x="1300" y="0"/><node id="r" x="200" y="{ramp_y}"/>
</nodes>"""

_RAMP = """<edges><edge id="A" from="a" to="b" numLanes="2" speed="30"/>
<edge id="R" from="r" to="b" numLanes="1" speed="20"/>
<edge id="B" from="b" to="c" numLanes="3" speed="30"{shape}/>
<edge id="C" from="c" to="d" numLanes="2" speed="30"/></edges>"""
#: a left-side ramp: the third lane is added on the left (netconvert lays an edge's lanes
#: out to the right of its line: moved up one lane, the main lanes run straight on)
_UP_ONE_LANE = ' shape="500,3.2 750,3.2"'

#: the ramp into lane 0 (the right in right-hand traffic), or into lane 2 (the left)
_RIGHT = """<connections><connection from="A" to="B" fromLane="0" toLane="1"/>
<connection from="A" to="B" fromLane="1" toLane="2"/>
<connection from="R" to="B" fromLane="0" toLane="0"/>
<connection from="B" to="C" fromLane="1" toLane="0"/>
<connection from="B" to="C" fromLane="2" toLane="1"/></connections>"""
_LEFT = """<connections><connection from="A" to="B" fromLane="0" toLane="0"/>
<connection from="A" to="B" fromLane="1" toLane="1"/>
<connection from="R" to="B" fromLane="0" toLane="2"/>
<connection from="B" to="C" fromLane="0" toLane="0"/>
<connection from="B" to="C" fromLane="1" toLane="1"/></connections>"""

_ZIPPER = """<edges><edge id="A" from="a" to="b" numLanes="2" speed="30"/>
<edge id="B" from="b" to="c" numLanes="2" speed="30"/>
<edge id="C" from="c" to="d" numLanes="1" speed="30"/></edges>"""

#: kind -> (nodes' extras, edges, connections, netconvert options)
_KINDS = {
    "right_hand": ({"c": "", "ramp_y": "-100"}, _RAMP.format(shape=""), _RIGHT, []),
    "left_hand": ({"c": "", "ramp_y": "-100"}, _RAMP.format(shape=""), _RIGHT, ["--lefthand"]),
    "left_side": ({"c": "", "ramp_y": "100"}, _RAMP.format(shape=_UP_ONE_LANE), _LEFT, []),
    "zipper": ({"c": ' type="zipper"', "ramp_y": "-100"}, _ZIPPER, "<connections/>", []),
}


def _build(tmp: Path, kind: str) -> Path:
    from sumo_erss.sim.sumo_types import sumo_binary

    nodes, edges, connections, options = _KINDS[kind]
    (tmp / "n.nod.xml").write_text(_NODES.format(**nodes))
    (tmp / "n.edg.xml").write_text(edges)
    (tmp / "n.con.xml").write_text(connections)
    out = tmp / f"{kind}.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-x", "n.con.xml",
         *options, "-o", str(out)], cwd=tmp, check=True, capture_output=True,
    )  # fmt: skip
    return out


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "sumo_erss", *args], cwd=cwd, capture_output=True, text=True
    )


def _inspect(net: Path, cwd: Path) -> dict[str, str | None]:
    """zone id -> the reason `net inspect` gives for not supporting it (None: supported)."""
    p = _cli("net", "inspect", str(net), cwd=cwd)
    assert p.returncode == 0, p.stdout + p.stderr
    header, *rows = p.stdout.splitlines()
    for unit in ("length_m", "limit_mps", "ramp_mps", "width_m", "curv_1pm"):
        assert unit in header
    out: dict[str, str | None] = {}
    last = ""
    for row in rows:
        if row.startswith(" "):
            out[last] = row.strip().removeprefix("not supported: ")
        else:
            last = row.split()[0]
            out[last] = None
    return out


@pytest.mark.parametrize(
    ("kind", "zone", "zone_kind", "target"),
    [
        ("right_hand", "B_0", ZoneKind.ON_RAMP, "B_1"),
        ("left_hand", "B_0", ZoneKind.ON_RAMP, "B_1"),  # lane 0 is the left one there
        ("left_side", "B_2", ZoneKind.ON_RAMP, "B_1"),
        ("zipper", "B_0", ZoneKind.ZIPPER, "B_1"),
    ],
)
def test_net_inspect_and_run_agree_on_every_zone(
    tmp_path: Path, kind: str, zone: str, zone_kind: ZoneKind, target: str
) -> None:
    net = _build(tmp_path, kind)
    (found,) = zones_of(net)
    assert found.id == zone and found.kind is zone_kind and target in found.target_lanes
    assert _inspect(net, tmp_path) == {zone: None}
    p = _cli("run", "--network", str(net), "--zone", zone, "--set", "sim.duration_s=20",
             "--out", str(tmp_path / "run"), cwd=tmp_path)  # fmt: skip
    assert p.returncode == 0, p.stdout + p.stderr
    assert "completed (merged)" in p.stdout


@pytest.mark.parametrize("kind", ["right_hand", "left_hand", "left_side", "zipper"])
def test_the_ego_is_taken_over_in_the_merge_lane_and_merges(tmp_path: Path, kind: str) -> None:
    net = _build(tmp_path, kind)
    r = sumo_erss.run(zone_scenario(net, duration_s=20.0))
    assert r.status == "completed", r.reason
    assert any(e["kind"] == "takeover" for e in r.events)
    ego = r.history[r.history["id"] == "ego"]
    assert int(ego["lane"].iloc[0]) == -1 and int(ego["lane"].iloc[-1]) == 0
    assert abs(float(ego["d"].iloc[-1])) < 0.2  # centred on the target lane
    assert float(ego["heading_error"].abs().max()) < 0.15  # a smooth change, no swerve
    assert r.kpis["lateral_overshoot_m"] < 0.1
    assert r.kpis["collisions_geom"] == 0 and r.kpis["collisions_sumo"] == 0


def test_a_merge_to_the_right_is_a_mirrored_merge_to_the_left(tmp_path: Path) -> None:
    from sumo_erss.road.merge import merge_geometry

    for kind, side in (("right_hand", 1.0), ("left_hand", -1.0), ("left_side", -1.0)):
        folder = tmp_path / kind
        folder.mkdir()
        net = _build(folder, kind)
        (z,) = zones_of(net)
        g = merge_geometry(net, z.target_lanes, z.merge_lanes, z.left_lanes)
        assert g.reference.side == side, kind
        assert g.merge_lane_d_m == pytest.approx(-3.2, abs=0.2), kind
        assert g.road_high_d_m == pytest.approx(1.5 * 3.2, abs=0.01), kind  # one lane beyond


def test_a_zipper_drop_is_two_lanes_into_one(tmp_path: Path) -> None:
    (z,) = zones_of(_build(tmp_path, "zipper"))
    assert z.merge_lanes == ("A_0", "B_0") and z.target_lanes == ("A_1", "B_1", "C_0")
    assert z.left_lanes == 0 and z.ramp_edge is None
    assert z.ego_route == ("A", "B", "C")


def test_the_printed_scenario_names_no_absolute_path(tmp_path: Path) -> None:
    """`net inspect --toml` writes paths relative to the folder it runs in (where the file
    is saved), and leaves the package's own files to the loader."""
    net = _build(tmp_path, "right_hand")
    work = tmp_path / "work"
    work.mkdir()
    p = _cli("net", "inspect", str(net), "--toml", cwd=work)
    assert p.returncode == 0, p.stderr
    data = tomllib.loads(p.stdout)
    assert data["network"] == "../right_hand.net.xml"
    assert "site-packages" not in p.stdout and str(tmp_path) not in p.stdout
    assert data["road"]["zone"] == "B_0"
    (work / "zone.toml").write_text(p.stdout)
    # the folder moves, the network with it: the scenario still runs
    moved = tmp_path / "elsewhere"
    (moved / "work").mkdir(parents=True)
    net.rename(moved / net.name)
    (work / "zone.toml").rename(moved / "work" / "zone.toml")
    r = sumo_erss.run(moved / "work" / "zone.toml", overrides={"sim.duration_s": 20.0})
    assert r.status == "completed", r.reason


def test_every_zone_of_a_road_that_narrows_further_on_runs(tmp_path: Path) -> None:
    """Four lanes with the ramp's, then three, then two: the target lane has one lane
    beside it downstream, not the two it has at the ramp (run used to refuse the on-ramp
    that net inspect listed: road.left_lanes too large)."""
    from sumo_erss.sim.sumo_types import sumo_binary

    (tmp_path / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="500" y="0"/>'
        '<node id="c" x="750" y="0"/><node id="d" x="1000" y="0"/>'
        '<node id="e" x="1500" y="0"/><node id="r" x="200" y="-100"/></nodes>'
    )
    lanes = {"A": ("a", "b", 3), "R": ("r", "b", 1), "B": ("b", "c", 4), "C": ("c", "d", 3),
             "D": ("d", "e", 2)}  # fmt: skip
    (tmp_path / "n.edg.xml").write_text(
        "<edges>"
        + "".join(
            f'<edge id="{e}" from="{f}" to="{t}" numLanes="{n}" speed="{20 if e == "R" else 30}"/>'
            for e, (f, t, n) in lanes.items()
        )
        + "</edges>"
    )
    links = [("A", "B", 0, 1), ("A", "B", 1, 2), ("A", "B", 2, 3), ("R", "B", 0, 0),
             ("B", "C", 1, 0), ("B", "C", 2, 1), ("B", "C", 3, 2), ("C", "D", 0, 0),
             ("C", "D", 1, 1)]  # fmt: skip
    (tmp_path / "n.con.xml").write_text(
        "<connections>"
        + "".join(
            f'<connection from="{a}" to="{b}" fromLane="{i}" toLane="{j}"/>' for a, b, i, j in links
        )
        + "</connections>"
    )
    net = tmp_path / "narrow.net.xml"
    subprocess.run(
        [sumo_binary("netconvert"), "-n", "n.nod.xml", "-e", "n.edg.xml", "-x", "n.con.xml",
         "-o", str(net)], cwd=tmp_path, check=True, capture_output=True,
    )  # fmt: skip
    listed = _inspect(net, tmp_path)
    assert listed == {"B_0": None, "C_2": None}  # the on-ramp and the left lane's drop
    assert {z.id: z.left_lanes for z in zones_of(net)} == {"B_0": 1, "C_2": 1}
    for zone in listed:
        p = _cli("run", "--network", str(net), "--zone", zone, "--set", "sim.duration_s=20",
                 cwd=tmp_path)  # fmt: skip
        assert p.returncode == 0, (zone, p.stdout + p.stderr)
        assert "completed (merged)" in p.stdout, zone
