"""What every ``sumo-erss bench`` row is, and how its measurements are taken: each in a
fresh process, ratios per interleaved repeat reported as median and min."""

from __future__ import annotations

import statistics
import sys
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from typing import Any


@dataclass(frozen=True)
class BenchRow:
    """One measured ratio: what, the value, its unit, the target and whether it is met
    (None: a row reported without a target)."""

    name: str
    value: float
    unit: str
    target: str
    met: bool | None
    detail: str


def in_process(fn: Callable[[Any], Any], arg: Any) -> Any:
    with ProcessPoolExecutor(max_workers=1, mp_context=get_context("spawn")) as pool:
        return pool.submit(fn, arg).result()


def med_min(vals: list[float]) -> tuple[float, float]:
    return statistics.median(vals), min(vals)


def peak_rss_mib() -> float:
    """This program's peak resident memory, MiB: Linux's VmHWM, which starts afresh at
    exec. ``getrusage``'s ru_maxrss does not: a child started by a large parent (pytest,
    the bench itself) reports the parent's size until it outgrows it. Elsewhere
    ru_maxrss (kB on Linux, bytes on macOS)."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return float(line.split()[1]) / 1024.0
    except OSError:
        pass
    import resource

    peak = float(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
    return peak / 1024.0**2 if sys.platform == "darwin" else peak / 1024.0
