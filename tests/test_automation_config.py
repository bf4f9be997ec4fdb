"""``[automation]``: the section, its --set keys, its input checks (exit 2 before SUMO
starts) and the seeded per-vehicle selection (docs/automation.md)."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from sumo_erss.cli import main
from sumo_erss.errors import InputError
from sumo_erss.runs import load
from sumo_erss.scenario.automation import AutomatedRole, AutomationConfig, Release, draw_u
from sumo_erss.scenario.load import load_scenario
from sumo_erss.scenario.preflight import preflight

ROOT = Path(__file__).resolve().parents[1]
DENSE = ROOT / "scenarios" / "merge-dense.toml"

ids = st.text(st.characters(codec="utf-8"), min_size=1)
shares = st.floats(0.0, 1.0)


@given(st.integers(0, 2**31 - 1), ids)
def test_the_draw_is_a_function_of_seed_and_id_in_the_unit_interval(seed: int, vid: str) -> None:
    u = draw_u(seed, vid)
    assert 0.0 <= u < 1.0
    assert draw_u(seed, vid) == u  # no state: the insertion order cannot matter


@given(st.integers(0, 2**31 - 1), ids, shares, shares)
def test_a_vehicle_automated_at_a_share_is_automated_at_every_larger_one(
    seed: int, vid: str, a: float, b: float
) -> None:
    low, high = sorted((a, b))
    cfg_low = AutomationConfig(ramp_share=low, main_share=low)
    cfg_high = AutomationConfig(ramp_share=high, main_share=high)
    for role in AutomatedRole:
        if cfg_low.selects(seed, vid, role):
            assert cfg_high.selects(seed, vid, role)
    assert not AutomationConfig().selects(seed, vid, AutomatedRole.RAMP)
    assert AutomationConfig(ramp_share=1.0).selects(seed, vid, AutomatedRole.RAMP)


def test_the_share_selected_matches_the_share_asked() -> None:
    cfg = AutomationConfig(ramp_share=0.25)
    n = sum(cfg.selects(7, f"bg_ramp.{i}", AutomatedRole.RAMP) for i in range(4000))
    assert abs(n / 4000 - 0.25) < 0.025
    # the main-road share is its own
    assert not any(cfg.selects(7, f"bg_main.{i}", AutomatedRole.MAIN) for i in range(200))


def test_set_reaches_the_section() -> None:
    cfg = load_scenario(
        DENSE,
        {
            "automation.ramp_share": "0.5",
            "automation.main_share": "0.25",
            "automation.vtype": "connected_car",
            "automation.release": "never",
        },
    )
    a = cfg.automation
    assert (a.ramp_share, a.main_share, a.vtype, a.release) == (
        0.5,
        0.25,
        "connected_car",
        Release.NEVER,
    )
    assert a.active and not load_scenario(DENSE).automation.active


def test_an_unknown_key_names_the_allowed_ones() -> None:
    with pytest.raises(InputError, match="allowed under automation: ramp_share, main_share"):
        load_scenario(DENSE, {"automation.share": "0.5"})


def _exit_2(capsys: pytest.CaptureFixture[str], *argv: str) -> str:
    t0 = time.perf_counter()
    code = main(list(argv))
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert time.perf_counter() - t0 < 5.0  # refused up front, not after a simulation
    return err


@pytest.mark.parametrize(
    ("settings", "needle"),
    [
        (["automation.ramp_share=1.5"], "automation.ramp_share: must be in [0, 1], got 1.5"),
        (["automation.main_share=-0.1"], "automation.main_share: must be in [0, 1]"),
        (["automation.release=sometimes"], "must be one of 'after_merge', 'never'"),
        (
            ["automation.ramp_share=0.5", "automation.vtype=robotaxi"],
            "automation.vtype: unknown vType 'robotaxi'; the scenario's files define: ",
        ),
        (
            ["automation.main_share=0.5", "background.demand=none"],
            "automation.main_share: 0.5 > 0, but no route of demand 'none' enters the corridor",
        ),
        (
            ["automation.ramp_share=0.1", "planner.name=sumo"],
            "automation: planner 'sumo' cannot drive an automated vehicle",
        ),
    ],
)
def test_bad_automation_exits_2_before_sumo_starts(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, settings: list[str], needle: str
) -> None:
    argv = ["run", "merge-dense", "--out", str(tmp_path / "run")]
    for s in settings:
        argv += ["--set", s]
    err = _exit_2(capsys, *argv)
    assert needle in err and "merge-dense.toml" in err
    assert not (tmp_path / "run").exists()


def test_preflight_checks_the_vtype_against_the_files_the_scenario_loads() -> None:
    ok = load(DENSE, overrides={"automation.ramp_share": "1", "automation.vtype": "steady_car"})
    preflight(ok)  # one of the package's types, which merge-dense loads
    bad = load(DENSE, overrides={"automation.ramp_share": "1", "automation.vtype": "x"})
    with pytest.raises(InputError, match="unknown vType 'x'"):
        preflight(bad)
