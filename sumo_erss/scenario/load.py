"""Load a scenario TOML into :class:`ScenarioConfig`, with ``--set key=value`` overrides.

Every error is an :class:`InputError` naming the file, the field and what is
allowed. Relative paths in the TOML are resolved against the TOML's folder.
Override keys are dotted paths into the TOML, e.g. ``background.demand``,
``rss.response_time_s`` or ``vehicles.<id>.speed_mps``; the value is parsed
with the type of the field it sets.
"""

from __future__ import annotations

import dataclasses
import enum
import tomllib
import types
import typing
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from sumo_erss.comm.v2v import V2VConfig
from sumo_erss.errors import InputError
from sumo_erss.planning.config import PlannerConfig
from sumo_erss.safety.params import RSS_PRESETS, RssParams, rss_preset
from sumo_erss.scenario.automation import AutomationConfig
from sumo_erss.scenario.catalogue import from_package_ref
from sumo_erss.scenario.config import (
    BackgroundConfig,
    RoadConfig,
    ScenarioConfig,
    SimConfig,
    VehicleConfig,
)
from sumo_erss.scenario.drivers import with_drivers
from sumo_erss.scenario.zone_fill import default_warmup_s, fill_from_zone
from sumo_erss.vehicle.actuator import ActuatorParams
from sumo_erss.vehicle.platoon import CaccParams

_SECTIONS: dict[str, type] = {
    "sim": SimConfig,
    "road": RoadConfig,
    "planner": PlannerConfig,
    "rss": RssParams,
    "v2v": V2VConfig,
    "platoon": CaccParams,
    "actuator": ActuatorParams,
    "automation": AutomationConfig,
}


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _parse_scalar(text: str, tp: Any, where: str, flag: str = "--set") -> Any:
    """Parse an override string for a field of type ``tp``."""
    try:
        if tp is bool:
            low = text.strip().lower()
            if low in ("true", "1", "yes", "on"):
                return True
            if low in ("false", "0", "no", "off"):
                return False
            raise ValueError(text)
        if tp is int:
            return int(text)
        if tp is float:
            return float(text)
        if tp is str or _is_enum(tp):
            return text  # an enum field checks its value itself
        origin = typing.get_origin(tp)
        if origin is tuple:
            return [part.strip() for part in text.split(",") if part.strip()]
    except ValueError:
        raise InputError(f"{flag} {where}: {text!r} is not a valid {_type_name(tp)}") from None
    raise InputError(f"{flag} {where}: this field cannot be set from the command line")


def _is_enum(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, enum.Enum)


def _coerce(value: Any, tp: Any, where: str, file: Path) -> Any:
    """Check/convert a TOML value against a field type."""
    origin = typing.get_origin(tp)
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise InputError(f"{file}: {where}: must be a number, got {value!r}")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(f"{file}: {where}: must be an integer, got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise InputError(f"{file}: {where}: must be true or false, got {value!r}")
        return value
    if tp is str or _is_enum(tp):
        if not isinstance(value, str):
            raise InputError(f"{file}: {where}: must be a string, got {value!r}")
        return value  # an enum field checks its value itself (naming the allowed values)
    if origin is tuple:
        if not isinstance(value, list | tuple) or not all(isinstance(v, str) for v in value):
            raise InputError(f"{file}: {where}: must be a list of strings, got {value!r}")
        return tuple(value)
    if origin in (typing.Union, types.UnionType):
        return value
    raise InputError(f"{file}: {where}: unsupported value {value!r}")


def _with_preset(data: Mapping[str, Any], file: Path) -> Mapping[str, Any]:
    """[rss]: the preset's values, then the keys the table gives itself."""
    name = data.get("preset")
    if not name:
        return data
    if not isinstance(name, str) or name not in RSS_PRESETS:
        raise InputError(
            f"{file}: rss.preset: unknown name {name!r}; allowed: {', '.join(RSS_PRESETS)}"
        )
    base = {f.name: getattr(rss_preset(name), f.name) for f in dataclasses.fields(RssParams)}
    return {**base, **data}


def _build(cls: type, data: Mapping[str, Any], where: str, file: Path) -> Any:
    if not isinstance(data, Mapping):
        raise InputError(f"{file}: [{where}] must be a table")
    if cls is RssParams:
        data = _with_preset(data, file)
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls)]
    unknown = sorted(set(data) - set(names))
    if unknown:
        raise InputError(
            f"{file}: [{where}] unknown key {unknown[0]!r}; allowed: {', '.join(names)}"
        )
    kwargs = {k: _coerce(v, hints[k], f"{where}.{k}", file) for k, v in data.items()}
    try:
        return cls(**kwargs)
    except ValueError as exc:
        raise InputError(f"{file}: {exc}") from None


