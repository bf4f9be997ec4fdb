"""The bundled scenarios: TOML files in the repository's ``scenarios/`` folder."""

from __future__ import annotations

import tomllib
from pathlib import Path

from sumo_erss.errors import InputError


def data_dir(kind: str) -> Path:
    """A folder of the bundled data (``scenarios``, ``studies``, ``networks``, ``routes``),
    found with importlib.resources: inside the installed package, which carries them
    (in a source checkout ``sumo_erss/_data`` links to the top-level folders)."""
    from importlib.resources import files

    return Path(str(files("sumo_erss") / "_data" / kind))


def scenarios_dir() -> Path:
    """The folder of the bundled scenario TOMLs."""
    return data_dir("scenarios")


def bundled_studies() -> dict[str, Path]:
    """name -> TOML path of every bundled study."""
    folder = data_dir("studies")
    return {p.stem: p for p in sorted(folder.glob("*.toml"))} if folder.is_dir() else {}


def bundled() -> dict[str, Path]:
    """name -> TOML path of every bundled scenario."""
    folder = scenarios_dir()
    return {p.stem: p for p in sorted(folder.glob("*.toml"))} if folder.is_dir() else {}


def describe(path: Path) -> str:
    try:
        return str(tomllib.loads(path.read_text(encoding="utf-8")).get("description", ""))
    except (OSError, tomllib.TOMLDecodeError):
        return "(unreadable)"


def resolve(scenario: str | Path) -> Path:
    """A bundled scenario's name, or a path to a TOML file, -> the TOML path."""
    as_path = Path(scenario)
    if as_path.is_file():
        return as_path
    if as_path.suffix == ".toml" or (isinstance(scenario, Path) and as_path.exists()):
        raise InputError(f"{as_path}: scenario file not found")
    known = bundled()
    if str(scenario) not in known:
        raise InputError(
            f"scenario: unknown name {str(scenario)!r}; allowed: {', '.join(known)} "
            "or a path to a .toml file"
        )
    return known[str(scenario)]
