"""Limits that stay (issue 29): no module above 400 lines, no function above 60.

The modules and functions already over a limit are listed with the size they have now;
they may shrink, never grow, and leave the list once they are within the limit (the
splitting is issue 29's work). A new module or function over a limit fails at once.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "sumo_erss"
MODULE_LINES = 400
FUNCTION_LINES = 60

#: over the limit today: the most lines each may have (to be split, issue 29)
MODULES_OVER: dict[str, int] = {}
FUNCTIONS_OVER: dict[str, int] = {}


def _modules() -> dict[str, Path]:
    return {p.relative_to(PACKAGE).as_posix(): p for p in sorted(PACKAGE.rglob("*.py"))}


def test_no_module_grows_past_its_limit() -> None:
    over = {}
    for name, path in _modules().items():
        n = len(path.read_text(encoding="utf-8").splitlines())
        if n > MODULES_OVER.get(name, MODULE_LINES):
            over[name] = n
    assert over == {}, f"modules over {MODULE_LINES} lines (or their listed size): {over}"


def test_no_function_grows_past_its_limit() -> None:
    over = {}
    for name, path in _modules().items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                key = f"{name}:{node.name}"
                n = (node.end_lineno or node.lineno) - node.lineno + 1
                if n > FUNCTIONS_OVER.get(key, FUNCTION_LINES):
                    over[key] = n
    assert over == {}, f"functions over {FUNCTION_LINES} lines (or their listed size): {over}"


def test_the_list_holds_only_what_is_still_over() -> None:
    """An entry that is back within the limit leaves the list (so it cannot grow again)."""
    sizes = {n: len(p.read_text(encoding="utf-8").splitlines()) for n, p in _modules().items()}
    stale = [n for n in MODULES_OVER if sizes.get(n, 0) <= MODULE_LINES]
    assert stale == [], f"within {MODULE_LINES} lines now: remove from MODULES_OVER: {stale}"
