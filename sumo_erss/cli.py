"""Command line: ``sumo-erss`` (also ``python -m sumo_erss``). A thin layer over the API.

Exit codes: 0 ok, 1 a run failed (its status says why), 2 bad input.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import signal
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from sumo_erss.errors import InputError

if TYPE_CHECKING:
    from sumo_erss.sim.cosim import GuiOptions


def _cmd_rss(args: argparse.Namespace) -> int:
    from sumo_erss.safety.params import VehicleSize, rss_preset
    from sumo_erss.safety.rss import safe_lateral_distance, safe_longitudinal_distance

    for flag, value in (("--v-rear", args.v_rear), ("--v-front", args.v_front)):
        if not math.isfinite(value) or not 0.0 <= value <= 70.0:
            raise InputError(f"rss {flag}: must be a speed in [0, 70] m/s, got {value}")
    if not math.isfinite(args.v_lat) or not 0.0 <= args.v_lat <= 10.0:
        raise InputError(f"rss --v-lat: must be a lateral speed in [0, 10] m/s, got {args.v_lat}")
    try:
        p = rss_preset(args.preset)
        if args.response_time is not None:
            p = p.with_(response_time_s=args.response_time)
        if args.delay is not None:
            p = p.with_(comm_delay_s=args.delay)
    except ValueError as exc:  # the preset's name or a value out of its range
        raise InputError(f"rss: {exc}") from None
    size = VehicleSize()
    d_long = float(
        safe_longitudinal_distance(args.v_rear, args.v_front, p, p, size.length_m, size.length_m)
    )
    d_lat = float(safe_lateral_distance(args.v_lat, -args.v_lat, p, p, size.width_m, size.width_m))
    print(f"RSS preset {args.preset}: {p}")
    print(f"D_rss^long (rear {args.v_rear} m/s behind front {args.v_front} m/s): {d_long:.3f} m")
    print(f"D_rss^lat  (both drifting together at {args.v_lat} m/s):          {d_lat:.3f} m")
    return 0


def _cmd_scenarios(args: argparse.Namespace) -> int:
    from sumo_erss.scenario.catalogue import bundled, describe

    for name, path in bundled().items():
        print(f"{name:<20} {describe(path)}")
    return 0


def _cmd_planners(args: argparse.Namespace) -> int:
    from sumo_erss.planning.registry import planner_entries

    for entry in planner_entries():
        print(f"{entry.name:<12} {entry.summary}")
    return 0


def _cmd_kpis(args: argparse.Namespace) -> int:
    from sumo_erss.metrics.kpis import ALL_METRICS

    for m in ALL_METRICS:
        print(f"{m.name:<28} {m.unit:<7} {m.group.value:<8} {m.description}")
    return 0


def _format_kpis(row: dict[str, object]) -> str:
    lines = []
    for key, value in row.items():
        if isinstance(value, float):
            text = "" if value != value else f"{value:.4g}"  # NaN -> empty: does not apply
        else:
            text = str(value)
        lines.append(f"  {key:<28} {text}")
    return "\n".join(lines)


def _cmd_net_inspect(args: argparse.Namespace) -> int:
    from sumo_erss.road.zones import zones_of
    from sumo_erss.scenario.zone_scenario import zone_scenario, zone_toml

    net = Path(args.net)
    if args.toml is not None:
        zone = None if args.toml == "auto" else args.toml
        # the file is saved where the command runs: its paths are relative to this folder
        print(zone_toml(zone_scenario(net, zone), base=Path.cwd()), end="")
        return 0
    zones = zones_of(net)
    if not zones:
        print(f"{net}: no merge zone (no lane ends while a neighbour goes on)")
        return 0
    print(f"{'zone':<22} {'kind':<10} {'length_m':>8} {'limit_mps':>9} {'ramp_mps':>8} "
          f"{'width_m':>7} {'curv_1pm':>8}  ramp edge / merge lanes / target lanes")  # fmt: skip
    for z in zones:
        print(
            f"{z.id:<22} {z.kind.value:<10} {z.merge_length_m:8.1f} {z.speed_limit_mps:9.1f} "
            f"{z.ramp_speed_mps:8.1f} {z.lane_width_m:7.2f} {z.max_curvature_1pm:8.4f}  "
            f"{z.ramp_edge or '-'} / {','.join(z.merge_lanes)} / {','.join(z.target_lanes)}"
        )
        if z.not_supported:
            print(f"{'':<22} not supported: {z.not_supported}")
    return 0


def _demand(text: str | None) -> tuple[float, float] | None:
    """``--demand MAIN,RAMP`` (veh/h per main lane, veh/h on the ramp)."""
    if text is None:
        return None
    parts = text.split(",")
    try:
        main, ramp = (float(p) for p in parts) if len(parts) == 2 else (math.nan, math.nan)
    except ValueError:
        main = ramp = math.nan
    if not (math.isfinite(main) and math.isfinite(ramp)):
        raise InputError(f"--demand: expected MAIN,RAMP in veh/h (e.g. 500,150), got {text!r}")
    return main, ramp


def _scenario_source(args: argparse.Namespace, tmp: Path) -> str:
    """The scenario to run: the positional name/TOML, or one written into ``tmp`` for a
    merge zone of ``--network`` / ``--sumocfg``."""
    from sumo_erss.scenario.sumocfg import read_sumocfg
    from sumo_erss.scenario.zone_scenario import zone_scenario, zone_toml

    given = [x for x in (args.scenario, args.network, args.sumocfg) if x]
    if len(given) != 1:
        raise InputError("run: give one of a scenario (name or .toml), --network or --sumocfg")
    if args.scenario:
        if args.zone or args.routes or args.demand:
            raise InputError("--zone / --routes / --demand: only with --network or --sumocfg")
        return str(args.scenario)
    if args.network:
        cfg = zone_scenario(
            Path(args.network),
            args.zone,
            [Path(r) for r in args.routes or []],
            demand_vph=_demand(args.demand),
        )
    else:
        sc = read_sumocfg(Path(args.sumocfg))
        # SUMO's end -1 (or none) means "no end": a run lasts until the merge, 120 s at most
        ends = sc.end_s is not None and sc.end_s > sc.begin_s
        duration = min(sc.end_s - sc.begin_s, 120.0) if ends and sc.end_s else 120.0
        cfg = zone_scenario(
            sc.net_file,
            args.zone,
            [*sc.route_files, *(Path(r) for r in args.routes or [])],
            duration_s=max(duration, 1.0),
            warmup_s=sc.begin_s,
            additional=sc.additional_files,
            step_length_s=0.1 if sc.step_length_s is None else sc.step_length_s,
            demand_vph=_demand(args.demand),
        )
    path = tmp / "scenario.toml"
    path.write_text(zone_toml(cfg), encoding="utf-8")
    return str(path)


def _gui(args: argparse.Namespace) -> bool | GuiOptions:
    """--gui with its --delay / --gui-stay (InputError for those without --gui)."""
    from sumo_erss.sim.cosim import GuiOptions

    if not args.gui:
        if args.delay is not None or args.gui_stay:
            raise InputError("--delay / --gui-stay: only with --gui")
        return False
    delay = 0.0 if args.delay is None else args.delay
    if not math.isfinite(delay) or not 0.0 <= delay <= 10000.0:
        raise InputError(f"--delay: must be in [0, 10000] ms per step, got {delay}")
    return GuiOptions(delay_ms=delay, stay=args.gui_stay)


def _cmd_run(args: argparse.Namespace) -> int:
    import tempfile

    with tempfile.TemporaryDirectory(prefix="sumo-erss-zone-") as tmp:
        return _run_one(args, _scenario_source(args, Path(tmp)))


def _run_one(args: argparse.Namespace, scenario: str) -> int:
    from contextlib import nullcontext

    from sumo_erss.api import run
    from sumo_erss.metrics.export import claim_folder, figures_in
    from sumo_erss.scenario.load import parse_overrides

    overrides: dict[str, Any] = dict(parse_overrides(args.set or []))
    out = Path(args.out) if args.out else None
    if args.sumo_output is not None:
        overrides["sim.sumo_outputs"] = args.sumo_output
    if args.sumo_output_format is not None:
        overrides["sim.sumo_output_format"] = args.sumo_output_format
    if args.sumo_args is not None:
        overrides["sim.sumo_args"] = shlex.split(args.sumo_args)  # values may hold commas
    if (args.sumo_output or overrides.get("sim.sumo_outputs")) and out is None:
        raise InputError("--sumo-output: give --out, the run folder SUMO's files go into")
    with claim_folder(out) if out is not None else nullcontext():
        result = run(
            scenario,
            planner=args.planner,
            seed=args.seed,
            overrides=overrides,
            backend=args.backend,
            gui=_gui(args),
        )
        try:
            if out is not None:
                result.write(out)
        finally:
            result.discard_sumo_files()
    args.written = out is not None  # an interrupt from here on: the run folder is written
    if result.traceback and "SumoError" not in result.traceback.strip().splitlines()[-1]:
        kept = f" (kept in {out / 'run.json'})" if out is not None else ""  # a bug of ours
        print(f"{result.traceback}sumo-erss: internal error in the run{kept}", file=sys.stderr)
    row = {str(k): v for k, v in result.kpi_row().iloc[0].to_dict().items()}
    print(
        f"{result.scenario} / {result.planner} / seed {result.seed}: {result.status} "
        f"({result.reason})"
    )
    print(_format_kpis(row))
    t = result.timing
    print(
        f"  wall {t['wall_s']:.2f} s for {t['sim_s']:.1f} simulated s "
        f"({t['sim_s_per_wall_s']:.1f} sim-s per wall-s)"
    )
    if out is not None:
        print(f"wrote {out / 'kpis.csv'}, {out / 'trajectory.csv'}, {out / 'run.json'}")
        for path in result.sumo_files.values():
            print(f"wrote {out / 'sumo' / path.name}")
        for fig in figures_in(out):
            print(f"kept {fig} (from the previous run; draw it again with sumo-erss plot)")
    return 0 if result.ok else 1


def _cmd_plot(args: argparse.Namespace) -> int:
    from sumo_erss.viz.figures import plot_run

    formats = tuple(f.strip() for f in args.format.split(",") if f.strip())
    for path in plot_run(Path(args.run_dir), formats):
        print(f"wrote {path}")
    return 0


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from sumo_erss.studies.reproduce import reproduce

    if args.seeds < 1:
        raise InputError(f"reproduce --seeds: must be a number of seeds >= 1, got {args.seeds}")
    seeds = list(range(1, args.seeds + 1))
    files = reproduce(Path(args.out), seeds=seeds, figures=not args.no_figures)
    for path in files.values():
        print(f"wrote {path}")
    print((Path(args.out) / "table1.md").read_text(encoding="utf-8"))
    return 0


def _cmd_bench(args: argparse.Namespace) -> int:
    from sumo_erss.bench.run import bench_json, run_bench

    out = Path(args.json)
    folder = out.parent
    if out.is_dir() or not folder.is_dir() or not os.access(folder, os.W_OK):
        raise InputError(f"bench --json {out}: cannot be written (give a file in a writable dir)")
    rows = run_bench(quick=args.quick)
    print(f"{'measure':<26} {'value':>9}  {'target':<8} {'met':<4} detail")
    for r in rows:
        print(
            f"{r.name:<26} {r.value:>8.2f}{r.unit:<2} {r.target:<8} "
            f"{'-' if r.met is None else 'yes' if r.met else 'no':<4} {r.detail}"
        )
    out.write_text(json.dumps(bench_json(rows), indent=2) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


def _seeds(text: str) -> tuple[int, ...]:
    """``--seeds``: the study's seeds (InputError naming the forms it takes)."""
    from sumo_erss.studies.grid import parse_seeds

    if any(part.strip().startswith("-") for part in text.split(",")):
        raise InputError(
            f"--seeds: seeds are integers 0..2147483647 (SUMO's seed); give e.g. 1-20, 1,3,5 "
            f"or 0-9,20, got {text!r}"
        )
    return parse_seeds(text)


