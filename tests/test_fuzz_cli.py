"""Fuzz ``sumo-erss run --set``: whatever keys and values a user types, the command never
ends in a traceback, and its exit code says whose fault it is.

Each fuzzed ``--set`` pair declares its class: ``INPUT`` (a key that does not exist, a
value the field's type cannot parse: exit 2 with one line), ``VALID`` (a value the
scenario already has: the run goes on, exit 0 or 1, never 2) or ``ANY`` (an arbitrary
value: 0, 1 or 2). A case is INPUT if one of its pairs is, VALID if all are. An internal
failure (a bug) exits 1 with its traceback, never 2 as if the input were wrong.
"""

from __future__ import annotations

import dataclasses
import enum
import typing
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sumo_erss.cli import main
from sumo_erss.scenario.catalogue import resolve
from sumo_erss.scenario.config import VehicleConfig
from sumo_erss.scenario.load import _SECTIONS, load_scenario


class Kind(enum.Enum):
    INPUT = "input error"
    VALID = "valid"
    ANY = "any"


Pair = tuple[str, str, Kind]

_CFG = load_scenario(resolve("merge"))
_FIELDS: dict[str, tuple[type, object]] = {}  # key -> (field type, the scenario's value)
for _sec, _cls in _SECTIONS.items():
    _hints = typing.get_type_hints(_cls)
    for _f in dataclasses.fields(_cls):
        _FIELDS[f"{_sec}.{_f.name}"] = (_hints[_f.name], getattr(getattr(_CFG, _sec), _f.name))
for _v in _CFG.vehicles:
    _hints = typing.get_type_hints(VehicleConfig)
    for _f in dataclasses.fields(VehicleConfig):
        if _f.name != "id":
            _FIELDS[f"vehicles.{_v.id}.{_f.name}"] = (_hints[_f.name], getattr(_v, _f.name))

KEYS = [*_FIELDS, "vehicles.ghost.speed_mps", "vehicles.ego.id", "background.demand", "seed"]
KEYS += ["name", "network", "description", "nosuch", "sim", "a.b.c.d"]
UNKNOWN_KEYS = ["nosuch", "sim", "a.b.c.d", "rss.nosuch", "vehicles.ghost.speed_mps",
                "vehicles.ego.id", "background.nosuch"]  # fmt: skip
NUMBER_KEYS = [k for k, (tp, _) in _FIELDS.items() if tp in (int, float)]
BOOL_KEYS = [k for k, (tp, _) in _FIELDS.items() if tp is bool]

VALUES = st.one_of(
    st.sampled_from(["", "nan", "inf", "-inf", "-1", "0", "1e9", "1e-9", "true", "no",
                     "light", "heavy", "main_in_0,merge_1", "eramp-c", "x=y", "[1]"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**12), 10**12).map(str),
    st.text(max_size=12),
)  # fmt: skip


def _text(value: object) -> str:
    """A scenario value as ``--set`` takes it."""
    if isinstance(value, tuple):
        return ",".join(str(v) for v in value)
    if isinstance(value, enum.Enum):
        return str(value.value)
    return str(value)


_NOT_A_NUMBER = st.sampled_from(["", "x", "[1]", "1,2", "nan", "inf", "-inf", "1e999"])
INPUT_PAIRS = st.one_of(
    st.tuples(st.sampled_from(UNKNOWN_KEYS), VALUES),
    st.tuples(st.sampled_from(NUMBER_KEYS), _NOT_A_NUMBER),
    st.tuples(st.sampled_from(BOOL_KEYS), st.sampled_from(["", "maybe", "2", "-1"])),
).map(lambda kv: (kv[0], kv[1], Kind.INPUT))
VALID_PAIRS = st.one_of(
    st.sampled_from([(k, _text(v), Kind.VALID) for k, (_, v) in _FIELDS.items()]),
    st.floats(0.5, 3.0).map(lambda d: ("sim.duration_s", repr(d), Kind.VALID)),
    st.sampled_from(["none", "light"]).map(lambda d: ("background.demand", d, Kind.VALID)),
)
ANY_PAIRS = st.tuples(st.sampled_from(KEYS), VALUES).map(lambda kv: (kv[0], kv[1], Kind.ANY))


