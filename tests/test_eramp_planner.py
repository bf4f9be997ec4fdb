"""eRAMP-NC on hand-made observations (no SUMO): the decision, the branch, the stop."""

import itertools
import math
from pathlib import Path

import pytest

from sumo_erss.planning.base import EgoObs, ObjectObs, Observation, PlannerContext
from sumo_erss.planning.config import PlannerConfig
from sumo_erss.planning.eramp import ERampCooperativePlanner, ERampPlanner
from sumo_erss.planning.eramp.coop_options import CoopOption
from sumo_erss.planning.eramp.speed import return_speed
from sumo_erss.planning.paths import LaneKeepPath, SigmoidPath
from sumo_erss.planning.registry import make_planner
from sumo_erss.road.merge import merge_geometry
from sumo_erss.safety.params import RssParams, VehicleSize

ROOT = Path(__file__).resolve().parents[1]


def _nc(ctx: PlannerContext) -> ERampPlanner:
    p = make_planner("eramp-nc", ctx)
    assert isinstance(p, ERampPlanner)
    return p


def _c(ctx: PlannerContext) -> ERampCooperativePlanner:
    p = make_planner("eramp-c", ctx)
    assert isinstance(p, ERampCooperativePlanner) and p.coop is not None
    return p


def _options(
    p: ERampPlanner, ego: EgoObs, objects: tuple[ObjectObs, ...], target: list[ObjectObs]
) -> list[CoopOption]:
    assert p.coop is not None
    return p.coop.options.options(ego, objects, target)


@pytest.fixture
def ctx() -> PlannerContext:
    geo = merge_geometry(
        ROOT / "networks" / "onramp" / "onramp.net.xml",
        ["main_in_0", "merge_1", "taper_1", "main_out_0"],
        ["merge_0", "taper_0"],
    )
    return PlannerContext(geo, PlannerConfig(), RssParams(), VehicleSize(4.8, 1.8), 0.1)


def ego(s: float, v: float) -> EgoObs:
    return EgoObs(s, -3.5, v, 0.0, 0.0, -1, 4.8, 1.8)


def car(vid: str, s: float, v: float, lane: int = 0) -> ObjectObs:
    return ObjectObs(vid, s, lane * 3.5, v, 0.0, 4.6, 1.8, lane)


def test_free_lane_commits_with_a_feasible_sigmoid(ctx: PlannerContext) -> None:
    p = _nc(ctx)
    plan = p.plan(Observation(0.0, ego(760.0, 20.0), ()))
    assert p.phase == "changing"
    assert isinstance(plan.path, SigmoidPath)
    sig = plan.path.sigmoid
    assert sig.bias_m == pytest.approx(-3.5) and sig.bias_m + sig.width_m == pytest.approx(0.0)
    assert sig.end_m <= ctx.geometry.merge_end_s_m
    assert (sig.end_m - sig.start_m) / 20.0 <= ctx.config.rho_lc_s + 1e-9
    assert plan.events[0].kind == "lane_change_decision"
    assert dict(plan.events[0].details)["branch"] == "free"
    assert plan.speed.target_mps == pytest.approx(20.0)


def test_fast_car_alongside_blocks_the_merge(ctx: PlannerContext) -> None:
    p = _nc(ctx)
    plan = p.plan(Observation(0.0, ego(760.0, 20.0), (car("c", 755.0, 25.0),)))
    assert p.phase == "approach"
    assert isinstance(plan.path, LaneKeepPath)


def test_merges_behind_a_faster_car_ahead(ctx: PlannerContext) -> None:
    p = _nc(ctx)
    plan = p.plan(Observation(0.0, ego(760.0, 18.0), (car("c", 840.0, 25.0),)))
    assert p.phase == "changing"
    assert dict(plan.events[0].details)["branch"] == "behind"


def test_left_lane_vehicles_do_not_form_gaps(ctx: PlannerContext) -> None:
    p = _nc(ctx)
    plan = p.plan(Observation(0.0, ego(760.0, 20.0), (car("left", 850.0, 20.0, lane=1),)))
    assert p.phase == "changing"
    assert dict(plan.events[0].details)["branch"] == "free"


