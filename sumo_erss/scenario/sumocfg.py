"""A SUMO configuration file (``.sumocfg``) as the source of a scenario: the network,
the route and additional files and the begin / end / step length, read as SUMO reads
them (paths relative to the file)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from sumo_erss.errors import InputError


@dataclass(frozen=True)
class SumoConfigFile:
    """What a scenario takes from a ``.sumocfg`` (paths absolute)."""

    source: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    begin_s: float
    end_s: float | None
    step_length_s: float | None


def _values(root: ET.Element, name: str) -> list[str]:
    out = []
    for el in root.iter():
        if el.tag.rsplit("}", 1)[-1] == name and el.get("value") is not None:
            out.append(str(el.get("value")))
    return out


def _number(root: ET.Element, name: str, path: Path) -> float | None:
    values = _values(root, name)
    if not values:
        return None
    try:
        return float(values[-1])
    except ValueError:
        raise InputError(
            f"{path}: <{name} value={values[-1]!r}> is not a number of seconds"
        ) from None


def read_sumocfg(path: Path) -> SumoConfigFile:
    """Read ``path``; InputError naming the file and the element for what is missing."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: SUMO configuration file not found")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise InputError(f"{path}: not a SUMO configuration (malformed XML: {exc})") from None
    base = path.resolve().parent

    def files(name: str) -> tuple[Path, ...]:
        out = []
        for value in _values(root, name):
            for part in value.replace(";", ",").split(","):
                if part.strip():
                    f = (base / part.strip()).resolve()
                    if not f.is_file():
                        raise InputError(
                            f"{path}: <{name}> names {part.strip()!r}, which is missing"
                        )
                    out.append(f)
        return tuple(out)

    nets = files("net-file")
    if not nets:
        raise InputError(f"{path}: no <net-file> in <input>")
    return SumoConfigFile(
        source=path.resolve(),
        net_file=nets[0],
        route_files=files("route-files"),
        additional_files=files("additional-files"),
        begin_s=_number(root, "begin", path) or 0.0,
        end_s=_number(root, "end", path),
        step_length_s=_step_length(root, path),
    )


def _step_length(root: ET.Element, path: Path) -> float | None:
    """``<step-length>`` in seconds (None: not given); InputError unless it is > 0."""
    value = _number(root, "step-length", path)
    if value is not None and not (math.isfinite(value) and value > 0.0):
        raise InputError(f"{path}: <step-length value={value:g}>: must be a number of seconds > 0")
    return value
