"""``sumo-erss study run`` and ``study report``: batch sweeps over scenarios, planners and
seeds, and the report of a study folder."""

from __future__ import annotations

import argparse
import dataclasses
import shlex
import sys
from pathlib import Path

from sumo_erss.errors import InputError
from sumo_erss.metrics.export import ensure_writable
from sumo_erss.scenario.catalogue import resolve
from sumo_erss.scenario.load import apply_overrides, parse_overrides, read_toml
from sumo_erss.studies.batch import StudyInterrupted, run_study
from sumo_erss.studies.grid import StudySpec, parse_seeds
from sumo_erss.studies.report import write_report
from sumo_erss.studies.study_file import load_study, override_study, parse_grid_args


def _seeds(text: str) -> tuple[int, ...]:
    """``--seeds``: the study's seeds (InputError naming the forms it takes)."""
    if any(part.strip().startswith("-") for part in text.split(",")):
        raise InputError(
            f"--seeds: seeds are integers 0..2147483647 (SUMO's seed); give e.g. 1-20, 1,3,5 "
            f"or 0-9,20, got {text!r}"
        )
    return parse_seeds(text)


def _study_spec(args: argparse.Namespace) -> StudySpec:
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


def _check_study_keys(spec: StudySpec, args: argparse.Namespace) -> None:
    """The swept and fixed keys against each scenario of each part, each error naming
    where the key was given: ``--grid``, ``--set`` or the study file's ``[grid]`` /
    ``[set]`` / ``[[part]]`` (the study's own check would say ``--set`` for all of them)."""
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


def cmd_study_run(args: argparse.Namespace) -> int:
    spec = _study_spec(args)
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


def cmd_study_report(args: argparse.Namespace) -> int:
    for path in write_report(Path(args.out_dir), formats=tuple(args.format.split(","))):
        print(f"wrote {path}")
    return 0
