"""What every ``sumo-erss bench`` row is, and how its measurements are taken: each in a
fresh process, ratios per interleaved repeat reported as median and min."""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import time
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


def fresh_python_s(args: list[str], repeats: int = 1) -> float:
    """Wall time of ``python ARGS`` in a fresh interpreter (no bytecode written), the min
    over ``repeats``, s."""
    best = float("inf")
    env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, *args], check=True, capture_output=True, env=env)
        best = min(best, time.perf_counter() - t0)
    return best


def import_s(module: str, repeats: int = 1) -> float:
    """What ``import module`` costs a fresh interpreter above ``python -c pass``, s: the
    start-up share of the imports, measured apart from the process that runs (whose
    imports are at the top of its modules, paid before its function is called)."""
    return fresh_python_s(["-c", f"import {module}"], repeats) - fresh_python_s(
        ["-c", "pass"], repeats
    )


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

    peak = float(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
    return peak / 1024.0**2 if sys.platform == "darwin" else peak / 1024.0