def _study_spec(args: argparse.Namespace) -> object:
    import dataclasses

    from sumo_erss.scenario.load import parse_overrides
    from sumo_erss.studies.grid import StudySpec
    from sumo_erss.studies.study_file import load_study, override_study, parse_grid_args

    def names(items: list[str] | None) -> tuple[str, ...]:
        return tuple(n.strip() for item in items or [] for n in item.split(",") if n.strip())

    axes = parse_grid_args(args.grid or [])
    fixed = tuple(parse_overrides(args.set or []).items())
    if args.study is not None:
        spec = override_study(
            load_study(Path(args.study)),
            scenarios=names(args.scenario),
            planners=names(args.planner),
            seeds=_seeds(args.seeds) if args.seeds is not None else (),
            axes=axes,
            fixed=fixed,
        )
        if args.run_timeout is not None:
            spec = dataclasses.replace(spec, run_timeout_s=args.run_timeout)
        return spec
    if not args.scenario or not args.planner:
        raise InputError(
            "study run: give a study TOML, or --scenario and --planner (and --seeds, --grid)"
        )
    return StudySpec(
        scenarios=names(args.scenario),
        planners=names(args.planner),
        seeds=_seeds(args.seeds if args.seeds is not None else "1"),
        axes=axes,
        fixed=fixed,
        run_timeout_s=args.run_timeout,
    )


