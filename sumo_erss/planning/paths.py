"""Lateral paths d(s) in lane coordinates that the tracker follows (m, along the reference line)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from sumo_erss.planning.sigmoid import Sigmoid


class LateralPath(Protocol):
    """A lateral offset d(s) (m) with its first two derivatives in s."""

    def d(self, s: float) -> float: ...
    def dd_ds(self, s: float) -> float: ...
    def d2d_ds2(self, s: float) -> float: ...


@dataclass(frozen=True, slots=True)
class LaneKeepPath:
    """Constant offset: keep the lane whose centre is at ``d_m``."""

    d_m: float

    def d(self, s: float) -> float:
        return self.d_m

    def dd_ds(self, s: float) -> float:
        return 0.0

    def d2d_ds2(self, s: float) -> float:
        return 0.0


@dataclass(frozen=True, slots=True)
class HeadingPath:
    """A straight line through (``s0_m``, ``d0_m``) with slope ``slope`` (dd/ds): the
    direction a potential-field planner's descent points in (planning/cmp.py)."""

    s0_m: float
    d0_m: float
    slope: float

    def d(self, s: float) -> float:
        return self.d0_m + self.slope * (s - self.s0_m)

    def dd_ds(self, s: float) -> float:
        return self.slope

    def d2d_ds2(self, s: float) -> float:
        return 0.0


@dataclass(frozen=True, slots=True)
class SigmoidPath:
    """A sigmoid lane change d(s) = f_sig(s)."""

    sigmoid: Sigmoid

    def d(self, s: float) -> float:
        return float(self.sigmoid.lateral(s))

    def dd_ds(self, s: float) -> float:
        return float(self.sigmoid.slope(s))

    def d2d_ds2(self, s: float) -> float:
        return float(self.sigmoid.second(s))

    @property
    def target_d_m(self) -> float:
        return self.sigmoid.bias_m + self.sigmoid.width_m
