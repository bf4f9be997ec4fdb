"""Merge-zone geometry of a SUMO network, read with sumolib (no simulation needed).

A merge zone is described by the chain of lanes of the *target* lane (the
main-road lane the ego merges into) and the chain of the *merge* lane (the
acceleration lane, ending in a lane drop). Lane coordinates (s, d) are taken
along the target lane's centreline: d = 0 is the target lane centre, the merge
lane lies at d < 0 (to the right; for a merge to the right - left-hand traffic, a
left-side ramp - the reference line is mirrored, d positive to the right, so the merge
lane again lies at d < 0 and the planner sees a merge to the left).
"""

from __future__ import annotations

import functools
import gzip
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import sumolib
from numpy.typing import ArrayLike, NDArray

from sumo_erss.errors import InputError
from sumo_erss.road.frenet import ReferenceLine

#: Lane indices by role (``MergeGeometry.lane_index``): the lane the ego merges from (the
#: acceleration lane, or the lane an obstacle blocks) and the lane it merges into.
MERGE_LANE = -1
TARGET_LANE = 0

#: A merge is done once the vehicle is this close to the target-lane centre ...
MERGE_DONE_D_M = 0.2
#: ... and its heading this close to the lane's (the planners and the KPIs share both).
MERGE_DONE_HEADING_RAD = math.radians(1.0)


def merge_done(d_m: ArrayLike, heading_error_rad: ArrayLike) -> NDArray[np.bool_]:
    """The one "merge done" test: centred on the target lane (d from its centre) and
    aligned with it (element-wise for arrays)."""
    return (np.abs(d_m) < MERGE_DONE_D_M) & (np.abs(heading_error_rad) < MERGE_DONE_HEADING_RAD)


def is_merged(d_m: float, heading_error_rad: float) -> bool:
    """:func:`merge_done` for one vehicle."""
    return abs(d_m) < MERGE_DONE_D_M and abs(heading_error_rad) < MERGE_DONE_HEADING_RAD


@dataclass(frozen=True, eq=False)
class MergeGeometry:
    """Where the merge happens, in lane coordinates of the target lane (m, m/s)."""

    reference: ReferenceLine
    lane_width_m: float
    merge_lane_d_m: float
    merge_start_s_m: float
    merge_end_s_m: float
    speed_limit_mps: float
    road_low_d_m: float
    road_high_d_m: float
    target_lanes: tuple[str, ...]
    merge_lanes: tuple[str, ...]
    #: the merge corridor: the edges of both lane chains and the edges feeding them, and
    #: the junctions they meet at (internal lanes there belong to the corridor too).
    #: Empty: every vehicle counts (a geometry built without a network)
    corridor_edges: frozenset[str] = frozenset()
    corridor_nodes: frozenset[str] = frozenset()

    def on_corridor(self, lane_id: str) -> bool:
        """A vehicle on ``lane_id`` is on the merge road (not on a bridge over it or a
        parallel road): a corridor edge's lane, or an internal lane of a corridor junction."""
        if not self.corridor_edges:
            return True
        if lane_id.startswith(":"):
            return lane_id[1:].rsplit("_", 2)[0] in self.corridor_nodes
        return edge_of(lane_id) in self.corridor_edges

    @property
    def marking_d_m(self) -> float:
        """Lateral position of the marking between merge lane and target lane, m."""
        return 0.5 * self.merge_lane_d_m

    def lane_index(self, d_m: float) -> int:
        """Lane index relative to the target lane (0), merge lane = -1, next left = +1."""
        return math.floor(d_m / self.lane_width_m + 0.5)


class CorridorLanes:
    """:meth:`MergeGeometry.on_corridor` by lane id, remembered: a run meets a few dozen
    lane ids, and every part of each step asks about every vehicle's."""

    def __init__(self, geometry: MergeGeometry) -> None:
        self._of = geometry.on_corridor
        self._known: dict[str, bool] = {}

    def __call__(self, lane_id: str) -> bool:
        known = self._known.get(lane_id)
        if known is None:
            known = self._known[lane_id] = self._of(lane_id)
        return known


def edge_of(lane_id: str) -> str:
    """The edge id of a (non-internal) lane id."""
    return lane_id.rsplit("_", 1)[0]