def _check_study_keys(spec: Any, args: argparse.Namespace) -> None:
    """The swept and fixed keys against each scenario of each part, each error naming
    where the key was given: ``--grid``, ``--set`` or the study file's ``[grid]`` /
    ``[set]`` / ``[[part]]`` (the study's own check would say ``--set`` for all of them)."""
    from sumo_erss.scenario.catalogue import resolve
    from sumo_erss.scenario.load import apply_overrides, parse_overrides, read_toml
    from sumo_erss.studies.study_file import parse_grid_args

    cli_axes = {a.key for a in parse_grid_args(args.grid or [])}
    cli_fixed = set(parse_overrides(args.set or []))
    own = {a.key for a in spec.axes} | {k for k, _ in spec.fixed}
    for part in spec.parts_resolved():
        table = f"{args.study}: " + (f"part {part.name!r} " if part.name else "")

        def where(key: str, kind: str, cli: set[str], table: str = table) -> str:
            if key in cli:
                return f"--{kind}"
            return f"{args.study}: [{kind}]" if key in own else f"{table}[{kind}]"

        checks = [(where(a.key, "grid", cli_axes), a.key, v) for a in part.axes for v in a.values]
        checks += [(where(k, "set", cli_fixed), k, v) for k, v in part.fixed]
        for scenario in part.scenarios:
            try:
                raw = read_toml(resolve(scenario))
            except InputError:
                continue  # the study names the unknown scenario itself
            for flag, key, value in checks:
                text = value if isinstance(value, list | tuple) else str(value)
                apply_overrides(raw, {key: text}, flag=flag)