def test_far_lane_car_alongside_does_not_block_the_merge(ctx: PlannerContext) -> None:
    """A car alongside in the lane beyond the target lane (3.5 m past the path's end): the
    sigmoid stops the ego's lateral motion at the target centre, so Lemma 2 is taken from
    there with no lateral speed toward it (2.0 m needed, 3.5 m there). With the ego's peak
    lateral speed at the CP (~1.7 m/s) it would ask ~5.7 m and block every such merge."""
    p = _nc(ctx)
    plan = p.plan(Observation(0.0, ego(760.0, 20.0), (car("left", 760.0, 20.0, lane=1),)))
    assert p.phase == "changing" and plan.risk <= p.fields.eps
    assert isinstance(plan.path, SigmoidPath)
    assert plan.path.target_d_m == pytest.approx(0.0)


def test_car_straddling_into_the_target_lane_still_blocks_the_merge(ctx: PlannerContext) -> None:
    """Less than half a lane beyond the path's end the envelope rule does not apply: a car
    drifting over the far marking (d = 1.5 m) alongside keeps the ego in its lane."""
    p = _nc(ctx)
    drift = ObjectObs("drift", 760.0, 1.5, 20.0, 0.0, 4.6, 1.8, 0)
    plan = p.plan(Observation(0.0, ego(760.0, 20.0), (drift,)))
    assert p.phase == "approach"
    assert isinstance(plan.path, LaneKeepPath)


def test_far_lane_risk_counts_from_the_envelope_edge(ctx: PlannerContext) -> None:
    """The far-lane car's field along the change equals the field it has on an ego that
    keeps its lane at the change's outermost point within the horizon (no lateral speed),
    and stays below eps; lateral speed toward it no longer counts."""
    p = _nc(ctx)
    sig_plan = p.plan(Observation(0.0, ego(760.0, 20.0), ()))
    assert isinstance(sig_plan.path, SigmoidPath)
    edge = sig_plan.path.d(760.0 + 20.0 * 5.0)  # the sigmoid is monotone: its last sample
    fast = (car("fast", 700.0, 32.0, lane=1),)
    at_edge = EgoObs(760.0, edge, 20.0, 0.0, 0.0, 0, 4.8, 1.8)
    changing = p.risk.risk(sig_plan.path, ego(760.0, 20.0), 20.0, fast, 5.0)
    keeping = p.risk.risk(LaneKeepPath(edge), at_edge, 20.0, fast, 5.0)
    assert changing == pytest.approx(keeping, rel=1e-9)
    assert changing <= p.fields.eps
    # while the same car in the target lane is deep inside its RSS ellipse
    inside = p.risk.risk(sig_plan.path, ego(760.0, 20.0), 20.0, (car("fast", 700.0, 32.0),), 5.0)
    assert inside > 1.0


class _Ramp:
    """A straight lateral path from (s0, d0) at slope k that levels off at d_end."""

    def __init__(self, s0: float, d0: float, k: float, d_end: float) -> None:
        self.s0, self.d0, self.k, self.d_end = s0, d0, k, d_end

    def d(self, s: float) -> float:
        return min(self.d0 + self.k * (s - self.s0), self.d_end)

    def dd_ds(self, s: float) -> float:
        return self.k if self.d0 + self.k * (s - self.s0) < self.d_end else 0.0

    def d2d_ds2(self, s: float) -> float:
        return 0.0


def test_a_yawed_ego_reaches_further_sideways(ctx: PlannerContext) -> None:
    """merge-dense seed 21 (eRAMP-NC): a re-merge from standstill yaws the ego ~0.29 rad;
    its front corner then reaches 0.69 m further toward the target lane than its centre
    and half width say, and a car passing at 29 m/s with 0.5 m between centre-based
    outlines hit it. The risk check takes the yawed outline: Lemma 2 asks ~2.8 m of it
    (2.15 m with the body straight), the car is 2.32 m away."""
    p = _nc(ctx)
    me = EgoObs(988.8, -2.32, 0.5, 0.0, 0.29, -1, 4.8, 1.8)
    passing = (car("fast", 986.0, 29.3),)
    path = _Ramp(988.8, -2.32, math.tan(0.29), -0.5)
    assert p.risk.risk(path, me, 0.5, passing, 12.0) > p.fields.eps
    # standing straight at the same spot, the passing car is outside every ellipse
    assert p.risk.risk(LaneKeepPath(-2.32), me, 0.5, passing, 12.0) <= p.fields.eps


def _start_change(ctx: PlannerContext) -> ERampPlanner:
    p = _nc(ctx)
    p.plan(Observation(0.0, ego(760.0, 20.0), ()))
    assert p.phase == "changing"
    return p