def _schema_type(path: Sequence[str], raw: Mapping[str, Any], flag: str = "--set") -> Any:
    """The field type an override key points to (raises InputError if unknown)."""
    key = ".".join(path)
    head = path[0]
    top = {
        "name": str,
        "description": str,
        "seed": int,
        "network": str,
    }
    if len(path) == 1 and head in top:
        return top[head]
    if head in _SECTIONS and len(path) == 2:
        cls = _SECTIONS[head]
        hints = typing.get_type_hints(cls)
        if path[1] in hints:
            return hints[path[1]]
        allowed = ", ".join(f.name for f in dataclasses.fields(cls))
        raise InputError(f"{flag} {key}: unknown key; allowed under {head}: {allowed}")
    if head == "background" and len(path) == 2 and path[1] in _BACKGROUND_SCALARS:
        return _BACKGROUND_SCALARS[path[1]]
    if head == "vehicles" and len(path) == 3:
        ids = [v.get("id") for v in raw.get("vehicles", [])]
        if path[1] not in ids:
            raise InputError(f"{flag} {key}: no vehicle {path[1]!r}; vehicles: {', '.join(ids)}")
        hints = typing.get_type_hints(VehicleConfig)
        if path[2] in hints and path[2] != "id":
            return hints[path[2]]
        allowed = ", ".join(f.name for f in dataclasses.fields(VehicleConfig) if f.name != "id")
        raise InputError(f"{flag} {key}: unknown key; allowed under vehicles.<id>: {allowed}")
    sections = ", ".join(
        [
            *top,
            *_SECTIONS,
            *(f"background.{k}" for k in _BACKGROUND_SCALARS),
            "vehicles.<id>.<field>",
        ]
    )
    raise InputError(f"{flag} {key}: unknown key; allowed: {sections}")


def apply_overrides(
    raw: dict[str, Any], overrides: Mapping[str, str | Sequence[str]], flag: str = "--set"
) -> dict[str, Any]:
    """Apply dotted ``key=value`` overrides to a raw TOML dict: values as strings (a list
    field splits at commas), or a list of strings for a list field (kept as it is, so an
    item may hold a comma, e.g. a SUMO option's value). Errors name the keys as ``flag``
    (``--set``, ``--grid``, a study file's ``[grid]``) gives them."""
    out = {k: (dict(v) if isinstance(v, dict) else v) for k, v in raw.items()}
    out["vehicles"] = [dict(v) for v in raw.get("vehicles", [])]
    # a preset given on the command line replaces the file's [rss] values (its own keys,
    # given too, still override it): applied first
    for key, text in sorted(overrides.items(), key=lambda kv: kv[0] != "rss.preset"):
        path = key.split(".")
        if key == "rss.preset":
            out["rss"] = {"preset": str(text)}
            continue
        tp = _schema_type(path, out, flag)
        if isinstance(text, list | tuple) and typing.get_origin(tp) is tuple:
            value: Any = [str(t) for t in text]
        else:
            value = _parse_scalar(str(text), tp, key, flag)
        if len(path) == 1:
            out[path[0]] = value
        elif path[0] == "vehicles":
            for v in out["vehicles"]:
                if v.get("id") == path[1]:
                    v[path[2]] = value
        else:
            section = out.setdefault(path[0], {})
            if not isinstance(section, dict):
                raise InputError(f"{flag} {key}: [{path[0]}] is not a table in the scenario")
            section[path[1]] = value
    return out


def parse_overrides(items: Sequence[str]) -> dict[str, str]:
    """``["a.b=1", ...]`` -> ``{"a.b": "1"}`` (InputError on a missing '=')."""
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise InputError(f"--set {item!r}: expected key=value, e.g. background.demand=heavy")
        out[key.strip()] = value.strip()
    return out


def _path(base: Path, value: Any, where: str, file: Path, *, must_exist: bool = True) -> Path:
    if not isinstance(value, str) or not value:
        raise InputError(f"{file}: {where}: must be a file path string, got {value!r}")
    try:
        packaged = from_package_ref(value)  # sumo_erss:networks/... wherever it is installed
    except InputError as exc:
        raise InputError(f"{file}: {where}: {exc}") from None
    p = packaged if packaged is not None else Path(value)
    p = p if p.is_absolute() else (base / p)
    p = p.resolve()
    if must_exist and not p.is_file():
        raise InputError(f"{file}: {where}: file not found: {p}")
    return p


def read_toml(path: Path) -> dict[str, Any]:
    """A TOML file's content; InputError naming the file if it is not TOML or not UTF-8."""
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: malformed TOML ({exc})") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file") from None


_TOP_KEYS = ("name", "description", "network", "additional", "seed", "background", "vehicles")