def _cmd_study_run(args: argparse.Namespace) -> int:
    from sumo_erss.metrics.export import ensure_writable
    from sumo_erss.studies.batch import StudyInterrupted, run_study
    from sumo_erss.studies.grid import StudySpec

    spec = _study_spec(args)
    assert isinstance(spec, StudySpec)
    if args.jobs is not None and args.jobs < 1:
        raise InputError(f"-j: must be >= 1, got {args.jobs}")
    out = Path(args.out)
    _check_study_keys(spec, args)
    ensure_writable(out, run_folder=False)  # before the workers start
    try:
        res = run_study(
            spec,
            out,
            workers=args.jobs,
            dask=args.dask,
            keep_runs=args.keep_runs,
            quiet=args.quiet,
        )
    except StudyInterrupted as exc:
        import shlex

        again = shlex.join(["sumo-erss", *sys.argv[1:]]) if sys.argv[1:] else "the same command"
        print(
            f"sumo-erss: interrupted: {exc.done} of {exc.total} runs done in {exc.out}; "
            f"resume with: {again}",
            file=sys.stderr,
        )
        return 130
    if not args.quiet:
        print(
            f"{spec.name}: {res.total} runs ({res.skipped} already done, {res.ran} run on "
            f"{res.engine}, {res.failed} failed); wrote {res.runs_csv} and {res.summary_csv}"
            + (
                f"; {res.rejected} unreadable row(s) kept in runs.rejected.csv"
                if res.rejected
                else ""
            )
        )
    return 1 if res.failed else 0


