"""Errors the CLI turns into exit codes (2: bad input) without a traceback."""

from __future__ import annotations


class InputError(ValueError):
    """Bad user input: names the file, the field and what is allowed (exit code 2)."""
