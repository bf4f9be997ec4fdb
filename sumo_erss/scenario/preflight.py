"""Checks of a resolved scenario against its files, before SUMO starts.

SUMO reports a bad lane, an unknown vehicle type or a truncated route file only after the
warm-up, or crashes on a truncated network; it clamps a departure position past the
lane's end without a word. Everything here is read with sumolib and the XML parser and
reported as InputError naming the file and the field.
"""

from __future__ import annotations

import contextlib
import itertools
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_erss.errors import InputError
from sumo_erss.road.merge import read_net
from sumo_erss.scenario.automation_checks import check_automation
from sumo_erss.scenario.config import ScenarioConfig, VehicleConfig
from sumo_erss.scenario.sumo_options import check_sumo_args

#: a departure speed this much above the lane's limit is a typo, not a study
_SPEED_OVER_LIMIT = 1.5


@dataclass
class FileCache:
    """Networks and parsed XML files read once per process (a study checks many cells)."""

    nets: dict[Path, Any] = field(default_factory=dict)
    xml: dict[Path, ET.Element] = field(default_factory=dict)

    def net(self, path: Path) -> Any:
        if path not in self.nets:
            self.nets[path] = read_net(path)
        return self.nets[path]

    def tree(self, path: Path, what: str) -> ET.Element:
        if path not in self.xml:
            try:
                self.xml[path] = ET.parse(path).getroot()
            except ET.ParseError as exc:
                raise InputError(f"{path}: {what} is not well-formed XML ({exc})") from None
            except OSError as exc:
                raise InputError(f"{path}: {what} cannot be read ({exc.strerror})") from None
        return self.xml[path]


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _type_ids(roots: Iterable[ET.Element]) -> set[str]:
    ids = {"DEFAULT_VEHTYPE", "DEFAULT_PEDTYPE", "DEFAULT_BIKETYPE"}
    for root in roots:
        for el in root.iter():
            if _local(el.tag) in ("vType", "vTypeDistribution") and el.get("id"):
                ids.add(str(el.get("id")))
    return ids


def _type_max_speeds(roots: Iterable[ET.Element]) -> dict[str, float]:
    out: dict[str, float] = {}
    for root in roots:
        for el in root.iter():
            if _local(el.tag) == "vType" and el.get("id") and el.get("maxSpeed"):
                with contextlib.suppress(ValueError):
                    out[str(el.get("id"))] = float(str(el.get("maxSpeed")))
    return out


#: trips from more start edges than this are checked for connectivity by SUMO alone
_MAX_REACH_SOURCES = 200


def _check_route(net: Any, edges: list[str], where: str, file: Path) -> None:
    for e in edges:
        if not net.hasEdge(e):
            raise InputError(f"{file}: {where}: edge {e!r} is not in the network")
    for a, b in itertools.pairwise(edges):
        outgoing = {x.getID() for x in net.getEdge(a).getOutgoing()}
        if b not in outgoing:
            raise InputError(
                f"{file}: {where}: edge {b!r} does not follow {a!r} in the network "
                f"(from {a!r} one reaches: {', '.join(sorted(outgoing)) or 'nothing'})"
            )


def _check_route_file(net: Any, root: ET.Element, file: Path) -> None:
    """Every route's edges, and the from / to / via edges of every trip, flow and vehicle,
    are in the network (SUMO finds an unknown one only after it starts, and exits)."""
    reach: dict[str, set[str] | None] = {}  # start edge -> the edges one reaches from it
    for el in root.iter():
        tag = _local(el.tag)
        name = f"<{tag} id={el.get('id', '(unnamed)')!r}>"
        if tag == "route" and el.get("edges"):
            _check_route(
                net, str(el.get("edges")).split(), f"route {el.get('id', '(unnamed)')!r}", file
            )
        if tag not in ("trip", "flow", "vehicle"):
            continue
        for attr in ("from", "to", "via"):
            for e in str(el.get(attr) or "").split():
                if not net.hasEdge(e):
                    raise InputError(
                        f"{file}: {name} {attr}={e!r}: edge {e!r} is not in the network"
                    )
        _check_trip_connects(net, el, name, file, reach)