def _cmd_study_report(args: argparse.Namespace) -> int:
    from sumo_erss.studies.report import write_report

    for path in write_report(Path(args.out_dir), formats=tuple(args.format.split(","))):
        print(f"wrote {path}")
    return 0


def _add_study_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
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
    r.set_defaults(func=_cmd_study_run)
    rp = ss.add_parser("report", help="report.md and figures of a study folder (viz extra)")
    rp.add_argument("out_dir", help="a folder written by 'study run --out'")
    rp.add_argument("--format", default="png", help="figure formats: png,pdf,svg")
    rp.set_defaults(func=_cmd_study_report)


class _VersionAction(argparse.Action):
    """``--version``: sumo-erss's version and the SUMO release (asked only when given)."""

    def __init__(self, option_strings: Sequence[str], dest: str, help: str | None = None):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, help=help)

    def __call__(self, parser: argparse.ArgumentParser, *args: object) -> None:
        from sumo_erss.sim.versions import version_text
        from sumo_erss.version import __version__

        print(version_text(__version__))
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

    rss = sub.add_parser("rss", help="RSS safe distances (Lemmas 1-2) for given speeds")
    rss.add_argument("--v-rear", type=float, default=25.0, help="rear speed, m/s")
    rss.add_argument("--v-front", type=float, default=20.0, help="front speed, m/s")
    rss.add_argument("--v-lat", type=float, default=0.5, help="approach lateral speed, m/s")
    rss.add_argument(
        "--preset", default="erss-ramp-paper", help="a preset of rss.preset (docs/errata.md, 8)"
    )
    rss.add_argument("--response-time", type=float, default=None, help="rho_rt, s")
    rss.add_argument("--delay", type=float, default=None, help="rho_cd, s")
    rss.set_defaults(func=_cmd_rss)

    sc = sub.add_parser("scenarios", help="list bundled scenarios")
    sc.set_defaults(func=_cmd_scenarios)
    pl = sub.add_parser("planners", help="list planners")
    pl.set_defaults(func=_cmd_planners)
    kp = sub.add_parser("kpis", help="list the KPI columns: unit, group, definition")
    kp.set_defaults(func=_cmd_kpis)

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
    ni.set_defaults(func=_cmd_net_inspect)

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
    r.add_argument("--gui", action="store_true", help="open sumo-gui (implies --backend traci)")
    r.add_argument(
        "--delay", type=float, default=None, metavar="MS", help="sumo-gui: delay per step, ms"
    )
    r.add_argument(
        "--gui-stay", action="store_true", help="sumo-gui: keep the window open at the end"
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
    r.set_defaults(func=_cmd_run)

    pt = sub.add_parser("plot", help="draw the paper's figures for a run folder (viz extra)")
    pt.add_argument("run_dir", help="a folder written by 'run --out'")
    pt.add_argument("--format", default="png", help="comma-separated: png, pdf, svg (default png)")
    pt.set_defaults(func=_cmd_plot)

    rp = sub.add_parser("reproduce", help="the paper's merge and emergency studies + tables")
    rp.add_argument("--out", default="out/reproduce", help="output folder")
    rp.add_argument("--seeds", type=int, default=1, help="seeds per planner (mean over them)")
    rp.add_argument("--no-figures", action="store_true", help="tables only")
    rp.set_defaults(func=_cmd_reproduce)

    _add_study_parser(sub)

    b = sub.add_parser("bench", help="performance ratios (docs/performance.md), side by side")
    b.add_argument("--quick", action="store_true", help="one repetition, fewer runs")
    b.add_argument("--json", default="bench.json", help="where to write the rows (bench.json)")
    b.set_defaults(func=_cmd_bench)
    return parser


def _terminate(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


#: options whose value may begin with '-' (a SUMO option, a negative seed)
_DASH_VALUES: tuple[str, ...] = ("--sumo-args", "--seeds")


def _glue_dash_values(argv: Sequence[str], ours: set[str]) -> list[str]:
    """``--sumo-args --emission-output=em.xml`` -> ``--sumo-args=--emission-output=em.xml``
    (argparse would take the value for an option of its own and say 'expected one
    argument'); a value that is one of our own options is left to argparse."""
    out: list[str] = []
    items = list(argv)
    i = 0
    while i < len(items):
        token = items[i]
        value = items[i + 1] if i + 1 < len(items) else None
        dash = value is not None and value.startswith("-")
        if token in _DASH_VALUES and dash and str(value).split("=", 1)[0] not in ours:
            out.append(f"{token}={value}")
            i += 2
            continue
        out.append(token)
        i += 1
    return out


def _option_strings(parser: argparse.ArgumentParser) -> set[str]:
    """Every option string of ``parser`` and of its subcommands."""
    found: set[str] = set()
    for action in parser._actions:
        found.update(action.option_strings)
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                found |= _option_strings(sub)
    return found


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    given = sys.argv[1:] if argv is None else argv
    args = parser.parse_args(_glue_dash_values(given, _option_strings(parser)))
    if getattr(args, "gui", False):
        args.backend = "traci"
    # SIGTERM stops a command as Ctrl-C does: SUMO closed, nothing half-written
    old = signal.signal(signal.SIGTERM, _terminate) if _main_thread() else None
    try:
        if args.func in (_cmd_run, _cmd_study_run, _cmd_reproduce, _cmd_bench):
            from sumo_erss.sim.versions import check_sumo_versions

            check_sumo_versions()  # once, before anything starts SUMO
        code: int = args.func(args)
        sys.stdout.flush()  # here, so that a closed pipe is caught below
    except BrokenPipeError:
        return _stdout_closed()
    except InputError as exc:
        print(f"sumo-erss: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        out = getattr(args, "out", None)
        written = getattr(exc, "written", False) or getattr(args, "written", False)
        done = "the new run was written to" if written else "nothing was written to"
        where = f"; {done} {out}" if out and args.command == "run" else ""
        print(f"sumo-erss: interrupted{where}", file=sys.stderr)
        return 130
    except Exception:  # not the user's input: a bug, reported with its traceback
        import traceback

        traceback.print_exc()
        print(
            "sumo-erss: internal error (a bug, not your input): please report it with the "
            "traceback above",
            file=sys.stderr,
        )
        return 1
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)
    return code


def _stdout_closed() -> int:
    """The reader of stdout went away (``sumo-erss kpis | head``): stop quietly, as Python's
    docs advise (stdout onto devnull, so that the exit's flush does not fail again), with
    the shell's code for a command a SIGPIPE ended."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    return 128 + signal.SIGPIPE


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


if __name__ == "__main__":
    raise SystemExit(main())
