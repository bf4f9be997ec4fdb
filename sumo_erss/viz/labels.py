"""Axis labels from the metric registry (metrics/registry.py: each KPI's name and unit)
and from a swept scenario key's own name (its unit from the name's suffix)."""

from __future__ import annotations

from sumo_erss.metrics.kpis import ALL_METRICS

#: a name's unit suffix and the unit it stands for (the project's naming rule)
_SUFFIX_UNITS: tuple[tuple[str, str], ...] = (
    ("_mps2", "m/s²"),
    ("_mps3", "m/s³"),
    ("_mps", "m/s"),
    ("_radps", "rad/s"),
    ("_rad", "rad"),
    ("_deg", "deg"),
    ("_1pm", "1/m"),
    ("_vph", "veh/h"),
    ("_ms", "ms"),
    ("_m", "m"),
    ("_s", "s"),
)
#: units of the registry written as a reader of a paper expects them
_UNIT_TEXT = {"m/s^2": "m/s²", "m/s^3": "m/s³", "bool": "-", "count": "-"}


def _split_unit(name: str) -> tuple[str, str]:
    """(the name without its unit suffix, the unit); a share or a count is '-'."""
    for suffix, unit in _SUFFIX_UNITS:
        if name.endswith(suffix):
            return name[: -len(suffix)], unit
    return name, "-"


def metric_label(name: str) -> str:
    """A KPI's axis label: its words, the paper's symbol where the registry gives one
    ('ML: ...'), the registry's unit: ``merge length ML [m]``."""
    metric = next((m for m in ALL_METRICS if m.name == name), None)
    words, unit = _split_unit(name)
    words = words.replace("_", " ")
    if metric is None:
        return f"{words} [{unit}]"
    head = metric.description.split(":", 1)[0]
    symbol = f" {head}" if ":" in metric.description and head.isupper() and len(head) <= 4 else ""
    return f"{words}{symbol} [{_UNIT_TEXT.get(metric.unit, metric.unit)}]"


def key_label(key: str) -> str:
    """A swept scenario key's axis label: ``background.connected_share`` reads
    ``connected share (background) [-]``, ``rss.response_time_s`` ``response time (rss) [s]``."""
    section, _, field = key.rpartition(".")
    words, unit = _split_unit(field)
    where = f" ({section})" if section else ""
    if unit == "-" and not words.endswith(("share", "prob")):
        return f"{words.replace('_', ' ')}{where}"  # a name (a demand level, a preset)
    return f"{words.replace('_', ' ')}{where} [{unit}]"