def _check_trip_connects(
    net: Any, el: ET.Element, name: str, file: Path, reach: dict[str, set[str] | None]
) -> None:
    """A trip's or flow's from -> via... -> to can be driven (SUMO's router finds no route
    otherwise and the run fails after it starts). Each start edge's reachable set is
    computed once (``reach``); past ``_MAX_REACH_SOURCES`` start edges (a random-trips file
    on a large network) the rest are left to SUMO."""
    start, end = el.get("from"), el.get("to")
    if start is None or end is None:
        return  # a vehicle with a route, or a flow given by junctions / a route
    stops = [start, *str(el.get("via") or "").split(), end]
    for a, b in itertools.pairwise(stops):
        if a == b:
            continue
        if a not in reach:
            too_many = len(reach) >= _MAX_REACH_SOURCES
            reach[a] = None if too_many else {e.getID() for e in net.getReachable(net.getEdge(a))}
        reachable = reach[a]
        if reachable is not None and b not in reachable:
            raise InputError(
                f"{file}: {name}: no route from edge {a!r} to edge {b!r} in the network "
                "(the edges exist but do not connect)"
            )


def _check_vehicle(
    cfg: ScenarioConfig, v: VehicleConfig, net: Any, types: set[str], vmax: dict[str, float]
) -> None:
    src = cfg.source or cfg.network
    where = f"vehicles.{v.id}"
    _check_route(net, list(v.route), f"{where}.route", src)
    if v.type_id not in types:
        raise InputError(
            f"{src}: {where}.type_id: no vType {v.type_id!r} in the additional or route files; "
            f"known: {', '.join(sorted(types - {'DEFAULT_PEDTYPE', 'DEFAULT_BIKETYPE'}))}"
        )
    edge = net.getEdge(v.route[0])
    lanes = edge.getLaneNumber()
    if v.lane >= lanes:
        raise InputError(
            f"{src}: {where}.lane: edge {edge.getID()!r} has lanes 0..{lanes - 1}, got {v.lane}"
        )
    lane = edge.getLane(v.lane)
    if v.pos_m > lane.getLength():
        raise InputError(
            f"{src}: {where}.pos_m: lane {lane.getID()!r} is {lane.getLength():.1f} m long, "
            f"got {v.pos_m} m"
        )
    limit = float(lane.getSpeed())
    for name in ("speed_mps", "desired_speed_mps", "max_speed_mps"):
        value = float(getattr(v, name))
        if value > _SPEED_OVER_LIMIT * limit:
            raise InputError(
                f"{src}: {where}.{name}: {value} m/s is far above lane {lane.getID()!r}'s "
                f"limit of {limit:.1f} m/s (allowed up to {_SPEED_OVER_LIMIT * limit:.1f})"
            )
        top = vmax.get(v.type_id)
        if top is not None and value > top + 1e-9:
            raise InputError(
                f"{src}: {where}.{name}: {value} m/s is above vType {v.type_id!r}'s maxSpeed "
                f"of {top} m/s"
            )
    if v.role == "obstacle" and v.swerve_at_s >= 0.0:
        fewest = min(net.getEdge(e).getLaneNumber() for e in v.route)
        if v.swerve_to_lane >= fewest:
            raise InputError(
                f"{src}: {where}.swerve_to_lane: its route has lanes 0..{fewest - 1}, "
                f"got {v.swerve_to_lane}"
            )
    if v.depart_s >= cfg.sim.duration_s:
        raise InputError(
            f"{src}: {where}.depart_s: {v.depart_s} s is not before the end of the run "
            f"(sim.duration_s = {cfg.sim.duration_s} s); the vehicle would never appear"
        )


def _lanes(net: Any, ids: tuple[str, ...], field: str, src: object) -> list[Any]:
    out = []
    for lid in ids:
        try:
            out.append(net.getLane(lid))
        except Exception:
            raise InputError(f"{src}: road.{field}: the network has no lane {lid!r}") from None
    return out


