"""What a merge zone of a network fills into a scenario: the zone itself (:func:`pick_zone`),
the ego's start on its ramp (:func:`ego_start`), the warm-up that lets background traffic
reach the merge (:func:`default_warmup_s`), and the lanes and ego of a scenario file with
``[road] zone = "auto"`` (:func:`fill_from_zone`).

Both the TOML loader (``load.py``) and the scenario built from a bare network
(``zone_scenario.py``) use these, so neither imports the other.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from sumo_erss.errors import InputError
from sumo_erss.road.merge import fill_time_s, read_net
from sumo_erss.road.zones import MergeZone, ZoneKind, zones_of
from sumo_erss.scenario.catalogue import data_dir
from sumo_erss.scenario.config import RoadConfig

#: the ego starts this far before the acceleration lane on the ramp, m
_RAMP_START_M = 50.0
#: the ego's speed never starts above this, m/s (a ramp rated for motorway speed)
_START_SPEED_MAX_MPS = 25.0


def pick_zone(net_file: Path, zone: str | None) -> MergeZone:
    """The zone called ``zone`` (None or "auto": the longest on-ramp, else the longest zone,
    the planner supports) of a network; InputError with the reason for a zone it does not
    support (:attr:`MergeZone.not_supported`)."""
    zones = zones_of(net_file)
    if not zones:
        raise InputError(
            f"{net_file}: no merge zone (a lane that ends while its left neighbour goes on); "
            "give road.target_lanes and road.merge_lanes in a scenario file"
        )
    if zone in (None, "auto"):
        usable = [z for z in zones if z.not_supported is None]
        if not usable:
            raise InputError(
                f"{net_file}: no merge zone the planner supports; zone {zones[0].id!r}: "
                f"not supported: {zones[0].not_supported}"
            )
        return max(usable, key=lambda z: (z.kind == ZoneKind.ON_RAMP, z.merge_length_m))
    by_id = {z.id: z for z in zones}
    if zone not in by_id:
        raise InputError(
            f"--zone: {zone!r} is not a merge zone of {net_file}; zones: {', '.join(by_id)}"
        )
    if by_id[zone].not_supported:
        raise InputError(
            f"--zone: zone {zone!r} of {net_file}: not supported: {by_id[zone].not_supported}"
        )
    return by_id[zone]


def ego_start(net_file: Path, zone: MergeZone) -> tuple[str, float, float]:
    """(first edge, position on it, speed) of the ego for ``zone``."""
    net = read_net(net_file)
    route = zone.ego_route
    first = net.getEdge(route[0])  # type: ignore[attr-defined]
    length = float(first.getLength())
    on_ramp = zone.ramp_edge is not None
    pos = max(length - _RAMP_START_M, 0.0) if on_ramp else min(5.0, 0.5 * length)
    speed = min(zone.ramp_speed_mps, _START_SPEED_MAX_MPS)
    return route[0], pos, speed


def default_warmup_s(network: Path, road: RoadConfig) -> float:
    """The warm-up of a scenario with background traffic that sets none: the time a car at
    the speed limit needs to drive the whole target-lane chain, rounded up to 10 s, so the
    traffic has reached the merge before the ego enters (without it, every demand level
    gives the same run: the ego merges before the first background car arrives)."""
    return 10.0 * math.ceil(fill_time_s(network, road.target_lanes) / 10.0)


def fill_from_zone(data: dict[str, Any], net: Path, zone_id: str) -> dict[str, Any]:
    """A scenario file's table ``data`` with ``[road] zone = zone_id`` of network ``net``:
    the lanes from the zone where the file gives none, and an ego starting on its ramp
    where no vehicle has the ego role (or the ego has no route)."""
    zone = pick_zone(net, None if zone_id == "auto" else zone_id)
    road = {
        "target_lanes": list(zone.target_lanes),
        "merge_lanes": list(zone.merge_lanes),
        "left_lanes": zone.left_lanes,
        **data["road"],
    }
    vehicles = [dict(v) for v in data.get("vehicles", []) if isinstance(v, dict)]
    egos = [v for v in vehicles if v.get("role") == "ego"]
    _, pos, speed = ego_start(net, zone)
    start = {
        "route": list(zone.ego_route),
        "lane": zone.ramp_lane,
        "pos_m": pos,
        "speed_mps": speed,
    }
    if not egos:
        vehicles.insert(0, {"id": "ego", "role": "ego", "type_id": "ego_car", **start})
    elif "route" not in egos[0]:
        egos[0].update({k: v for k, v in start.items() if k not in egos[0]})
    out = {**data, "road": road, "vehicles": vehicles}
    if "additional" not in data:  # the package's vehicle types (ego_car, bg_car, ...)
        out["additional"] = [str(data_dir("routes") / "vtypes.add.xml")]
    if "background" not in data:
        out["background"] = {"routes": {"none": str(data_dir("routes") / "empty.rou.xml")}}
    return out
