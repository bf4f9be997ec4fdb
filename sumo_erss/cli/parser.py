"""The ``sumo-erss`` argument parser: every command's options, and where its code is.

This module imports only the standard library, so that ``sumo-erss --help`` (and a typo's
usage message) stays fast: each command names its function as ``"module:function"`` in the
``sumo_erss.cli`` package (:func:`command`), and only the module of the command that runs
is imported, with its imports at its top. A command that starts SUMO says so
(``starts_sumo``): the SUMO versions are checked once before it runs.
"""

from __future__ import annotations

import argparse
import importlib
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, cast

if TYPE_CHECKING:
    Subparsers = argparse._SubParsersAction[argparse.ArgumentParser]
Command = Callable[[argparse.Namespace], int]


def command(spec: str) -> Command:
    """The function of ``"module:function"`` in the ``sumo_erss.cli`` package."""
    module, name = spec.split(":")
    return cast(Command, getattr(importlib.import_module(f"sumo_erss.cli.{module}"), name))


def _runs(p: argparse.ArgumentParser, spec: str, *, starts_sumo: bool = False) -> None:
    p.set_defaults(handler=spec, starts_sumo=starts_sumo)


class _VersionAction(argparse.Action):
    """``--version``: sumo-erss's version and the SUMO release (asked only when given)."""

    def __init__(self, option_strings: Sequence[str], dest: str, help: str | None = None):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, help=help)

    def __call__(self, parser: argparse.ArgumentParser, *args: object) -> None:
        command("version:print_version")(argparse.Namespace())
        parser.exit()


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sumo-erss",
        description="eRSS-RAMP motion planning co-simulated with Eclipse SUMO",
    )
    parser.add_argument(
        "--version", action=_VersionAction, help="print sumo-erss's and SUMO's versions"
    )
    sub = parser.add_subparsers(dest="command", required=True)
    _add_info(sub)
    _add_net(sub)
    _add_run(sub)
    _add_plot(sub)
    _add_reproduce(sub)
    _add_study(sub)
    _add_bench(sub)
    return parser


def _add_info(sub: Subparsers) -> None:
    rss = sub.add_parser("rss", help="RSS safe distances (Lemmas 1-2) for given speeds")
    rss.add_argument("--v-rear", type=float, default=25.0, help="rear speed, m/s")
    rss.add_argument("--v-front", type=float, default=20.0, help="front speed, m/s")
    rss.add_argument("--v-lat", type=float, default=0.5, help="approach lateral speed, m/s")
    rss.add_argument(
        "--preset", default="erss-ramp-paper", help="a preset of rss.preset (docs/errata.md, 8)"
    )
    rss.add_argument("--response-time", type=float, default=None, help="rho_rt, s")
    rss.add_argument("--delay", type=float, default=None, help="rho_cd, s")
    _runs(rss, "info:cmd_rss")

    _runs(sub.add_parser("scenarios", help="list bundled scenarios"), "info:cmd_scenarios")
    _runs(sub.add_parser("planners", help="list planners"), "info:cmd_planners")
    kp = sub.add_parser("kpis", help="list the KPI columns: unit, group, definition")
    _runs(kp, "info:cmd_kpis")


def _add_net(sub: Subparsers) -> None:
    net = sub.add_parser("net", help="SUMO networks: find their merge zones")
    nets = net.add_subparsers(dest="net_command", required=True)
    ni = nets.add_parser("inspect", help="list a network's merge zones; --toml prints a scenario")
    ni.add_argument("net", help="a .net.xml")
    ni.add_argument(
        "--toml",
        nargs="?",
        const="auto",
        default=None,
        metavar="ZONE",
        help="print a ready scenario file for ZONE (default: the longest on-ramp)",
    )
    _runs(ni, "networks:cmd_net_inspect")


def _add_run(sub: Subparsers) -> None:
    r = sub.add_parser("run", help="run one scenario with one planner")
    r.add_argument("scenario", nargs="?", help="bundled scenario name or path to a .toml")
    r.add_argument("--network", default=None, help="a .net.xml: run its merge zone, no TOML")
    r.add_argument("--sumocfg", default=None, help="a .sumocfg: its network, routes, begin/end")
    r.add_argument("--zone", default=None, help="the merge zone (sumo-erss net inspect)")
    r.add_argument(
        "--routes", nargs="+", default=None, metavar="FILE", help="background route files"
    )
    r.add_argument(
        "--demand",
        default=None,
        metavar="MAIN,RAMP",
        help="generated traffic with --network: veh/h per main lane, veh/h on the ramp",
    )
    r.add_argument("--planner", default=None, help="planner name (default: the scenario's)")
    r.add_argument("--seed", type=int, default=None, help="SUMO seed (default: the scenario's)")
    r.add_argument(
        "--set",
        action="append",
        metavar="KEY=VALUE",
        help="override a scenario field, e.g. background.demand=heavy",
    )
    r.add_argument("--out", default=None, help="folder for kpis.csv, trajectory.csv, run.json")
    _add_run_sumo_options(r)
    _runs(r, "run:cmd_run", starts_sumo=True)


