"""examples/gui_screenshot.py under Xvfb: sumo-gui's own screenshot shows the route, the chosen
trajectory and the ego in its state's colour (sim/view.py). Skipped where xvfb-run is missing."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_acodwa.sim.view import ROUTE_COLOUR, STATE_COLOURS, TRAJECTORY_COLOUR

ROOT = Path(__file__).resolve().parent.parent
pytestmark = [pytest.mark.sumo, pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="needs xvfb-run")]


def _pixels(img: np.ndarray, rgba: tuple[int, int, int, int], tol: int = 12) -> int:
    return int(np.all(np.abs(img[..., :3].astype(int) - np.array(rgba[:3])) <= tol, axis=-1).sum())


def test_screenshot_shows_route_trajectory_and_ego_colour(tmp_path):
    import matplotlib.image
    out = tmp_path / "gui.png"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x900x24", sys.executable,
                        str(ROOT / "examples" / "gui_screenshot.py"), str(out), "--scenario", "paper_3",
                        "--step", "20", "--zoom", "600"], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "paper_3 after 20 steps, ego following" in r.stdout
    img = (matplotlib.image.imread(out) * 255).round().astype(np.uint8)
    assert img.shape[0] > 500 and img.shape[1] > 1000
    # a 0.3 m route line and a 0.2 m arc at 600 % zoom cover thousands of pixels; the ego's body more
    assert _pixels(img, ROUTE_COLOUR) > 2000
    assert _pixels(img, TRAJECTORY_COLOUR) > 2000
    assert _pixels(img, STATE_COLOURS["following"]) > 2000


def test_screenshot_without_display_says_so_in_one_line():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["PYTHONPATH"] = str(ROOT)
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "gui_screenshot.py"), "x.png"], env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "xvfb-run" in r.stderr
