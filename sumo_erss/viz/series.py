"""What the run figures and the study figures share: the ego's motion-state panels and
the speeds of the recorded vehicles, coloured by role."""

from __future__ import annotations

from typing import Any

import numpy as np

from sumo_erss.viz.run_data import RunData
from sumo_erss.viz.style import ROLE_COLOURS, ROLE_NAMES

# (trajectory column, axis label, scale): the paper's ego motion-state panels
MOTION_SERIES: tuple[tuple[str, str, float], ...] = (
    ("sideslip", "sideslip [rad]", 1.0),
    ("heading_error", "heading (to lane) [rad]", 1.0),
    ("steer", "front steering [deg]", float(np.degrees(1.0))),
    ("yaw_rate", "heading rate [rad/s]", 1.0),
)


def speeds_axes(ax: Any, data: RunData) -> dict[str, Any]:
    """Each recorded vehicle's speed, coloured by role (one legend entry per role)."""
    legend: dict[str, Any] = {}
    for _, rows in data.hist.groupby("id", sort=True):
        role = str(rows["role"].iloc[0])
        ego = role == "ego"
        (h,) = ax.plot(rows["t"], rows["speed"], color=ROLE_COLOURS.get(role, "0.4"),
                       lw=1.6 if ego else 0.8, ls="-." if role == "platoon" else "-",
                       zorder=3 if ego else 2)  # fmt: skip
        legend.setdefault(ROLE_NAMES.get(role, role), h)
    return legend
