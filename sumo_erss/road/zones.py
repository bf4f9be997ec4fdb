"""Merge zones of any SUMO network, found with sumolib.

A merge zone is a lane that ends while a neighbour continues: an on-ramp's acceleration
lane (fed by a ramp edge), a lane drop of the main carriageway, or a zipper drop (the
lane leads only where its neighbour leads, into an edge of fewer lanes). For each zone
the acceleration lane is followed upstream (while it runs alongside the main road) and
the target lane - the ending lane's neighbour - upstream and downstream along its
connections, so curved OSM geometry and junctions in between do not matter.

Zones are found on either side of the road: the ending lane's neighbour of the next
higher index (the left one in right-hand traffic) or of the next lower. A merge to the
right (left-hand traffic, a left-side ramp) gets a mirrored reference line
(``road/merge.py``), so the planner sees every merge as one to the left. A zone whose
geometry cannot be built is listed with :attr:`MergeZone.not_supported`, the reason a
run refuses it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np

from sumo_erss.errors import InputError
from sumo_erss.road.merge import lane_edges, merge_geometry, read_net

#: how far the target lane is followed up- and downstream of the acceleration lane, m
_TARGET_REACH_M = 400.0


class ZoneKind(StrEnum):
    ON_RAMP = "on_ramp"  # an acceleration lane fed by a ramp edge
    LANE_DROP = "lane_drop"  # a lane of the carriageway ends
    ZIPPER = "zipper"  # two lanes lead into one (a zipper junction): the outer one ends


@dataclass(frozen=True)
class MergeZone:
    """One merge zone: its lanes (upstream to downstream) and what a user needs to know."""

    id: str
    kind: ZoneKind
    merge_lanes: tuple[str, ...]  # the acceleration (ending) lane chain
    target_lanes: tuple[str, ...]  # the lane the ego merges into
    left_lanes: int  # lanes left of the target lane where the merge lane ends
    ramp_edge: str | None  # the edge feeding the acceleration lane (on-ramps)
    ramp_lane: int  # the index of the ramp lane (or, for a lane drop, of the merge lane)
    # that leads into the acceleration lane: where the ego and the ramp traffic start
    merge_length_m: float  # length of the acceleration lane chain
    speed_limit_mps: float  # of the target lane, alongside the acceleration lane
    ramp_speed_mps: float  # of the ramp edge (or of the acceleration lane)
    lane_width_m: float
    max_curvature_1pm: float  # of the target lane along the zone
    #: why a run cannot use this zone (None: it can); net inspect lists it, run refuses it
    not_supported: str | None = None

    @property
    def ego_route(self) -> tuple[str, ...]:
        """Edges an ego merging here drives: the ramp, the acceleration lane's edges, then
        the target lane's edges downstream of them."""
        merge_edges = lane_edges(self.merge_lanes)
        tail = lane_edges(self.target_lanes)
        after = tail[tail.index(merge_edges[-1]) + 1 :] if merge_edges[-1] in tail else ()
        head = (self.ramp_edge,) if self.ramp_edge else ()
        return (*head, *merge_edges, *after)


#: the acceleration lane is followed upstream at most this far, m
_MERGE_REACH_M = 1500.0


def _onward(lane: Any) -> list[Any]:
    """The connections that lead on along the road (a U-turn does not)."""
    return [c for c in lane.getOutgoing() if c.getDirection() != "t"]


def _continues(lane: Any) -> bool:
    return bool(_onward(lane))


#: the neighbour of a lane toward the higher lane index (+1: left in right-hand traffic)
#: or the lower (-1)
_UP, _DOWN = 1, -1


def _beside(lane: Any, step: int = _UP) -> Any | None:
    lanes = lane.getEdge().getLanes()
    i = lane.getIndex() + step
    return lanes[i] if 0 <= i < len(lanes) else None


def _is_drivable(lane: Any) -> bool:
    return bool(lane.allows("passenger"))


def _into(lane: Any) -> set[Any]:
    return {c.getToLane() for c in _onward(lane)}


def _ends_beside(lane: Any, other: Any) -> bool:
    """``lane`` ends beside ``other``, which goes on: it has no way on, or (a zipper) it
    leads only where ``other`` leads, into an edge of fewer lanes."""
    if not _is_drivable(lane) or not _is_drivable(other) or not _continues(other):
        return False
    into = _into(lane)
    if not into:
        return True
    fewer = all(t.getEdge().getLaneNumber() < lane.getEdge().getLaneNumber() for t in into)
    return fewer and into <= _into(other)


def find_merge_zones(net: Any) -> list[MergeZone]:
    """Every merge zone of a sumolib network (read with ``withInternal=False``)."""
    zones = []
    for edge in net.getEdges():
        if edge.getFunction() == "internal":
            continue
        for lane in edge.getLanes():
            up, down = _beside(lane, _UP), _beside(lane, _DOWN)
            if up is not None and _ends_beside(lane, up):
                zones.append(_zone(lane, _UP))
            elif down is not None and _ends_beside(lane, down):
                if lane.getOutgoing() and not _continues(lane):
                    continue  # a lane that only turns round (a U-turn lane), no merge
                if _continues(lane) and _ends_beside(down, lane):
                    continue  # a zipper: the lower lane ends (found above)
                zones.append(_zone(lane, _DOWN))
    return sorted(zones, key=lambda z: z.id)


