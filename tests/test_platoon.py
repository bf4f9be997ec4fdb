"""CACC string stability (frequency and time domain) and the connected agent's cooperation."""

import numpy as np
import pytest

from sumo_erss.comm.v2v import CooperationEnd, CooperationRequest, Delivered
from sumo_erss.vehicle.connected import ConnectedAgent
from sumo_erss.vehicle.platoon import CaccParams, cacc_accel, string_gain

P = CaccParams()


@pytest.mark.parametrize("delay", [0.0005, 0.05, 0.3])
def test_string_gain_at_most_one(delay: float) -> None:
    w = np.logspace(-3, 2, 5000)
    assert float(np.max(string_gain(P, w, delay))) <= 1.0 + 1e-9


def test_acc_without_feedforward_has_gain_above_one_for_short_gaps() -> None:
    """A sanity check that the test can fail: a tiny time gap without V2V is not stable."""
    weak = CaccParams(time_gap_s=0.1, k_a=0.0)
    assert float(np.max(string_gain(weak, np.logspace(-3, 2, 5000), 0.0))) > 1.0


def simulate(n: int, delay_s: float, dt: float = 0.01, t_end: float = 40.0):  # type: ignore[no-untyped-def]
    """A platoon of n CACC vehicles behind a leader that brakes 22 -> 12 m/s at 3 m/s^2."""
    length = 4.8
    v = np.full(n + 1, 22.0)
    gap0 = P.desired_centre_gap_m(22.0, length, length)
    x = -np.arange(n + 1) * gap0
    a_hist = [np.zeros(n + 1)]
    lag = max(round(delay_s / dt), 0)
    errors = np.zeros((int(t_end / dt), n + 1))
    for k in range(errors.shape[0]):
        t = k * dt
        a = np.zeros(n + 1)
        a[0] = -3.0 if t >= 5.0 and v[0] > 12.0 else 0.0
        a_old = a_hist[max(len(a_hist) - 1 - lag, 0)]
        for i in range(1, n + 1):
            a[i] = cacc_accel(
                P, v[i], 30.0, x[i - 1] - x[i], v[i - 1], a_old[i - 1], length, length
            )
            errors[k, i] = x[i - 1] - x[i] - P.desired_centre_gap_m(v[i], length, length)
        v = np.maximum(v + a * dt, 0.0)
        x = x + v * dt
        a_hist.append(a)
    return errors


@pytest.mark.parametrize("delay", [0.0005, 0.05, 0.3])
def test_platoon_of_six_spacing_error_does_not_grow(delay: float) -> None:
    err = simulate(6, delay)
    peaks = np.max(np.abs(err[:, 1:]), axis=0)
    assert peaks[0] > 0.05  # the braking disturbs the first follower
    assert np.all(np.diff(peaks) <= 1e-6 * peaks[0] + 1e-9), peaks


def test_agent_cooperates_brakes_within_bound_and_releases() -> None:
    agent = ConnectedAgent("c1", P, 22.0, response_delay_s=0.1, responsive=True)
    req = CooperationRequest("ego", "c1", 1.0, 7, 100.0, 30.0, "brake", 14.0, 4.0)
    agent.receive(1.0005, [Delivered(req, 1.0005)], decide=lambda: True)
    assert agent.outbox(1.05) == []  # still deciding
    replies = agent.outbox(1.2)
    assert len(replies) == 1 and replies[0].accepted  # type: ignore[union-attr]
    v, amin = 20.0, 0.0
    for k in range(100):
        a = agent.accel(1.2 + 0.1 * k, v, 4.8, None, 0.0, None, 4.8)
        amin = min(amin, a)
        v += a * 0.1
    assert v == pytest.approx(14.0, abs=0.2)
    assert amin >= -4.0 - 1e-9
    agent.receive(12.0, [Delivered(CooperationEnd("ego", "c1", 12.0, 7), 12.0)], lambda: True)
    assert agent.cooperation is None
    assert agent.accel(12.0, 14.0, 4.8, None, 0.0, None, 4.8) > 0.0  # back to cruising


def test_cooperating_platoon_member_brakes_within_bound_behind_a_far_predecessor() -> None:
    """A platoon member asked for a big drop (22 -> 5 m/s) keeps to a_brake^min = 4 m/s^2
    when its predecessor is far ahead (the CTG term must not brake it at a_brake^max), but
    still brakes harder when the predecessor really closes in."""
    agent = ConnectedAgent("c1", P, 22.0, response_delay_s=0.0, responsive=True)
    req = CooperationRequest("ego", "c1", 1.0, 3, 100.0, 30.0, "brake", 5.0, 4.0)
    agent.receive(1.0, [Delivered(req, 1.0)], decide=lambda: True)
    agent.outbox(1.0)
    v, x, x_pred, amin = 22.0, 0.0, 200.0, 0.0
    for k in range(80):
        a = agent.accel(1.0 + 0.1 * k, v, 4.8, x_pred - x, 22.0, 0.0, 4.8)
        amin = min(amin, a)
        v = max(v + a * 0.1, 0.0)
        x += v * 0.1
        x_pred += 22.0 * 0.1
    assert v == pytest.approx(5.0, abs=0.3)
    assert amin >= -4.0 - 1e-9 and amin < -3.9
    # predecessor 8 m ahead (centres) and stopping hard: the spacing term brakes harder
    a_close = agent.accel(10.0, 15.0, 4.8, 8.0, 5.0, -8.0, 4.8)
    assert a_close < -4.0


def test_non_responsive_agent_never_replies() -> None:
    agent = ConnectedAgent("c1", P, 22.0, response_delay_s=0.1, responsive=False)
    req = CooperationRequest("ego", "c1", 1.0, 1, 100.0, 30.0, "brake", 14.0, 4.0)
    agent.receive(1.0, [Delivered(req, 1.0)], decide=lambda: True)
    assert agent.outbox(5.0) == [] and agent.cooperation is None


def test_declining_agent_replies_no() -> None:
    agent = ConnectedAgent("c1", P, 22.0, response_delay_s=0.0, responsive=True)
    req = CooperationRequest("ego", "c1", 1.0, 1, 100.0, 30.0, "accelerate", 25.0, 3.5)
    agent.receive(1.0, [Delivered(req, 1.0)], decide=lambda: False)
    (reply,) = agent.outbox(1.0)
    assert not reply.accepted and agent.cooperation is None  # type: ignore[union-attr]
