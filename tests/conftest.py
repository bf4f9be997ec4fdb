"""Shared fixtures: paths of the bundled data."""

from __future__ import annotations

import signal
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# A shell that starts the tests in the background (``make test &``) ignores SIGINT, and
# an ignored signal stays ignored in every child: the tests that interrupt a sumo-erss
# process with SIGINT would then wait for it in vain. Ctrl-C is what they test, so the
# tests' own process takes SIGINT back.
if signal.getsignal(signal.SIGINT) == signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture
def merge_toml() -> Path:
    return ROOT / "scenarios" / "merge.toml"


@pytest.fixture
def nogap_toml() -> Path:
    return ROOT / "tests" / "data" / "nogap.toml"
