"""``sumo-erss net inspect``: a network's merge zones, or a ready scenario file for one."""

from __future__ import annotations

import argparse
from pathlib import Path

from sumo_erss.road.zones import zones_of
from sumo_erss.scenario.zone_scenario import zone_scenario, zone_toml


def cmd_net_inspect(args: argparse.Namespace) -> int:
    net = Path(args.net)
    if args.toml is not None:
        zone = None if args.toml == "auto" else args.toml
        # the file is saved where the command runs: its paths are relative to this folder
        print(zone_toml(zone_scenario(net, zone), base=Path.cwd()), end="")
        return 0
    zones = zones_of(net)
    if not zones:
        print(f"{net}: no merge zone (no lane ends while a neighbour goes on)")
        return 0
    print(f"{'zone':<22} {'kind':<10} {'length_m':>8} {'limit_mps':>9} {'ramp_mps':>8} "
          f"{'width_m':>7} {'curv_1pm':>8}  ramp edge / merge lanes / target lanes")  # fmt: skip
    for z in zones:
        print(
            f"{z.id:<22} {z.kind.value:<10} {z.merge_length_m:8.1f} {z.speed_limit_mps:9.1f} "
            f"{z.ramp_speed_mps:8.1f} {z.lane_width_m:7.2f} {z.max_curvature_1pm:8.4f}  "
            f"{z.ramp_edge or '-'} / {','.join(z.merge_lanes)} / {','.join(z.target_lanes)}"
        )
        if z.not_supported:
            print(f"{'':<22} not supported: {z.not_supported}")
    return 0
