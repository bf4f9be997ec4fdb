"""The command line: listings, a real run, and exit code 2 with a one-line message on bad input."""

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from sumo_erss.metrics.kpis import KPI_COLUMNS
from sumo_erss.sim.recorder import TRAJECTORY_COLUMNS


def cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "sumo_erss", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def test_lists() -> None:
    out = cli("scenarios")
    assert out.returncode == 0 and "merge" in out.stdout
    out = cli("planners")
    assert out.returncode == 0 and "eramp-nc" in out.stdout


def test_run_writes_three_files(tmp_path: Path) -> None:
    out = cli("run", "merge", "--planner", "eramp-nc", "--seed", "1", "--out", str(tmp_path))
    assert out.returncode == 0, out.stderr
    assert "completed" in out.stdout
    kpis = pd.read_csv(tmp_path / "kpis.csv")
    assert list(kpis.columns) == ["scenario", "planner", "seed", "status", *KPI_COLUMNS]
    assert kpis.loc[0, "status"] == "completed"
    traj = pd.read_csv(tmp_path / "trajectory.csv")
    assert list(traj.columns) == list(TRAJECTORY_COLUMNS)
    assert (tmp_path / "run.json").read_text().count('"lane_change_decision"') >= 1


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (("run", "nowhere"), "scenario: unknown name 'nowhere'"),
        (
            ("run", "merge", "--planner", "magic"),
            "planner: unknown name 'magic'; allowed: eramp-nc",
        ),
        (("run", "merge", "--set", "rss.foo=1"), "--set rss.foo: unknown key"),
        (("run", "merge", "--set", "seed=x"), "--set seed: 'x' is not a valid int"),
        (
            ("run", "merge", "--set", "rss.brake_min_mps2=0"),
            ": rss.brake_min_mps2: must be in (0, 20]",
        ),
        (
            ("run", "merge", "--set", "rss.brake_min_mps2=9"),
            "rss.brake_min_mps2: must be <= rss.brake",
        ),
        (("run", "merge", "--set", "broken"), "expected key=value"),
        (("reproduce", "--seeds", "0"), "reproduce --seeds: must be a number of seeds >= 1"),
        (("reproduce", "--seeds", "-3"), "reproduce --seeds: must be a number of seeds >= 1"),
        (("rss", "--preset", "nosuch"), "rss: rss.preset: unknown name 'nosuch'"),
        (("rss", "--response-time", "-1"), "response_time_s"),
        (("run", "merge", "--sumo-args", "-Z 1"), "sim.sumo_args: -Z is not an option of this"),
        (("run", "merge", "--sumo-args", "-C x.xml"), "-C (--save-configuration) is set by"),
        (("study", "run", "--scenario", "merge", "--planner", "sumo", "--seeds", "-1-2",
          "--out", "never"), "--seeds: seeds are integers 0..2147483647"),
        (("study", "run", "--scenario", "merge", "--planner", "sumo", "--seeds=-1",
          "--out", "never"), "--seeds: seeds are integers 0..2147483647"),
    ],
)  # fmt: skip
def test_bad_input_exit_2(args: tuple[str, ...], needle: str) -> None:
    out = cli(*args)
    assert out.returncode == 2, out.stdout + out.stderr
    assert needle in out.stderr
    assert "Traceback" not in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1


def test_malformed_toml(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [\n", encoding="utf-8")
    out = cli("run", str(bad))
    assert out.returncode == 2 and "malformed TOML" in out.stderr and "Traceback" not in out.stderr


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        ("<net><edge id=", "broken.net.xml: not a readable SUMO network"),
        (
            '<net version="1.20">\n</net>\n',
            "road.target_lanes: the network has no lane 'main_in_0'",
        ),
        # a truncated <net> crashes SUMO 1.28 itself: it must never reach SUMO
        ("<net>", "broken.net.xml: not a readable SUMO network"),
    ],
)
def test_corrupt_network(tmp_path: Path, root: Path, content: str, needle: str) -> None:
    net = tmp_path / "broken.net.xml"
    net.write_text(content, encoding="utf-8")
    text = (root / "scenarios" / "merge.toml").read_text(encoding="utf-8")
    text = text.replace('"../networks/onramp/onramp.net.xml"', f'"{net}"')
    text = text.replace('"../', f'"{root}/')
    toml = tmp_path / "corrupt.toml"
    toml.write_text(text, encoding="utf-8")
    out = cli("run", str(toml))
    assert out.returncode == 2, out.stdout + out.stderr
    assert needle in out.stderr
    assert "Traceback" not in out.stderr


