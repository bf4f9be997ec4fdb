"""The ``sumo_erss.cli`` package: every command's module loads, and the parser alone
(``sumo-erss --help``, a usage error) imports neither pandas nor SUMO nor the API."""

from __future__ import annotations

import argparse
import subprocess
import sys

from sumo_erss.cli.parser import build_parser, command


def _handlers(parser: argparse.ArgumentParser) -> dict[str, tuple[str, bool]]:
    """``{command path: (its "module:function", starts SUMO)}`` of every leaf command."""
    found: dict[str, tuple[str, bool]] = {}
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                inner = _handlers(sub)
                if inner:
                    found.update({f"{name} {k}": v for k, v in inner.items()})
                else:
                    found[name] = (sub.get_default("handler"), sub.get_default("starts_sumo"))
    return found


def test_every_command_names_a_function_that_exists() -> None:
    handlers = _handlers(build_parser())
    assert len(handlers) == 12, handlers  # (animate: issue 33)
    for name, (spec, _) in handlers.items():
        assert callable(command(spec)), name
    starts = {name for name, (_, starts_sumo) in handlers.items() if starts_sumo}
    assert starts == {"run", "study run", "reproduce", "bench"}


def test_the_parser_alone_imports_neither_pandas_nor_sumo() -> None:
    code = (
        "import sys; from sumo_erss.cli import build_parser; build_parser(); "
        "print(sorted(m for m in ('pandas', 'numpy', 'libsumo', 'sumo_erss.api') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout
