"""The stated RSS rule for a V2V-coordinated follower (docs/responsibility.md, "Pairs inside a
CACC platoon"): Lemma 1 with the leader's braking announced - the follower's response time
is the beacon's age plus one control period, summed along its chain of CACC predecessors,
and it brakes as hard as the leader, up to its a_brake^max. Pure math with Hypothesis, and
real SUMO runs of the emergency-brake platoon."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import sumo_erss.api as api
from sumo_erss.safety.params import RssParams
from sumo_erss.safety.responsibility import ResponsibilityMonitor, Traffic, pair_safety
from sumo_erss.safety.rss import safe_longitudinal_distance
from sumo_erss.scenario.catalogue import resolve
from sumo_erss.scenario.load import load_scenario
from sumo_erss.sim.rss_params import VehicleRss

PLAIN = RssParams()
LINK_S = 0.2  # a fresh beacon (0.1 s) plus one control period (0.1 s)
CTG_S, D_MIN_M, LENGTH_M = 0.6, 2.0, 4.5


def coordinated(p: RssParams = PLAIN, rho_s: float = LINK_S) -> RssParams:
    return p.with_(response_time_s=rho_s, comm_delay_s=0.0, brake_min_mps2=p.brake_max_mps2)


def platoon(v_mps: float, n: int = 3, gap_s: float = CTG_S) -> Traffic:
    """``n`` vehicles in one lane at ``v_mps``, each ``gap_s`` (CTG) behind the one ahead."""
    centre = v_mps * gap_s + D_MIN_M + LENGTH_M
    rows = [
        (f"p{k + 1}", "car", 500.0 - k * centre, 0.0, LENGTH_M, 1.8, v_mps, 0.0) for k in range(n)
    ]
    return Traffic.build(rows, [PLAIN] * n)


def chain(tr: Traffic, rho_s: float = LINK_S) -> Traffic:
    ids = tr.ids
    return tr.coordinate(
        {ids[k]: (ids[k - 1], coordinated(rho_s=rho_s)) for k in range(1, len(ids))}
    )


def dangerous_pairs(tr: Traffic) -> set[tuple[str, str]]:
    ps = pair_safety(tr, 250.0)
    return {
        (tr.ids[int(i)], tr.ids[int(j)])
        for i, j, d in zip(ps.i, ps.j, ps.dangerous, strict=True)
        if d
    }


@given(st.floats(5.0, 36.0))
@settings(max_examples=60, deadline=None)
def test_a_ctg_platoon_is_dangerous_by_plain_rss_and_safe_by_the_coordinated_rule(v: float) -> None:
    tr = platoon(v)
    assert ("p1", "p2") in dangerous_pairs(tr)  # CTG 0.6 s < D_rss^long
    assert dangerous_pairs(chain(tr)) == set()  # p1-p2, p2-p3 and p1-p3 (two links)


@given(
    st.floats(0.0, 40.0),
    st.floats(0.0, 40.0),
    st.floats(0.05, 0.8),
    st.floats(0.5, 60.0),
)
@settings(max_examples=200, deadline=None)
def test_the_coordinated_distance_is_lemma_1_with_the_coordinated_parameters(
    v_r: float, v_f: float, rho: float, gap_m: float
) -> None:
    """One pair: the monitor's distance is Lemma 1 of the coordinated set, never more than
    the plain one, and it judges the pair as Lemma 1 does."""
    rows = [
        ("lead", "car", 100.0 + gap_m, 0.0, LENGTH_M, 1.8, v_f, 0.0),
        ("foll", "car", 100.0, 0.0, LENGTH_M, 1.8, v_r, 0.0),
    ]
    tr = Traffic.build(rows, [PLAIN, PLAIN]).coordinate({"foll": ("lead", coordinated(rho_s=rho))})
    need = float(
        safe_longitudinal_distance(v_r, v_f, coordinated(rho_s=rho), PLAIN, LENGTH_M, LENGTH_M)
    )
    plain = float(safe_longitudinal_distance(v_r, v_f, PLAIN, PLAIN, LENGTH_M, LENGTH_M))
    assert need <= plain + 1e-9
    ps = pair_safety(tr, 250.0)
    if abs(gap_m - need) > 1e-6:
        assert bool(ps.lon_safe[0]) == (gap_m > need)


def test_a_chain_sums_its_links_and_ends_where_it_is_no_quicker() -> None:
    tr = chain(platoon(20.0, n=4))
    # p4 behind p1: three links of 0.2 s; behind p2 two; each below the plain 0.8305 s
    assert tr.chain[(3, 0)] == pytest.approx(3 * LINK_S)
    assert tr.chain[(3, 1)] == pytest.approx(2 * LINK_S)
    # links of 0.5 s: two reach 1.0 s, slower than the plain response: not coordinated
    slow = chain(platoon(20.0, n=3), rho_s=0.5)
    assert (2, 1) in slow.chain and (2, 0) not in slow.chain


def test_the_coordinated_follower_is_blamed_when_it_does_not_brake_with_its_leader() -> None:
    """The envelope is the coordinated pattern: a follower that keeps its speed while its
    leader brakes at 8 m/s^2 leaves it and is responsible."""
    mon = ResponsibilityMonitor(0.1, 250.0)
    v = 20.0
    s_lead, s_foll, v_lead = 520.0, 500.0, v
    blamed = 0
    for k in range(30):
        rows = [
            ("lead", "car", s_lead, 0.0, LENGTH_M, 1.8, v_lead, 0.0),
            ("foll", "car", s_foll, 0.0, LENGTH_M, 1.8, v, 0.0),
        ]
        tr = Traffic.build(rows, [PLAIN, PLAIN]).coordinate({"foll": ("lead", coordinated())})
        blamed += sum("foll" in d.responsible for d in mon.update(0.1 * k, tr))
        s_lead += 0.1 * v_lead
        s_foll += 0.1 * v
        v_lead = max(v_lead - 0.8, 0.0)
    events = mon.finish()
    assert blamed > 0
    assert any(e.get("rule") == "v2v_coordinated" for e in events)


def test_the_vehicle_rss_gives_the_coordinated_set_only_when_it_is_quicker() -> None:
    cfg = load_scenario(resolve("emergency-brake"))
    rss = VehicleRss.of_scenario(cfg)
    p = rss.coordinated("p2", "", 0.1)
    assert p.total_delay_s == pytest.approx(0.1 + cfg.sim.control_period_s)
    assert p.brake_min_mps2 == min(cfg.rss.brake_max_mps2, cfg.platoon.brake_max_mps2)
    assert rss.coordinated("p2", "", 5.0) == rss.of("p2")  # a stale beacon: plain RSS


@pytest.mark.parametrize("planner", ["eramp-c", "eramp-nc"])
def test_the_emergency_brake_platoon_is_not_dangerous_all_run(planner: str) -> None:
    """emergency-brake: the CACC platoon p1-p4 at CTG 0.6 s. By plain RSS every pair of it
    was dangerous for the whole run (25 s); judged by the coordinated rule, only the first
    period before any beacon has arrived."""
    r = api.run("emergency-brake", planner=planner)
    inside = [
        e
        for e in r.events
        if e["kind"] == "rss_dangerous" and all(v.startswith("p") for v in e["vehicles"])
    ]
    longest = max((e["t_end"] - e["t"] for e in inside), default=0.0)
    assert longest <= 0.2 + 1e-9, inside
    assert r.kpis["collisions_geom"] == 0
    assert r.kpis["ego_responsible_s"] == 0.0
