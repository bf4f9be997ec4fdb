"""The README and docs quote no run counts as today's results ("merges in 57 of seeds
1-60"): they drift with every planner change. A page names the study that measures
them instead; a count of a past measurement says it is one ("counts of that day")."""

from __future__ import annotations

import re
from pathlib import Path

COUNT = re.compile(r"\b(all of|\d+ of) (seeds )?\d+\b(?! (m|s|km|ms|veh)\b)")
GENERATED = {"cli.md", "scenario-reference.md", "kpis.md"}


def test_no_result_counts_quoted_as_current(root: Path) -> None:
    pages = [root / "README.md", *sorted((root / "docs").glob("*.md"))]
    found = []
    for page in pages:
        if page.name in GENERATED:
            continue
        paragraphs = re.split(r"\n\s*\n", page.read_text(encoding="utf-8"))
        for para in paragraphs:
            text = " ".join(para.split())
            hit = COUNT.search(text)
            if hit and "counts of that day" not in text:
                found.append(f"{page.name}: {hit.group(0)!r} in {text[:80]!r}")
    assert not found, found
