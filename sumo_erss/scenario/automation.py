"""``[automation]``: a share of the background's ramp and main-road cars driven by the
run's planner (docs/automation.md).

Which SUMO-inserted vehicle is automated is drawn from the scenario's seed and the
vehicle's id alone (:func:`draw_u`): the same vehicles on a seed whatever the order SUMO
inserts them in, whatever the planner, and a vehicle automated at a share stays
automated at every larger share (the draw is compared with the share).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from enum import StrEnum

from sumo_erss.checks import check_range


class Release(StrEnum):
    """When an automated vehicle goes back to SUMO."""

    AFTER_MERGE = "after_merge"  # merged and settled (sim.post_merge_s), original modes
    NEVER = "never"  # driven by its planner until it leaves the corridor


class AutomatedRole(StrEnum):
    """Where an automated vehicle was taken over."""

    RAMP = "ramp"  # on the acceleration lane
    MAIN = "main"  # on entry to the corridor's target lane


#: a role's salt in the draw (the ramp and the main-road draws are apart)
_SALT = "sumo-erss automation"


def draw_u(seed: int, vid: str) -> float:
    """The vehicle's uniform draw in [0, 1) from the seed and its id (BLAKE2b of both:
    no state, no insertion order)."""
    digest = hashlib.blake2b(f"{_SALT}:{seed}:{vid}".encode(), digest_size=8).digest()
    return int.from_bytes(digest, "big") / 2.0**64


@dataclass(frozen=True)
class AutomationConfig:
    """``ramp_share`` / ``main_share``: the share of the ramp's / main road's background
    vehicles the planner drives; ``vtype``: the vType they are given at the takeover (the
    package's or one the scenario's files define); ``release``: :class:`Release`."""

    ramp_share: float = 0.0
    main_share: float = 0.0
    vtype: str = "ego_car"
    release: Release = Release.AFTER_MERGE

    def __post_init__(self) -> None:
        check_range("automation", "ramp_share", self.ramp_share, 0.0, 1.0)
        check_range("automation", "main_share", self.main_share, 0.0, 1.0)
        if not isinstance(self.vtype, str) or not self.vtype:
            raise ValueError(f"automation.vtype: must be a vType id, got {self.vtype!r}")
        if self.release not in tuple(Release):
            allowed = ", ".join(repr(str(r)) for r in Release)
            raise ValueError(f"automation.release: must be one of {allowed}, got {self.release!r}")
        object.__setattr__(self, "release", Release(self.release))

    @property
    def active(self) -> bool:
        """Any vehicle may be automated (both shares 0: today's runs, bit for bit)."""
        return self.ramp_share > 0.0 or self.main_share > 0.0

    def share(self, role: AutomatedRole) -> float:
        return self.ramp_share if role is AutomatedRole.RAMP else self.main_share

    def selects(self, seed: int, vid: str, role: AutomatedRole) -> bool:
        """Is ``vid``, first seen in ``role``, automated on ``seed``?"""
        share = self.share(role)
        return share > 0.0 and draw_u(seed, vid) < share