def load_scenario(
    path: Path, overrides: Mapping[str, str | Sequence[str]] | None = None
) -> ScenarioConfig:
    """Read ``path`` (TOML), apply overrides, validate, and resolve file paths."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: scenario file not found")
    data = apply_overrides(read_toml(path), overrides or {})
    data = _fill_from_zone(data, path)
    _check_top_level(data, path)
    base = path.parent
    sections = {
        name: _build(cls, data.get(name, {}), name, path) for name, cls in _SECTIONS.items()
    }
    background = _background(data.get("background", {}), base, path)
    if background.demand != "none" and "warmup_s" not in data.get("sim", {}):
        network = _path(base, data["network"], "network", path)
        warmup = default_warmup_s(network, sections["road"])
        sections["sim"] = dataclasses.replace(sections["sim"], warmup_s=warmup)
    vehicles_raw = data["vehicles"]
    if not isinstance(vehicles_raw, list):
        raise InputError(f"{path}: vehicles must be an array of tables ([[vehicles]])")
    vehicles = tuple(
        _build(VehicleConfig, v, f"vehicles[{i}]", path) for i, v in enumerate(vehicles_raw)
    )
    additional = data.get("additional", [])
    if not isinstance(additional, list):
        raise InputError(f"{path}: additional must be a list of file paths")
    try:
        cfg = ScenarioConfig(
            name=_coerce(data["name"], str, "name", path),
            description=_coerce(data.get("description", ""), str, "description", path),
            network=_path(base, data["network"], "network", path),
            additional=tuple(
                _path(base, a, f"additional[{i}]", path) for i, a in enumerate(additional)
            ),
            seed=_coerce(data.get("seed", 1), int, "seed", path),
            background=background,
            vehicles=vehicles,
            **sections,  # sim, road, planner, rss, v2v, platoon, actuator, automation
            source=path.resolve(),
        )
    except InputError:
        raise  # it names the file already
    except ValueError as exc:
        raise InputError(f"{path}: {exc}") from None
    return with_drivers(cfg, path)  # the background's vTypes (scenario/drivers.py)


def _fill_from_zone(data: dict[str, Any], path: Path) -> dict[str, Any]:
    """``[road] zone = "auto"`` (or a zone id): the lanes and the ego from the network's
    merge zone (``zone_fill.py``)."""
    road = data.get("road")
    if not isinstance(road, dict) or not road.get("zone"):
        return data
    if not isinstance(data.get("network"), str):
        raise InputError(f"{path}: road.zone needs network = the .net.xml")
    net = _path(path.parent, data["network"], "network", path)
    return fill_from_zone(data, net, str(road["zone"]))


def _check_top_level(data: Mapping[str, Any], path: Path) -> None:
    allowed_top = {*_TOP_KEYS, *_SECTIONS}
    unknown = sorted(set(data) - allowed_top)
    if unknown:
        raise InputError(
            f"{path}: unknown top-level key {unknown[0]!r}; "
            f"allowed: {', '.join(sorted(allowed_top))}"
        )
    for req in ("name", "network", "road", "vehicles"):
        if req not in data or (req == "vehicles" and not data["vehicles"]):
            raise InputError(f"{path}: missing required key {req!r}")


def _background(bg: object, base: Path, path: Path) -> BackgroundConfig:
    """The ``[background]`` table: the demand level and its route files."""
    if not isinstance(bg, Mapping):
        raise InputError(f"{path}: [background] must be a table")
    keys = {"routes", "rss_presets", *_BACKGROUND_SCALARS}
    unknown = sorted(set(bg) - keys)
    if unknown:
        raise InputError(
            f"{path}: [background] unknown key {unknown[0]!r}; allowed: {', '.join(sorted(keys))}"
        )
    routes_raw = bg.get("routes", {})
    if not isinstance(routes_raw, Mapping):
        raise InputError(f"{path}: background.routes must be a table demand = file(s)")
    routes = tuple(
        (level, _path(base, f, f"background.routes.{level}", path))
        for level, files in routes_raw.items()
        for f in (files if isinstance(files, list) else [files])
    )
    values: dict[str, Any] = {}
    for key, tp in _BACKGROUND_SCALARS.items():
        if key not in bg:
            continue
        value = bg[key]
        if tp is float and (isinstance(value, bool) or not isinstance(value, int | float | str)):
            raise InputError(f"{path}: background.{key}: must be a number, got {value!r}")
        if tp is str and not isinstance(value, str):
            raise InputError(f"{path}: background.{key}: must be a string, got {value!r}")
        try:
            values[key] = tp(value)
        except ValueError:
            raise InputError(f"{path}: background.{key}: must be a number, got {value!r}") from None
    presets = bg.get("rss_presets", {})
    if not isinstance(presets, Mapping) or not all(isinstance(v, str) for v in presets.values()):
        raise InputError(f"{path}: background.rss_presets must be a table vType = preset name")
    try:
        return BackgroundConfig(routes=routes, rss_presets=tuple(sorted(presets.items())), **values)
    except ValueError as exc:
        raise InputError(f"{path}: {exc}") from None


#: the [background] keys that take one value (and can be set with --set)
_BACKGROUND_SCALARS: dict[str, type] = {
    "demand": str,
    "scale": float,
    "connected_share": float,
    "non_responsive_share": float,
    "rss_preset": str,
    "drivers": str,
    "driver_tuning": str,
}
