"""Errors the CLI turns into exit codes (2: bad input) without a traceback."""

from __future__ import annotations


class InputError(ValueError):
    """Bad user input: names the file, the field and what is allowed (exit code 2)."""


class SetupError(InputError):
    """The installation does not fit together (e.g. libsumo and the sumo binary of two SUMO
    releases): says what was found and how to fix it (exit code 2, no traceback)."""
