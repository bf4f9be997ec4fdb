import math

import pytest

from sumo_erss.safety.params import RSS_PRESETS, RssParams, VehicleSize, rss_preset


def test_defaults_match_paper_and_ad_rss() -> None:
    p = RssParams()
    assert p.response_time_s == 0.83
    assert p.comm_delay_s == 0.0005
    assert (p.accel_max_mps2, p.brake_min_mps2, p.brake_max_mps2) == (3.5, 4.0, 8.0)
    assert (p.lat_accel_max_mps2, p.lat_brake_min_mps2, p.lateral_margin_m) == (0.2, 0.8, 0.1)
    assert p.total_delay_s == pytest.approx(0.8305)


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("response_time_s", -0.1, r"rss\.response_time_s: must be in \[0, 10\] s"),
        ("comm_delay_s", math.nan, r"rss\.comm_delay_s: must be a finite number"),
        ("brake_min_mps2", 0.0, r"rss\.brake_min_mps2: must be in \(0, 20\] m/s\^2"),
        ("brake_max_mps2", 0.0, r"rss\.brake_max_mps2: must be in \(0, 20\] m/s\^2"),
        ("lat_brake_min_mps2", 0.0, r"rss\.lat_brake_min_mps2"),
        ("accel_max_mps2", -1.0, r"rss\.accel_max_mps2"),
        ("lateral_margin_m", math.inf, r"rss\.lateral_margin_m: must be a finite"),
        ("response_time_s", "1", r"rss\.response_time_s: must be a finite number"),
    ],
)
def test_bad_values_name_field_and_range(field: str, value: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        RssParams(**{field: value})  # type: ignore[arg-type]


def test_brake_min_above_brake_max_is_rejected() -> None:
    with pytest.raises(
        ValueError, match=r"rss\.brake_min_mps2: must be <= rss\.brake_max_mps2 \(5\.0\)"
    ):
        RssParams(brake_min_mps2=6.0, brake_max_mps2=5.0)


def test_frozen_and_with_revalidates() -> None:
    p = RssParams()
    with pytest.raises(AttributeError):
        p.response_time_s = 1.0  # type: ignore[misc]
    assert p.with_(response_time_s=0.5).response_time_s == 0.5
    with pytest.raises(ValueError, match="response_time_s"):
        p.with_(response_time_s=-1.0)


def test_presets() -> None:
    assert set(RSS_PRESETS) == {
        "erss-ramp-paper", "ad-rss-default", "ieee9304756-conservative", "ieee9304756-aggressive"
    }  # fmt: skip
    assert rss_preset("erss-ramp-paper") == RssParams()  # the defaults are the paper's set
    assert rss_preset("ad-rss-default").response_time_s == 1.0
    assert all(p.source for p in RSS_PRESETS.values())
    p = RssParams.from_preset("ieee9304756-aggressive", brake_max_mps2=9.0)
    assert (p.preset, p.response_time_s, p.brake_max_mps2) == ("ieee9304756-aggressive", 0.53, 9.0)
    with pytest.raises(ValueError, match="allowed: erss-ramp-paper, ad-rss-default"):
        rss_preset("reckless")
    with pytest.raises(ValueError, match="rss.preset"):
        RssParams(preset="reckless")


@pytest.mark.parametrize(("length", "width"), [(0.0, 1.8), (4.5, -1.0), (math.nan, 1.8)])
def test_vehicle_size_validation(length: float, width: float) -> None:
    with pytest.raises(ValueError, match="VehicleSize"):
        VehicleSize(length, width)
