"""The values that cross the SUMO boundary: modes, options, snapshots and the error type.

Plain Python (no libsumo): the backend (:mod:`.backend`, the only module that talks to
SUMO) converts SUMO's state into these, and the rest of the package reads them.
"""

from __future__ import annotations

import math
import shutil
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import IntFlag
from pathlib import Path


class SpeedMode(IntFlag):
    """Bits of ``vehicle.setSpeedMode`` (SUMO docs, "speed mode (0xb3)")."""

    SAFE_SPEED = 1  # regard the safe speed to the leader
    MAX_ACCEL = 2  # regard the maximum acceleration
    MAX_DECEL = 4  # regard the maximum deceleration
    RIGHT_OF_WAY = 8  # regard right of way at intersections
    RED_LIGHT = 16  # brake hard for red lights
    IGNORE_JUNCTION_RIGHT_OF_WAY = 32  # (inverted) disregard right of way within intersections

    @classmethod
    def sumo_default(cls) -> SpeedMode:
        return cls.SAFE_SPEED | cls.MAX_ACCEL | cls.MAX_DECEL | cls.RIGHT_OF_WAY | cls.RED_LIGHT

    @classmethod
    def controlled(cls) -> SpeedMode:
        """Safe-speed checks OFF, physical limits ON (a planner's mistake shows as a collision)."""
        return cls.MAX_ACCEL | cls.MAX_DECEL | cls.RIGHT_OF_WAY | cls.RED_LIGHT


class LaneChangeMode(IntFlag):
    """Bits of ``vehicle.setLaneChangeMode`` (SUMO docs, "lane change mode (0xb6)")."""

    STRATEGIC = 1
    STRATEGIC_OVERRIDE = 2
    COOPERATIVE = 4
    COOPERATIVE_OVERRIDE = 8
    SPEED_GAIN = 16
    SPEED_GAIN_OVERRIDE = 32
    KEEP_RIGHT = 64
    KEEP_RIGHT_OVERRIDE = 128
    RESPECT_OTHERS = 256
    RESPECT_OTHERS_ALL = 512
    SUBLANE = 1024
    SUBLANE_OVERRIDE = 2048

    @classmethod
    def sumo_default(cls) -> LaneChangeMode:
        return LaneChangeMode(1621)

    @classmethod
    def none(cls) -> LaneChangeMode:
        return LaneChangeMode(0)


class SumoError(RuntimeError):
    """SUMO failed (start, step or command); the run gets status ``error``."""


@dataclass(frozen=True, slots=True)
class VehicleSnapshot:
    """One vehicle as SUMO reports it in a step (SI units, heading mathematical rad).

    ``x_m, y_m`` is the front-bumper centre (SUMO's position).
    """

    id: str
    x_m: float
    y_m: float
    heading_rad: float
    speed_mps: float
    accel_mps2: float
    lane_id: str
    length_m: float
    width_m: float
    type_id: str

    @property
    def centre(self) -> tuple[float, float]:
        h = 0.5 * self.length_m
        return self.x_m - h * math.cos(self.heading_rad), self.y_m - h * math.sin(self.heading_rad)


@dataclass(frozen=True, slots=True)
class CollisionRecord:
    """One entry of SUMO's collision list in a step."""

    collider: str
    victim: str
    kind: str
    lane_id: str
    time_s: float


@dataclass(frozen=True)
class Snapshot:
    """Everything read from SUMO after one step."""

    step: int
    time_s: float
    vehicles: Mapping[str, VehicleSnapshot]
    collisions: tuple[CollisionRecord, ...] = ()
    arrived: tuple[str, ...] = ()


@dataclass(frozen=True)
class SumoOptions:
    """How to start SUMO. Paths are absolute or relative to the working directory."""

    net_file: Path
    route_files: tuple[Path, ...] = ()
    additional_files: tuple[Path, ...] = ()
    step_length_s: float = 0.1
    seed: int = 1
    lateral_resolution_m: float = 0.0  # 0: no sublane model
    backend: str = "libsumo"
    gui: bool = False
    extra_args: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if self.backend not in ("libsumo", "traci"):
            raise ValueError(
                f"SumoOptions.backend: must be 'libsumo' or 'traci', got {self.backend!r}"
            )
        if self.gui and self.backend != "traci":
            raise ValueError("SumoOptions.gui: sumo-gui needs backend 'traci'")

    def command(self) -> list[str]:
        binary = sumo_binary("sumo-gui" if self.gui else "sumo")
        cmd = [
            binary,
            "-n",
            str(self.net_file),
            "--step-length",
            repr(self.step_length_s),
            "--seed",
            str(self.seed),
            "--collision.action",
            "warn",
            "--collision.mingap-factor",
            "0",
            "--collision.check-junctions",
            "true",
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--duration-log.disable",
            "true",
            "--time-to-teleport",
            "-1",
        ]
        if self.route_files:
            cmd += ["-r", ",".join(str(p) for p in self.route_files)]
        if self.additional_files:
            cmd += ["-a", ",".join(str(p) for p in self.additional_files)]
        if self.lateral_resolution_m > 0.0:
            cmd += ["--lateral-resolution", repr(self.lateral_resolution_m)]
        if self.gui:
            cmd += ["--start", "--quit-on-end"]
        return cmd + list(self.extra_args)


def sumo_binary(name: str) -> str:
    """Path of a SUMO binary: next to this Python (the eclipse-sumo wheel), else on PATH."""
    local = Path(sys.executable).parent / name
    if local.exists():
        return str(local)
    found = shutil.which(name)
    return found if found else name