@pytest.mark.skipif(os.geteuid() == 0, reason="root can write anywhere")
def test_unwritable_out_non_root(tmp_path: Path) -> None:
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    out = cli("run", "merge", "--out", str(ro / "x"))
    assert out.returncode == 2 and "cannot be written" in out.stderr


def test_unwritable_out(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("", encoding="utf-8")
    out = cli("run", "merge", "--out", str(blocker / "sub"))
    assert out.returncode == 2
    assert "--out" in out.stderr and "cannot be written" in out.stderr
    assert "Traceback" not in out.stderr


def test_failed_run_exits_1(tmp_path: Path, nogap_toml: Path) -> None:
    out = cli("run", str(nogap_toml), "--set", "sim.duration_s=24")
    assert out.returncode == 1, out.stdout + out.stderr
    assert "merge_failed" in out.stdout


@pytest.mark.parametrize("command", [("kpis",), ("planners",), ("scenarios",), ("rss",)])
def test_closed_stdout_is_quiet(command: tuple[str, ...]) -> None:
    """``sumo-erss kpis | head``: the reader closes the pipe before the output is written;
    the command stops with 141 (SIGPIPE's shell code) and no BrokenPipeError traceback."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "sumo_erss", *command],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # the reader is gone before the child has started writing
    err = proc.stderr.read()
    assert proc.wait(timeout=60) == 141, err
    assert err == ""


def test_sumo_args_value_starting_with_dash(tmp_path: Path) -> None:
    """``--sumo-args "--emission-output=em.xml"`` (no space: argparse took it for an option
    of its own) reaches SUMO, which writes the file."""
    out = cli("run", "merge", "--set", "sim.duration_s=1", "--sumo-args",
              "--emission-output=em.xml", cwd=tmp_path)  # fmt: skip
    assert out.returncode in (0, 1), out.stderr
    assert (tmp_path / "em.xml").is_file()


def test_short_sumo_option_checked_before_the_folder(tmp_path: Path) -> None:
    out = cli("run", "merge", "--sumo-args", "-Z 1", "--out", str(tmp_path / "run"))
    assert out.returncode == 2 and "-Z is not an option" in out.stderr, out.stderr
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize(
    ("flag", "item", "needle"),
    [
        ("--grid", "rss.nosuch=1,2", "error: --grid rss.nosuch: unknown key; allowed under rss"),
        ("--grid", "sim.duration_s=1,x", "error: --grid sim.duration_s: 'x' is not a valid float"),
        ("--set", "sim.duration_s=x", "error: --set sim.duration_s: 'x' is not a valid float"),
    ],
)
def test_study_key_errors_name_their_flag(flag: str, item: str, needle: str) -> None:
    out = cli("study", "run", "--scenario", "merge", "--planner", "sumo", flag, item,
              "--out", "never")  # fmt: skip
    assert out.returncode == 2, out.stderr
    assert needle in out.stderr and len(out.stderr.strip().splitlines()) == 1


def test_study_unwritable_out_checked_first(tmp_path: Path) -> None:
    """The --out check runs before the study starts its workers: its own message, not the
    OSError the study folder's creation met."""
    blocker = tmp_path / "file"
    blocker.write_text("", encoding="utf-8")
    for out_dir in (blocker, blocker / "sub"):
        out = cli("study", "run", "--scenario", "merge", "--planner", "sumo", "--out",
                  str(out_dir))  # fmt: skip
        assert out.returncode == 2, out.stderr
        assert f"--out {out_dir}: " in out.stderr and "Traceback" not in out.stderr
        assert "is a file" in out.stderr or "no write access" in out.stderr, out.stderr


def test_missing_network_names_the_file_once() -> None:
    out = cli("run", "merge", "--set", "network=/nonexist.net.xml")
    assert out.returncode == 2, out.stderr
    assert "network: file not found: /nonexist.net.xml" in out.stderr
    assert out.stderr.count("merge.toml") == 1, out.stderr
