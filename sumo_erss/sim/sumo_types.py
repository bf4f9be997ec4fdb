"""The values that cross the SUMO boundary: modes, options, snapshots and the error type.

Plain Python (no libsumo): the backend (:mod:`.backend`, the only module that talks to
SUMO) converts SUMO's state into these, and the rest of the package reads them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import IntFlag, StrEnum
from pathlib import Path

from sumo_erss.scenario.sumo_options import sumo_binary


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
    #: the footprint's centre, m (computed once: every part of the loop reads it)
    cx_m: float = field(init=False)
    cy_m: float = field(init=False)

    def __post_init__(self) -> None:
        h = 0.5 * self.length_m
        object.__setattr__(self, "cx_m", self.x_m - h * math.cos(self.heading_rad))
        object.__setattr__(self, "cy_m", self.y_m - h * math.sin(self.heading_rad))

    @property
    def centre(self) -> tuple[float, float]:
        return self.cx_m, self.cy_m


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


class ContextMode(StrEnum):
    """How the backend reads the vehicles around the observers (docs/performance.md)."""

    #: one context subscription, on one observer, whose radius covers every observer's;
    #: each observer's context is cut out of it (sim/context_union.py)
    ONE = "one"
    #: a context subscription per observer (what the first releases did; kept to check
    #: that ONE gives the same vehicles in the same order, and for ``sumo-erss bench``)
    EACH = "each"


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
    #: SUMO's own outputs to write: (kind, file) with kind one of fcd, tripinfo, summary,
    #: collision, ssm, lanechange; the file's extension (.xml, .csv, .parquet) sets its format
    outputs: tuple[tuple[str, Path], ...] = ()
    #: sumo-gui: delay per step (ms), keep the window open at the end, a view settings file
    #: SUMO's --scale of the route files' demand (1: as written)
    scale: float = 1.0
    gui_delay_ms: float = 0.0
    gui_stay: bool = False
    gui_settings: Path | None = None
    contexts: ContextMode = ContextMode.ONE

    def __post_init__(self) -> None:
        if self.backend not in ("libsumo", "traci"):
            raise ValueError(
                f"SumoOptions.backend: must be 'libsumo' or 'traci', got {self.backend!r}"
            )
        if self.gui and self.backend != "traci":
            raise ValueError("SumoOptions.gui: sumo-gui needs backend 'traci'")
        if not (isinstance(self.gui_delay_ms, int | float) and 0.0 <= self.gui_delay_ms <= 10000):
            raise ValueError(
                f"--delay: must be in [0, 10000] ms per step, got {self.gui_delay_ms!r}"
            )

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
        if self.scale != 1.0:
            cmd += ["--scale", repr(float(self.scale))]
        if self.gui:
            cmd += ["--start", "--delay", repr(float(self.gui_delay_ms))]
            if not self.gui_stay:
                cmd.append("--quit-on-end")
            if self.gui_settings is not None:
                cmd += ["--gui-settings-file", str(self.gui_settings)]
        for kind, path in self.outputs:
            cmd += _output_args(kind, path)
        return cmd + list(self.extra_args)


#: SUMO's option for each output kind (ssm is a device: every vehicle carries it)
_OUTPUT_OPTIONS = {
    "fcd": "--fcd-output",
    "tripinfo": "--tripinfo-output",
    "summary": "--summary-output",
    "collision": "--collision-output",
    "lanechange": "--lanechange-output",
}


def _output_args(kind: str, path: Path) -> list[str]:
    if kind == "ssm":
        return [
            "--device.ssm.probability", "1",
            "--device.ssm.file", str(path),
            "--device.ssm.measures", "TTC DRAC PET",
        ]  # fmt: skip
    if kind == "tripinfo":  # vehicles still driving at the end get a row too (flagged)
        return [_OUTPUT_OPTIONS[kind], str(path), "--tripinfo-output.write-unfinished", "true"]
    return [_OUTPUT_OPTIONS[kind], str(path)]
