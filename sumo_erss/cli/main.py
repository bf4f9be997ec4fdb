"""``main``: parse, check the SUMO versions for a command that starts SUMO, run the command,
and turn its end into an exit code (0 ok, 1 a run failed or a bug, 2 bad input, 130 an
interrupt)."""

from __future__ import annotations

import argparse
import os
import signal
import sys
import threading
import traceback
from collections.abc import Sequence

from sumo_erss.cli.parser import build_parser, command
from sumo_erss.errors import InputError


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
        func = command(args.handler)
        if args.starts_sumo:
            command("version:check_sumo")(args)  # once, before anything starts SUMO
        code: int = func(args)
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
    return threading.current_thread() is threading.main_thread()
