"""What the parts of one eRAMP planner share: the parts themselves and the plan state."""

from __future__ import annotations

from dataclasses import dataclass

from sumo_erss.comm.v2v import Delivered
from sumo_erss.planning.base import Phase, PlannerContext
from sumo_erss.planning.eramp.cooperation import Cooperation
from sumo_erss.planning.eramp.frame import MergeFrame
from sumo_erss.planning.eramp.gaps import GapChoice, GapSearch
from sumo_erss.planning.eramp.path_choice import PathChoice
from sumo_erss.planning.eramp.risk import RiskCheck
from sumo_erss.planning.fields import FieldParams
from sumo_erss.planning.sigmoid import Sigmoid


@dataclass(frozen=True)
class Parts:
    """The parts of one planner (built once in ``initialize``)."""

    ctx: PlannerContext
    fields: FieldParams
    frame: MergeFrame
    risk: RiskCheck
    paths: PathChoice
    gaps: GapSearch
    coop: Cooperation | None  # eRAMP-C only


@dataclass
class PlanState:
    """The planner's state between control periods."""

    phase: Phase = Phase.APPROACH
    sigmoid: Sigmoid | None = None  # the committed lane change
    v_star_mps: float = 0.0  # the speed held while changing (v_e*)
    gap: GapChoice | None = None  # the chosen gap
    waiting: bool = False  # waiting_for_gap was reported
    from_standstill: bool = False  # the committed change starts from (near) standstill
    kept: Sigmoid | None = None  # the change kept past its point of no return
    danger: bool = False  # T_DT^long has passed (the danger trigger)
    inbox: tuple[Delivered, ...] = ()  # the V2V deliveries of this period
