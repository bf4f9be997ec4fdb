"""`sumo-erss animate RUN_DIR` (issue 33): a GIF of a run in (s, d) through Pillow, no
ffmpeg needed; MP4 only with ffmpeg; bad options are exit 2 before anything is drawn."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image

import sumo_erss


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "sumo_erss", *args], capture_output=True,
                          text=True, timeout=300)  # fmt: skip


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("demo") / "run"
    sumo_erss.run("merge", planner="eramp-nc", seed=1).write(out)  # make demo's run
    return out


def test_animate_writes_a_gif_of_the_demo(demo: Path) -> None:
    p = _cli("animate", str(demo))
    assert p.returncode == 0, p.stderr
    gif = demo / "animation.gif"
    assert p.stdout.strip() == f"wrote {gif}"
    steps = pd.read_csv(demo / "trajectory.csv").query("role == 'ego'")["t"].nunique()
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.size == (700, 315)  # 7 in at 100 dpi
        assert im.n_frames == math.ceil(steps / 2)  # a frame every 2 steps
        first = np.asarray(im.convert("RGB"))
        im.seek(im.n_frames - 1)
        last = np.asarray(im.convert("RGB"))
    assert (first != last).any()  # the window follows the ego
    # the run folder stays a run folder: a new run into it keeps the animation
    again = _cli("run", "merge", "--planner", "eramp-nc", "--out", str(demo))
    assert again.returncode == 0, again.stderr
    assert f"kept {gif}" in again.stdout


def test_animate_bad_options_are_exit_2(demo: Path, tmp_path: Path) -> None:
    p = _cli("animate", str(demo), "--format", "avi")
    assert p.returncode == 2 and "must be one of gif, mp4, got 'avi'" in p.stderr
    p = _cli("animate", str(demo), "--fps", "0")
    assert p.returncode == 2 and "--fps" in p.stderr
    p = _cli("animate", str(tmp_path))
    assert p.returncode == 2 and "holds no trajectory.csv" in p.stderr
    if shutil.which("ffmpeg") is None:
        p = _cli("animate", str(demo), "--format", "mp4")
        assert p.returncode == 2 and "needs ffmpeg" in p.stderr
    assert "Traceback" not in p.stderr


def test_plot_options_and_show_rss_needs_gui(demo: Path) -> None:
    p = _cli("plot", str(demo), "--frame", "world", "--width", "one", "--format", "svg")
    assert p.returncode == 0, p.stderr
    text = (demo / "paths.svg").read_text(encoding="utf-8")
    assert ">x [m]<" in text and 'width="252pt"' in text
    p = _cli("run", "merge", "--show-rss")
    assert p.returncode == 2 and "only with --gui" in p.stderr
