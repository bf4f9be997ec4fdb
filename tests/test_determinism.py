"""Determinism: the same scenario and seed give the same history, whatever the process.

Python randomises string hashing per process (PYTHONHASHSEED), so anything that iterates
a set of vehicle ids can reorder the vehicles between two processes, and float sums over
them then differ in the last bit (and a threshold may flip). Two fresh processes with
different hash seeds must write the same trajectory, byte for byte.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_RUN = """
import hashlib, sys
import sumo_erss
r = sumo_erss.run("merge-dense", planner="eramp-c", seed=3)
print(hashlib.sha256(r.history.to_csv(index=False).encode()).hexdigest())
"""


def _digest(hash_seed: str) -> str:
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}
    out = subprocess.run(
        [sys.executable, "-c", _RUN], env=env, cwd=ROOT, capture_output=True, text=True, check=True
    )
    return out.stdout.strip().splitlines()[-1]


def test_the_history_does_not_depend_on_the_hash_seed() -> None:
    # merge-dense seed 3 with eRAMP-C: connected cars whose context subscriptions were
    # made in hash order (the risk field then differed in the last bit between processes)
    first, second = _digest("1"), _digest("2")
    assert len(first) == len(hashlib.sha256().hexdigest())
    assert first == second
