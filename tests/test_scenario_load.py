"""Scenario TOML loading, --set overrides and the bad-input messages."""

from pathlib import Path

import pytest

from sumo_erss.errors import InputError
from sumo_erss.scenario.catalogue import bundled, resolve
from sumo_erss.scenario.load import load_scenario, parse_overrides


def test_bundled_merge_loads(merge_toml: Path) -> None:
    cfg = load_scenario(merge_toml)
    assert cfg.name == "merge"
    assert cfg.ego.id == "ego" and cfg.ego.speed_mps == 20.0
    main = next(v for v in cfg.vehicles if v.id == "main")
    assert (main.speed_mps, main.max_speed_mps) == (16.0, 22.0)
    assert cfg.network.is_file() and cfg.background.route_file.is_file()
    assert "merge" in bundled()


@pytest.mark.parametrize("name", sorted(bundled()))
def test_every_bundled_scenario_loads_with_its_files(name: str) -> None:
    cfg = load_scenario(resolve(name))
    assert cfg.name == name  # the file name is the scenario's name
    assert cfg.network.is_file() and cfg.background.route_file.is_file()
    assert all(p.is_file() for p in cfg.additional)


def test_overrides_apply_with_types(merge_toml: Path) -> None:
    cfg = load_scenario(
        merge_toml,
        {
            "background.demand": "heavy",
            "rss.response_time_s": "0.5",
            "seed": "7",
            "vehicles.main.speed_mps": "18",
            "planner.sensor_range_m": "200",
            "road.target_lanes": "main_in_0,merge_1,taper_1,main_out_0",
        },
    )
    assert cfg.background.demand == "heavy"
    assert cfg.background.route_file.name == "onramp_heavy.rou.xml"
    assert cfg.rss.response_time_s == 0.5 and cfg.seed == 7
    assert next(v for v in cfg.vehicles if v.id == "main").speed_mps == 18.0
    assert cfg.planner.sensor_range_m == 200.0


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"rss.reaction": "1"}, r"--set rss\.reaction: unknown key; allowed under rss: "),
        ({"nope": "1"}, r"--set nope: unknown key; allowed: "),
        ({"rss.response_time_s": "fast"}, r"'fast' is not a valid float"),
        ({"seed": "1.5"}, r"'1\.5' is not a valid int"),
        ({"rss.response_time_s": "-1"}, r"merge\.toml: rss\.response_time_s: must be in \[0, 10\]"),
        ({"background.demand": "extreme"}, r"background\.demand: must be one of none, light"),
        ({"vehicles.bus.speed_mps": "3"}, r"no vehicle 'bus'; vehicles: ego, main"),
        ({"vehicles.ego.colour": "red"}, r"allowed under vehicles.<id>"),
        ({"sim.control_period_s": "0.15"}, r"whole multiple of step_length_s"),
        ({"planner.kappa_min_1pm": "0.9"}, r"kappa_min_1pm: must be <= kappa_max_1pm"),
    ],
)
def test_bad_overrides(merge_toml: Path, overrides: dict[str, str], message: str) -> None:
    with pytest.raises(InputError, match=message):
        load_scenario(merge_toml, overrides)


def test_parse_overrides() -> None:
    assert parse_overrides(["a.b=1", "c = x"]) == {"a.b": "1", "c": "x"}
    with pytest.raises(InputError, match="expected key=value"):
        parse_overrides(["nonsense"])


def write(tmp_path: Path, text: str, name: str = "s.toml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def base_toml(root: Path, **replace: str) -> str:
    text = (root / "scenarios" / "merge.toml").read_text(encoding="utf-8")
    text = text.replace('"../', f'"{root}/')
    for old, new in replace.items():
        text = text.replace(old, new)
    return text


def test_malformed_toml(tmp_path: Path) -> None:
    p = write(tmp_path, "name = \n")
    with pytest.raises(InputError, match=r"s\.toml: malformed TOML"):
        load_scenario(p)


def test_missing_network_names_file_and_field(tmp_path: Path, root: Path) -> None:
    p = write(tmp_path, base_toml(root, **{"networks/onramp/onramp.net.xml": "networks/x.net.xml"}))
    with pytest.raises(InputError, match=r"s\.toml: network: file not found: .*x\.net\.xml"):
        load_scenario(p)


def test_unknown_key_lists_allowed(tmp_path: Path, root: Path) -> None:
    p = write(tmp_path, base_toml(root, **{"[sim]\n": "[sim]\nspeed = 3\n"}))
    with pytest.raises(InputError, match=r"\[sim\] unknown key 'speed'; allowed: step_length_s"):
        load_scenario(p)


def test_wrong_type_in_toml(tmp_path: Path, root: Path) -> None:
    p = write(tmp_path, base_toml(root, **{"duration_s = 40.0": 'duration_s = "long"'}))
    with pytest.raises(InputError, match=r"sim\.duration_s: must be a number, got 'long'"):
        load_scenario(p)


def test_two_egos_rejected(tmp_path: Path, root: Path) -> None:
    p = write(tmp_path, base_toml(root, **{'role = "main"': 'role = "ego"'}))
    with pytest.raises(InputError, match="exactly one vehicle with role 'ego'"):
        load_scenario(p)


def test_unknown_scenario_name() -> None:
    with pytest.raises(InputError, match=r"scenario: unknown name 'mrege'; allowed: .*merge"):
        resolve("mrege")


def test_rss_presets_load_and_explicit_keys_override_them(tmp_path: Path) -> None:
    from sumo_erss.safety.params import RssParams, rss_preset

    merge = resolve("merge")
    assert load_scenario(merge).rss == RssParams(preset="erss-ramp-paper")
    ad = load_scenario(merge, {"rss.preset": "ad-rss-default"}).rss
    assert (ad.preset, ad.response_time_s, ad.comm_delay_s) == ("ad-rss-default", 1.0, 0.0)
    # the preset from the command line replaces the file's [rss]; its own keys still win
    mixed = load_scenario(
        merge, {"rss.brake_max_mps2": "9", "rss.preset": "ieee9304756-aggressive"}
    ).rss
    assert mixed == rss_preset("ieee9304756-aggressive").with_(
        brake_max_mps2=9.0, preset="ieee9304756-aggressive"
    )
    # in a file: the preset, then the table's own keys
    text = merge.read_text(encoding="utf-8").replace(
        'preset = "erss-ramp-paper"', 'preset = "ad-rss-default"\nresponse_time_s = 0.7'
    )
    f = tmp_path / "m.toml"
    f.write_text(text.replace('"../', f'"{merge.parent.parent}/'), encoding="utf-8")
    own = load_scenario(f).rss
    assert (own.preset, own.response_time_s, own.accel_max_mps2) == ("ad-rss-default", 0.7, 3.5)
    with pytest.raises(InputError, match=r"rss.preset: unknown name 'nope'; allowed: erss-ramp"):
        load_scenario(merge, {"rss.preset": "nope"})
