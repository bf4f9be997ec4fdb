"""Planner names -> factories. ``sumo-erss planners`` lists them."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sumo_erss.errors import InputError
from sumo_erss.planning.base import Planner, PlannerContext


@dataclass(frozen=True)
class PlannerEntry:
    name: str
    summary: str
    factory: Callable[[PlannerContext], Planner]
    drives_ego: bool = True  # False: SUMO's own models drive the ego (the "sumo" baseline)


def _eramp_nc(ctx: PlannerContext) -> Planner:
    from sumo_erss.planning.eramp import ERampPlanner

    return ERampPlanner(ctx)


def _eramp_c(ctx: PlannerContext) -> Planner:
    from sumo_erss.planning.eramp_coop import ERampCooperativePlanner

    return ERampCooperativePlanner(ctx)


def _cmp(ctx: PlannerContext) -> Planner:
    from sumo_erss.planning.cmp import CmpPlanner

    return CmpPlanner(ctx)


def _gmp(ctx: PlannerContext) -> Planner:
    from sumo_erss.planning.gmp import GmpPlanner

    return GmpPlanner(ctx)


def _sumo(ctx: PlannerContext) -> Planner:
    from sumo_erss.planning.sumo_native import SumoNativePlanner

    return SumoNativePlanner(ctx)


def planner_entries() -> tuple[PlannerEntry, ...]:
    """The registered planners, in display order."""
    return (
        PlannerEntry(
            "eramp-nc",
            "eRSS-RAMP, non-cooperative (Definitions 1, 3, 4): RSS threshold speeds, "
            "sigmoid paths under (10a)-(10c), RSS potential field as risk check",
            _eramp_nc,
        ),
        PlannerEntry(
            "eramp-c",
            "eRSS-RAMP, cooperative (Definitions 2, 5): V2V requests for v_o* to a connected "
            "partner, Definition 1 fallback on decline / timeout / loss",
            _eramp_c,
        ),
        PlannerEntry(
            "cmp",
            "baseline: conventional potential field at constant speed (fixed elliptic "
            "obstacles, lane Gaussians, boundary barriers, target-lane attraction)",
            _cmp,
        ),
        PlannerEntry(
            "gmp",
            "baseline: Gaussian potential field with relative-speed-stretched obstacles and "
            "field-based speed planning (TriPField family)",
            _gmp,
        ),
        PlannerEntry(
            "sumo",
            "baseline: SUMO's own models drive the ego (Krauss + LC2013, or SL2015 with "
            "sim.lateral_resolution_m > 0), same KPIs",
            _sumo,
            drives_ego=False,
        ),
    )


def planner_names() -> tuple[str, ...]:
    return tuple(e.name for e in planner_entries())


def planner_entry(name: str) -> PlannerEntry:
    for entry in planner_entries():
        if entry.name == name:
            return entry
    raise InputError(f"planner: unknown name {name!r}; allowed: {', '.join(planner_names())}")


def make_planner(name: str, ctx: PlannerContext) -> Planner:
    for entry in planner_entries():
        if entry.name == name:
            return entry.factory(ctx)
    raise InputError(f"planner: unknown name {name!r}; allowed: {', '.join(planner_names())}")