def test_a_change_past_its_point_of_no_return_is_kept(ctx: PlannerContext) -> None:
    """A fast car appears behind in the target lane (field far above risk_factor * eps)
    while the ego, centre 0.25 m short of the marking, heads 0.1 rad toward it at 20 m/s:
    steering back would still carry it ~1.4 m over the marking, so the change is kept
    (one event) instead of being abandoned across the lane."""
    p = _start_change(ctx)
    late = EgoObs(800.0, -2.0, 20.0, 0.0, 0.1, -1, 4.8, 1.8)
    threat = (car("fast", 720.0, 35.0),)
    plan = p.plan(Observation(2.0, late, threat))
    assert p.phase == "changing" and isinstance(plan.path, SigmoidPath)
    assert [e.kind for e in plan.events] == ["lane_change_kept"]
    assert "RSS ellipse" in dict(plan.events[0].details)["reason"]
    again = p.plan(Observation(2.1, EgoObs(802.0, -1.85, 20.0, 0.0, 0.1, -1, 4.8, 1.8), threat))
    assert p.phase == "changing" and again.events == ()


def test_a_change_that_can_still_steer_back_is_revoked(ctx: PlannerContext) -> None:
    """The same threat with the ego nearly parallel to its lane (0.01 rad): it can steer
    back without crossing the marking, so the change is revoked."""
    p = _start_change(ctx)
    early = EgoObs(800.0, -2.0, 20.0, 0.0, 0.01, -1, 4.8, 1.8)
    plan = p.plan(Observation(2.0, early, (car("fast", 720.0, 35.0),)))
    assert p.phase == "approach" and isinstance(plan.path, LaneKeepPath)
    assert [e.kind for e in plan.events] == ["lane_change_revoked"]


def test_stop_profile_never_overshoots_the_lane_end(ctx: PlannerContext) -> None:
    """A wall of cars: no gap; the speed target must allow a comfortable stop before the end."""
    wall = tuple(car(f"c{i}", 700.0 + 15.0 * i, 20.0) for i in range(20))
    p = _nc(ctx)
    s_end = ctx.geometry.merge_end_s_m
    for s in (900.0, 950.0, 975.0, 990.0):
        plan = p.plan(Observation(0.0, ego(s, 15.0), wall))
        assert p.phase == "approach"
        room = s_end - s - 2.4
        assert plan.speed.target_mps**2 / (2 * ctx.config.brake_comfort_mps2) <= max(room, 0)


def coop_ctx(ctx: PlannerContext, rho_ct_s: float) -> PlannerContext:
    import dataclasses

    return dataclasses.replace(ctx, config=dataclasses.replace(ctx.config, rho_ct_s=rho_ct_s))


def member(vid: str, s: float, v: float) -> ObjectObs:
    return ObjectObs(vid, s, 0.0, v, 0.0, 4.8, 1.8, 0, connected=True, platoon=True)


def test_cooperative_planner_asks_the_member_behind_to_brake(ctx: PlannerContext) -> None:
    from sumo_erss.comm.v2v import CooperationRequest

    p = _c(ctx)
    plan = p.plan(Observation(0.0, ego(760.0, 20.0), (member("m", 757.0, 16.0),)))
    (req,) = plan.outbox
    assert isinstance(req, CooperationRequest)
    assert req.receiver == "m" and req.response == "brake"
    assert req.target_speed_mps < 16.0
    # the ask covers a change started at once: the earlier CP needs a lower speed than
    # rho_ct's fixed wait would (measured 11.6 m/s, not 12.8), more than a_brake^min
    # sheds in rho_ct (docs/errata.md, 10: the partner brakes until the CP), and the
    # request names that earlier CP
    assert 16.0 - req.target_speed_mps > ctx.rss.brake_min_mps2 * ctx.config.rho_ct_s
    m = member("m", 757.0, 16.0)
    options = _options(_c(ctx), ego(760.0, 20.0), (m,), [m])
    (option,) = [o for o in options if o.branch == "ahead_coop"]
    assert req.p_c_m < option.sigmoid.center_m
    assert p.phase == "changing"


