"""The V2V bus: exact delivery times, seeded loss, validation."""

import pytest

from sumo_erss.comm.v2v import StateBeacon, V2VBus, V2VConfig


def beacon(t: float, sender: str = "a") -> StateBeacon:
    return StateBeacon(sender, t, 0.0, 0.0, 20.0, 0.0, 0)


def test_delivery_after_delay_including_sub_step_delays() -> None:
    bus = V2VBus(V2VConfig(delay_s=0.05), seed=1)
    bus.send(beacon(1.0))
    assert bus.deliver(1.0) == {}
    assert bus.deliver(1.04) == {}
    got = bus.deliver(1.1)["*"]
    assert got[0].t_delivered_s == pytest.approx(1.05)


def test_loss_is_seeded_and_about_right() -> None:
    def lost(seed: int) -> int:
        bus = V2VBus(V2VConfig(loss_prob=0.3), seed=seed)
        for k in range(2000):
            bus.send(beacon(k * 0.1))
        return bus.lost

    assert lost(3) == lost(3)
    assert 500 < lost(3) < 700
    bus = V2VBus(V2VConfig(loss_prob=1.0), seed=0)
    bus.send(beacon(0.0))
    assert bus.deliver(10.0) == {} and bus.lost == 1


def test_order_and_non_response() -> None:
    bus = V2VBus(V2VConfig(delay_s=0.3, non_responsive=("b",)), seed=0)
    bus.send(beacon(2.0, "late"))
    bus.send(beacon(1.0, "early"))
    got = bus.deliver(3.0)["*"]
    assert [d.message.sender for d in got] == ["early", "late"]
    assert not bus.responds("b") and bus.responds("a")


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"delay_s": -0.1}, "v2v.delay_s"),
        ({"loss_prob": 1.5}, "v2v.loss_prob"),
        ({"cooperation_prob": -1.0}, "v2v.cooperation_prob"),
    ],
)
def test_config_validation(kwargs: dict[str, float], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        V2VConfig(**kwargs)
