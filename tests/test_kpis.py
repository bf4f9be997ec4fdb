"""KPIs from synthetic histories: merge interval, AMS = ML/MT, PO, counts, empty cells."""

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.metrics.export import history_frame
from sumo_erss.metrics.kpis import KPI_COLUMNS, compute_kpis
from sumo_erss.metrics.merge_interval import merge_interval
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


# --- NaN-skipping extremes, missing cells, a DataFrame or the loop's table ---------------

_float_or_nan = st.one_of(
    st.just(math.nan), st.just(0.0), st.floats(-50.0, 50.0, allow_nan=False), st.just(math.inf)
)


@settings(max_examples=300, deadline=None)
@given(st.lists(_float_or_nan, min_size=0, max_size=12))
def test_nan_max_and_nan_min_skip_nan(values: list[float]) -> None:
    """docs/kpis.md: a peak (a lowest value) is the largest (smallest) value that is not
    NaN, infinities included, and NaN when no value is."""
    from sumo_erss.metrics.cells import nan_max, nan_min

    kept = [v for v in values if not math.isnan(v)]
    hi, lo = nan_max(np.array(values)), nan_min(values)
    if not kept:
        assert math.isnan(hi) and math.isnan(lo)
    else:
        assert hi == max(kept) and lo == min(kept)
        assert all(lo <= v <= hi for v in kept)


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from(["p1", "p2", "p10", math.nan, None]), _float_or_nan),
        min_size=1,
        max_size=15,
    )
)
def test_platoon_speed_drop_is_the_largest_drop_below_a_members_first_speed(
    rows: list[tuple[object, float]],
) -> None:
    """Per member (rows without an id belong to none): its first row's speed minus its
    lowest; the KPI is the largest of those that is a number."""
    from sumo_erss.metrics.history_table import HistoryTable
    from sumo_erss.metrics.kpis import _speed_drop

    speeds: dict[str, list[float]] = {}
    for vid, v in rows:
        if isinstance(vid, str):
            speeds.setdefault(vid, []).append(v)
    drops = []
    for vs in speeds.values():
        kept = [v for v in vs if not math.isnan(v)]
        if kept and not math.isnan(vs[0] - min(kept)):
            drops.append(vs[0] - min(kept))
    got = _speed_drop(HistoryTable(["id", "speed"], rows))
    assert (math.isnan(got) and not drops) or got == max(drops)
    if drops and not math.isinf(got):
        assert got >= 0.0 or all(math.isnan(vs[0]) for vs in speeds.values())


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


_cell = _float_or_nan  # (the recorder fills a float column with NaN, never None)
_text_cell = st.sampled_from(["", "p1", "p1;p2", "ego", math.nan, None])
_mode_cell = st.sampled_from(["", "comfort", "urgent", math.nan, None])


def _same(a: object, b: object) -> bool:
    return a == b or (isinstance(a, float) and isinstance(b, float) and a != a and b != b)


@settings(max_examples=150, deadline=None)
@given(
    st.lists(
        st.tuples(_cell, _cell, _cell, _cell, _text_cell, _mode_cell, st.booleans()),
        min_size=1,
        max_size=25,
    ),
    st.booleans(),
)
def test_kpis_with_missing_cells_follow_their_definitions(
    cells: list[tuple[object, ...]], pandas_na: bool
) -> None:
    """Histories with NaN, None (or pandas' NA) and missing text: the loop's table and
    a DataFrame of it give the same KPIs, and those with a one-line definition in
    docs/kpis.md have it (peaks skip NaN, sideslip counts only at >= 1 m/s, a missing
    collision cell is no collision)."""
    from sumo_erss.metrics.history_table import HistoryTable

    rec = Recorder()
    for k, (speed, slip, steer, yaw, hit, mode, platoon) in enumerate(cells):
        rec.add(
            t=k * DT, id="p1" if platoon else "ego", role="platoon" if platoon else "ego",
            speed=speed, sideslip=slip, steer=steer, yaw_rate=yaw, accel=0.0, d=0.0,
            heading_error=0.0, phase="approach", collision_geom=hit, long_mode=mode,
        )  # fmt: skip
    ego = [c for c in cells if not c[6]]
    if not ego:
        return
    frame = history_frame(rec.table())
    if pandas_na:  # a user's DataFrame with pandas' own missing value in its text columns
        for col in ("collision_geom", "long_mode"):
            frame[col] = frame[col].astype("string")
    table = compute_kpis(HistoryTable(rec.table().columns, rec._rows), DT)
    from_frame = compute_kpis(frame, DT)
    assert all(_same(table[k], from_frame[k]) for k in table), "a DataFrame differs"

    def peak(vals: list[float]) -> float:
        kept = [abs(v) for v in vals if not math.isnan(v)]
        return max(kept) if kept else math.nan

    speeds = [float(c[0]) for c in ego]  # type: ignore[arg-type]
    assert _same(table["max_abs_yaw_rate_radps"], peak([float(c[3]) for c in ego]))  # type: ignore[arg-type]
    assert _same(table["max_abs_steer_deg"], math.degrees(peak([float(c[2]) for c in ego])))  # type: ignore[arg-type]
    slip = [float(c[1]) if s >= 1.0 else 0.0 for c, s in zip(ego, speeds, strict=True)]  # type: ignore[arg-type]
    assert _same(table["max_abs_sideslip_rad"], peak(slip))
    kept = [v for v in speeds if not math.isnan(v)]
    assert _same(table["ego_min_speed_mps"], min(kept) if kept else math.nan)
    if all(not isinstance(c[4], str) or c[4] == "" for c in cells):
        assert table["collisions_geom"] == 0
