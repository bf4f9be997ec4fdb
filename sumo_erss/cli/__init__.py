"""Command line: ``sumo-erss`` (also ``python -m sumo_erss``). A thin layer over the API.

Exit codes: 0 ok, 1 a run failed (its status says why), 2 bad input.

The parser (:mod:`sumo_erss.cli.parser`) holds every command's options; each group of
commands has its module (``info``, ``networks``, ``run``, ``study``, ``reproduce``,
``bench``, ``version``), imported only when one of its commands runs.
"""

from __future__ import annotations

from sumo_erss.cli.main import main
from sumo_erss.cli.parser import build_parser

__all__ = ["build_parser", "main"]