def test_inside_a_platoon_needs_two_partners(ctx: PlannerContext) -> None:
    """Alongside p2 with p1 70 m ahead (both 25 m/s): D_rss^long behind p1 is ~85 m, so no
    single partner is enough; with rho_ct = 3 s p2 brakes and p1 accelerates (rho_ct = 1 s:
    p1 cannot pull away far enough)."""

    pair = (member("p2", 759.0, 25.0), member("p1", 830.0, 25.0))
    p = _c(ctx)
    assert _options(p, ego(760.0, 25.0), pair, list(pair)) == []
    q = _c(coop_ctx(ctx, 3.0))
    options = _options(q, ego(760.0, 25.0), pair, list(pair))
    inside = [o for o in options if o.branch == "inside_coop"]
    assert inside, options
    kinds = {a.vehicle: a.response for a in inside[0].asks}
    assert kinds == {"p2": "brake", "p1": "accelerate"}


def emergency_ctx(ctx: PlannerContext) -> PlannerContext:
    """Definitions 4 / 5: the danger trigger, next to a CTG platoon (tau 0.6 s, 2 m)."""
    import dataclasses

    from sumo_erss.safety.erss_coop import PlatoonSpacing

    return dataclasses.replace(
        ctx,
        config=dataclasses.replace(ctx.config, lane_change_trigger="danger"),
        platoon_spacing=PlatoonSpacing(0.6, 2.0),
    )


def _brake_floor(planner: ERampPlanner, platoon_head_s: float) -> float | None:
    stopped = ObjectObs("fv", 790.0, -3.5, 0.0, -8.0, 4.6, 1.8, -1)
    head = member("p1", platoon_head_s, 22.0)
    tail = member("p2", platoon_head_s - 22.0, 22.0)
    plan = planner.plan(Observation(0.0, ego(760.0, 22.0), (stopped, head, tail)))
    return plan.speed.brake_floor_mps2


@pytest.mark.parametrize(
    ("head_s", "floor"),
    [(762.0, "max"), (790.0, "max"), (700.0, "min")],
    ids=["alongside-p1", "behind-p1", "ahead-of-p1"],
)
def test_definition_4_1_braking_floor_depends_on_the_platoon_head(
    ctx: PlannerContext, head_s: float, floor: str
) -> None:
    """4.1.A: ego ahead of c_p^1 brakes (at most) a_brake^min; 4.1.B: behind or alongside
    c_p^1 it brakes at least a_brake^max while RSS rule 1 is violated."""
    ectx = emergency_ctx(ctx)
    expected = ectx.rss.brake_max_mps2 if floor == "max" else ectx.rss.brake_min_mps2
    assert _brake_floor(_nc(ectx), head_s) == expected


def test_definition_4_1_b_floor_needs_a_platoon_and_not_cooperation(ctx: PlannerContext) -> None:

    ectx = emergency_ctx(ctx)
    no_platoon = emergency_ctx(ctx).__class__(**{**ectx.__dict__, "platoon_spacing": None})
    assert _brake_floor(_nc(no_platoon), 762.0) == ctx.rss.brake_min_mps2
    # Definition 5.1: a cooperating ego keeps a_brake^min next to the platoon
    assert _brake_floor(_c(ectx), 762.0) == ctx.rss.brake_min_mps2


def test_definition_5_adds_the_ctg_spacing_to_the_cooperative_targets(
    ctx: PlannerContext,
) -> None:
    """ineq_9 adds v_p tau + D_p,safe^min + (l_e + l_p)/2 to D_rss^long,*: the member
    behind must brake to a lower v_p^* than Definition 2 (a merge) asks for the same
    geometry (the accelerate side, ineq_11 / ineq_12, is checked in test_erss)."""

    def targets(c: PlannerContext) -> dict[str, float]:
        p = _c(coop_ctx(c, 3.0))
        behind = member("pb", 745.0, 22.0)
        out: dict[str, float] = {}
        for o in _options(p, ego(760.0, 22.0), (behind,), [behind]):
            for a in o.asks:
                out[a.vehicle] = a.target_speed_mps
        return out

    def2, def5 = targets(ctx), targets(emergency_ctx(ctx))
    assert set(def2) == {"pb"}, def2
    # 22 m/s: the CTG spacing is 0.6 * 22 + 2 + 4.8 = 20 m more room to open
    assert def5.get("pb", -1.0) < def2["pb"] - 1.0


