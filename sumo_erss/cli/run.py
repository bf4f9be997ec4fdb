"""``sumo-erss run`` (one scenario with one planner, a network's merge zone or a .sumocfg)
and ``sumo-erss plot`` (the paper's figures of a run folder)."""

from __future__ import annotations

import argparse
import math
import shlex
import sys
import tempfile
from contextlib import nullcontext
from pathlib import Path
from typing import Any

from sumo_erss.api import run
from sumo_erss.errors import InputError
from sumo_erss.metrics.export import claim_folder, figures_in
from sumo_erss.scenario.load import parse_overrides
from sumo_erss.scenario.sumocfg import read_sumocfg
from sumo_erss.scenario.zone_scenario import zone_scenario, zone_toml
from sumo_erss.sim.cosim import GuiOptions
from sumo_erss.sim.gui_overlay import RssOverlay
from sumo_erss.viz.animate import animate_run
from sumo_erss.viz.figures import Frame, plot_run
from sumo_erss.viz.style import Column, FigureStyle


def _format_kpis(row: dict[str, object]) -> str:
    lines = []
    for key, value in row.items():
        if isinstance(value, float):
            text = "" if value != value else f"{value:.4g}"  # NaN -> empty: does not apply
        else:
            text = str(value)
        lines.append(f"  {key:<28} {text}")
    return "\n".join(lines)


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
    if not args.gui:
        if args.delay is not None or args.gui_stay or args.show_rss:
            raise InputError("--delay / --gui-stay / --show-rss: only with --gui")
        return False
    delay = 0.0 if args.delay is None else args.delay
    if not math.isfinite(delay) or not 0.0 <= delay <= 10000.0:
        raise InputError(f"--delay: must be in [0, 10000] ms per step, got {delay}")
    return GuiOptions(delay_ms=delay, stay=args.gui_stay)


def cmd_run(args: argparse.Namespace) -> int:
    with tempfile.TemporaryDirectory(prefix="sumo-erss-zone-") as tmp:
        return _run_one(args, _scenario_source(args, Path(tmp)))


def _run_one(args: argparse.Namespace, scenario: str) -> int:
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
            listeners=[RssOverlay()] if args.show_rss else [],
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


def cmd_plot(args: argparse.Namespace) -> int:
    formats = tuple(f.strip() for f in args.format.split(",") if f.strip())
    style = FigureStyle(column=Column(args.width), titles=args.titles, dpi=args.dpi)
    for path in plot_run(Path(args.run_dir), formats, Frame(args.frame), style):
        print(f"wrote {path}")
    return 0


def cmd_animate(args: argparse.Namespace) -> int:
    out = Path(args.out) if args.out else None
    path = animate_run(Path(args.run_dir), args.format, args.fps, args.every, out)
    print(f"wrote {path}")
    return 0
