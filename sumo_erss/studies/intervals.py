"""95 % intervals that stay inside the quantity's domain, for a study's small samples.

- the mean of a KPI: a bootstrap percentile interval (``B`` resamples with a fixed seed,
  so a summary is reproducible). Its ends are means of resamples of the observed values,
  so they stay within the observed range: a length, a time or a speed never gets a
  negative bound, as Student's t interval does at n = 2. At small n it is too narrow (at
  n = 2 it is the two values): read it with ``_n``.
- a share of runs: Wilson's score interval, inside [0, 1] and not empty at 0 or n of n.
"""

from __future__ import annotations

import math

import numpy as np

#: bootstrap resamples and the fixed seed of their generator
BOOT_RESAMPLES = 2000
BOOT_SEED = 0
_Z95 = 1.959963984540054  # two-sided 95 % quantile of the standard normal


def bootstrap_mean_ci(x: np.ndarray) -> tuple[float, float]:
    """The 95 % bootstrap percentile interval of the mean of ``x`` (NaN below 2 values)."""
    n = len(x)
    if n < 2:
        return math.nan, math.nan
    rng = np.random.default_rng(BOOT_SEED)
    means = x[rng.integers(0, n, size=(BOOT_RESAMPLES, n))].mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    # a mean of resamples lies within [min, max]; clip the last ulp of rounding too
    low, high = float(x.min()), float(x.max())
    lo = min(max(float(lo), low), high)
    return lo, max(min(float(hi), high), lo)


def wilson_ci(k: int, n: int) -> tuple[float, float]:
    """Wilson's 95 % score interval of a proportion ``k`` of ``n`` (NaN when n = 0)."""
    if n <= 0:
        return math.nan, math.nan
    p = k / n
    z2 = _Z95 * _Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = _Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    # exactly 0 and 1 at k = 0 and k = n (in exact arithmetic; rounding left an ulp)
    return max(0.0, min(centre - half, p)), min(1.0, max(centre + half, p))