def _floor_after_swerve(planner: ERampPlanner, head_s: float) -> float | None:
    """Step 1: c_fv ahead in the ego's lane; step 2: c_fv has moved into the target lane and
    a stopped car is revealed close ahead (RSS rule 1 violated)."""
    head, tail = member("p1", head_s, 22.0), member("p2", head_s - 22.0, 22.0)
    fv_in_lane = ObjectObs("fv", 840.0, -3.5, 20.0, 0.0, 4.6, 1.8, -1)
    planner.plan(Observation(0.0, ego(760.0, 22.0), (fv_in_lane, head, tail)))
    fv_swerved = ObjectObs("fv", 842.0, 0.0, 20.0, 0.0, 4.6, 1.8, 0)
    stopped = ObjectObs("stop", 800.0, -3.5, 0.0, 0.0, 4.6, 1.8, -1)
    plan = planner.plan(Observation(0.1, ego(762.0, 22.0), (fv_swerved, stopped, head, tail)))
    return plan.speed.brake_floor_mps2


@pytest.mark.parametrize(
    ("planner_name", "head_s", "floor"),
    [
        ("eramp-nc", 700.0, "max"),  # 4.2.A: ahead of c_p^1, c_fv swerved
        ("eramp-nc", 765.0, "max"),  # 4.2.B -> 4.1.B
        ("eramp-c", 700.0, "min"),  # 5.2.A -> 5.1.A
        ("eramp-c", 765.0, "max"),  # 5.2.B -> 4.1.B
    ],
)
def test_definition_4_2_and_5_2_braking_floor_after_a_swerve(
    ctx: PlannerContext, planner_name: str, head_s: float, floor: str
) -> None:
    ectx = emergency_ctx(ctx)
    expected = ectx.rss.brake_max_mps2 if floor == "max" else ectx.rss.brake_min_mps2
    planner = _nc(ectx) if planner_name == "eramp-nc" else _c(ectx)
    assert _floor_after_swerve(planner, head_s) == expected


def test_a_stop_behind_a_standing_vehicle_triggers_the_avoidance(ctx: PlannerContext) -> None:
    """With the danger trigger, a standing car ahead (RSS rule 1 still holds) ends the
    cruise at once, also with a parked car in the target lane near it (staggered: the ego
    passes that one and changes lanes between them); a car that is only slow never does."""
    far = ObjectObs("stop", 900.0, -3.5, 0.0, 0.0, 4.6, 1.8, -1)
    p = _nc(emergency_ctx(ctx))
    plan = p.plan(Observation(0.0, ego(760.0, 22.0), (far,)))
    assert plan.phase != "cruise"
    assert "longitudinal_danger" in [e.kind for e in plan.events]
    other = ObjectObs("other", 870.0, 0.0, 0.0, 0.0, 4.6, 1.8, 0)
    q = _nc(emergency_ctx(ctx))
    assert q.plan(Observation(0.0, ego(760.0, 22.0), (far, other))).phase != "cruise"
    near = ObjectObs("stop", 772.0, -3.5, 0.0, 0.0, 4.6, 1.8, -1)
    other_near = ObjectObs("other", 766.0, 0.0, 0.0, 0.0, 4.6, 1.8, 0)
    q2 = _nc(emergency_ctx(ctx))
    assert q2.plan(Observation(0.0, ego(760.0, 0.0), (near, other_near))).phase != "cruise"
    slow = ObjectObs("slow", 772.0, -3.5, 0.3, 0.0, 4.6, 1.8, -1)
    r = _nc(emergency_ctx(ctx))
    assert r.plan(Observation(0.0, ego(760.0, 0.0), (slow,))).phase == "cruise"


