"""Compare a golden run with its frozen record: discrete facts exactly, numbers within a
tolerance (the rule is in docs/architecture.md, "Behaviour-preserving changes").

Exact: the status and every other text or integer KPI, the kinds, keys and order of the
events and their text fields, and per controlled vehicle its number of steps and the
run-length coded text columns of every step (phase, lane, role, neighbour ids,
collision and responsibility marks). Within ``REL_TOL`` / ``ABS_TOL``: every real KPI,
every number inside an event, and the trajectory's number columns (sampled once per
simulated second, and their minimum, maximum and mean over every step).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

#: relative tolerance on numbers: a reordered sum moves a result by a few ulps (1e-16
#: relative) and a closed-loop run of ~600 steps amplifies that by orders of magnitude
#: at most, while a change a user could see moves a metre by a millimetre (1e-6) or more
REL_TOL = 1e-6
#: absolute tolerance for numbers that are zero in one run and 1e-17 in the other
ABS_TOL = 1e-9


def close(a: float, b: float) -> bool:
    """The tolerance test: both NaN, both the same infinity, or within REL_TOL / ABS_TOL."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return math.isclose(a, b, rel_tol=REL_TOL, abs_tol=ABS_TOL)


def _is_int_text(text: str) -> bool:
    return text.lstrip("-").isdigit()


def _as_float(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def kpi_diffs(frozen: Mapping[str, str], now: Mapping[str, str]) -> Iterator[str]:
    """The KPI cells that differ: text and integers exactly, reals within the tolerance."""
    if frozen.keys() != now.keys():
        yield f"kpi columns {sorted(frozen.keys() ^ now.keys())}"
        return
    for col, a in frozen.items():
        b = now[col]
        fa, fb = _as_float(a), _as_float(b)
        exact = _is_int_text(a) or _is_int_text(b) or fa is None or fb is None
        if (a != b) if exact else not close(fa or 0.0, fb or 0.0):
            yield f"kpi {col}: {a!r} -> {b!r}"


def value_diffs(frozen: Any, now: Any, where: str) -> Iterator[str]:
    """Recursive comparison of JSON values: numbers within the tolerance, the rest exactly."""
    if isinstance(frozen, bool) or isinstance(now, bool) or frozen is None or now is None:
        if frozen != now or type(frozen) is not type(now):
            yield f"{where}: {frozen!r} -> {now!r}"
    elif isinstance(frozen, int | float) and isinstance(now, int | float):
        if isinstance(frozen, int) and isinstance(now, int):
            if frozen != now:
                yield f"{where}: {frozen!r} -> {now!r}"
        elif not close(float(frozen), float(now)):
            yield f"{where}: {frozen!r} -> {now!r}"
    elif isinstance(frozen, dict) and isinstance(now, dict):
        if frozen.keys() != now.keys():
            yield f"{where}: keys {sorted(frozen)} -> {sorted(now)}"
            return
        for key in frozen:
            yield from value_diffs(frozen[key], now[key], f"{where}.{key}")
    elif isinstance(frozen, list) and isinstance(now, list):
        if len(frozen) != len(now):
            yield f"{where}: {len(frozen)} items -> {len(now)}"
            return
        for i, (a, b) in enumerate(zip(frozen, now, strict=True)):
            yield from value_diffs(a, b, f"{where}[{i}]")
    elif frozen != now:
        yield f"{where}: {frozen!r} -> {now!r}"


def event_diffs(
    frozen: Sequence[Mapping[str, Any]], now: Sequence[Mapping[str, Any]]
) -> Iterator[str]:
    """The kinds and their order first (exactly), then each event's fields."""
    kinds_a = [e.get("kind") for e in frozen]
    kinds_b = [e.get("kind") for e in now]
    if kinds_a != kinds_b:
        first = next(
            (i for i, (a, b) in enumerate(zip(kinds_a, kinds_b, strict=False)) if a != b),
            min(len(kinds_a), len(kinds_b)),
        )
        a, b = kinds_a[first : first + 3], kinds_b[first : first + 3]
        yield f"event kinds differ from event {first}: {a} -> {b}"
        return
    for i, (a, b) in enumerate(zip(frozen, now, strict=True)):
        yield from value_diffs(a, b, f"events[{i}]({a.get('kind')})")


def record_diffs(frozen: Mapping[str, Any], now: Mapping[str, Any]) -> Iterator[str]:
    """Everything that differs between two records of one case (see ``cases.record``)."""
    yield from event_diffs(frozen["events"], now["events"])
    yield from value_diffs(frozen["vehicles"], now["vehicles"], "trajectory")
