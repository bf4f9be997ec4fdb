"""Paper-ready run figures (issue 33), checked in the SVG's text: paths in lane
coordinates (s, d) with a tick each second, one legend entry per kind of mark, no
baked-in title, journal column widths, fonts embedded in the PDF, small multiples."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest

import sumo_erss
from sumo_erss.errors import InputError
from sumo_erss.viz.figures import Frame, plot_run, plot_study
from sumo_erss.viz.paths import ticks
from sumo_erss.viz.run_data import RunData
from sumo_erss.viz.style import Column, FigureStyle

SVG = "{http://www.w3.org/2000/svg}"


def svg_texts(path: Path) -> list[str]:
    return [t.text or "" for t in ET.parse(path).iter(f"{SVG}text")]


def svg_legend(path: Path) -> list[str]:
    """The texts of the figure's legend(s), in order."""
    out: list[str] = []
    for g in ET.parse(path).iter(f"{SVG}g"):
        if re.fullmatch(r"legend_\d+", g.get("id", "")):
            out += [t.text or "" for t in g.iter(f"{SVG}text")]
    return out


@pytest.fixture(scope="module")
def a10(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("a10") / "run"
    sumo_erss.run("a10kw-east", planner="eramp-nc").write(out)
    return out


def test_a10kw_east_paths_in_lane_coordinates_one_entry_per_kind(a10: Path) -> None:
    plot_run(a10, ("svg",))
    svg = a10 / "paths.svg"
    legend = svg_legend(svg)
    assert len(legend) == len(set(legend)), legend  # one entry per kind, none repeated
    for entry in ("ego", "1 s ticks", "T_LC^dec", "merge end", "planned sigmoid",
                  "P_c (sigmoid centre)", "lane boundary", "merge lane",
                  "end of the merge lane"):  # fmt: skip
        assert entry in legend, entry
    texts = svg_texts(svg)
    assert "s along the target lane [m]" in texts and "d across it [m]" in texts
    assert not any("seed" in t for t in texts)  # no baked-in title
    assert "3 s" in texts  # the ego's ticks say their time every 5 s


def test_a_tick_every_second_on_every_trace(tmp_path: Path) -> None:
    sumo_erss.run("merge", planner="eramp-nc").write(tmp_path)
    data = RunData(tmp_path)
    for _, rows in data.hist.groupby("id"):
        t = rows["t"].to_numpy()
        tk = ticks(rows)["t"].to_numpy()
        assert len(tk) == int(t.max()) - int(-(-t.min() // 1)) + 1  # every full second
        assert (abs(tk - tk.round()) < 1e-6).all()
    assert set(data.hist["role"]) == {"ego", "main"}


def test_titles_world_frame_and_column_widths(a10: Path) -> None:
    one = FigureStyle(column=Column.ONE, titles=True)
    plot_run(a10, ("svg",), Frame.WORLD, one)
    svg = a10 / "paths.svg"
    texts = svg_texts(svg)
    assert "x [m]" in texts and "y [m]" in texts
    assert any("a10kw-east / eramp-nc / seed 1" in t for t in texts)  # asked for
    width = ET.parse(svg).getroot().get("width", "")
    assert width == "252pt"  # 3.5 in
    plot_run(a10, ("svg",))
    assert ET.parse(a10 / "paths.svg").getroot().get("width") == "504pt"  # 7 in


def test_pdf_fonts_are_embedded_truetype(a10: Path) -> None:
    (pdf,) = [p for p in plot_run(a10, ("pdf",)) if p.stem == "paths"]
    raw = pdf.read_bytes()
    assert b"/FontFile2" in raw  # TrueType embedded (Type 42)
    assert b"/Type3" not in raw


def test_bad_style_is_an_input_error() -> None:
    with pytest.raises(InputError, match="figure dpi"):
        FigureStyle(dpi=10)


def test_many_runs_are_small_multiples_not_a_legend_per_vehicle(tmp_path: Path) -> None:
    rows = []
    for planner in ("eramp-c", "eramp-nc", "sumo"):
        sumo_erss.run("emergency-brake", planner=planner).write(tmp_path / planner)
        rows.append({"planner": planner, "run_dir": planner})
    paths = plot_study(tmp_path, "emergency", pd.DataFrame(rows))
    assert [p.name for p in paths] == [f"emergency_{s}.png" for s in ("paths", "motion", "speeds")]
    vehicles = pd.read_csv(tmp_path / "sumo" / "trajectory.csv")["id"].nunique()
    assert vehicles >= 5  # the emergency platoon: many vehicles, three planners
    plot_study(tmp_path, "svg", pd.DataFrame(rows), ("svg",))
    legend = svg_legend(tmp_path / "svg_speeds.svg")
    assert set(legend) <= {"ego", "platoon vehicle", "main-lane vehicle", "scripted obstacle"}
    assert len(legend) == len(set(legend))
    texts = svg_texts(tmp_path / "svg_speeds.svg")
    assert {"eramp-c", "eramp-nc", "sumo"} <= set(texts)  # one panel per planner


def _table() -> pd.DataFrame:
    """A study's runs: two planners, a swept response time and a pooled loss, n = 2 at
    0.5 s and 6 at 0.83 s for eramp-nc."""
    rows = []
    for planner, n_by_value in (("eramp-nc", {0.5: 2, 0.83: 6}), ("sumo", {0.5: 3, 0.83: 3})):
        for value, n in n_by_value.items():
            for k in range(n):
                status = "completed" if k % 3 else "merge_failed"
                rows.append({"scenario": "merge", "planner": planner, "seed": k + 1,
                             "rss.response_time_s": value, "v2v.loss_prob": 0.1 * (k % 2),
                             "status": status, "merge_length_m": 40.0 + k,
                             "merge_time_s": 2.5 + 0.1 * k})  # fmt: skip
    return pd.DataFrame(rows)


def test_study_figures_registry_labels_points_n_and_pooled_axes(tmp_path: Path) -> None:
    from sumo_erss.studies.intervals import wilson_ci
    from sumo_erss.viz.study_figures import box_plots, completion_plot

    params = ("rss.response_time_s", "v2v.loss_prob")
    (box,) = box_plots(_table(), "rss.response_time_s", tmp_path, ("svg",), params=params)
    texts = svg_texts(box)
    assert "merge length ML [m]" in texts and "merge time MT [s]" in texts
    assert "response time (rss) [s]" in texts  # not the raw key
    # completed runs per group: eramp-nc 0.5 s: 1 of 2, 0.83 s: 4 of 6; sumo: 2 of 3 each
    n_texts = sorted(t for t in texts if t.startswith("n="))
    assert n_texts == ["n=1", "n=1", "n=2", "n=2", "n=2", "n=2", "n=4", "n=4"]
    assert any("pooled over seeds and loss prob (v2v) [-]" in t for t in texts)
    assert svg_legend(box) == ["eramp-nc", "sumo"]
    (everything,) = box_plots(_table(), None, tmp_path, ("svg",), params=params)
    assert "all" not in svg_texts(everything) and "planner" in svg_texts(everything)
    (share,) = completion_plot(_table(), "rss.response_time_s", tmp_path, ("svg",),
                               params=params, interval=wilson_ci)  # fmt: skip
    texts = svg_texts(share)
    assert "completed share of runs [-]" in texts and "n=2" in texts and "n=6" in texts
    assert any("95 % Wilson intervals from n = 3" in t for t in texts)


def test_no_interval_below_3_runs_and_wilson_from_3() -> None:
    from sumo_erss.studies.intervals import wilson_ci
    from sumo_erss.viz.study_figures import _shares

    rates, counts, cis = _shares(_table(), "rss.response_time_s", "eramp-nc", [0.5, 0.83],
                                 wilson_ci)  # fmt: skip
    assert counts == [2, 6] and rates == [0.5, 4 / 6]
    assert all(v != v for v in cis[0])  # NaN: no interval at n = 2
    assert cis[1] == wilson_ci(4, 6) and 0.0 <= cis[1][0] < 4 / 6 < cis[1][1] <= 1.0
