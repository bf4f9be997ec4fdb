"""A scenario file filled in from a merge zone, and background traffic from several route
files with SUMO's --scale."""

from __future__ import annotations

from pathlib import Path

import sumolib

import sumo_erss
from sumo_erss.api import load

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "onramp" / "onramp.net.xml"


def test_road_zone_auto_fills_in_the_lanes_and_the_ego(tmp_path: Path) -> None:
    toml = tmp_path / "zone.toml"
    toml.write_text(f'name = "mine"\nnetwork = "{NET}"\n\n[road]\nzone = "auto"\n')
    cfg = load(toml)
    assert cfg.road.merge_lanes == ("merge_0", "taper_0")
    assert cfg.road.target_lanes == ("main_in_0", "merge_1", "taper_1", "main_out_0")
    (ego,) = cfg.vehicles
    assert ego.route == ("ramp", "merge", "taper", "main_out") and ego.speed_mps > 20.0
    r = sumo_erss.run(toml, overrides={"sim.duration_s": 30.0})
    assert r.status == "completed", r.reason


def test_an_explicit_lane_list_wins_over_the_zone_and_is_checked(tmp_path: Path) -> None:
    toml = tmp_path / "zone.toml"
    toml.write_text(
        f'name = "mine"\nnetwork = "{NET}"\n\n[road]\nzone = "taper_0"\nmerge_lanes = ["taper_0"]\n'
    )
    cfg = load(toml)
    assert cfg.road.merge_lanes == ("taper_0",)
    assert cfg.road.target_lanes[0] == "main_in_0"


def _trips(out: Path) -> list[str]:
    return [t.id for t in sumolib.output.parse(str(out / "sumo" / "tripinfo.xml"), "tripinfo")]


def test_several_route_files_per_level_and_the_scale(tmp_path: Path) -> None:
    extra = tmp_path / "extra.rou.xml"
    extra.write_text(
        '<routes><flow id="extra" type="bg_car" route="bg_main" begin="0" end="60" '
        'vehsPerHour="600" departLane="best" departSpeed="max"/></routes>'
    )
    light = ROOT / "routes" / "onramp_light.rou.xml"
    base = {"background.demand": "light", "sim.warmup_s": 40.0, "sim.duration_s": 20.0,
            "sim.sumo_outputs": "tripinfo"}  # fmt: skip
    toml = tmp_path / "two.toml"
    text = (ROOT / "scenarios" / "merge.toml").read_text().replace("../", f"{ROOT}/")
    text = text.replace('light = "', 'light = ["')
    text = text.replace('onramp_light.rou.xml"', f'onramp_light.rou.xml", "{extra}"]')
    toml.write_text(text)
    cfg = load(toml, overrides={"background.demand": "light"})
    assert cfg.background.route_files == (light, extra)
    full = sumo_erss.run(toml, overrides=base)
    assert full.status != "error", full.reason
    full.write(tmp_path / "full")
    full.discard_sumo_files()
    half = sumo_erss.run(toml, overrides={**base, "background.scale": 0.5})
    half.write(tmp_path / "half")
    half.discard_sumo_files()
    trips_full, trips_half = _trips(tmp_path / "full"), _trips(tmp_path / "half")
    assert any(t.startswith("extra.") for t in trips_full)  # the second file was loaded
    assert any(t.startswith("bg_main") for t in trips_full)
    assert len(trips_half) < 0.8 * len(trips_full)  # --scale 0.5 thins the demand


def test_generated_flows_for_a_network_with_no_routes(tmp_path: Path) -> None:
    from sumo_erss.road.zones import zones_of
    from sumo_erss.scenario.flows import flows_xml
    from sumo_erss.scenario.zone_scenario import zone_scenario

    (zone,) = zones_of(NET)
    xml = flows_xml(zone, 2, 500.0, 150.0)
    assert 'vehsPerHour="1000"' in xml and 'vehsPerHour="150"' in xml  # 500 per lane x 2
    assert 'edges="main_in merge taper main_out"' in xml
    assert 'edges="ramp merge taper main_out"' in xml
    cfg = zone_scenario(NET, demand_vph=(500.0, 150.0))
    assert cfg.background.demand == "light" and cfg.sim.warmup_s > 0.0  # the road fills
    r = sumo_erss.run(cfg, overrides=None)
    assert r.status != "error", r.reason
    seen = {str(v) for v in r.history["tlead_id"].dropna()} | {
        str(v) for v in r.history["lead_id"].dropna()
    }
    assert any(v.startswith(("gen_main", "gen_ramp")) for v in seen)  # traffic around the ego


def test_bad_demand_exits_2(tmp_path: Path) -> None:
    import subprocess
    import sys

    for args in (["--demand", "500"], ["--demand", "500,x"], ["--demand", "5000,10"]):
        p = subprocess.run(
            [sys.executable, "-m", "sumo_erss", "run", "--network", str(NET), *args],
            capture_output=True, text=True, cwd=tmp_path,
        )  # fmt: skip
        assert p.returncode == 2 and "--demand" in p.stderr, (args, p.stderr)
