"""Fuzz ``sumo-erss run --set``: whatever keys and values a user types, the command ends
with exit 0, 1 or 2 and one-line errors, never a traceback."""

from __future__ import annotations

import dataclasses

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sumo_erss.cli import main
from sumo_erss.scenario.config import VehicleConfig
from sumo_erss.scenario.load import _SECTIONS

KEYS = [f"{sec}.{f.name}" for sec, cls in _SECTIONS.items() for f in dataclasses.fields(cls)]
KEYS += [f"vehicles.{vid}.{f.name}" for vid in ("ego", "main", "ghost")
         for f in dataclasses.fields(VehicleConfig)]  # fmt: skip
KEYS += ["background.demand", "seed", "name", "network", "description", "nosuch", "sim", "a.b.c.d"]

VALUES = st.one_of(
    st.sampled_from(
        [
            "",
            "nan",
            "inf",
            "-inf",
            "-1",
            "0",
            "1e9",
            "1e-9",
            "true",
            "no",
            "light",
            "heavy",
            "main_in_0,merge_1",
            "eramp-c",
            "x=y",
            "[1]",
        ]
    ),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**12), 10**12).map(str),
    st.text(max_size=12),
)


def _check(capsys: pytest.CaptureFixture[str], sets: list[tuple[str, str]]) -> None:
    argv = ["run", "merge", "--set", "sim.duration_s=2"]
    for key, value in sets:
        argv += ["--set", f"{key}={value}"]
    code = main(argv)  # an exception escaping here is the traceback a user would see
    err = capsys.readouterr().err
    assert code in (0, 1, 2), (argv, code)
    assert "Traceback" not in err
    if code == 2:
        lines = [ln for ln in err.splitlines() if ln.startswith("sumo-erss:")]
        assert len(lines) == 1, err


SETS = st.lists(st.tuples(st.sampled_from(KEYS), VALUES), min_size=1, max_size=3)
_FAST = settings(max_examples=40, deadline=None,
                 suppress_health_check=[HealthCheck.function_scoped_fixture])  # fmt: skip
_LONG = settings(max_examples=400, deadline=None,
                 suppress_health_check=[HealthCheck.function_scoped_fixture])  # fmt: skip


@_FAST
@given(sets=SETS)
def test_set_fuzz(capsys: pytest.CaptureFixture[str], sets: list[tuple[str, str]]) -> None:
    _check(capsys, sets)


@pytest.mark.slow
@_LONG
@given(sets=SETS)
def test_set_fuzz_long(capsys: pytest.CaptureFixture[str], sets: list[tuple[str, str]]) -> None:
    _check(capsys, sets)