def lane_edges(lanes: Sequence[str]) -> tuple[str, ...]:
    """The edges a chain of lanes runs along, in order, each once."""
    out: list[str] = []
    for lane in lanes:
        edge = edge_of(lane)
        if not out or out[-1] != edge:
            out.append(edge)
    return tuple(out)


def read_net(net_file: Path) -> object:
    """The network, read with sumolib (InputError naming the file if it cannot be). The
    last few networks read are kept (a zone scenario, its preflight and the geometry all
    read the same file); a file changed on disk is read again."""
    net_file = Path(net_file)
    if not net_file.is_file():
        raise InputError(f"{net_file}: network file not found")
    stat = net_file.stat()
    return _read_net(str(net_file.resolve()), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=4)
def _read_net(path: str, mtime_ns: int, size: int) -> object:
    _check_net_root(path)
    try:
        return sumolib.net.readNet(path, withInternal=False)
    except Exception as exc:  # sumolib raises xml.sax / ValueError / IndexError variants
        raise InputError(f"{path}: not a readable SUMO network ({exc})") from exc


def _check_net_root(path: str) -> None:
    """InputError unless the file's root element is SUMO's ``<net>`` (sumolib reads a route
    or additional file as an empty network without a word)."""
    try:
        with gzip.open(path) if path.endswith(".gz") else open(path, "rb") as f:
            first = next(ET.iterparse(f, events=("start",)), None)
    except (ET.ParseError, OSError, EOFError) as exc:
        raise InputError(f"{path}: not a readable SUMO network (malformed XML: {exc})") from None
    root = "nothing" if first is None else first[1].tag.rsplit("}", 1)[-1]
    if root != "net":
        raise InputError(
            f"{path}: not a SUMO network (its root element is <{root}>, a .net.xml has <net>)"
        )


def _lane(net: object, net_file: Path, lane_id: str, field: str) -> object:
    try:
        return net.getLane(lane_id)  # type: ignore[attr-defined]
    except Exception:
        raise InputError(
            f"{net_file}: road.{field} names lane {lane_id!r}, which the network lacks"
        ) from None


def _chain(
    net: object, net_file: Path, lane_ids: Sequence[str], field: str, join: bool = True
) -> tuple[list[tuple[float, float]], list[float], list[float]]:
    """The shape points of a chain of lanes (``join``: a point shared by two consecutive
    lanes once), with each lane's width and speed limit."""
    pts: list[tuple[float, float]] = []
    widths, speeds = [], []
    for lid in lane_ids:
        ln = _lane(net, net_file, lid, field)
        shape = [(float(x), float(y)) for x, y in ln.getShape()]  # type: ignore[attr-defined]
        if join and pts and np.hypot(pts[-1][0] - shape[0][0], pts[-1][1] - shape[0][1]) < 1e-6:
            shape = shape[1:]
        pts.extend(shape)
        widths.append(float(ln.getWidth()))  # type: ignore[attr-defined]
        speeds.append(float(ln.getSpeed()))  # type: ignore[attr-defined]
    return pts, widths, speeds