def test_ineq_13_keeps_a_cooperating_ego_behind_the_swerved_front_vehicle(
    ctx: PlannerContext,
) -> None:
    from sumo_erss.safety import erss_coop

    """Definition 5.2.A: the ego ahead of c_p^1, c_fv has swerved into the target lane 38 m
    ahead at 15 m/s: the ego's target speed is capped by ineq_13 (and not without a swerve)."""
    from sumo_erss.safety.erss import LongState

    ectx = emergency_ctx(ctx)
    head, tail = member("p1", 700.0, 22.0), member("p2", 678.0, 22.0)
    p = _c(ectx)
    p.plan(
        Observation(
            0.0,
            ego(760.0, 22.0),
            (ObjectObs("fv", 840.0, -3.5, 20.0, 0.0, 4.6, 1.8, -1), head, tail),
        )
    )
    fv = ObjectObs("fv", 800.0, 0.0, 15.0, 0.0, 4.6, 1.8, 0)
    plan = p.plan(Observation(0.1, ego(762.0, 22.0), (fv, head, tail)))
    expected = erss_coop.emergency_swerve_ahead_coop(
        LongState(762.0, 22.0, ectx.rss, ectx.ego_size),
        LongState(800.0, 15.0, ectx.rss, VehicleSize(4.6, 1.8)),
        ectx.config.rho_ct_s,
        ectx.config.rho_lc_s,
    )
    assert bool(expected.feasible) and float(expected.speed_mps) < 22.0
    assert plan.speed.target_mps <= float(expected.speed_mps) + 1e-9
    # the same fv seen only in the target lane (no swerve observed): no ineq_13 cap
    q = _c(ectx)
    free = q.plan(Observation(0.1, ego(762.0, 22.0), (fv, head, tail)))
    cap = q.emergency.swerve_cap_mps(ego(762.0, 22.0), (fv, head, tail), True, False)
    assert cap == float("inf")
    assert free.speed.target_mps >= plan.speed.target_mps


def test_a_ramp_car_merging_ahead_is_not_a_swerve_in_a_merge(ctx: PlannerContext) -> None:
    """Only the emergency (danger) mode tracks swerves: in a merge, a ramp car ahead that
    merges first must not trigger Definition 4.2 / 5.2."""
    import dataclasses

    from sumo_erss.safety.erss_coop import PlatoonSpacing

    mctx = dataclasses.replace(ctx, platoon_spacing=PlatoonSpacing(0.6, 2.0))
    for c, swerves in ((mctx, False), (emergency_ctx(ctx), True)):
        p = _c(c)
        p.plan(
            Observation(
                0.0, ego(700.0, 20.0), (ObjectObs("r", 740.0, -3.5, 20.0, 0.0, 4.6, 1.8, -1),)
            )
        )
        p.plan(
            Observation(
                0.1, ego(702.0, 20.0), (ObjectObs("r", 742.0, 0.0, 20.0, 0.0, 4.6, 1.8, 0),)
            )
        )
        assert bool(p.emergency.swerved) is swerves


def test_definition_3_caps_the_speed_toward_a_pair_of_standing_cars(ctx: PlannerContext) -> None:
    """Two parked cars 30 m apart ahead: the target speed when the ego reaches the first is
    at most the ineq_5 speed (D_long^{j+1} <= half their spacing); far away it is higher
    (a comfortable slow-down toward it); once both are passed there is no cap."""
    from sumo_erss.safety import erss
    from sumo_erss.safety.erss import LongState
    from sumo_erss.safety.params import VehicleSize

    ectx = emergency_ctx(ctx)
    o1 = ObjectObs("o1", 900.0, 0.0, 0.0, 0.0, 4.6, 1.8, 0)
    o2 = ObjectObs("o2", 930.0, -3.5, 0.0, 0.0, 4.6, 1.8, -1)
    size = VehicleSize(4.6, 1.8)
    v3 = float(
        erss.static_obstacles_max_speed(
            LongState(0.0, 0.0, ectx.rss, ectx.ego_size),
            LongState(900.0, 0.0, ectx.rss, size),
            LongState(930.0, 0.0, ectx.rss, size),
        ).speed_mps
    )
    assert 1.0 < v3 < 6.0
    p = _nc(ectx)
    at_first = p.emergency.static_pair_cap_mps(ego(895.3, 0.0), (o1, o2))
    assert at_first == pytest.approx(v3, abs=1e-6)
    assert p.emergency.static_pair_cap_mps(ego(700.0, 20.0), (o1, o2)) > 15.0
    assert p.emergency.static_pair_cap_mps(ego(900.0, 4.0), (o1, o2)) == pytest.approx(v3, abs=1e-6)
    assert p.emergency.static_pair_cap_mps(ego(945.0, 4.0), (o1, o2)) == math.inf
    assert p.emergency.static_pair_cap_mps(ego(895.0, 4.0), (o1,)) == math.inf  # a single car: none


