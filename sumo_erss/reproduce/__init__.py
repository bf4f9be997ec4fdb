"""The paper's reproduction (``sumo-erss reproduce``): its two studies in SUMO, the tables
next to the paper's numbers, and a sensitivity sweep over the RSS presets.

- ``study.py``: :func:`reproduce`, the runs and the folder they are written into;
- ``tables.py``: Table I and the emergency table, each difference with its reason;
- ``sensitivity.py``: ``merge-paper`` under every preset and both initial speeds;
- ``paper.py``: the paper's Table I, the planners and the columns of both tables.
"""

from __future__ import annotations

from sumo_erss.reproduce.study import reproduce

__all__ = ["reproduce"]