def merge_geometry(
    net_file: Path,
    target_lanes: Sequence[str],
    merge_lanes: Sequence[str],
    left_lanes: int = 1,
) -> MergeGeometry:
    """Build the :class:`MergeGeometry` from lane ids of ``net_file``.

    Args:
        net_file: the ``.net.xml``.
        target_lanes: lane ids of the target lane, upstream to downstream.
        merge_lanes: lane ids of the acceleration lane, upstream to downstream
            (the last one ends in the lane drop).
        left_lanes: main-road lanes beyond the target lane, on the side away from the
            merge lane (road boundary).
    """
    net = read_net(net_file)
    if not target_lanes or not merge_lanes:
        raise InputError(f"{net_file}: road.target_lanes and road.merge_lanes must be non-empty")

    pts, widths, speeds = _chain(net, net_file, target_lanes, "target_lanes")
    ref = ReferenceLine.from_points(np.asarray(pts), spacing_m=1.0)
    m_arr = np.asarray(_chain(net, net_file, merge_lanes, "merge_lanes", join=False)[0])
    s_m, d_m = ref.to_frenet(m_arr[:, 0], m_arr[:, 1])
    width = float(np.mean(widths))
    merge_d = float(np.median(d_m))
    if merge_d > 0.0:  # a merge to the right: the mirrored line reads it as one to the left
        ref = ReferenceLine.from_points(np.asarray(pts), spacing_m=1.0, side=-1.0)
        s_m, d_m = ref.to_frenet(m_arr[:, 0], m_arr[:, 1])
        merge_d = float(np.median(d_m))
    if merge_d >= 0.0:
        raise InputError(
            f"{net_file}: road.merge_lanes must lie beside road.target_lanes "
            f"(found mean offset {merge_d:+.2f} m)"
        )
    edges, nodes = _corridor(net, (*target_lanes, *merge_lanes))
    return MergeGeometry(
        reference=ref,
        lane_width_m=width,
        merge_lane_d_m=merge_d,
        merge_start_s_m=float(np.min(s_m)),
        merge_end_s_m=float(np.max(s_m)),
        speed_limit_mps=float(min(speeds)),
        road_low_d_m=merge_d - 0.5 * width,
        road_high_d_m=(left_lanes + 0.5) * width,
        target_lanes=tuple(target_lanes),
        merge_lanes=tuple(merge_lanes),
        corridor_edges=edges,
        corridor_nodes=nodes,
    )


def _corridor(net: object, lane_ids: Sequence[str]) -> tuple[frozenset[str], frozenset[str]]:
    """The edges of the lanes, the edges that feed the first ones (the ramp, the main road
    upstream), and every junction at their ends."""
    edges: set[Any] = set()
    for lid in lane_ids:
        edges.add(_lane(net, Path("network"), lid, "lanes").getEdge())  # type: ignore[attr-defined]
    feeders = {p for e in edges for p in e.getIncoming()}  # type: ignore[attr-defined]
    corridor = edges | feeders
    nodes = {n.getID() for e in corridor for n in (e.getFromNode(), e.getToNode())}
    return frozenset(e.getID() for e in corridor), frozenset(nodes)


def fill_time_s(net_file: Path, lanes: Sequence[str]) -> float:
    """Time a car at the speed limit needs to drive the chain of ``lanes`` (s): how long
    background traffic inserted at the upstream end takes to fill the road."""
    net = read_net(net_file)
    total = 0.0
    for lid in lanes:
        try:
            ln = net.getLane(lid)  # type: ignore[attr-defined]
        except Exception:
            raise InputError(
                f"{net_file}: road.target_lanes names lane {lid!r}, which the network lacks"
            ) from None
        total += float(ln.getLength()) / max(float(ln.getSpeed()), 1.0)
    return total


#: the throughput section lies this far past the end of the acceleration lane, m
THROUGHPUT_AFTER_M = 20.0


def throughput_section(net_file: Path, geometry: MergeGeometry) -> tuple[tuple[str, float], ...]:
    """Where to count the traffic through the merge: ``(lane id, position)`` on every lane
    of the main-road edge that carries the target lane :data:`THROUGHPUT_AFTER_M` past the
    acceleration lane's end (the chain's last lane end if it is shorter)."""
    net = read_net(net_file)
    want = geometry.merge_end_s_m + THROUGHPUT_AFTER_M
    lanes = [_lane(net, net_file, lid, "target_lanes") for lid in geometry.target_lanes]
    for i, ln in enumerate(lanes):
        shape = np.array(ln.getShape(), dtype=np.float64)  # type: ignore[attr-defined]
        shape_m = float(np.sum(np.hypot(*np.diff(shape, axis=0).T)))
        # where the lane starts on the reference line (junctions lie between the lanes)
        s0 = float(geometry.reference.to_frenet(shape[0, 0], shape[0, 1])[0])
        length = float(ln.getLength())  # type: ignore[attr-defined]
        if want <= s0 + shape_m or i == len(lanes) - 1:
            frac = min(max((want - s0) / max(shape_m, 1e-6), 0.0), 1.0)
            pos = min(frac * length, max(length - 0.5, 0.0))
            edge = ln.getEdge()  # type: ignore[attr-defined]
            return tuple(
                (str(other.getID()), min(pos, max(float(other.getLength()) - 0.5, 0.0)))
                for other in edge.getLanes()
                if other.allows("passenger")
            )
    return ()