def _check_chain(lanes: list[Any], field: str, src: object) -> None:
    """Each lane leads into the next (a connection, possibly through a junction)."""
    for a, b in itertools.pairwise(lanes):
        if a.getEdge() is b.getEdge():
            raise InputError(
                f"{src}: road.{field}: {a.getID()!r} and {b.getID()!r} are on the same edge; "
                "list one lane per edge, upstream to downstream"
            )
        into = [c.getToLane().getID() for c in a.getOutgoing()]
        if b.getID() not in into:
            raise InputError(
                f"{src}: road.{field}: {a.getID()!r} does not lead into {b.getID()!r} "
                f"(it leads into {', '.join(into) or 'nothing'})"
            )


def _check_road(cfg: ScenarioConfig, net: Any) -> None:
    """The lanes exist, each list is a connected chain, and every merge lane is directly
    beside a target lane, on the same side for all (the lane the ego merges into is its
    neighbour of the next higher index or, for a merge to the right, the next lower)."""
    src = cfg.source or cfg.network
    target = _lanes(net, cfg.road.target_lanes, "target_lanes", src)
    merge = _lanes(net, cfg.road.merge_lanes, "merge_lanes", src)
    _check_chain(target, "target_lanes", src)
    _check_chain(merge, "merge_lanes", src)
    target_ids = {t.getID() for t in target}
    steps = set()
    for m in merge:
        lanes = m.getEdge().getLanes()
        beside = {
            step: lanes[m.getIndex() + step].getID()
            for step in (1, -1)
            if 0 <= m.getIndex() + step < len(lanes)
        }
        found = [step for step, lid in beside.items() if lid in target_ids]
        if not found:
            names = ", ".join(repr(x) for x in beside.values()) or "none"
            raise InputError(
                f"{src}: road.merge_lanes: {m.getID()!r} is not directly beside a target "
                f"lane (its neighbours: {names}; road.target_lanes: "
                f"{', '.join(sorted(target_ids))})"
            )
        steps.add(found[0])
    if len(steps) > 1:
        raise InputError(f"{src}: road.merge_lanes: some lie left, some right of road.target_lanes")
    step = steps.pop()
    room = [
        t.getEdge().getLaneNumber() - 1 - t.getIndex() if step == 1 else t.getIndex()
        for t in target
    ]
    if cfg.road.left_lanes > min(room):
        raise InputError(
            f"{src}: road.left_lanes: the target lanes have at most {min(room)} lane(s) "
            f"beyond them, away from the merge lane, got {cfg.road.left_lanes}"
        )


def preflight(cfg: ScenarioConfig, cache: FileCache | None = None) -> None:
    """Raise InputError for anything in ``cfg`` its files contradict."""
    cache = cache or FileCache()
    src = cfg.source or cfg.network
    net = cache.net(cfg.network)
    _check_road(cfg, net)
    try:
        check_sumo_args(cfg.sim.sumo_args)
    except ValueError as exc:
        raise InputError(f"{src}: {exc}") from None
    roots = [cache.tree(p, "additional file") for p in cfg.additional]
    route_roots = []
    for route_file in cfg.background.route_files:
        route_root = cache.tree(route_file, f"route file of demand {cfg.background.demand!r}")
        if _local(route_root.tag) != "routes":
            raise InputError(f"{route_file}: expected a <routes> file, found <{route_root.tag}>")
        _check_route_file(net, route_root, route_file)
        route_roots.append(route_root)
    types = _type_ids([*roots, *route_roots])
    vmax = _type_max_speeds([*roots, *route_roots])
    check_automation(cfg, types, route_roots)
    for v in cfg.vehicles:
        _check_vehicle(cfg, v, net, types, vmax)
    known = {v.id for v in cfg.vehicles}
    unknown = sorted(set(cfg.v2v.non_responsive) - known)
    if unknown:
        raise InputError(
            f"{src}: v2v.non_responsive: no vehicle {unknown[0]!r}; vehicles: "
            f"{', '.join(sorted(known))}"
        )
