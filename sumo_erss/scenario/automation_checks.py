"""``[automation]`` against the scenario's files, before SUMO starts (docs/automation.md):
a planner that cannot drive, an unknown vType, a main-road share without a corridor
entry are input errors (exit 2)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable

from sumo_erss.errors import InputError
from sumo_erss.planning.registry import planner_entry
from sumo_erss.road.merge import edge_of
from sumo_erss.scenario.config import ScenarioConfig


def _route_edges(root: ET.Element) -> list[list[str]]:
    """The edge lists the route file's vehicles, flows and trips drive: a ``route=`` id
    (a named ``<route>``), a ``<route>`` inside them, or ``from`` / ``via`` / ``to``. A
    named route that nothing drives is no traffic."""
    named = {
        str(el.get("id")): str(el.get("edges", "")).split()
        for el in root
        if _local(el.tag) == "route" and el.get("id")
    }
    out = []
    for el in root:
        if _local(el.tag) not in ("vehicle", "flow", "trip"):
            continue
        inner = [str(r.get("edges", "")).split() for r in el if _local(r.tag) == "route"]
        if el.get("route") in named:
            out.append(named[str(el.get("route"))])
        elif inner:
            out.extend(inner)
        elif el.get("from"):
            via = str(el.get("via", "")).split()
            out.append([str(el.get("from")), *via, *str(el.get("to", "")).split()])
    return out


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def main_road_entries(cfg: ScenarioConfig, route_roots: Iterable[ET.Element]) -> list[list[str]]:
    """The demand's routes that enter the corridor on its first target lane's edge from
    upstream (main-road traffic): those that hold that edge and do not start on it after
    the ramp's edges."""
    first = edge_of(cfg.road.target_lanes[0])
    ramp = {edge_of(lane) for lane in cfg.road.merge_lanes} - {first}
    out = []
    for root in route_roots:
        for edges in _route_edges(root):
            if first in edges and not ramp & set(edges[: edges.index(first)]):
                out.append(edges)
    return out


def check_automation(
    cfg: ScenarioConfig, types: set[str], route_roots: Iterable[ET.Element]
) -> None:
    """InputError naming the file and the key for an ``[automation]`` the scenario cannot
    run (nothing to check with both shares 0)."""
    auto = cfg.automation
    if not auto.active:
        return
    src = cfg.source or cfg.network
    name = cfg.planner.name
    if not planner_entry(name).drives_ego:
        raise InputError(
            f"{src}: automation: planner {name!r} cannot drive an automated vehicle (SUMO "
            "drives its vehicles); use a planner that steers (eramp-nc, eramp-c, cmp, gmp), "
            "or set automation.ramp_share and automation.main_share to 0"
        )
    if auto.vtype not in types:
        raise InputError(
            f"{src}: automation.vtype: unknown vType {auto.vtype!r}; the scenario's files "
            f"define: {', '.join(sorted(types)) or 'none'}"
        )
    if auto.main_share > 0.0 and not main_road_entries(cfg, route_roots):
        raise InputError(
            f"{src}: automation.main_share: {auto.main_share:g} > 0, but no route of demand "
            f"{cfg.background.demand!r} enters the corridor on "
            f"{edge_of(cfg.road.target_lanes[0])!r} (road.target_lanes[0]'s edge): there "
            "is no main-road car to automate; set automation.main_share = 0"
        )