def _add_run_sumo_options(r: argparse.ArgumentParser) -> None:
    """``run``'s options for sumo-gui, the backend and SUMO's own outputs and options."""
    r.add_argument("--gui", action="store_true", help="open sumo-gui (implies --backend traci)")
    r.add_argument(
        "--delay", type=float, default=None, metavar="MS", help="sumo-gui: delay per step, ms"
    )
    r.add_argument(
        "--gui-stay", action="store_true", help="sumo-gui: keep the window open at the end"
    )
    r.add_argument(
        "--show-rss",
        action="store_true",
        help="sumo-gui: draw the RSS distances, the plan and the pairs' states (docs/figures.md)",
    )
    r.add_argument("--backend", default="libsumo", choices=("libsumo", "traci"))
    r.add_argument(
        "--sumo-output",
        default=None,
        metavar="LIST",
        help="SUMO's own outputs into OUT/sumo/: fcd,tripinfo,summary,collision,ssm,lanechange",
    )
    r.add_argument(
        "--sumo-output-format",
        default=None,
        metavar="FMT",
        help="xml (default), csv or parquet",
    )
    r.add_argument(
        "--sumo-args",
        default=None,
        metavar="ARGS",
        help='other SUMO options, quoted, e.g. "--emission-output em.xml" (checked first)',
    )


def _add_plot(sub: Subparsers) -> None:
    pt = sub.add_parser("plot", help="draw the paper's figures for a run folder (viz extra)")
    pt.add_argument("run_dir", help="a folder written by 'run --out'")
    pt.add_argument("--format", default="png", help="comma-separated: png, pdf, svg (default png)")
    pt.add_argument(
        "--frame",
        default="lane",
        choices=("lane", "world"),
        help="paths in lane coordinates s, d (default) or world x, y",
    )
    pt.add_argument(
        "--width",
        default="two",
        choices=("one", "two"),
        help="a journal's one column (3.5 in) or two (7 in, default)",
    )
    pt.add_argument("--titles", action="store_true", help="a title on each figure (default none)")
    pt.add_argument("--dpi", type=int, default=200, help="PNG resolution, dots per inch (200)")
    _runs(pt, "run:cmd_plot")
    an = sub.add_parser("animate", help="an animation of a run folder in s, d (viz extra)")
    an.add_argument("run_dir", help="a folder written by 'run --out'")
    an.add_argument("--format", default="gif", help="gif (Pillow, default) or mp4 (needs ffmpeg)")
    an.add_argument("--fps", type=float, default=10.0, help="frames per second (default 10)")
    an.add_argument("--every", type=int, default=2, help="simulation steps per frame (default 2)")
    an.add_argument("--out", default=None, help="the file (default RUN_DIR/animation.FORMAT)")
    _runs(an, "run:cmd_animate")


def _add_reproduce(sub: Subparsers) -> None:
    rp = sub.add_parser("reproduce", help="the paper's merge and emergency studies + tables")
    rp.add_argument("--out", default="out/reproduce", help="output folder")
    rp.add_argument("--seeds", type=int, default=1, help="seeds per planner (mean over them)")
    rp.add_argument("--no-figures", action="store_true", help="tables only")
    _runs(rp, "reproduce:cmd_reproduce", starts_sumo=True)


def _add_study(sub: Subparsers) -> None:
    st = sub.add_parser("study", help="batch studies: sweeps over scenarios, planners, seeds")
    ss = st.add_subparsers(dest="study_command", required=True)
    r = ss.add_parser("run", help="run (or resume) a study into --out")
    r.add_argument("study", nargs="?", default=None, help="a study TOML (see studies/)")
    r.add_argument("--scenario", action="append", help="scenario name(s) or TOML path(s)")
    r.add_argument("--planner", action="append", help="planner name(s), comma separated")
    r.add_argument("--seeds", default=None, help="seeds, e.g. 1-20 or 1,3,5 (default 1)")
    r.add_argument(
        "--grid",
        action="append",
        metavar="KEY=V1,V2",
        help="sweep a scenario key, e.g. background.demand=light,medium",
    )
    r.add_argument("--set", action="append", metavar="KEY=VALUE", help="fix a key in every run")
    r.add_argument("--out", required=True, help="study folder (runs.csv, summary.csv)")
    r.add_argument("-j", "--jobs", type=int, default=None, help="worker processes (the cores)")
    r.add_argument(
        "--dask", default=None, metavar="local|tcp://HOST:PORT", help="run on a Dask cluster"
    )
    r.add_argument(
        "--run-timeout",
        type=float,
        default=None,
        metavar="S",
        help="wall-time limit per run (default 60 s + 2 s per simulated s)",
    )
    r.add_argument("--keep-runs", action="store_true", help="also write each run's folder")
    r.add_argument("--quiet", action="store_true", help="no progress output")
    _runs(r, "study:cmd_study_run", starts_sumo=True)
    rp = ss.add_parser("report", help="report.md and figures of a study folder (viz extra)")
    rp.add_argument("out_dir", help="a folder written by 'study run --out'")
    rp.add_argument("--format", default="png", help="figure formats: png,pdf,svg")
    _runs(rp, "study:cmd_study_report")


def _add_bench(sub: Subparsers) -> None:
    b = sub.add_parser("bench", help="performance ratios (docs/performance.md), side by side")
    b.add_argument("--quick", action="store_true", help="one repetition, fewer runs")
    b.add_argument("--json", default="bench.json", help="where to write the rows (bench.json)")
    _runs(b, "bench:cmd_bench", starts_sumo=True)