def _kind(pairs: list[Pair]) -> Kind:
    kinds = {kind for _, _, kind in pairs}
    if Kind.INPUT in kinds:
        return Kind.INPUT
    return Kind.VALID if kinds == {Kind.VALID} else Kind.ANY


def _check(capsys: pytest.CaptureFixture[str], pairs: list[Pair]) -> None:
    argv = ["run", "merge", "--set", "sim.duration_s=2"]
    for key, value, _ in pairs:
        argv += ["--set", f"{key}={value}"]
    expected = _kind(pairs)
    code = main(argv)  # an exception escaping here is the traceback a user would see
    err = capsys.readouterr().err
    assert "Traceback" not in err, (argv, err)
    allowed = {Kind.INPUT: {2}, Kind.VALID: {0, 1}, Kind.ANY: {0, 1, 2}}[expected]
    assert code in allowed, (argv, expected, code, err)
    if code == 2:
        lines = [ln for ln in err.splitlines() if ln.startswith("sumo-erss:")]
        assert len(lines) == 1, err


PAIRS = st.one_of(INPUT_PAIRS, VALID_PAIRS, ANY_PAIRS)
SETS = st.lists(PAIRS, min_size=1, max_size=3)
_FAST = settings(max_examples=40, deadline=None,
                 suppress_health_check=[HealthCheck.function_scoped_fixture])  # fmt: skip
_LONG = settings(max_examples=400, deadline=None,
                 suppress_health_check=[HealthCheck.function_scoped_fixture])  # fmt: skip


@_FAST
@given(pairs=SETS)
def test_set_fuzz(capsys: pytest.CaptureFixture[str], pairs: list[Pair]) -> None:
    _check(capsys, pairs)


@pytest.mark.slow
@_LONG
@given(pairs=SETS)
def test_set_fuzz_long(capsys: pytest.CaptureFixture[str], pairs: list[Pair]) -> None:
    _check(capsys, pairs)


@_FAST
@given(pairs=st.lists(INPUT_PAIRS, min_size=1, max_size=2))
def test_input_errors_exit_2(capsys: pytest.CaptureFixture[str], pairs: list[Pair]) -> None:
    _check(capsys, pairs)  # fast: none of them starts SUMO


def test_internal_failure_is_not_exit_2(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """A ValueError from inside a valid run (here the KPI step, after a real SUMO run) is a
    bug: exit 1 with the traceback to report, not exit 2 as for bad input."""
    import sumo_erss.runs

    def broken(*args: object, **kwargs: object) -> None:
        raise ValueError("an internal check failed")

    monkeypatch.setattr(sumo_erss.runs, "compute_kpis", broken)
    code = main(["run", "merge", "--set", "sim.duration_s=1"])
    captured = capsys.readouterr()
    err = captured.err
    assert code == 1, err
    assert ": error (" in captured.out  # the run's status
    assert "Traceback" in err and "an internal check failed" in err
    assert "internal error" in err and "sumo-erss: error:" not in err


def test_a_run_sumo_refuses_is_its_message_without_a_traceback(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """SUMO's own error (it refused a route after it started) is not a bug of ours: exit 1,
    SUMO's message as the status's reason, no Python traceback on the screen."""
    import sumo_erss.runs
    from sumo_erss.sim.backend import SumoError

    def refused(*args: object, **kwargs: object) -> None:
        raise SumoError("SUMO step 0 failed: Vehicle 't1' has no valid route.")

    monkeypatch.setattr(sumo_erss.runs, "compute_kpis", refused)
    code = main(["run", "merge", "--set", "sim.duration_s=1"])
    captured = capsys.readouterr()
    assert code == 1
    assert "has no valid route" in captured.out
    assert "Traceback" not in captured.err
