"""Command line: ``sumo-erss`` (also ``python -m sumo_erss``). A thin layer over the API.

Exit codes: 0 ok, 1 a run failed (its status says why), 2 bad input.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from sumo_erss.errors import InputError


def _cmd_rss(args: argparse.Namespace) -> int:
    from sumo_erss.safety.params import VehicleSize, rss_preset
    from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance

    p = rss_preset(args.preset)
    if args.response_time is not None:
        p = p.with_(response_time_s=args.response_time)
    if args.delay is not None:
        p = p.with_(comm_delay_s=args.delay)
    size = VehicleSize()
    d_long = float(
        safe_longitudinal_distance(args.v_rear, args.v_front, p, p, size.length_m, size.length_m)
    )
    d_lat = float(safe_lateral_distance(args.v_lat, -args.v_lat, p, p, size.width_m, size.width_m))
    print(f"RSS preset {args.preset}: {p}")
    print(f"D_rss^long (rear {args.v_rear} m/s behind front {args.v_front} m/s): {d_long:.3f} m")
    print(f"D_rss^lat  (both drifting together at {args.v_lat} m/s):          {d_lat:.3f} m")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sumo-erss",
        description="eRSS-RAMP motion planning co-simulated with Eclipse SUMO",
    )
    sub = parser.add_subparsers(dest="command", required=True)

    rss = sub.add_parser("rss", help="RSS safe distances (Lemmas 1-2) for given speeds")
    rss.add_argument("--v-rear", type=float, default=25.0, help="rear speed, m/s")
    rss.add_argument("--v-front", type=float, default=20.0, help="front speed, m/s")
    rss.add_argument("--v-lat", type=float, default=0.5, help="approach lateral speed, m/s")
    rss.add_argument("--preset", default="default", help="default | conservative | aggressive")
    rss.add_argument("--response-time", type=float, default=None, help="rho_rt, s")
    rss.add_argument("--delay", type=float, default=None, help="rho_cd, s")
    rss.set_defaults(func=_cmd_rss)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        code: int = args.func(args)
    except (InputError, ValueError) as exc:
        print(f"sumo-erss: error: {exc}", file=sys.stderr)
        return 2
    return code


if __name__ == "__main__":
    raise SystemExit(main())
