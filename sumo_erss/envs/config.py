"""The environment's options: action type, shield, observation and reward (docs/gym.md).

Plain frozen dataclasses, checked in ``__post_init__`` so that a bad option is a
``ValueError`` naming the option and its allowed values before SUMO starts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum


class ActionType(StrEnum):
    """``continuous``: acceleration and a lateral target; ``meta``: five discrete actions."""

    CONTINUOUS = "continuous"
    META = "meta"


class ShieldType(StrEnum):
    """``none``: the action is applied as given; ``erss``: checked by the eRSS shield."""

    NONE = "none"
    ERSS = "erss"


class MetaAction:
    """The indices of the ``meta`` action space (highway-env's names where they exist)."""

    KEEP_LANE = 0  # back to the centre of the lane the ego is in (ends a change)
    CHANGE_LEFT = 1  # a sigmoid change to the lane left of the one the ego is in
    FASTER = 2  # the target speed up by EnvConfig.speed_step_mps
    SLOWER = 3  # ... down by it
    IDLE = 4  # keep the current target lane and speed
    NAMES = ("keep_lane", "change_left", "faster", "slower", "idle")


def _choice(name: str, value: object, kind: type[StrEnum]) -> None:
    allowed = ", ".join(repr(str(v)) for v in kind)
    if not isinstance(value, str) or value not in tuple(kind):
        raise ValueError(f"{name}: must be one of {allowed}, got {value!r}")


def _positive(name: str, value: object, unit: str) -> None:
    ok = isinstance(value, int | float) and not isinstance(value, bool)
    if not ok or not math.isfinite(float(value)) or float(value) <= 0.0:  # type: ignore[arg-type]
        raise ValueError(f"{name}: must be a number > 0 {unit}, got {value!r}")


@dataclass(frozen=True)
class RewardConfig:
    """The reward's terms and their weights (docs/gym.md, "Reward").

    Per step: ``progress * ds / v_ref`` (distance along the road, normalised by the
    scenario's desired speed times the step), ``merged`` once when the merge completes,
    ``- jerk * |j| / 10`` and ``- lat_accel * |a_lat| / 3`` (comfort, m/s^3 and m/s^2
    scaled to about 1), ``- collision`` once on a collision, ``- rss_danger * cost`` for
    every second the ego was RSS-responsible in the step.
    """

    progress: float = 1.0
    merged: float = 10.0
    jerk: float = 0.05
    lat_accel: float = 0.05
    collision: float = 20.0
    rss_danger: float = 5.0

    def __post_init__(self) -> None:
        for name in ("progress", "merged", "jerk", "lat_accel", "collision", "rss_danger"):
            value = getattr(self, name)
            ok = isinstance(value, int | float) and not isinstance(value, bool)
            if not ok or not math.isfinite(float(value)) or float(value) < 0.0:
                raise ValueError(f"reward.{name}: must be a weight >= 0, got {value!r}")


@dataclass(frozen=True)
class EnvConfig:
    """What the environment is, beyond the scenario.

    ``vehicles_count``: rows of the observation (the ego first); ``policy_period_s``: the
    time one action holds (None: the scenario's control period; else a multiple of it);
    ``speed_step_mps``: the meta actions' speed change.
    """

    action: ActionType = ActionType.CONTINUOUS
    shield: ShieldType = ShieldType.NONE
    vehicles_count: int = 8
    normalize: bool = False
    policy_period_s: float | None = None
    speed_step_mps: float = 2.5
    reward: RewardConfig = field(default_factory=RewardConfig)

    def __post_init__(self) -> None:
        _choice("action", self.action, ActionType)
        _choice("shield", self.shield, ShieldType)
        object.__setattr__(self, "action", ActionType(self.action))
        object.__setattr__(self, "shield", ShieldType(self.shield))
        n = self.vehicles_count
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 64:
            raise ValueError(f"vehicles_count: must be an integer in [1, 64], got {n!r}")
        if not isinstance(self.normalize, bool):
            raise ValueError(f"normalize: must be True or False, got {self.normalize!r}")
        if self.policy_period_s is not None:
            _positive("policy_period_s", self.policy_period_s, "s")
        _positive("speed_step_mps", self.speed_step_mps, "m/s")
        if not isinstance(self.reward, RewardConfig):
            raise ValueError(f"reward: must be a RewardConfig, got {self.reward!r}")
