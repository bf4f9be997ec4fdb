"""``sumo-erss reproduce``: the paper's merge and emergency studies and their tables."""

from __future__ import annotations

import argparse
from pathlib import Path

from sumo_erss.errors import InputError
from sumo_erss.studies.reproduce import reproduce


def cmd_reproduce(args: argparse.Namespace) -> int:
    if args.seeds < 1:
        raise InputError(f"reproduce --seeds: must be a number of seeds >= 1, got {args.seeds}")
    seeds = list(range(1, args.seeds + 1))
    files = reproduce(Path(args.out), seeds=seeds, figures=not args.no_figures)
    for path in files.values():
        print(f"wrote {path}")
    print((Path(args.out) / "table1.md").read_text(encoding="utf-8"))
    return 0
