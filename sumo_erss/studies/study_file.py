"""Reading a study TOML (``studies/*.toml``) into a :class:`StudySpec` (docs/studies.md)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from sumo_erss.errors import InputError
from sumo_erss.studies.grid import Axis, StudySpec, _check_value, parse_seeds


def _names(value: Any, where: str, file: Path) -> tuple[str, ...]:
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise InputError(f"{file}: {where}: must be a list of names, got {value!r}")
    return tuple(value)


_STUDY_KEYS = (
    "name",
    "description",
    "scenarios",
    "planners",
    "seeds",
    "run_timeout_s",
    "set",
    "grid",
)


def load_study(path: Path) -> StudySpec:
    """Read a study TOML (see ``studies/*.toml`` and docs/studies.md)."""
    path = Path(path)
    if not path.is_file():
        from sumo_erss.scenario.catalogue import bundled_studies

        known = bundled_studies()
        if path.suffix != ".toml" and str(path) in known:
            path = known[str(path)]
        else:
            raise InputError(f"{path}: study file not found; bundled studies: {', '.join(known)}")
    from sumo_erss.scenario.load import read_toml

    raw = read_toml(path)
    unknown = sorted(set(raw) - set(_STUDY_KEYS))
    if unknown:
        raise InputError(f"{path}: unknown key {unknown[0]!r}; allowed: {', '.join(_STUDY_KEYS)}")
    for req in ("scenarios", "planners", "seeds"):
        if req not in raw:
            raise InputError(f"{path}: missing required key {req!r}")
    scenarios = tuple(_scenario_ref(s, path) for s in _names(raw["scenarios"], "scenarios", path))
    grid = raw.get("grid", {})
    fixed = raw.get("set", {})
    if not isinstance(grid, Mapping) or not isinstance(fixed, Mapping):
        raise InputError(f"{path}: [grid] and [set] must be tables of key = value(s)")
    axes = []
    for key, values in grid.items():
        vals = values if isinstance(values, list) else [values]
        axes.append(Axis(str(key), tuple(_check_value(v, f"{path}: grid.{key}") for v in vals)))
    timeout = raw.get("run_timeout_s")
    if timeout is not None and (isinstance(timeout, bool) or not isinstance(timeout, int | float)):
        raise InputError(f"{path}: run_timeout_s: must be a number of seconds, got {timeout!r}")
    name = raw.get("name", path.stem)
    if not isinstance(name, str) or not name:
        raise InputError(f"{path}: name: must be a non-empty string, got {name!r}")
    try:
        return StudySpec(
            scenarios=scenarios,
            planners=_names(raw["planners"], "planners", path),
            seeds=parse_seeds(raw["seeds"], f"{path}: seeds"),
            axes=tuple(axes),
            fixed=tuple((str(k), _check_value(v, f"{path}: set.{k}")) for k, v in fixed.items()),
            name=name,
            description=str(raw.get("description", "")),
            run_timeout_s=None if timeout is None else float(timeout),
        )
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None


def _scenario_ref(name: str, study_file: Path) -> str:
    """A bundled scenario's name stays a name; a path is taken relative to the study file."""
    if name.endswith(".toml") or "/" in name:
        p = Path(name)
        return str(p if p.is_absolute() else (study_file.parent / p).resolve())
    return name
