"""One RSS parameter set per vehicle (docs/responsibility.md, "One parameter set per vehicle").

The planner, the ego's RSS-safe start speed at the takeover, the history's margin columns
and the responsibility monitor all ask :class:`VehicleRss` for a vehicle's parameters,
so they judge a pair alike: the ego's are the planner's (``[rss]`` with the V2V delay
folded in, :func:`planner_rss`); the vehicles the scenario commands (connected, platoon,
scripted obstacles) have the scenario's ``[rss]``; SUMO-driven vehicles have
``background.rss_presets[vType]``, else ``background.rss_preset``, else the scenario's
``[rss]`` (what the ego assumes of them).

A V2V-coordinated follower (a vehicle we command by CACC with its predecessor's announced
acceleration fed forward) is judged behind that predecessor by its coordinated set
(:meth:`VehicleRss.coordinated`, docs/responsibility.md, "Pairs inside a CACC platoon").
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from sumo_erss.safety.params import RssParams, rss_preset
from sumo_erss.scenario.config import ScenarioConfig


def planner_rss(cfg: ScenarioConfig) -> RssParams:
    """The ego's (the planner's) RSS parameters: the scenario's ``[rss]``, never assuming
    less V2V delay (rho_cd in Lemma 1) than the link has (``v2v.delay_s``)."""
    return cfg.rss.with_(comm_delay_s=max(cfg.rss.comm_delay_s, cfg.v2v.delay_s))


@dataclass(frozen=True)
class VehicleRss:
    """The RSS parameters each vehicle is judged by (:meth:`of`)."""

    ego_id: str
    ego: RssParams  # the planner's
    controlled: frozenset[str]  # the other vehicles the scenario commands
    scenario: RssParams
    background: RssParams  # SUMO-driven vehicles of a vType not in by_type
    by_type: Mapping[str, RssParams]  # SUMO-driven vehicles by vType
    control_period_s: float = 0.1  # a command acts over one control period
    coordinated_brake_mps2: float = 8.0  # the hardest braking a CACC follower commands
    #: background vehicles the planner drives (sim/automation.py adds them at the
    #: takeover): judged by the planner's parameters, as the ego is
    automated: set[str] = field(default_factory=set)

    def __post_init__(self) -> None:
        if not self.ego_id:
            raise ValueError("VehicleRss.ego_id: must not be empty")
        if self.ego_id in self.controlled:
            raise ValueError(f"VehicleRss.controlled: must not hold the ego {self.ego_id!r}")

    @classmethod
    def of_scenario(cls, cfg: ScenarioConfig, ego: RssParams | None = None) -> VehicleRss:
        """The scenario's sets; the ego's are ``ego`` (default :func:`planner_rss`)."""
        bg = cfg.background
        ego_id = cfg.ego.id
        return cls(
            ego_id=ego_id,
            ego=planner_rss(cfg) if ego is None else ego,
            controlled=frozenset(v.id for v in cfg.vehicles if v.id != ego_id),
            scenario=cfg.rss,
            background=rss_preset(bg.rss_preset) if bg.rss_preset else cfg.rss,
            by_type={vt: rss_preset(name) for vt, name in bg.rss_presets},
            control_period_s=cfg.sim.control_period_s,
            coordinated_brake_mps2=cfg.platoon.brake_max_mps2,
        )

    def of(self, vid: str, vtype: str = "") -> RssParams:
        """The parameters of vehicle ``vid`` (of SUMO vType ``vtype``)."""
        if vid == self.ego_id or vid in self.automated:
            return self.ego
        if vid in self.controlled:
            return self.scenario
        return self.by_type.get(vtype, self.background)

    def coordinated(self, vid: str, vtype: str, beacon_age_s: float) -> RssParams:
        """The parameters of ``vid`` as a V2V-coordinated follower behind its CACC
        predecessor, whose beacon it last received ``beacon_age_s`` after it was sent.

        Lemma 1 with the leader's braking announced: the follower learns of it with the
        beacon's age and acts on it over one control period, so its response time is
        that age plus the period (not rho_rt); its controller feeds the announced
        acceleration forward, so it brakes as hard as the leader, up to its own
        a_brake^max and the CACC's braking limit (not only a_brake^min). A response no
        quicker than its own rho leaves its plain parameters.
        """
        p = self.of(vid, vtype)
        rho = max(beacon_age_s, 0.0) + self.control_period_s
        if rho >= p.total_delay_s:
            return p
        brake = max(min(p.brake_max_mps2, self.coordinated_brake_mps2), p.brake_min_mps2)
        return p.with_(response_time_s=rho, comm_delay_s=0.0, brake_min_mps2=brake)