def _zone(end_lane: Any, step: int) -> MergeZone:
    merge, ramp = _acceleration_chain(end_lane, step)
    core = [_beside(m, step) for m in merge]
    target = _extend_target([c for c in core if c is not None], ramp)
    length = float(sum(m.getLength() for m in merge))
    shape = np.array([p for lane in target for p in lane.getShape()], dtype=float)
    ramp_speed = ramp.getSpeed() if ramp is not None else merge[0].getSpeed()
    kind = ZoneKind.ON_RAMP if ramp is not None else ZoneKind.LANE_DROP
    if ramp is None and _continues(end_lane):
        kind = ZoneKind.ZIPPER
    return MergeZone(
        id=end_lane.getID(),
        kind=kind,
        merge_lanes=tuple(m.getID() for m in merge),
        target_lanes=tuple(t.getID() for t in target),
        left_lanes=min(_beyond(t, step) for t in (_beside(end_lane, step), *target)),
        ramp_edge=ramp.getID() if ramp is not None else None,
        ramp_lane=_feeding_lane(merge[0], ramp, step),
        merge_length_m=length,
        speed_limit_mps=float(min(c.getSpeed() for c in core if c is not None)),
        ramp_speed_mps=float(ramp_speed),
        lane_width_m=float(np.mean([m.getWidth() for m in merge])),
        max_curvature_1pm=_max_curvature(shape),
    )


def _beyond(lane: Any, step: int) -> int:
    """How many lanes ``lane``'s edge has beyond it, away from the merge lane (``step``:
    the side the merge lane's target lies on)."""
    return int(
        lane.getEdge().getLaneNumber() - 1 - lane.getIndex() if step == _UP else lane.getIndex()
    )


def _acceleration_chain(end_lane: Any, step: int = _UP) -> tuple[list[Any], Any | None]:
    """The ending lane and its predecessors that run alongside the main road, upstream
    first; and the edge feeding the first of them (None: the lane starts with the road)."""
    chain = [end_lane]
    while sum(lane.getLength() for lane in chain) < _MERGE_REACH_M:
        first = chain[0]
        preds = [p for p in first.getIncoming() if p not in chain]
        alongside = [p for p in preds if _feeds_beside(p, first, step)]
        if len(alongside) != 1:
            break
        chain.insert(0, alongside[0])
    first = chain[0]
    feeders = [p for p in first.getIncoming() if not _feeds_beside(p, first, step)]
    feeder_edges = {p.getEdge() for p in feeders}  # a ramp of two lanes is one edge
    ramp = feeder_edges.pop() if len(feeder_edges) == 1 else None
    beside = _beside(first, step)
    if ramp is not None and beside is not None:
        main_preds = {p.getEdge().getID() for p in beside.getIncoming()}
        if ramp.getID() in main_preds:
            ramp = None  # the lane widens out of the main road: a lane drop, no ramp
    return chain, ramp


def _feeding_lane(first: Any, ramp: Any | None, step: int = _UP) -> int:
    """The index of the lane the ego starts in: the ramp's lane that leads into the first
    acceleration lane (the outermost such), or the first acceleration lane's own."""
    if ramp is None:
        return int(first.getIndex())
    into = [p.getIndex() for p in first.getIncoming() if p.getEdge() is ramp and _is_drivable(p)]
    if not into:
        return int(first.getIndex())
    return int(min(into) if step == _UP else max(into))


def _feeds_beside(pred: Any, lane: Any, step: int = _UP) -> bool:
    """``pred``'s neighbour (on the ``step`` side) leads into ``lane``'s (both run on)."""
    pl, ll = _beside(pred, step), _beside(lane, step)
    return pl is not None and ll is not None and any(c.getToLane() is ll for c in _onward(pl))


def _extend_target(core: list[Any], ramp: Any | None) -> list[Any]:
    """The target lane beside the acceleration lane, followed along its connections for
    ``_TARGET_REACH_M`` up- and downstream while the way is unique (not from the ramp)."""
    lanes = list(core)
    reach = 0.0
    while reach < _TARGET_REACH_M:
        preds = [p for p in lanes[0].getIncoming() if ramp is None or p.getEdge() is not ramp]
        if len(preds) != 1 or preds[0] in lanes:
            break
        lanes.insert(0, preds[0])
        reach += preds[0].getLength()
    reach = 0.0
    while reach < _TARGET_REACH_M:
        succs = [c.getToLane() for c in _onward(lanes[-1])]
        if len(succs) != 1 or succs[0] in lanes:
            break
        lanes.append(succs[0])
        reach += succs[0].getLength()
    return lanes


def _max_curvature(shape: np.ndarray) -> float:
    """Largest curvature of a polyline (circle through three consecutive points), 1/m."""
    if len(shape) < 3:
        return 0.0
    a, b, c = shape[:-2], shape[1:-1], shape[2:]
    ab = np.linalg.norm(b - a, axis=1)
    bc = np.linalg.norm(c - b, axis=1)
    ca = np.linalg.norm(a - c, axis=1)
    cross = np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.where(ab * bc * ca > 1e-9, 2.0 * cross / (ab * bc * ca), 0.0)
    return float(np.max(k)) if k.size else 0.0


def zones_of(net_file: Path) -> list[MergeZone]:
    """The merge zones of ``net_file`` (InputError if it cannot be read), each with the
    reason a run would refuse it, if any (:attr:`MergeZone.not_supported`: what building
    its merge geometry reports), so that what is listed and what runs agree."""
    return [_checked(net_file, z) for z in find_merge_zones(read_net(net_file))]


def _checked(net_file: Path, zone: MergeZone) -> MergeZone:
    try:
        merge_geometry(net_file, zone.target_lanes, zone.merge_lanes, zone.left_lanes)
    except InputError as exc:
        reason = str(exc).removeprefix(f"{net_file}: ")
        return dataclasses.replace(zone, not_supported=reason)
    return zone