def test_cooperative_re_merge_from_standstill_asks_the_connected_car_behind(
    ctx: PlannerContext,
) -> None:
    """An ego waiting at the lane end (Definition 1.3) with a connected car approaching
    in the target lane: eRAMP-NC keeps waiting, eRAMP-C asks that car to brake (Definition
    2.1 with an ego that accelerates from standstill) and the asked target speed keeps
    the car D_rss^long behind the ego at the CP and at the end of the change."""
    from sumo_erss.comm.v2v import CooperationRequest
    from sumo_erss.safety.rss import d_long_m

    s_wait = ctx.geometry.merge_end_s_m - 30.0  # where a waiting ego stands
    partner = ObjectObs("c1", s_wait - 100.0, 0.0, 24.0, 0.0, 4.6, 1.8, 0, connected=True)
    obs = Observation(10.0, ego(s_wait, 0.0), (partner,))
    nc = _nc(ctx)
    assert nc.plan(obs).phase == "approach"
    p = _c(ctx)
    plan = p.plan(obs)
    (req,) = [m for m in plan.outbox if isinstance(m, CooperationRequest)]
    assert req.receiver == "c1" and req.response == "brake"
    assert 0.0 < req.target_speed_mps < 24.0
    assert plan.speed.target_mps == pytest.approx(0.0, abs=0.2)  # waits for the reply
    # the same check by hand at the CP: partner braking at 4 m/s^2 to v*, then holding it
    sig = p.sigmoid
    assert sig is not None
    v_go = p.v_star_mps
    for point in (sig.center_m, sig.end_m):
        dist = point - s_wait
        t = ctx.config.rho_ct_s + p.frame.accel_time_s(dist, v_go)
        v_e = min((2.0 * ctx.config.accel_mps2 * dist) ** 0.5, v_go)
        t_b = (24.0 - req.target_speed_mps) / 4.0
        during = min(t, t_b)
        x = partner.s_m + 24.0 * during - 2.0 * during**2
        x += req.target_speed_mps * max(t - t_b, 0.0)
        v_p = max(req.target_speed_mps, 24.0 - 4.0 * t)
        d = d_long_m(v_p, v_e, ctx.rss, ctx.rss, 4.6, 4.8)
        assert x + d <= point + 1e-6


def test_a_revoked_change_rolls_back_only_while_the_body_reaches_the_target_lane(
    ctx: PlannerContext,
) -> None:
    """After a revoke the ego creeps on (to steer back) only while its body still reaches
    over the lane marking; slightly off its lane centre but clear of the target lane it
    stands, and keeps the room a re-merge from standstill needs."""
    p = _nc(ctx)
    s = ctx.geometry.merge_end_s_m - 30.0
    into = EgoObs(s, -2.4, 0.0, 0.0, 0.0, -1, 4.8, 1.8)  # left edge at -1.5 m > marking
    clear = EgoObs(s, -3.1, 0.0, 0.0, 0.0, -1, 4.8, 1.8)  # left edge at -2.2 m
    just_clear = EgoObs(s, -2.75, 0.0, 0.0, 0.0, -1, 4.8, 1.8)  # left edge 0.1 m short of it
    assert ctx.geometry.marking_d_m == pytest.approx(-1.75, abs=0.01)
    assert return_speed(p.frame, into) > 0.5
    assert return_speed(p.frame, clear) == 0.0
    # measured on the wheel's 110 m ramp: creeping on here ate the room of every later
    # re-merge (light traffic, seeds 1-10: 7 completed with a 0.3 m margin, 8 without)
    assert return_speed(p.frame, just_clear) == 0.0


def test_only_braking_partners_let_the_change_start_on_acceptance(ctx: PlannerContext) -> None:
    """An accelerating partner's ineq_4 holds rho_ct after T_LC^dec, so a change that needs
    one keeps the start after rho_ct: covering leaves its asks as they are and restart
    declines; a merge ahead of a braking partner may start on acceptance."""
    pair = (member("p2", 759.0, 25.0), member("p1", 830.0, 25.0))
    q = _c(coop_ctx(ctx, 3.0))
    assert q.coop is not None
    (inside,) = [
        o for o in _options(q, ego(760.0, 25.0), pair, list(pair)) if o.branch == "inside_coop"
    ]
    assert not inside.restartable
    e = ego(760.0, 25.0)
    assert q.coop.options.covering(e, pair, list(pair), inside) is inside
    assert q.coop.options.restart(e, pair, list(pair), inside) is None
    m = member("m", 757.0, 16.0)
    p = _c(ctx)
    (ahead,) = [o for o in _options(p, ego(760.0, 20.0), (m,), [m]) if o.branch == "ahead_coop"]
    assert ahead.restartable


