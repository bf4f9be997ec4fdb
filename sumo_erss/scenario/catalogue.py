"""The bundled scenarios: TOML files in the repository's ``scenarios/`` folder."""

from __future__ import annotations

import tomllib
from importlib.resources import files
from pathlib import Path

from sumo_erss.errors import InputError


def data_dir(kind: str) -> Path:
    """A folder of the bundled data (``scenarios``, ``studies``, ``networks``, ``routes``),
    found with importlib.resources: inside the installed package, which carries them
    (in a source checkout ``sumo_erss/_data`` links to the top-level folders)."""
    return Path(str(files("sumo_erss") / "_data" / kind))


#: how a scenario file names one of the package's own data files, wherever it is installed
PACKAGE_PREFIX = "sumo_erss:"
_DATA_KINDS = ("networks", "routes", "scenarios", "studies")


def package_ref(path: Path) -> str | None:
    """``sumo_erss:networks/x/x.net.xml`` for a file of the bundled data (None otherwise)."""
    resolved = Path(path).resolve()
    for kind in _DATA_KINDS:
        root = data_dir(kind).resolve()
        if resolved.is_relative_to(root):
            return f"{PACKAGE_PREFIX}{kind}/{resolved.relative_to(root).as_posix()}"
    return None


def from_package_ref(value: str) -> Path | None:
    """The file a ``sumo_erss:KIND/...`` reference names (None: not such a reference);
    InputError for a kind that is not one of the bundled data folders."""
    if not value.startswith(PACKAGE_PREFIX):
        return None
    kind, _, rest = value[len(PACKAGE_PREFIX) :].partition("/")
    if kind not in _DATA_KINDS or not rest:
        raise InputError(
            f"{value!r}: a package file is {PACKAGE_PREFIX}KIND/PATH with KIND one of "
            + ", ".join(_DATA_KINDS)
        )
    return data_dir(kind) / rest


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
