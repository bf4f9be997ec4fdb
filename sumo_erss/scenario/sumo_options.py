"""The installed SUMO as the scenario checks see it: where its binaries are and which
options it accepts (``sim.sumo_args`` is checked against them before SUMO starts)."""

from __future__ import annotations

import difflib
import functools
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from sumo_erss.scenario.config import SUMO_ARGS_RESERVED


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


@functools.cache
def sumo_short_options() -> dict[str, str]:
    """The short options (``-n``) of the installed SUMO and their long names, from its
    ``--help`` (lines such as ``  -n, --net-file FILE``)."""
    done = subprocess.run(
        [sumo_binary("sumo"), "--help"], capture_output=True, text=True, check=False, timeout=60
    )
    found = re.findall(r"^\s+(-[A-Za-z]), (--[\w.-]+)", done.stdout, flags=re.MULTILINE)
    return dict(found)


def _is_option(token: str) -> bool:
    """``--name``, ``--name=value`` or ``-n`` (not a negative number given as a value)."""
    return token.startswith("--") or re.match(r"^-[A-Za-z]", token) is not None


def check_sumo_args(args: tuple[str, ...], where: str = "sim.sumo_args") -> None:
    """Every option in ``args``, long (``--name``) or short (``-n``), is one of the
    installed SUMO's, and a short one is not the short name of a reserved option
    (ValueError naming the first that is not, with the closest known names)."""
    if not any(_is_option(token) for token in args):
        return  # nothing to look up: SUMO's option list is not read
    known = known_sumo_options()
    if not known:
        return  # no template (an old SUMO): SUMO itself will refuse a wrong option
    for token in args:
        if not _is_option(token):
            continue
        name = token.split("=", 1)[0]
        if not name.startswith("--"):
            short = sumo_short_options()
            if name not in short:
                raise ValueError(
                    f"{where}: {name} is not an option of this SUMO; its short options: "
                    f"{' '.join(sorted(short, key=str.lower))} (or give the long --name)"
                )
            if short[name] in SUMO_ARGS_RESERVED:
                raise ValueError(
                    f"{where}: {name} ({short[name]}) is set by the co-simulation or "
                    "would break it (see sim.sumo_args in docs/scenario-reference.md)"
                )
            continue
        if name not in known:
            close = difflib.get_close_matches(name, sorted(known), n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise ValueError(f"{where}: {name} is not an option of this SUMO{hint}")
