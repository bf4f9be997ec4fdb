"""capacity_vph: the highest 5-min flow past the merge before breakdown (docs/kpis.md)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.metrics.capacity import capacity_kpis, interval_flows
from sumo_erss.runs import run


def _loops(path: Path, per_interval: list[tuple[int, float]], lanes: int = 2) -> Path:
    """A loops file as SUMO writes it: 1 s intervals per lane; ``per_interval`` gives the
    vehicles per lane per second and their speed for each 300 s interval."""
    lines = ["<detector>"]
    for k, (n, v) in enumerate(per_interval):
        for t in range(k * 300, (k + 1) * 300):
            for lane in range(lanes):
                speed = v if n > 0 else -1.0
                lines.append(
                    f'<interval begin="{t}.00" end="{t + 1}.00" id="l{lane}" '
                    f'nVehContrib="{n}" speed="{speed}"/>'
                )
    path.write_text("\n".join([*lines, "</detector>"]) + "\n")
    return path


@settings(max_examples=25, deadline=None)
@given(
    flows=st.lists(st.integers(0, 1), min_size=2, max_size=5),
    drop=st.integers(1, 4),
)
def test_capacity_is_the_highest_flow_before_the_first_speed_drop(
    tmp_path_factory: pytest.TempPathFactory, flows: list[int], drop: int
) -> None:
    speeds = [30.0 if i < drop else 5.0 for i in range(len(flows))]
    path = _loops(tmp_path_factory.mktemp("c") / "loops.xml", list(zip(flows, speeds, strict=True)))
    k = capacity_kpis(path)
    broke = drop < len(flows) and flows[drop - 1] > 0 and flows[drop] > 0
    before = flows[:drop] if broke else flows
    assert k["capacity_vph"] == pytest.approx(max(before) * 2 * 3600.0)
    assert k["capacity_vph_per_lane"] == pytest.approx(max(before) * 3600.0)
    assert k["capacity_breakdown"] == (1.0 if broke else 0.0)
    assert (
        (k["capacity_breakdown_t_s"] == drop * 300.0)
        if broke
        else math.isnan(k["capacity_breakdown_t_s"])
    )


def test_a_run_shorter_than_one_interval_has_no_capacity(tmp_path: Path) -> None:
    path = tmp_path / "loops.xml"
    path.write_text(
        '<detector><interval begin="0" end="1" id="a" nVehContrib="1" speed="30"/></detector>'
    )
    assert interval_flows(path) == (1, [])
    assert math.isnan(capacity_kpis(path)["capacity_vph"])


def test_merge_capacity_counts_the_first_demand_steps_in_free_flow() -> None:
    """Two 5-min steps of merge-capacity (2 x 1000 + 200, then 2 x 1150 + 300 veh/h): no
    breakdown, the capacity is the second step's flow, within what SUMO inserted."""
    res = run("merge-capacity", overrides={"sim.warmup_s": 600.0, "sim.duration_s": 5.0})
    k = res.kpis
    assert k["capacity_breakdown"] == 0.0 and math.isnan(k["capacity_breakdown_t_s"])
    assert 2200.0 < k["capacity_vph"] <= 2600.0 + 100.0
    assert k["capacity_vph_per_lane"] == pytest.approx(k["capacity_vph"] / 2)
