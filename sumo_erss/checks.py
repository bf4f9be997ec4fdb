"""The one validator for numeric config fields: finite, and inside a range a study could
use. Raises ValueError (the loaders turn it into InputError naming the file)."""

from __future__ import annotations

import math


def check_range(
    owner: str,
    name: str,
    value: object,
    low: float,
    high: float,
    *,
    low_open: bool = False,
    unit: str = "",
) -> None:
    """``owner.name`` must be a finite number in ``[low, high]`` (``(low, high]`` when
    ``low_open``)."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ValueError(f"{owner}.{name}: must be a finite number, got {value!r}")
    bad = value <= low if low_open else value < low
    if bad or value > high:
        bracket = "(" if low_open else "["
        suffix = f" {unit}" if unit else ""
        raise ValueError(
            f"{owner}.{name}: must be in {bracket}{low:g}, {high:g}]{suffix}, got {value!r}"
        )


def check_finite_positive(where: str, value: object) -> None:
    """``where`` (``Owner.field``) must be a finite number > 0."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"{where}: must be finite and > 0, got {value!r}")
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{where}: must be finite and > 0, got {value!r}")
