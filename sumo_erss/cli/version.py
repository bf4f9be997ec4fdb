"""``sumo-erss --version`` and the check, before a command starts SUMO, that libsumo and
the sumo binary are of one release."""

from __future__ import annotations

import argparse

from sumo_erss.sim.versions import check_sumo_versions, version_text
from sumo_erss.version import __version__


def print_version(args: argparse.Namespace) -> int:
    print(version_text(__version__))
    return 0


def check_sumo(args: argparse.Namespace) -> int:
    check_sumo_versions()
    return 0
