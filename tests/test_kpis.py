"""KPIs from synthetic histories: merge interval, AMS = ML/MT, PO, counts, empty cells."""

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.metrics.export import history_frame
from sumo_erss.metrics.kpis import KPI_COLUMNS, compute_kpis, merge_interval
from sumo_erss.sim.recorder import TRAJECTORY_COLUMNS, Recorder

DT = 0.1


def history(d: np.ndarray, phase: list[str], speed: float = 20.0, **extra: object) -> pd.DataFrame:
    rec = Recorder()
    for k, (dk, ph) in enumerate(zip(d, phase, strict=True)):
        row = dict(
            t=k * DT,
            id="ego",
            x=k * DT * speed,
            y=dk,
            s=k * DT * speed,
            d=dk,
            speed=speed,
            accel=0.0,
            heading=0.0,
            yaw_rate=0.0,
            sideslip=0.0,
            steer=0.0,
            role="ego",
            heading_error=0.0,
            lane=0,
            phase=ph,
            collision_geom="",
            collision_sumo="",
        )
        row.update(
            {
                key: (val[k] if isinstance(val, list | np.ndarray) else val)
                for key, val in extra.items()
            }
        )
        rec.add(**row)
    return history_frame(rec.table())


def sigmoid_merge(n: int = 200, start: int = 50, overshoot: float = 0.0) -> pd.DataFrame:
    t = np.arange(n) * DT
    d = -3.5 + 3.5 / (1.0 + np.exp(-2.0 * (t - (start * DT + 2.5))))
    d = d + overshoot * np.exp(-((t - (start * DT + 4.0)) ** 2))
    phase = ["approach"] * start + ["changing"] * (n - start)
    done = np.nonzero((np.abs(d) < 0.2) & (np.arange(n) > start))[0][0]
    phase = phase[:done] + ["merged"] * (n - done)
    return history(d, phase)


def test_columns_complete() -> None:
    assert len(TRAJECTORY_COLUMNS) == len(set(TRAJECTORY_COLUMNS))
    k = compute_kpis(sigmoid_merge(), DT)
    assert set(k) == set(KPI_COLUMNS)


def test_the_merge_interval_is_geometric_and_the_same_for_every_planner() -> None:
    """It starts once the ego has moved 0.2 m toward the target lane: for this sigmoid
    (centre at 7.5 s, slope 2 1/s, 3.5 m wide) at t = 7.5 - ln(16.5) / 2 = 6.098 s, the
    step at 6.1 s, whenever the planner says it decided; T_LC^dec is its own column."""
    h = sigmoid_merge()
    i0, i1 = merge_interval(h)  # type: ignore[misc]
    assert i0 == 61
    assert abs(h["d"].iloc[i1]) < 0.2 and abs(h["d"].iloc[i1 - 1]) >= 0.2
    k = compute_kpis(h, DT)
    assert k["t_lc_dec_s"] == pytest.approx(5.0)
    assert k["t_merge_start_s"] == pytest.approx(6.1)
    assert k["merge_time_s"] == pytest.approx((i1 - 61) * DT)
    assert k["merge_length_m"] == pytest.approx((i1 - 61) * DT * 20.0)
    assert k["path_oscillation"] is False
    # an earlier decision (2 s before, as eRAMP's) does not lengthen the interval
    early = h.copy()
    early.loc[30:50, "phase"] = "changing"
    k_early = compute_kpis(early, DT)
    assert k_early["t_lc_dec_s"] == pytest.approx(3.0)
    for name in ("merge_length_m", "merge_time_s", "t_merge_start_s", "t_merge_end_s"):
        assert k_early[name] == pytest.approx(k[name]), name


def test_times_are_after_the_takeover() -> None:
    h = sigmoid_merge()
    late = h.assign(t=h["t"] + 60.0)  # taken over at t = 60 s
    k, k_late = compute_kpis(h, DT), compute_kpis(late, DT)
    for name in ("t_lc_dec_s", "t_merge_start_s", "t_merge_end_s"):
        assert k_late[name] == pytest.approx(k[name]), name


def test_a_revoked_try_and_a_stop_do_not_count_in_the_interval() -> None:
    """A first try that moves 0.6 m toward the target lane and back, then a stop, then the
    change: the interval starts with the final change's first 0.2 m."""
    n = 260
    d = np.full(n, -3.5)
    d[20:40] = -3.5 + 0.6 * np.sin(np.linspace(0.0, np.pi, 20))  # out and back
    t = np.arange(n) * DT
    d[150:] = -3.5 + 3.5 / (1.0 + np.exp(-2.0 * (t[150:] - 18.0)))
    speed = np.full(n, 5.0)
    speed[100:150] = 0.0  # it stood from 10 s to 15 s
    phase = ["approach"] * 20 + ["changing"] * 20 + ["approach"] * 60 + ["changing"] * 160
    h = history(d, phase, speed=5.0)
    h["speed"] = speed
    # the final approach begins after the stop, at d(15 s) = -3.4913 m: 0.2 m on at
    # 18 - ln(15.77) / 2 = 16.621 s
    i0, _ = merge_interval(h)  # type: ignore[misc]
    assert i0 == 167
    # no stop: the out-and-back still ends the try; 0.2 m from -3.5 m at
    # 18 - ln(16.5) / 2 = 16.598 s
    still = history(d, phase, speed=5.0)
    assert merge_interval(still)[0] == 166  # type: ignore[index]


def test_overshoot_triggers_path_oscillation() -> None:
    k = compute_kpis(sigmoid_merge(overshoot=0.3), DT)
    assert k["path_oscillation"] is True
    assert k["lateral_overshoot_m"] > 0.1


def test_weaving_triggers_path_oscillation_without_overshoot() -> None:
    n = 200
    t = np.arange(n) * DT
    d = np.minimum(-3.5 + 0.5 * t, 0.0) + np.where(t < 7, 0.3 * np.sin(3 * t), 0.0)
    d = np.minimum(d, 0.0)
    phase = ["changing"] * 80 + ["merged"] * 120
    k = compute_kpis(history(d, phase), DT)
    assert k["path_oscillation"] is True


def test_no_merge_leaves_merge_kpis_empty() -> None:
    h = history(np.full(50, -3.5), ["approach"] * 50)
    k = compute_kpis(h, DT)
    for col in (
        "merge_length_m",
        "merge_time_s",
        "avg_merge_speed_mps",
        "path_oscillation",
        "platoon_max_speed_drop_mps",
        "min_ttc_s",
        "min_rss_margin_m",
    ):
        assert isinstance(k[col], float) and math.isnan(k[col]), col
    assert k["collisions_geom"] == 0


def test_collision_and_rss_counts() -> None:
    n = 30
    geom = [""] * 10 + ["car1"] * 5 + [""] * 5 + ["car1;car2"] * 10
    margin = np.where(np.arange(n) < 12, 5.0, -1.0)
    h = history(
        np.zeros(n),
        ["merged"] * n,
        collision_geom=geom,
        lead_rss_margin_m=margin,
        lead_gap_m=np.linspace(30, 1, n),
        lead_ttc_s=np.linspace(9, 2, n),
    )
    k = compute_kpis(h, DT)
    assert k["collisions_geom"] == 3  # car1, car1 again after a gap, car2
    assert k["rss_violation_s"] == pytest.approx(18 * DT)
    assert k["min_rss_margin_m"] == -1.0
    assert k["min_gap_m"] == pytest.approx(1.0)
    assert k["min_ttc_s"] == pytest.approx(2.0)


def test_follower_margin_counts_only_during_the_cut_in() -> None:
    h = sigmoid_merge()
    i0, i1 = merge_interval(h)  # type: ignore[misc]
    n = len(h)
    margin = np.full(n, 5.0)
    margin[i1 + 20 :] = -3.0  # the follower closes in after the merge: its responsibility
    h["follow_rss_margin_m"] = margin
    k = compute_kpis(h, DT)
    assert k["min_rss_margin_m"] == 5.0 and k["rss_violation_s"] == 0.0
    margin[i0 + 5] = -1.0  # a cut-in inside the follower's RSS distance: the ego's
    h["follow_rss_margin_m"] = margin
    k = compute_kpis(h, DT)
    assert k["min_rss_margin_m"] == -1.0 and k["rss_violation_s"] == pytest.approx(DT)


def test_steer_sign_changes_counts_oscillation_not_one_lane_change() -> None:
    from sumo_erss.metrics.kpis import steer_sign_changes

    t = np.linspace(0.0, 6.0, 61)
    one_change = 0.02 * np.sin(2.0 * np.pi * t / 6.0)  # left, then back: one sign change
    assert steer_sign_changes(one_change) == 1
    weave = 0.02 * np.sin(2.0 * np.pi * t / 1.5)  # four periods: seven sign changes
    assert steer_sign_changes(weave) == 7
    jitter = np.radians(0.05) * np.sign(np.sin(7.0 * t))  # below the 0.1 deg deadband
    assert steer_sign_changes(jitter) == 0
    assert steer_sign_changes(np.zeros(5)) == 0


