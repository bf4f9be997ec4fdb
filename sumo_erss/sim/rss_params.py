"""One RSS parameter set per vehicle (docs/responsibility.md, "One parameter set per vehicle").

The planner, the ego's RSS-safe start speed at the takeover, the history's margin columns
and the responsibility monitor all ask :class:`VehicleRss` for a vehicle's parameters,
so they judge a pair alike: the ego's are the planner's (``[rss]`` with the V2V delay
folded in, :func:`planner_rss`); the vehicles the scenario commands (connected, platoon,
scripted obstacles) have the scenario's ``[rss]``; SUMO-driven vehicles have
``background.rss_presets[vType]``, else ``background.rss_preset``, else the scenario's
``[rss]`` (what the ego assumes of them).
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
        )

    def of(self, vid: str, vtype: str = "") -> RssParams:
        """The parameters of vehicle ``vid`` (of SUMO vType ``vtype``)."""
        if vid == self.ego_id or vid in self.automated:
            return self.ego
        if vid in self.controlled:
            return self.scenario
        return self.by_type.get(vtype, self.background)
