"""Connected background traffic (background.connected_share) in real SUMO runs."""

from __future__ import annotations

import pytest

import sumo_erss.api as api
from sumo_erss.errors import InputError
from sumo_erss.sim.fleet import BACKGROUND_ROLE


def _equipped(r: api.RunResult) -> tuple[list[str], list[str]]:
    ev = [e for e in r.events if e["kind"] == "connected_background"]
    return (ev[0]["vehicles"], ev[0]["non_responsive"]) if ev else ([], [])


@pytest.fixture(scope="module")
def all_connected() -> api.RunResult:
    # seed 2: the cooperative merge's partners are background cars once they are equipped
    return api.run(
        "merge-dense", planner="eramp-c", seed=2, overrides={"background.connected_share": "1"}
    )


def test_a_connected_background_car_answers_and_is_handed_back(
    all_connected: api.RunResult,
) -> None:
    r = all_connected
    equipped, silent = _equipped(r)
    assert len(equipped) >= 5 and silent == []
    accepted = [
        e["partner"] for e in r.events if e["kind"] == "cooperation_accepted"
    ]  # fmt: skip
    partners = [p for p in accepted if p in equipped]
    assert partners, accepted
    # (a first partner may be released at once when the ego revokes its change)
    vid = max(partners, key=lambda p: int((r.history["id"] == p).sum()))
    rows = r.history[r.history["id"] == vid]
    assert len(rows) > 5 and set(rows["role"]) == {BACKGROUND_ROLE}
    assert set(rows["phase"]) == {"cooperating"}  # commanded only while it cooperates
    started = [e for e in r.events if e["kind"] == "cooperation_started" and e["vehicle"] == vid]
    v_o = started[0]["target_speed_mps"]
    # Definition 2: it heads for v_o* (brakes or accelerates toward it)
    first, last = rows["speed"].iloc[0], rows["speed"].iloc[-1]
    assert abs(last - v_o) < abs(first - v_o) or abs(last - v_o) < 0.5
    released = [e for e in r.events if e["kind"] == "cooperation_released" and e["vehicle"] == vid]
    if released:  # handed back to SUMO: no command (no row) after the release
        assert rows["t"].max() <= released[0]["t"] + 0.1 + 1e-9
    assert r.kpis["collisions_geom"] == 0


def test_no_share_no_connected_background() -> None:
    r = api.run("merge-dense", planner="eramp-c", seed=2)
    assert _equipped(r) == ([], [])
    assert not any(str(p).startswith("bg_") for p in (e.get("partner") for e in r.events))


def test_non_responsive_background_never_answers() -> None:
    r = api.run(
        "merge-dense",
        planner="eramp-c",
        seed=2,
        overrides={"background.connected_share": "1", "background.non_responsive_share": "1"},
    )
    equipped, silent = _equipped(r)
    assert equipped and silent == equipped
    accepted = {e["partner"] for e in r.events if e["kind"] == "cooperation_accepted"}
    assert not accepted & set(equipped)
    assert not (r.history["role"] == BACKGROUND_ROLE).any()


def test_the_equipped_draw_is_per_vehicle_and_seed() -> None:
    a = api.run(
        "merge-dense", planner="eramp-nc", seed=4, overrides={"background.connected_share": "0.5"}
    )
    b = api.run(
        "merge-dense", planner="eramp-nc", seed=4, overrides={"background.connected_share": "0.5"}
    )
    assert _equipped(a) == _equipped(b)
    assert str(a.kpis) == str(b.kpis)  # (NaN != NaN: compared as text)
    eq, _ = _equipped(a)
    c = api.run(
        "merge-dense", planner="eramp-nc", seed=4, overrides={"background.connected_share": "1"}
    )
    assert set(eq) <= set(_equipped(c)[0])  # a larger share equips a superset


@pytest.mark.parametrize("key", ["connected_share", "non_responsive_share"])
def test_a_share_outside_0_1_is_refused(key: str) -> None:
    with pytest.raises(InputError, match=f"background.{key}"):
        api.load("merge-dense", overrides={f"background.{key}": "1.5"})