def test_one_contact_listed_by_both_vehicles_counts_once() -> None:
    """The ego's row names p1 and p1's row names the ego, in the same steps: one contact
    (it was counted once per row, 2 for one contact in reproduce's cmp run)."""
    from sumo_erss.metrics.kpis import contact_events

    rows = []
    for k in range(8):
        touching = 2 <= k <= 4 or k == 7
        rows.append({"t": k * DT, "id": "ego", "collision_geom": "p1" if touching else ""})
        rows.append({"t": k * DT, "id": "p1", "collision_geom": "ego" if touching else ""})
        rows.append({"t": k * DT, "id": "p2", "collision_geom": "p3" if k == 3 else ""})
    h = pd.DataFrame(rows)
    # ego-p1 during steps 2-4, again at 7 (a new episode), and p2-p3 once
    assert contact_events(h, "collision_geom", DT) == 3
    assert contact_events(h[h["t"] < 5 * DT], "collision_geom", DT) == 2


def test_jerk_kpis_by_hand() -> None:
    """Per-step peak, the 1-s average and the comfort peak, on a profile built for each:
    a 1 s comfort ramp 0 -> -2 m/s^2, an urgent step to -6 m/s^2 held 0.5 s, a release
    jump to -4.5 (15 m/s^3, the brakes coming off: comfort mode, but within the settling
    second) and a comfort ramp back to 0 at 1.5 m/s^3."""
    n = 80
    accel = np.zeros(n)
    accel[10:21] = np.linspace(0.0, -2.0, 11)  # 2 m/s^3 for 1 s
    accel[21:40] = -2.0
    accel[40:45] = -6.0  # a 40 m/s^3 step, urgent
    accel[45:76] = np.linspace(-4.5, 0.0, 31)  # 15 m/s^3 jump, then 1.5 m/s^3
    mode = ["comfort"] * n
    mode[40:45] = ["urgent"] * 5
    d = np.full(n, -3.5)
    k = compute_kpis(history(d, ["approach"] * n, accel=accel, long_mode=mode), DT)
    assert k["max_jerk_mps3"] == pytest.approx(40.0)
    assert k["max_jerk_1s_mps3"] == pytest.approx(4.0)  # 1 s from t=3.9: -2 -> -6
    assert k["max_comfort_jerk_mps3"] == pytest.approx(2.0)  # the jump is not comfort
    mode[40:45] = ["comfort"] * 5  # no urgent step: the 40 m/s^3 step counts
    k2 = compute_kpis(history(d, ["approach"] * n, accel=accel, long_mode=mode), DT)
    assert k2["max_comfort_jerk_mps3"] == pytest.approx(40.0)
    native = compute_kpis(history(d, ["approach"] * n, accel=accel, long_mode=""), DT)
    assert math.isnan(native["max_comfort_jerk_mps3"])


# --- the KPIs without pandas (metrics/history_table.py) ---------------------------------

_float_or_nan = st.one_of(
    st.just(math.nan), st.just(0.0), st.just(-0.0), st.floats(-50.0, 50.0, allow_nan=False)
)


@settings(max_examples=300, deadline=None)
@given(st.lists(_float_or_nan, min_size=1, max_size=12))
def test_nan_skipping_max_and_min_are_pandas_bit_for_bit(values: list[float]) -> None:
    """The history's metrics took pandas' Series.max / Series.min: NaN skipped, NaN when
    all are; and which of 0.0 / -0.0 wins is pandas' too (checked through copysign)."""
    from sumo_erss.metrics.kpis import _nanmax, _nanmin

    a = np.array(values, dtype=np.float64)
    for ours, theirs in ((_nanmax(a), pd.Series(a).max()), (_nanmin(a), pd.Series(a).min())):
        if math.isnan(theirs):
            assert math.isnan(ours)
        else:
            assert ours == theirs and math.copysign(1.0, ours) == math.copysign(1.0, theirs)


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from(["p1", "p2", "p10", math.nan, None]), _float_or_nan),
        min_size=1,
        max_size=15,
    )
)
def test_platoon_speed_drop_is_the_groupby_it_replaced(rows: list[tuple[object, float]]) -> None:
    """Missing ids are dropped as groupby drops them; NaN speeds and signed zeros too."""
    from sumo_erss.metrics.history_table import HistoryTable
    from sumo_erss.metrics.kpis import _speed_drop

    frame = pd.DataFrame(rows, columns=["id", "speed"])
    old = float(frame.groupby("id")["speed"].agg(lambda v: float(v.iloc[0] - v.min())).max())
    new = _speed_drop(HistoryTable(["id", "speed"], rows))
    if math.isnan(old):
        assert math.isnan(new)
    else:
        assert new == old and math.copysign(1.0, new) == math.copysign(1.0, old)


