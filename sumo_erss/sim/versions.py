"""The SUMO release: libsumo (in this process) and the sumo binary (its ``--help``, option
template and SUMO's data) must be the same one; ``sumo-erss --version`` prints it."""

from __future__ import annotations

import functools
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

from sumo_erss.errors import SetupError
from sumo_erss.scenario.sumo_options import sumo_binary
from sumo_erss.sim.backend import libsumo_version


@functools.cache
def sumo_binary_version() -> str:
    """The sumo binary's version, or "" if it does not run; read once per process: the
    eclipse-sumo wheel's version when the binary is the wheel's (next to this Python),
    else what ``sumo --version`` says."""
    if Path(sumo_binary("sumo")).parent == Path(sys.executable).parent:
        try:
            return metadata.version("eclipse-sumo")
        except metadata.PackageNotFoundError:
            pass
    try:
        done = subprocess.run(
            [sumo_binary("sumo"), "--version"],
            capture_output=True,
            text=True,
            timeout=60,
            check=False,
        )
    except (OSError, subprocess.TimeoutExpired):
        return ""
    found = re.search(r"(\d+)[._](\d+)[._](\d+)", done.stdout.split("\n", 1)[0])
    return ".".join(found.groups()) if found else ""


def check_sumo_versions(libsumo: str | None = None, binary: str | None = None) -> None:
    """libsumo and the sumo binary are one SUMO release; SetupError naming both versions
    and the pip command that makes them agree. The versions default to the installed
    ones (a test gives its own)."""
    lib = libsumo_version() if libsumo is None else libsumo
    exe = sumo_binary_version() if binary is None else binary
    if not exe:
        raise SetupError(
            f"SUMO: the sumo binary ({sumo_binary('sumo')}) does not run (libsumo is {lib}); "
            f"install it with: pip install 'eclipse-sumo=={lib}'"
        )
    if exe != lib:
        raise SetupError(
            f"SUMO: libsumo is {lib} but the sumo binary ({sumo_binary('sumo')}) is {exe}; "
            f"install one release of both: pip install 'eclipse-sumo=={lib}' "
            f"'sumolib=={lib}' 'traci=={lib}' 'libsumo=={lib}'"
        )


def version_text(package_version: str) -> str:
    """What ``sumo-erss --version`` prints: the package and the SUMO release."""
    lib = libsumo_version()
    exe = sumo_binary_version() or "not found"
    sumo = f"SUMO {lib}" if exe == lib else f"SUMO: libsumo {lib}, sumo binary {exe} (differ)"
    return f"sumo-erss {package_version}\n{sumo}"
