"""``sumo-erss bench``: the performance ratios of docs/performance.md, side by side."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from sumo_erss.bench.run import bench_json, run_bench
from sumo_erss.errors import InputError


def cmd_bench(args: argparse.Namespace) -> int:
    out = Path(args.json)
    folder = out.parent
    if out.is_dir() or not folder.is_dir() or not os.access(folder, os.W_OK):
        raise InputError(f"bench --json {out}: cannot be written (give a file in a writable dir)")
    rows = run_bench(quick=args.quick)
    print(f"{'measure':<26} {'value':>9}  {'target':<8} {'met':<4} detail")
    for r in rows:
        print(
            f"{r.name:<26} {r.value:>8.2f}{r.unit:<2} {r.target:<8} "
            f"{'-' if r.met is None else 'yes' if r.met else 'no':<4} {r.detail}"
        )
    out.write_text(json.dumps(bench_json(rows), indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0
