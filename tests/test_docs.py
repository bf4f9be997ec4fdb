"""The docs that are generated from the code must match the code."""

from __future__ import annotations

from pathlib import Path

from sumo_erss.metrics.kpis import KPI_COLUMNS, METRICS
from sumo_erss.metrics.registry import reference_md

DOCS = Path(__file__).resolve().parents[1] / "docs"


def _generated(text: str) -> str:
    start = text.index("<!-- generated from the metric registry")
    start = text.index("\n", start) + 1
    return text[start : text.index("<!-- end of generated -->")]


def test_the_kpi_reference_matches_the_metric_registry() -> None:
    doc = _generated((DOCS / "kpis.md").read_text(encoding="utf-8"))
    assert doc == reference_md(METRICS), "regenerate docs/kpis.md from reference_md(METRICS)"
    # every kpis.csv column is documented once
    for name in KPI_COLUMNS:
        assert doc.count(f"| `{name}` |") == 1, name
