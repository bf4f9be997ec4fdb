"""RSS drawn live in sumo-gui (issue 33): a real sumo-gui under Xvfb, its screenshot's
pixels checked for the overlay's colours (and their absence without the overlay)."""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

import sumo_erss
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.gui_overlay import PAIR_COLOURS, PLAN_COLOUR, PairState, RssOverlay
from sumo_erss.sim.step import StepListener, StepState

VIEW = "View #0"
SHOT_AT_S = 7.0  # merge / eramp-nc: T_LC^dec at 6.0 s, the main-lane car ahead in the gap


@pytest.fixture(scope="module")
def display() -> Iterator[str]:
    """A display: the one there is, else a private Xvfb; skipped when neither is there."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("no display and no Xvfb (apt-get install xvfb; .ci/run installs it)")
    read, write = os.pipe()
    proc = subprocess.Popen([xvfb, "-displayfd", str(write), "-screen", "0", "1280x900x24",
                             "-nolisten", "tcp"], pass_fds=(write,),
                            stderr=subprocess.DEVNULL)  # fmt: skip
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    try:
        yield f":{number}"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


class Screenshot(StepListener):
    """Centres the view on the ego at ``at_s`` and saves sumo-gui's picture (which SUMO
    writes at the next step)."""

    def __init__(self, at_s: float, path: Path) -> None:
        self.at_s, self.path = at_s, path

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        if abs(step.time_s - self.at_s) < 1e-6:
            x, y = sumo.api.vehicle.getPosition("ego")
            sumo.api.gui.setOffset(VIEW, x + 15.0, y)
            sumo.api.gui.setZoom(VIEW, 2500.0)
            sumo.api.gui.screenshot(VIEW, str(self.path))


def _shot(display: str, path: Path, overlay: bool, monkeypatch: pytest.MonkeyPatch) -> RssOverlay:
    monkeypatch.setenv("DISPLAY", display)
    drawer = RssOverlay()
    listeners = [drawer] if overlay else []
    result = sumo_erss.run("merge", planner="eramp-nc", gui=True,
                           listeners=[*listeners, Screenshot(SHOT_AT_S, path)],
                           overrides={"sim.duration_s": SHOT_AT_S + 1.0,
                                      "sim.sumo_args": ["--window-size", "1000,700"]})  # fmt: skip
    assert result.status != "error", result.traceback
    assert path.is_file()
    return drawer


def _pixels(path: Path, colour: tuple[int, int, int, int], tol: int = 12) -> int:
    from PIL import Image

    rgb = np.asarray(Image.open(path).convert("RGB"), dtype=int)
    return int((np.abs(rgb - np.array(colour[:3])).max(axis=2) <= tol).sum())


def test_show_rss_draws_the_plan_and_the_pairs_in_sumo_gui(
    display: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    drawer = _shot(display, tmp_path / "rss.png", True, monkeypatch)
    _shot(display, tmp_path / "plain.png", False, monkeypatch)
    plan = _pixels(tmp_path / "rss.png", PLAN_COLOUR)
    unsafe = _pixels(tmp_path / "rss.png", PAIR_COLOURS[PairState.UNSAFE])
    assert plan > 500 and unsafe > 300, (plan, unsafe)  # the sigmoid and its CP; the pair
    assert _pixels(tmp_path / "plain.png", PLAN_COLOUR) < 20  # not sumo-gui's own colours
    assert _pixels(tmp_path / "plain.png", PAIR_COLOURS[PairState.UNSAFE]) < 20
    assert drawer.drawn["plan"] > 0 and drawer.drawn["lead"] > 0 and drawer.drawn["pair"] > 0


def test_run_gui_show_rss_on_the_command_line(display: str) -> None:
    import sys

    env = {**os.environ, "DISPLAY": display}
    p = subprocess.run([sys.executable, "-m", "sumo_erss", "run", "merge", "--gui", "--show-rss"],
                       capture_output=True, text=True, env=env, timeout=300)  # fmt: skip
    assert p.returncode == 0, p.stdout + p.stderr
    assert "merge / eramp-nc / seed 1: completed" in p.stdout
