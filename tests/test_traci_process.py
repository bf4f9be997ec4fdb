"""The TraCI backend's SUMO is never left behind (review issue 27, item 7): a real
``sumo-erss run merge --backend traci`` interrupted (SIGINT, SIGTERM) while its client
connects, or mid-run, returns within seconds and leaves no SUMO alive; SUMO runs in a
process group of its own and, once connected, listens on no interface."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _sumo_processes(marker: str) -> list[int]:
    """Live SUMO processes started with ``marker`` in their environment (any parent)."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            comm = (entry / "comm").read_text().strip()
            state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
            environ = (entry / "environ").read_bytes()
        except OSError:
            continue
        if comm.startswith("sumo") and state != "Z" and marker.encode() in environ:
            found.append(int(entry.name))
    return found


def _start(marker: str, *extra: str) -> subprocess.Popen[str]:
    env = {**os.environ, "SUMO_ERSS_TEST_MARK": marker, "PYTHONPATH": str(ROOT / "tests")}
    cmd = [sys.executable, "-m", "sumo_erss", "run", "merge", "--backend", "traci", *extra]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def _wait_for_sumo(marker: str, proc: subprocess.Popen[str], timeout_s: float = 30.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if _sumo_processes(marker):
            return
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.005)
    raise AssertionError("SUMO did not start")


def _stop_and_check(proc: subprocess.Popen[str], sig: signal.Signals, marker: str) -> str:
    t0 = time.monotonic()
    proc.send_signal(sig)  # the parent alone, as a supervisor would
    try:
        _, err = proc.communicate(timeout=15)
    finally:
        for pid in _sumo_processes(marker):  # (a failed test leaves nothing either)
            os.kill(pid, signal.SIGKILL)
    took_s = time.monotonic() - t0
    assert took_s < 6.0, took_s
    assert _sumo_processes(marker) == []
    return err


@pytest.mark.parametrize("delay_s", [0.0, 0.02, 0.05, 0.1, 0.3])
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupt_while_connecting_leaves_no_sumo(delay_s: float, sig: signal.Signals) -> None:
    marker = uuid.uuid4().hex
    proc = _start(marker)
    _wait_for_sumo(marker, proc)  # SUMO started: the client connects now
    time.sleep(delay_s)
    err = _stop_and_check(proc, sig, marker)
    if proc.returncode != 0:  # (a run can be over before a late signal)
        assert proc.returncode == 130, err
        assert "Traceback" not in err, err


def _socket_inodes(pids: list[int]) -> set[str]:
    inodes = set()
    for fd in (fd for pid in pids for fd in (Path("/proc") / str(pid) / "fd").iterdir()):
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith("socket:["):
            inodes.add(target[len("socket:[") : -1])
    return inodes


def _tcp_rows(inodes: set[str]) -> list[tuple[str, str, str]]:
    """(local address, remote address, state) of the TCP sockets with these inodes."""
    rows = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            f = line.split()
            if f[9] in inodes:
                rows.append((f[1], f[2], f[3]))
    return rows


def test_a_connected_sumo_listens_nowhere_and_ends_with_its_run() -> None:
    """Mid-run (the planner hangs): SUMO's only TCP socket is the connection from
    127.0.0.1, no listening socket; it has a process group of its own; SIGTERM to the
    run ends both within seconds."""
    marker = uuid.uuid4().hex
    proc = _start(marker, "--planner", "study_planners:HangingPlanner")
    _wait_for_sumo(marker, proc)
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline:
        pids = _sumo_processes(marker)  # (the wheel's sumo: a wrapper and the binary)
        if any(state == "01" for _, _, state in _tcp_rows(_socket_inodes(pids))):
            break  # connected
        time.sleep(0.05)
    time.sleep(0.5)
    pids = _sumo_processes(marker)
    rows = _tcp_rows(_socket_inodes(pids))
    assert rows, "SUMO has no TCP socket"
    assert all(state == "01" for _, _, state in rows), rows  # no LISTEN (0A)
    assert all(
        local.startswith("0100007F:") and remote.startswith("0100007F:")
        for local, remote, _ in rows
    ), rows
    groups = {os.getpgid(pid) for pid in pids}
    assert len(groups) == 1 and groups & set(pids), groups  # one group of its own,
    assert os.getpgid(proc.pid) not in groups  # not the run's
    err = _stop_and_check(proc, signal.SIGTERM, marker)
    assert proc.returncode == 130, err