def test_a_run_computes_its_kpis_without_pandas_and_hands_out_the_same_history() -> None:
    """In a fresh process a run never imports pandas; ``result.history`` does, and the
    KPIs computed from it as a DataFrame are the run's own, value for value."""
    import subprocess
    import sys

    code = (
        "import math, sys\n"
        "import sumo_erss\n"
        "from sumo_erss.metrics.kpis import METRICS, compute_kpis\n"
        "r = sumo_erss.run('merge-dense', planner='eramp-c', seed=2)\n"
        "assert 'pandas' not in sys.modules, 'the run imported pandas'\n"
        "h = r.history\n"
        "assert 'pandas' in sys.modules and len(h) == len(r.table) > 100\n"
        "again = compute_kpis(h, 0.1)\n"
        "for k in [m.name for m in METRICS]:\n"  # the traffic KPIs are SUMO's outputs'
        "    v, w = r.kpis[k], again[k]\n"
        "    same = (isinstance(v, float) and isinstance(w, float) and math.isnan(v)\n"
        "            and math.isnan(w)) or v == w\n"
        "    assert same, (k, v, w)\n"
        "print('ok', r.status)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.startswith("ok ")


def _old_contact_events(history: pd.DataFrame, column: str, step_length_s: float) -> int:
    """contact_events' row selection as it was written on pandas (the reference); the
    episodes are counted by the same code."""
    from sumo_erss.metrics.kpis import _episodes

    cells = history[column].fillna("").astype(str)
    hit = history.loc[cells != "", ["t", "id"]].assign(partners=cells[cells != ""])
    return _episodes(list(hit.itertuples(index=False, name=None)), step_length_s)


def _old_pandas_kpis(frame: pd.DataFrame) -> dict[str, float]:
    """The KPIs whose pandas expressions were replaced, computed the old way."""
    ego = frame[frame["role"] == "ego"].reset_index(drop=True)
    col = ego["long_mode"]
    mode = np.where(col.isna(), "", col.astype(str)).astype(str)
    return {
        "max_abs_sideslip_rad": float(
            np.max(np.abs(ego["sideslip"].where(ego["speed"] >= 1.0, 0.0)))
        ),
        "ego_min_speed_mps": float(ego["speed"].min()),
        "max_abs_steer_deg": float(np.degrees(np.max(np.abs(ego["steer"])))),
        "max_abs_yaw_rate_radps": float(np.max(np.abs(ego["yaw_rate"]))),
        "collisions_geom": float(_old_contact_events(frame, "collision_geom", DT)),
        "comfort_steps": float(np.count_nonzero(mode == "comfort")),
    }


_cell = _float_or_nan  # (the recorder fills a float column with NaN, never None)
_text_cell = st.sampled_from(["", "p1", "p1;p2", "ego", math.nan, None])
_mode_cell = st.sampled_from(["", "comfort", "urgent", math.nan, None])


@pytest.mark.filterwarnings("ignore::FutureWarning")  # the reference's fillna("") on floats
@settings(max_examples=150, deadline=None)
@given(
    st.lists(
        st.tuples(_cell, _cell, _cell, _cell, _text_cell, _mode_cell, st.booleans()),
        min_size=1,
        max_size=25,
    )
)
def test_the_kpis_without_pandas_are_the_pandas_expressions(
    cells: list[tuple[object, ...]],
) -> None:
    """Histories with NaN, None, signed zeros and missing text: each replaced pandas
    expression (NaN-skipping max/min, ``where``, ``fillna("").astype(str)``, ``isna``)
    gives what it gave on pandas, from a DataFrame and from the loop's own table."""
    from sumo_erss.metrics.history_table import HistoryTable

    rec = Recorder()
    for k, (speed, slip, steer, yaw, hit, mode, platoon) in enumerate(cells):
        rec.add(
            t=k * DT, id="p1" if platoon else "ego", role="platoon" if platoon else "ego",
            speed=speed, sideslip=slip, steer=steer, yaw_rate=yaw, accel=0.0, d=0.0,
            heading_error=0.0, phase="approach", collision_geom=hit, long_mode=mode,
        )  # fmt: skip
    frame = history_frame(rec.table())
    if not (frame["role"] == "ego").any():
        return
    old = _old_pandas_kpis(frame)
    ego_mode = [m for m, (*_, p) in zip([c[5] for c in cells], cells, strict=True) if not p]
    assert old["comfort_steps"] == sum(1 for m in ego_mode if m == "comfort")
    for new in (compute_kpis(frame, DT), compute_kpis(HistoryTable(rec.table().columns,
                                                                   rec._rows), DT)):  # fmt: skip
        for name, want in old.items():
            if name == "comfort_steps":
                continue
            got = float(new[name])
            if math.isnan(want):
                assert math.isnan(got), name
            else:
                assert got == want and math.copysign(1, got) == math.copysign(1, want), name
