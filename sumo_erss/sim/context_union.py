"""Every observer's context from one context subscription (docs/performance.md).

Each vehicle we control sees the vehicles within its radius: the ego 250 m, each
connected vehicle 150 m. One SUMO context subscription per observer makes SUMO search,
read and hand over the same vehicles several times a step. Instead the backend keeps a
single context subscription on one observer, the *hub*, with a radius that covers every
observer's circle, and cuts each observer's context out of it here.

The result is what the observers' own subscriptions would have given, in the same
order. SUMO puts a vehicle in a vehicle's context when it is on a lane whose bounding
box (the lane shape's, grown by 3 m) meets the circle's, and ``distanceTo(centre,
position) <= radius``: the 3-D distance between the two front-bumper positions
(``PositionVector::distance2D`` of a one-point shape). The same operations in the same
order are done here on the same doubles. A vehicle within an observer's radius is
within the hub's, as long as :func:`needed_radius_m` is covered, and it is then in the
hub's result, provided its position lies within those 3 m of its lane's shape (every
vehicle SUMO drives does; the ego, moved by moveToXY, stays within half a lane and a
car's width of the lane it is put on). Each context is ordered by id, as SUMO's are.
The union takes the observers in the order they were observed, and each vehicle where
it first appears.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TypeVar

T = TypeVar("T")
Position3 = tuple[float, float, float]


def distance_m(a: Position3, b: Position3) -> float:
    """SUMO's ``Position::distanceTo``: ``sqrt(dx * dx + dy * dy + dz * dz)``, m (plain
    floats: the same roundings as SUMO's doubles)."""
    dx, dy, dz = a[0] - b[0], a[1] - b[1], a[2] - b[2]
    return math.sqrt(dx * dx + dy * dy + dz * dz)


def needed_radius_m(
    hub: Position3, observers: Mapping[str, float], centres: Mapping[str, Position3]
) -> float:
    """The smallest radius around ``hub`` whose circle holds every observer's (those in
    ``centres``; an observer's radius in ``observers``), m."""
    return max(
        (distance_m(hub, c) + observers[v] for v, c in centres.items() if v in observers),
        default=0.0,
    )


def union_of_contexts(
    found: Mapping[str, T],
    positions: Mapping[str, Position3],
    observers: Mapping[str, float],
    centres: Mapping[str, Position3],
) -> dict[str, T]:
    """What ``found`` (the hub's context, ordered by id; each vehicle's ``positions``)
    holds of every observer's context, merged in the observers' order: for each observer
    with a known centre, the vehicles within its radius (``observers``)."""
    out: dict[str, T] = {}
    items = list(positions.items())
    for vid, radius in observers.items():
        centre = centres.get(vid)
        if centre is None:
            continue
        cx, cy, cz = centre
        for other, (x, y, z) in items:
            if other in out:
                continue  # (already in, where an earlier observer put it)
            dx, dy, dz = cx - x, cy - y, cz - z
            if math.sqrt(dx * dx + dy * dy + dz * dz) <= radius:
                out[other] = found[other]
    return out
