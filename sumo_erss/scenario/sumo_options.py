"""The installed SUMO as the scenario checks see it: where its binaries are and which
options it accepts (``sim.sumo_args`` is checked against them before SUMO starts)."""

from __future__ import annotations

import difflib
import functools
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path


def sumo_binary(name: str) -> str:
    """Path of a SUMO binary: next to this Python (the eclipse-sumo wheel), else on PATH."""
    local = Path(sys.executable).parent / name
    if local.exists():
        return str(local)
    found = shutil.which(name)
    return found if found else name


@functools.cache
def known_sumo_options() -> frozenset[str]:
    """The long option names (``--name``) the installed SUMO accepts, from its template."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "template.xml"
        subprocess.run(
            [sumo_binary("sumo"), "--save-template", str(out)],
            capture_output=True,
            check=False,
            timeout=60,
        )
        if not out.is_file():
            return frozenset()
        root = ET.parse(out).getroot()
    return frozenset(f"--{el.tag}" for section in root for el in section)


def check_sumo_args(args: tuple[str, ...], where: str = "sim.sumo_args") -> None:
    """Every ``--name`` in ``args`` is an option of the installed SUMO (ValueError naming
    the first one that is not, with the closest known names)."""
    if not any(token.startswith("--") for token in args):
        return  # nothing to look up: SUMO's option list is not read
    known = known_sumo_options()
    if not known:
        return  # no template (an old SUMO): SUMO itself will refuse a wrong option
    for token in args:
        if not token.startswith("--"):
            continue
        name = token.split("=", 1)[0]
        if name not in known:
            close = difflib.get_close_matches(name, sorted(known), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise ValueError(f"{where}: {name} is not an option of this SUMO{hint}")
