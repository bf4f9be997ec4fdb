"""The SUMO (or sumo-gui) process a TraCI run talks to, started and ended here.

``traci.start`` runs SUMO in the caller's process group with the caller's stdin, and
nothing ends it when the client is interrupted while it connects (its retry sleeps a
second): such a SUMO stayed behind, still listening, ignoring SIGTERM in its accept.
Here SUMO runs in a session (process group) of its own, so a Ctrl-C at the terminal
reaches only us, with stdin from /dev/null, and :meth:`SumoProcess.stop`, called on
every exit path, waits for it to end by itself, then sends SIGTERM to its group and
finally SIGKILL to the group (the wheel's ``sumo`` is a wrapper, the real SUMO its child).

SUMO's TraCI server (1.28, 1.29) has no option for the address it listens on: only
``--remote-port`` and ``--num-clients``, and it binds every interface. It closes that
listening socket once its one client is connected, so the exposure is the time from
SUMO opening the port to our connecting: the client tries 127.0.0.1 every 50 ms (not
traci's 1 s), and a SUMO that is not ended by its run is ended here.
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import time
from collections.abc import Sequence

#: how often the client tries to connect while SUMO loads, s
CONNECT_POLL_S = 0.05
#: how long SUMO may take to load before the connection is given up, s
CONNECT_TIMEOUT_S = 60.0
#: how long SUMO may take to end by itself after the client closed, then after SIGTERM, s
END_GRACE_S = 2.0
TERM_GRACE_S = 1.0


def free_loopback_port() -> int:
    """A TCP port free on 127.0.0.1 now (SUMO binds it a moment later)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


class SumoProcess:
    """One SUMO started with ``--remote-port`` in a process group of its own."""

    def __init__(self, command: Sequence[str]) -> None:
        self.port = free_loopback_port()
        self.args = [*command, "--remote-port", str(self.port)]
        self._proc = subprocess.Popen(
            self.args, stdin=subprocess.DEVNULL, start_new_session=True, close_fds=True
        )

    @property
    def pid(self) -> int:
        return self._proc.pid

    def exit_code(self) -> int | None:
        """SUMO's exit code, None while it runs."""
        return self._proc.poll()

    def _signal_group(self, sig: signal.Signals) -> None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(self._proc.pid, sig)  # (its group: start_new_session)

    def _waited(self, timeout_s: float) -> bool:
        try:
            self._proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return False
        return True

    def stop(self, grace_s: float = END_GRACE_S) -> None:
        """End SUMO and its group: ``grace_s`` to end by itself (after the client's
        close), then SIGTERM, then SIGKILL. Never raises; safe to call twice."""
        if self._proc.poll() is None and not self._waited(grace_s):
            self._signal_group(signal.SIGTERM)
            if not self._waited(TERM_GRACE_S):
                self._signal_group(signal.SIGKILL)
                self._waited(TERM_GRACE_S)
        # what is left in its group: the eclipse-sumo wheel's ``sumo`` is a Python
        # wrapper whose child is the real binary, which a SIGTERM ends only the wrapper of
        self._signal_group(signal.SIGKILL)


def connect_deadline() -> float:
    """The monotonic time by which SUMO must accept the connection."""
    return time.monotonic() + CONNECT_TIMEOUT_S