def _recheck_by_definition(gaps: object, gap: object, ego: object, target: list, t_cp: float,
                           t_end: float) -> str:  # fmt: skip
    """What the re-check means (docs/performance.md, "The gap re-check"): ineq_1 against
    every target-lane vehicle behind the gap that is not to be passed, then ineq_2
    against every one ahead of it, over the whole lane; the first failure, or ""."""
    if not target:
        return ""
    ids = [o.id for o in target]
    if gap is not None and gap.front in ids:  # type: ignore[attr-defined]
        split = ids.index(gap.front)  # type: ignore[attr-defined]
    elif gap is not None and gap.rear in ids:  # type: ignore[attr-defined]
        split = ids.index(gap.rear) + 1  # type: ignore[attr-defined]
    else:
        split = sum(1 for o in target if o.s_m <= ego.s_m)  # type: ignore[attr-defined]
    frame = gaps.frame  # type: ignore[attr-defined]
    lo_i, lo_ok, hi_i, hi_ok = gaps.thresholds(  # type: ignore[attr-defined]
        frame.ego_state(ego), target, 2.0 * t_cp, t_end
    )
    v = ego.speed_mps  # type: ignore[attr-defined]
    for k in range(split):
        if frame.to_pass(target[k], ego):
            continue
        if not (lo_ok[k] and v >= lo_i[k] - 1e-6):
            return f"rule ineq_1 fails against {target[k].id}"
    for k in range(split, len(target)):
        if not (hi_ok[k] and v <= hi_i[k] + 1e-6):
            return f"rule ineq_2 fails against {target[k].id}"
    return ""


@pytest.mark.parametrize(
    ("scenario", "planner", "seed"),
    [("merge-dense", "eramp-c", 2), ("merge-dense", "eramp-nc", 5),
     ("static-obstacles", "eramp-c", 1)],
)  # fmt: skip
def test_the_gap_recheck_is_both_rules_over_the_whole_lane(
    scenario: str, planner: str, seed: int, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every re-check of real runs (dense on-ramp traffic; parked cars to pass) returns
    what both rules over the whole target lane returned, reason for reason, also at
    other horizons and ego speeds (so that each rule fails on some) and with a car
    standing ahead on the rear side (one to pass with the danger trigger)."""
    from sumo_erss.planning.eramp.gaps import GapSearch

    new = GapSearch.recheck
    seen = {"calls": 0, "failures": 0}

    def both(self: GapSearch, gap: object, ego: object, target: list, t_cp: float,
             t_end: float) -> str:  # fmt: skip
        import dataclasses

        lanes = [target]
        if target:  # and a car standing 15 m ahead on the rear side: one to pass (danger)
            parked = dataclasses.replace(
                target[0],
                id="parked",
                s_m=ego.s_m + 15.0,
                speed_mps=0.0,  # type: ignore[attr-defined]
            )
            lanes.append([parked, *target])
        for lane, scale, v in itertools.product(lanes, (1.0, 0.0, 3.0), (None, 0.0, 10.0, 40.0)):
            e = ego if v is None else dataclasses.replace(ego, speed_mps=v)  # type: ignore[type-var]
            got = new(self, gap, e, lane, t_cp * scale, t_end * scale)  # type: ignore[arg-type]
            want = _recheck_by_definition(self, gap, e, lane, t_cp * scale, t_end * scale)
            assert got == want, (scale, v, got, want)
            seen["calls"] += 1
            seen["failures"] += bool(want)
        return new(self, gap, ego, target, t_cp, t_end)  # type: ignore[arg-type]

    monkeypatch.setattr(GapSearch, "recheck", both)
    if scenario.startswith("merge"):  # the on-ramp never passes a car: do, as with danger
        from sumo_erss.planning.eramp.frame import STATIC_SPEED_MPS, MergeFrame

        def to_pass(self: MergeFrame, o: ObjectObs, ego: EgoObs) -> bool:
            return o.speed_mps < STATIC_SPEED_MPS and o.s_m > ego.s_m

        monkeypatch.setattr(MergeFrame, "to_pass", to_pass)
    from sumo_erss.runs import run

    run(scenario, planner=planner, seed=seed)
    assert seen["calls"] > 30, seen
    if scenario.startswith("merge"):  # (past parked cars nothing fails here)
        assert 0 < seen["failures"] < seen["calls"], seen
