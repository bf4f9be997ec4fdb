"""The SUMO backend in real SUMO: subscriptions, IntFlag modes, takeover/release, errors."""

import dataclasses
import math
from pathlib import Path

import pytest

from sumo_erss.sim.backend import (
    ContextMode,
    LaneChangeMode,
    SpeedMode,
    SumoBackend,
    SumoError,
    SumoOptions,
)
from sumo_erss.sim.context_hub import ContextHub
from sumo_erss.sim.takeover import Takeovers

ROOT = Path(__file__).resolve().parents[1]


def options(**kw: object) -> SumoOptions:
    base = dict(
        net_file=ROOT / "networks" / "onramp" / "onramp.net.xml",
        route_files=(ROOT / "routes" / "onramp_none.rou.xml",),
        additional_files=(ROOT / "routes" / "vtypes.add.xml",),
    )
    base.update(kw)
    return SumoOptions(**base)  # type: ignore[arg-type]


def test_mode_flags() -> None:
    assert int(SpeedMode.sumo_default()) == 31
    assert int(SpeedMode.controlled()) == 30  # safe speed off, limits on
    assert int(LaneChangeMode.sumo_default()) == 1621
    assert LaneChangeMode.STRATEGIC in LaneChangeMode.sumo_default()


def test_takeover_and_release_restore_modes() -> None:
    with SumoBackend(options()) as sumo:
        sumo.add_vehicle("car", ["merge", "taper", "main_out"], "bg_car", 1, 10.0, 20.0)
        sumo.step()
        sumo.watch("car")
        snap = sumo.step()
        car = snap.vehicles["car"]
        assert car.lane_id == "merge_1" and car.speed_mps > 15.0
        assert math.isclose(car.heading_rad, 0.0, abs_tol=1e-6)  # driving east
        t = Takeovers()
        t.take(sumo, "car", "connected", SpeedMode.controlled(), LaneChangeMode.none())
        assert sumo.modes("car") == (SpeedMode.controlled(), LaneChangeMode.none())
        sumo.set_speed("car", 10.0)
        for _ in range(40):
            snap = sumo.step()
        assert snap.vehicles["car"].speed_mps == pytest.approx(10.0, abs=0.2)
        t.release(sumo, "car")
        assert sumo.modes("car") == (SpeedMode.sumo_default(), LaneChangeMode.sumo_default())
        assert "car" not in t


def test_move_to_xy_keeps_lateral_offset() -> None:
    with SumoBackend(options()) as sumo:
        sumo.add_vehicle("ego", ["merge", "taper", "main_out"], "ego_car", 0, 10.0, 20.0)
        sumo.step()
        sumo.watch("ego")
        sumo.move_to_xy("ego", 760.0, -7.0, 0.05)  # between the lanes
        snap = sumo.step()
        ego = snap.vehicles["ego"]
        assert (ego.x_m, ego.y_m) == pytest.approx((760.0, -7.0), abs=1e-6)
        assert ego.heading_rad == pytest.approx(0.05, abs=1e-6)


def test_missing_network_is_a_sumo_error_and_sumo_restarts(tmp_path: Path) -> None:
    # (a *corrupt* net file crashes SUMO 1.28 itself, libsumo included: the loader
    # validates networks with sumolib before SUMO ever sees them, see test_cli)
    with pytest.raises(SumoError, match="SUMO did not start"):
        SumoBackend(options(net_file=tmp_path / "missing.net.xml")).start()
    with SumoBackend(options()) as sumo:
        assert sumo.step().step == 1


def test_gui_needs_traci() -> None:
    with pytest.raises(ValueError, match="sumo-gui needs backend 'traci'"):
        options(gui=True)


def _observed_run(
    contexts: ContextMode, monkeypatch: pytest.MonkeyPatch, backend: str = "libsumo"
) -> tuple[list, int]:
    """Heavy traffic on the on-ramp; three observers with different radii enter one
    after the other, the first leaves the network first. Every step's vehicles, in
    order, with their values; and how often the one-context hub was (re)subscribed."""
    subscribed = [0]
    hub = ContextHub.subscribe

    def count(self: ContextHub, centres: object) -> None:
        subscribed[0] += 1
        hub(self, centres)  # type: ignore[arg-type]

    monkeypatch.setattr(ContextHub, "subscribe", count)
    radii = {"obs_a": 60.0, "obs_b": 250.0, "obs_c": 25.0}
    enter = {"obs_a": 5, "obs_b": 120, "obs_c": 200}
    steps: list = []
    off_road = 0
    opts = options(
        route_files=(ROOT / "routes" / "onramp_heavy.rou.xml",), contexts=contexts,
        backend=backend,
    )  # fmt: skip
    with SumoBackend(opts) as sumo:
        for k in range(1, 900):
            for vid, at in enter.items():
                if k == at:
                    sumo.add_vehicle(vid, ["main_in", "merge", "taper", "main_out"], "bg_car",
                                     1, 5.0, 25.0)  # fmt: skip
                if k == at + 1:
                    sumo.observe(vid, radii[vid])
            if 300 <= k < 330:  # driven off the road: in no context, yet observing
                sumo.move_to_xy("obs_b", 700.0 + k, -60.0, 0.0)
            snap = sumo.step()
            steps.append([tuple(dataclasses.astuple(v)) for v in snap.vehicles.values()])
            off_road += int(k > 300 and sumo.lane_id("obs_b") == "")
            if "obs_b" in snap.arrived:
                break
    assert off_road > 0  # (the case is exercised)
    return steps, subscribed[0]


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_one_context_gives_each_observers_context_in_the_same_order(
    monkeypatch: pytest.MonkeyPatch, backend: str
) -> None:
    """ContextMode.ONE cuts every observer's context out of one subscription: the same
    vehicles, in the same order, with the same values, as one subscription each - while
    observers enter, drift apart (the hub's radius is renewed) and the hub leaves. Over
    TraCI too, whose client merges a renewed subscription's answer into the old one."""
    each, _ = _observed_run(ContextMode.EACH, monkeypatch, backend)
    one, subscriptions = _observed_run(ContextMode.ONE, monkeypatch, backend)
    assert len(each) == len(one) > 300
    assert max(len(s) for s in each) > 10  # heavy traffic around the observers
    for k, (a, b) in enumerate(zip(each, one, strict=True)):
        assert a == b, f"step {k + 1}"
    # a hub per observer that joined (3), the renewals as they drift apart, a new hub
    # after the first one left
    assert subscriptions > 4
