"""Scene queries over perceived vehicles, as HighwayEnv's ``road.neighbour_vehicles``:
the vehicle ahead and behind in a lane, and the vehicles of a lane in order.

Lanes are :class:`~sumo_erss.road.merge.MergeGeometry` lane indices (``MERGE_LANE`` = -1,
``TARGET_LANE`` = 0). "Ahead" is strictly further along s; "behind" includes level.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol, TypeVar


class _OnLane(Protocol):
    @property
    def s_m(self) -> float: ...

    @property
    def lane(self) -> int: ...


V = TypeVar("V", bound=_OnLane)


def front_in_lane(vehicles: Iterable[V], lane: int, s_m: float) -> V | None:
    """The nearest vehicle strictly ahead of ``s_m`` in ``lane`` (None: none)."""
    ahead = [o for o in vehicles if o.lane == lane and o.s_m > s_m]
    return min(ahead, key=lambda o: o.s_m) if ahead else None


def rear_in_lane(vehicles: Iterable[V], lane: int, s_m: float) -> V | None:
    """The nearest vehicle at or behind ``s_m`` in ``lane`` (None: none)."""
    behind = [o for o in vehicles if o.lane == lane and o.s_m <= s_m]
    return max(behind, key=lambda o: o.s_m) if behind else None


def neighbour_vehicles(vehicles: Iterable[V], lane: int, s_m: float) -> tuple[V | None, V | None]:
    """(front, rear) of a position in ``lane``, in one call."""
    same = [o for o in vehicles if o.lane == lane]
    return front_in_lane(same, lane, s_m), rear_in_lane(same, lane, s_m)


def lane_vehicles(vehicles: Iterable[V], lane: int) -> list[V]:
    """The vehicles in ``lane``, rear to front."""
    return sorted((o for o in vehicles if o.lane == lane), key=lambda o: o.s_m)
