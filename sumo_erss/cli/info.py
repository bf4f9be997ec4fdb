"""``sumo-erss rss``, ``scenarios``, ``planners`` and ``kpis``: what the package holds."""

from __future__ import annotations

import argparse
import math

from sumo_erss.errors import InputError
from sumo_erss.metrics.kpis import ALL_METRICS
from sumo_erss.planning.registry import planner_entries
from sumo_erss.safety.params import VehicleSize, rss_preset
from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance
from sumo_erss.scenario.catalogue import bundled, describe


def cmd_rss(args: argparse.Namespace) -> int:
    for flag, value in (("--v-rear", args.v_rear), ("--v-front", args.v_front)):
        if not math.isfinite(value) or not 0.0 <= value <= 70.0:
            raise InputError(f"rss {flag}: must be a speed in [0, 70] m/s, got {value}")
    if not math.isfinite(args.v_lat) or not 0.0 <= args.v_lat <= 10.0:
        raise InputError(f"rss --v-lat: must be a lateral speed in [0, 10] m/s, got {args.v_lat}")
    try:
        p = rss_preset(args.preset)
        if args.response_time is not None:
            p = p.with_(response_time_s=args.response_time)
        if args.delay is not None:
            p = p.with_(comm_delay_s=args.delay)
    except ValueError as exc:  # the preset's name or a value out of its range
        raise InputError(f"rss: {exc}") from None
    size = VehicleSize()
    d_long = float(
        safe_longitudinal_distance(args.v_rear, args.v_front, p, p, size.length_m, size.length_m)
    )
    d_lat = float(safe_lateral_distance(args.v_lat, -args.v_lat, p, p, size.width_m, size.width_m))
    print(f"RSS preset {args.preset}: {p}")
    print(f"D_rss^long (rear {args.v_rear} m/s behind front {args.v_front} m/s): {d_long:.3f} m")
    print(f"D_rss^lat  (both drifting together at {args.v_lat} m/s):          {d_lat:.3f} m")
    return 0


def cmd_scenarios(args: argparse.Namespace) -> int:
    for name, path in bundled().items():
        print(f"{name:<20} {describe(path)}")
    return 0


def cmd_planners(args: argparse.Namespace) -> int:
    for entry in planner_entries():
        print(f"{entry.name:<12} {entry.summary}")
    return 0


def cmd_kpis(args: argparse.Namespace) -> int:
    for m in ALL_METRICS:
        print(f"{m.name:<28} {m.unit:<7} {m.group.value:<8} {m.description}")
    return 0
