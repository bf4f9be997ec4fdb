"""The SUMO backend in real SUMO: subscriptions, IntFlag modes, takeover/release, errors."""

import math
from pathlib import Path

import pytest

from sumo_erss.sim.backend import LaneChangeMode, SpeedMode, SumoBackend, SumoError, SumoOptions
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
