"""Golden KPIs: a refactoring must leave every frozen kpis.csv row exactly as it was.

The cases and the freezing command are in ``tests/golden/cases.py``; a behaviour change
re-freezes ``tests/golden/kpis.csv`` in its own commit.
"""

from __future__ import annotations

import difflib
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "golden"))

import cases as golden


def test_golden_header_matches_the_kpi_columns() -> None:
    frozen = golden.GOLDEN_CSV.read_text(encoding="utf-8").splitlines(keepends=True)
    assert frozen[0] == golden.header()
    assert len(frozen) - 1 == len(golden.cases())


@pytest.mark.slow
def test_golden_kpis_unchanged() -> None:
    frozen = golden.GOLDEN_CSV.read_text(encoding="utf-8").splitlines(keepends=True)
    now = [golden.header(), *golden.run_all()]
    diff = list(difflib.unified_diff(frozen, now, "frozen", "now", n=0))
    assert not diff, "".join(diff[:40])
