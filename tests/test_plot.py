"""trajectory.png: the drawing helper process (metrics/plot.py's Painter) and its fallback."""

import logging
import subprocess
import sys

import numpy as np

from sumo_acodwa.geometry import Disc, DrivableArea, Rect, ShapeSet
from sumo_acodwa.metrics.plot import Painter, draw_run, run_job


def _job(path):
    area = DrivableArea.box(0, -5, 60, 5)
    static = ShapeSet.from_shapes([Rect(20, 2, 0, 4.5, 1.8, kind="vehicle"), Disc(35, -2, 0.3, kind="poi")])
    xy = np.stack([np.linspace(2, 55, 80), np.sin(np.linspace(0, 3, 80))], -1)
    return run_job(path, area, static, xy, np.linspace(0, 8, 80), [xy[::10]], (2, 0), (55, 0), "test run")


def test_the_helper_draws_the_same_picture_as_this_process(tmp_path, caplog):
    here, there = tmp_path / "here.png", tmp_path / "there.png"
    draw_run(**_job(here))
    painter = Painter.start()
    assert painter.proc is not None
    helper = painter.proc
    with caplog.at_level(logging.WARNING):
        painter.draw([_job(there)])
    assert helper.returncode == 0 and painter.proc is None          # the helper drew it and is gone
    assert not [r for r in caplog.records if "helper" in r.getMessage()]
    assert there.read_bytes() == here.read_bytes() and len(here.read_bytes()) > 5000


def test_a_failed_helper_costs_no_picture(tmp_path, caplog):
    dead = subprocess.Popen([sys.executable, "-c", "import sys; sys.stdin.read(); sys.exit('no matplotlib here')"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    with caplog.at_level(logging.WARNING):
        Painter(dead).draw([_job(tmp_path / "a.png"), _job(tmp_path / "b.png")])
    assert (tmp_path / "a.png").stat().st_size > 5000 and (tmp_path / "b.png").stat().st_size > 5000
    msg = " ".join(r.getMessage() for r in caplog.records)
    assert "drew 0 of 2 pictures (no matplotlib here)" in msg


def test_an_unused_helper_is_stopped(tmp_path):
    painter = Painter.start()
    proc = painter.proc
    assert proc is not None
    painter.close()
    assert proc.poll() is not None and painter.proc is None
    painter.draw([_job(tmp_path / "c.png")])          # after close: drawn here
    assert (tmp_path / "c.png").stat().st_size > 5000
