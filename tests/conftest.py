"""Shared fixtures: paths of the bundled data."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture
def merge_toml() -> Path:
    return ROOT / "scenarios" / "merge.toml"


@pytest.fixture
def nogap_toml() -> Path:
    return ROOT / "tests" / "data" / "nogap.toml"
